#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The stage report against a COMP261 student's Java renderer.

docs/java/PipeStepFiles.java (the class the README gives students) is compiled with a reference
implementation of the assignment's Pipeline methods (tests/students/java), correct and with two
bugs students write; each writes its numbers into a folder, and `pipestep-cli diff SNAPSHOT
FOLDER` must name the stage where they first leave the lecture's: none for the correct one,
the cull for isHidden's n.z < 0, the edge lists for rows from (int) ymin (on scenes whose
fitted vertices are not whole numbers, where that bug shows). The README's copy of
the class must be the file's.

    stages.py PIPESTEP_CLI SOURCE_DIR SCENE_DIR WORK_DIR
"""
import glob
import os
import re
import shutil
import subprocess
import sys

CASES = [("", "none"), ("cull-sign", "cull"), ("edge-rows", "edges")]
SCENES = [("comp261-a-shapes.txt", 400, 300), ("comp261-a-car.txt", 240, 320)]


def main():
    cli, source, scenes, work = sys.argv[1:5]
    shutil.rmtree(work, ignore_errors=True)
    classes = os.path.join(work, "classes")
    os.makedirs(classes)
    writer = os.path.join(source, "docs", "java", "PipeStepFiles.java")
    with open(os.path.join(source, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    with open(writer, encoding="utf-8") as f:
        if f.read().strip() not in readme:
            print("README.md does not hold docs/java/PipeStepFiles.java as it is")
            return 1
    sources = sorted(glob.glob(os.path.join(source, "tests", "students", "java", "renderer",
                                            "*.java"))) + [writer]
    subprocess.run(["javac", "-Xlint:all", "-Werror", "-d", classes] + sources, check=True)
    failures = 0
    for scene, width, height in SCENES:
        path = os.path.join(scenes, scene)
        for convention in ["comp261", "pixel-centres"]:
            snapshot = os.path.join(work, f"{scene}-{convention}")
            subprocess.run([cli, "render", path, "--out", snapshot, "--convention", convention,
                            "--size", f"{width}x{height}"], check=True, capture_output=True)
            for bug, stage in CASES:
                folder = os.path.join(work, f"{scene}-{bug or 'correct'}")
                if not os.path.isdir(folder):
                    subprocess.run(["java", f"-Dpipestep.bug={bug}", "-cp", classes,
                                    "renderer.Main", path, folder, str(width), str(height)],
                                   check=True)
                r = subprocess.run([cli, "diff", snapshot, folder, "--out", folder + "-diff",
                                    "--diagnose"], capture_output=True, text=True)
                first = re.search(r"^first_stage=(\S+)", r.stdout, re.M)
                best = re.search(r"^best=(\S+)", r.stdout, re.M)
                ok = r.returncode in (0, 3) and first and first.group(1) == stage
                # The correct renderer is never told it has a mistake (its floats may still
                # put a pixel where two polygons meet at nearly one depth to the other).
                if not bug:
                    ok = ok and (not best or best.group(1) == "none")
                    ok = ok and (r.returncode == 0) == (best is None)
                print(f"{'ok  ' if ok else 'FAIL'} {scene} under {convention}, "
                      f"{bug or 'correct'}: {first.group(0) if first else r.stdout + r.stderr}")
                failures += not ok
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
