#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""A student's z-buffer renderer, written from the lecture and the COMP261 assignment alone.

It follows the assignment's own conventions, not PipeStep's: rows and pixels are sampled at
whole y and x, colours are truncated to 8 bits, the ambient light is the course GUI's slider at
its start (128 of 255) and the background is 128 grey. --bug NAME (repeatable) makes one of the
slips students make; with none it is a correct renderer of the course's kind. It writes a PNG
with the standard library only.

    renderer.py SCENE OUT.png [--size W H] [--rotate-x DEG] [--rotate-y DEG] [--bug NAME ...]

Reads the course's scene format A (line 1 the light direction, then x1 y1 z1 x2 y2 z2 x3 y3 z3
r g b per triangle).
"""
import argparse
import math
import struct
import sys
import zlib

BUGS = {
    # The mistakes PipeStep makes on purpose, as this renderer makes them.
    "cull-sign", "no-cull", "normal-reversed", "light-reversed", "light-not-rotated",
    "normal-not-normalised", "clamp-before-reflectance", "rounded-spans", "truncated-spans",
    "last-row-drawn", "y-up", "depth-reversed", "channels-reversed", "no-clamp", "flat-depth",
    "ambient-twice", "last-column-drawn",
    # Slips PipeStep does not make: the diagnosis must say it knows no mistake that draws them.
    "no-ambient", "cos-not-clamped", "last-polygon-skipped",
}


def read_scene(path):
    with open(path, encoding="utf-8") as f:
        rows = [line.split() for line in f if line.strip()]
    light = [float(v) for v in rows[0][:3]]
    triangles = []
    for row in rows[1:]:
        v = [float(x) for x in row[:9]]
        triangles.append(([v[0:3], v[3:6], v[6:9]], [int(c) for c in row[9:12]]))
    return light, triangles


def rotate_x(p, deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return [p[0], c * p[1] - s * p[2], s * p[1] + c * p[2]]


def rotate_y(p, deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return [c * p[0] + s * p[2], p[1], -s * p[0] + c * p[2]]


def float32(z):
    return struct.unpack("f", struct.pack("f", z))[0]


def render(scene, width, height, pitch, yaw, bugs):
    light, triangles = scene
    view = lambda p: rotate_x(rotate_y(p, yaw), pitch)  # the viewer looks along z
    turned = [([view(p) for p in tri], colour) for tri, colour in triangles]
    d = light if "light-not-rotated" in bugs else view(light)
    length = math.sqrt(sum(c * c for c in d))
    d = [c / length for c in d]
    if "light-reversed" in bugs:
        d = [-c for c in d]
    # Scale to fit the window, one factor for x, y and z, and centre.
    xs = [p[0] for tri, _ in turned for p in tri]
    ys = [p[1] for tri, _ in turned for p in tri]
    s = min(width / (max(xs) - min(xs)), height / (max(ys) - min(ys)))
    tx = (width - s * (max(xs) - min(xs))) / 2 - s * min(xs)
    ty = (height - s * (max(ys) - min(ys))) / 2 - s * min(ys)
    screen = [([[s * p[0] + tx, s * p[1] + ty, s * p[2]] for p in tri], colour)
              for tri, colour in turned]

    ambient = 128 / 255
    far = -math.inf if "depth-reversed" in bugs else math.inf
    depth = [far] * (width * height)
    image = [(128, 128, 128)] * (width * height)
    drawn = screen[:-1] if "last-polygon-skipped" in bugs else screen  # i < n - 1
    for tri, reflectance in drawn:
        v1, v2, v3 = tri
        a = [v2[i] - v1[i] for i in range(3)]
        b = [v3[i] - v2[i] for i in range(3)]
        if "normal-reversed" in bugs:
            a, b = b, a
        n = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
        if n == [0.0, 0.0, 0.0]:
            continue
        if "cull-sign" in bugs:
            if n[2] < 0:
                continue
        elif "no-cull" not in bugs and n[2] > 0:
            continue
        size = math.sqrt(sum(c * c for c in n))
        unit = n if "normal-not-normalised" in bugs else [c / size for c in n]
        cos = sum(unit[i] * d[i] for i in range(3))
        lit = cos if "cos-not-clamped" in bugs else max(0.0, cos)
        times = 0 if "no-ambient" in bugs else 2 if "ambient-twice" in bugs else 1
        light_in = times * ambient + lit
        colour = []
        for r in reflectance:
            if "clamp-before-reflectance" in bugs:
                value = min(1.0, light_in) * r / 255
            elif "no-clamp" in bugs:
                value = light_in * r / 255
            else:
                value = min(1.0, light_in * r / 255)
            byte = int(255 * value + 1e-9)  # (int), as the assignment's getShading
            byte = max(byte, 0)
            colour.append(byte & 255 if "no-clamp" in bugs else min(byte, 255))
        if "channels-reversed" in bugs:
            colour.reverse()
        colour = tuple(colour)

        # The edge list: for every whole y from the top vertex down, where the edges cross it.
        top = math.ceil(min(p[1] for p in tri))
        bottom = max(p[1] for p in tri)
        edges = [(tri[k], tri[(k + 1) % 3]) for k in range(3)]
        y = top
        while y < bottom or ("last-row-drawn" in bugs and y <= bottom):
            crossings = []
            for p, q in edges:
                if p[1] == q[1] or not (min(p[1], q[1]) <= y <= max(p[1], q[1])):
                    continue
                t = (y - p[1]) / (q[1] - p[1])
                crossings.append((p[0] + t * (q[0] - p[0]), p[2] + t * (q[2] - p[2])))
            if crossings and 0 <= y < height:
                xl, zl = min(crossings)
                xr, zr = max(crossings)
                if "rounded-spans" in bugs:
                    first, last = math.floor(xl + 0.5), math.floor(xr + 0.5)
                elif "truncated-spans" in bugs:
                    first, last = math.ceil(xl), int(xr) - 1
                elif "last-column-drawn" in bugs:
                    first, last = math.ceil(xl), math.floor(xr)
                else:
                    first, last = math.ceil(xl), math.ceil(xr) - 1
                slope = (zr - zl) / (xr - xl) if xr > xl else 0.0
                row = height - 1 - y if "y-up" in bugs else y
                for x in range(max(first, 0), min(last, width - 1) + 1):
                    z = v1[2] if "flat-depth" in bugs else zl + (x - xl) * slope
                    z = float32(z)
                    i = row * width + x
                    if (z > depth[i]) if "depth-reversed" in bugs else (z < depth[i]):
                        depth[i] = z
                        image[i] = colour
            y += 1
    return image


def write_png(path, width, height, pixels):
    raw = b"".join(b"\x00" + bytes(c for p in pixels[y * width:(y + 1) * width] for c in p)
                   for y in range(height))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 6)))
        f.write(chunk(b"IEND", b""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene")
    parser.add_argument("out")
    parser.add_argument("--size", nargs=2, type=int, default=[600, 600])
    parser.add_argument("--rotate-x", type=float, default=0.0)
    parser.add_argument("--rotate-y", type=float, default=0.0)
    parser.add_argument("--bug", action="append", default=[], choices=sorted(BUGS))
    args = parser.parse_args()
    width, height = args.size
    image = render(read_scene(args.scene), width, height, args.rotate_x, args.rotate_y,
                   set(args.bug))
    write_png(args.out, width, height, image)
    return 0


if __name__ == "__main__":
    sys.exit(main())
