#!/usr/bin/env python3
"""Writes the scene files the lessons ship with, in the course's format A.

Every polygon is wound anticlockwise as seen from outside, the course's convention, so that
n = (v2 - v1) x (v3 - v2) is the outward normal and a face towards the viewer has n.z < 0.
Run it from anywhere; it rewrites the files under lessons/.
"""
import math
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent / "lessons"


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def outward(polygon, centre):
    """Orders the vertices so the lecture's normal points away from `centre`."""
    n = cross(sub(polygon[1], polygon[0]), sub(polygon[2], polygon[1]))
    middle = [sum(v[i] for v in polygon) / len(polygon) for i in range(3)]
    return polygon if dot(n, sub(middle, centre)) > 0 else list(reversed(polygon))


def rotate(p, yaw, pitch):
    """Right-handed Ry(yaw) then Rx(pitch), angles in degrees."""
    c, s = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
    x, y, z = p[0] * c + p[2] * s, p[1], -p[0] * s + p[2] * c
    c, s = math.cos(math.radians(pitch)), math.sin(math.radians(pitch))
    return [x, y * c - z * s, y * s + z * c]


def box(centre, size, yaw, pitch, colour):
    """A box as 12 triangles, turned by yaw and pitch about its centre."""
    hx, hy, hz = (s / 2 for s in size)
    corners = [[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    corners = [[a + b for a, b in zip(rotate(c, yaw, pitch), centre)] for c in corners]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    triangles = []
    for a, b, c, d in faces:
        for t in ((a, b, c), (a, c, d)):
            triangles.append((outward([corners[i] for i in t], centre), colour))
    return triangles


def number(v):
    text = f"{v:.4f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def write(path, light, polygons):
    lines = [" ".join(number(v) for v in light)]
    for polygon, colour in polygons:
        coordinates = [number(v) for vertex in polygon for v in vertex]
        lines.append(" ".join(coordinates + [str(c) for c in colour]))
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n")
    print(f"wrote {path.relative_to(ROOT.parent)}: {len(polygons)} polygons")


# Lesson 8: two blocks that pass through each other, so the z-buffer decides pixel by pixel.
write(ROOT / "08-z-buffer" / "blocks.txt", [0.5, -0.6, -0.62],
      box([0, 0, 0], [200, 120, 120], 30, 25, (230, 120, 40)) +
      box([60, -10, 10], [80, 220, 80], -25, 25, (60, 140, 230)))
