#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The diagnosis against students' renderers: renderer.py, correct and with one or two bugs,
on course scenes from two views, each image given to `pipestep-cli diff --diagnose`.

What must hold:
- a correct renderer (of the course's convention) is never told it has a mistake;
- of the visible bugs PipeStep knows (its mistakes on purpose, single and in pairs), at least
  9 in 10 are named so that re-rendering with the named mistakes, under the convention the
  diagnosis assumed, draws the student's picture (99.5% of pixels within 2 levels a channel);
- where a bug PipeStep does not know is in the set, at least 9 in 10 are told that no known
  mistake draws it (best=none), or that something else differs as well, unless what is named
  does draw the picture.

    check.py PIPESTEP_CLI SCENE_DIR WORK_DIR
"""
import os
import subprocess
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
RENDERER = os.path.join(HERE, "renderer.py")

SCENES = ["comp261-a-tetras.txt", "comp261-a-shapes.txt", "comp261-a-car.txt"]
VIEWS = [(0, 30), (20, -40)]
KNOWN = ["cull-sign", "no-cull", "normal-reversed", "light-reversed", "light-not-rotated",
         "normal-not-normalised", "clamp-before-reflectance", "rounded-spans",
         "truncated-spans", "last-row-drawn", "y-up", "depth-reversed", "channels-reversed",
         "no-clamp", "flat-depth", "ambient-twice", "last-column-drawn"]
UNKNOWN = ["no-ambient", "cos-not-clamped", "last-polygon-skipped"]
PAIRS = [("cull-sign", "light-not-rotated"), ("channels-reversed", "y-up"),
         ("rounded-spans", "normal-not-normalised"), ("light-not-rotated", "last-row-drawn"),
         ("truncated-spans", "clamp-before-reflectance"), ("depth-reversed", "channels-reversed"),
         ("ambient-twice", "cull-sign"), ("flat-depth", "channels-reversed"),
         ("last-row-drawn", "last-column-drawn"), ("no-clamp", "light-not-rotated"),
         ("no-ambient", "y-up"), ("last-polygon-skipped", "cull-sign")]


def read_png(path):
    """The pixels of an 8-bit RGB or RGBA PNG without interlacing, as (r, g, b) rows."""
    with open(path, "rb") as f:
        data = f.read()
    pos, idat, width, height, channels = 8, b"", 0, 0, 3
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big")
            channels = {2: 3, 6: 4}[body[9]]
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b, c = previous[i], previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        previous = line
    return rows


def share_within(a, b, levels=2):
    same = total = 0
    for row_a, row_b in zip(a, b):
        for p, q in zip(row_a, row_b):
            total += 1
            same += all(abs(p[c] - q[c]) <= levels for c in range(3))
    return same / total


def run(command):
    return subprocess.run(command, capture_output=True, text=True)


def main():
    cli, scenes, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    sets = [()] + [(b,) for b in KNOWN + UNKNOWN] + PAIRS
    counts = {"correct": [0, 0], "known": [0, 0], "unknown": [0, 0]}
    failures = []
    # Each scene from each view, and the tetrahedra unturned too: their fitted corners lie on
    # whole x, where a span's last column shows.
    views = [(scene, pitch, yaw) for scene in SCENES for pitch, yaw in VIEWS]
    views.append(("comp261-a-tetras.txt", 0, 0))
    for scene, pitch, yaw in views:
        path = os.path.join(scenes, scene)
        name = f"{scene[:-4]}-{pitch}-{yaw}"
        view = ["--rotate-x", str(pitch), "--rotate-y", str(yaw)]
        lecture = os.path.join(work, name + "-lecture")
        r = run([cli, "render", path, "--out", lecture] + view)
        if r.returncode != 0:
            print(r.stderr)
            return 2
        correct_png = os.path.join(work, name + "-correct.png")
        subprocess.run([sys.executable, RENDERER, path, correct_png] + view, check=True)
        correct = read_png(correct_png)
        for bugs in sets:
            label = f"{name} {'+'.join(bugs) or 'correct'}"
            png = os.path.join(work, f"{name}-{'-'.join(bugs) or 'none'}.png")
            argv = [sys.executable, RENDERER, path, png] + view
            for b in bugs:
                argv += ["--bug", b]
            subprocess.run(argv, check=True)
            theirs = read_png(png)
            if bugs and theirs == correct:
                continue  # not visible from here
            kind = ("correct" if not bugs
                    else "known" if all(b in KNOWN for b in bugs) else "unknown")
            counts[kind][1] += 1
            diff = run([cli, "diff", lecture, png, "--out", png + "-diff", "--diagnose"])
            out = diff.stdout
            best = next((l for l in out.splitlines() if l.startswith("best=")), None)
            named = best and not best.startswith("best=none")
            redraws = False
            if named:
                convention = "comp261" if "convention: Your image follows the comp261" in out \
                    else "pixel-centres"
                names = best.split()[0][len("best="):].split("+")
                again = os.path.join(work, "again")
                argv = [cli, "render", path, "--out", again, "--convention", convention] + view
                for m in names:
                    argv += ["--mistake", m]
                if run(argv).returncode == 0:
                    redraws = share_within(read_png(os.path.join(again, "image.png")),
                                           theirs) >= 0.995
            if kind == "correct":
                ok = not named
            elif kind == "known":
                ok = named and redraws
            else:
                ok = (not named) or redraws or "something else differs as well" in out
            counts[kind][0] += ok
            verdict = "ok  " if ok else "FAIL"
            print(f"{verdict} {label}: {best or out.splitlines()[0]}")
            if not ok:
                failures.append(label)
    print()
    for kind, (good, total) in counts.items():
        print(f"{kind}: {good} of {total} as they should be")
    correct_ok = counts["correct"][0] == counts["correct"][1]
    known_ok = counts["known"][0] * 10 >= counts["known"][1] * 9
    unknown_ok = counts["unknown"][0] * 10 >= counts["unknown"][1] * 9
    return 0 if correct_ok and known_ok and unknown_ok else 1


if __name__ == "__main__":
    sys.exit(main())
