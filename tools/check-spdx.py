#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Every source file of PipeStep starts with its SPDX licence line (after a #! line or an XML
declaration). Run with --add to add it where it is missing; without, exit 1 naming the files
that lack it (a test runs it so)."""
import pathlib
import sys

LINE = "SPDX-License-Identifier: MIT"
ROOT = pathlib.Path(__file__).resolve().parent.parent
SKIP = {"lessons", "docs", ".git", "node_modules"}


def comment(path):
    if path.suffix in (".cpp", ".h"):
        return "// " + LINE
    if path.suffix in (".ui", ".xml", ".svg"):
        return "<!-- " + LINE + " -->"
    if path.suffix == ".1":
        return '.\\" ' + LINE
    return "# " + LINE


def sources():
    for path in sorted(ROOT.rglob("*")):
        parts = path.relative_to(ROOT).parts
        # (Build folders, build*, are made, not written.)
        if (not path.is_file() or parts[0] in SKIP or parts[0].startswith("build")
                or "corpus" in parts):
            continue
        if (path.suffix in (".cpp", ".h", ".py", ".sh", ".ui", ".cmake", ".svg", ".1")
                or path.name in ("CMakeLists.txt", "run", "build.sh")
                or path.name.endswith(".metainfo.xml") or path.suffix == ".desktop"):
            yield path


def main():
    add = "--add" in sys.argv
    missing = []
    for path in sources():
        text = path.read_text(encoding="utf-8")
        head = text.splitlines()[:3]
        if any(LINE in line for line in head):
            continue
        if not add:
            missing.append(str(path.relative_to(ROOT)))
            continue
        lines = text.splitlines(keepends=True)
        at = 1 if lines and (lines[0].startswith("#!") or lines[0].startswith("<?xml")) else 0
        lines.insert(at, comment(path) + "\n")
        path.write_text("".join(lines), encoding="utf-8")
    if missing:
        print("no SPDX licence line in:", *missing, sep="\n  ")
        return 1
    return 0


sys.exit(main())
