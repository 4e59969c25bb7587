#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Draws PipeStep's icon, data/icons/pipestep.svg: a triangle rasterised into an 8 x 8 grid of
pixels, each pixel coloured by its depth as the heatmap colours it (viridis, near dark), the
triangle's edges over it and the scanline being drawn; then the PNG sizes the desktop menus
use, with ImageMagick (convert). Run it after changing the drawing; the files are committed."""
import pathlib
import subprocess

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "data" / "icons"
# Viridis at 0, 1/4, 1/2, 3/4, 1 (tools/make-colormaps.py has the whole table).
STOPS = [(68, 1, 84), (59, 82, 139), (33, 145, 140), (94, 201, 98), (253, 231, 37)]


def viridis(t):
    t = min(max(t, 0.0), 1.0) * (len(STOPS) - 1)
    i = min(int(t), len(STOPS) - 2)
    f = t - i
    a, b = STOPS[i], STOPS[i + 1]
    return "#%02x%02x%02x" % tuple(round(a[k] + (b[k] - a[k]) * f) for k in range(3))


def inside(p, a, b, c):
    def side(u, v, w):
        return (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0])
    s1, s2, s3 = side(a, b, p), side(b, c, p), side(c, a, p)
    return (s1 >= 0 and s2 >= 0 and s3 >= 0) or (s1 <= 0 and s2 <= 0 and s3 <= 0)


def svg():
    cell, origin, n = 24, 32, 8
    # The triangle in grid units (pixel centres at k + 0.5), z growing to the right.
    a, b, c = (0.4, 7.6), (3.2, 0.5), (7.6, 6.0)
    parts = ['<?xml version="1.0" encoding="UTF-8"?>',
             '<!-- SPDX-License-Identifier: MIT -->',
             '<svg xmlns="http://www.w3.org/2000/svg" width="256" height="256" '
             'viewBox="0 0 256 256">',
             '<rect x="8" y="8" width="240" height="240" rx="44" fill="#1d2230"/>',
             '<rect x="32" y="32" width="192" height="192" fill="#2b3244"/>']
    for y in range(n):
        for x in range(n):
            if inside((x + 0.5, y + 0.5), a, b, c):
                parts.append('<rect x="%d" y="%d" width="%d" height="%d" fill="%s"/>' % (
                    origin + x * cell, origin + y * cell, cell, cell, viridis(x / (n - 1))))
    for k in range(n + 1):
        at = origin + k * cell
        parts.append('<line x1="%d" y1="32" x2="%d" y2="224" stroke="#11151f" '
                     'stroke-width="2"/>' % (at, at))
        parts.append('<line x1="32" y1="%d" x2="224" y2="%d" stroke="#11151f" '
                     'stroke-width="2"/>' % (at, at))
    points = " ".join("%g,%g" % (origin + p[0] * cell, origin + p[1] * cell) for p in (a, b, c))
    parts.append('<polygon points="%s" fill="none" stroke="#ffeb00" stroke-width="7" '
                 'stroke-linejoin="round"/>' % points)
    scan = origin + 4.5 * cell
    parts.append('<line x1="20" y1="%g" x2="236" y2="%g" stroke="#ff3cc8" stroke-width="6" '
                 'stroke-linecap="round"/>' % (scan, scan))
    parts.append('</svg>')
    return "\n".join(parts) + "\n"


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "pipestep.svg").write_text(svg(), encoding="utf-8")
    for size in (16, 24, 32, 48, 64, 128, 256):
        subprocess.run(["convert", "-background", "none", "-density", str(max(72, size * 72 // 64)),
                        str(OUT / "pipestep.svg"), "-resize", "%dx%d" % (size, size),
                        "PNG32:" + str(OUT / ("pipestep-%d.png" % size))], check=True)


main()
