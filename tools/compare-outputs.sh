#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs one pipestep-cli over the course scenes and every lesson, writing everything it prints
# and every file it writes into OUT, so that two builds can be compared byte for byte:
#   tools/compare-outputs.sh OLD/pipestep-cli old-out
#   tools/compare-outputs.sh NEW/pipestep-cli new-out
#   diff -r old-out new-out
# Each run happens in the same place (then moved to OUT), so that the texts, which name the
# folders written, do not differ by where they were written.
set -uo pipefail
cli=$(realpath "$1")
out=$(realpath -m "$2")
here=$(cd "$(dirname "$0")/.." && pwd)
scenes=$here/tests/data/scenes
work=${TMPDIR:-/tmp}/pipestep-compare-outputs
rm -rf "$out" "$work" && mkdir -p "$work" && cd "$work" || exit 1
cp -r "$here/lessons" lessons
cp "$scenes"/*.txt .
run() { # NAME ARGS...: stdout, stderr and the exit code into NAME.txt
    local name=$1
    shift
    { "$cli" "$@"; echo "exit $?"; } >"$name.txt" 2>&1
}
for scene in *.txt; do
    base=${scene%.txt}
    run "check-$base" check "$scene"
    run "render-$base" render "$scene" --out "render-$base"
    run "render-$base-turned" render "$scene" --out "render-$base-turned" --rotate-y 30 \
        --rotate-x -20 --shading gouraud --light 1,-1,-1:0.8,0.6,0.4
    run "render-$base-comp261" render "$scene" --out "render-$base-comp261" --convention comp261
    run "explain-$base" explain "$scene" --polygon 0
done
for lesson in lessons/*/; do
    name=$(basename "$lesson")
    run "check-$name" check "$lesson"
    run "lesson-$name" lesson "$lesson" --out "lesson-$name" --no-pdf
    run "worksheet-$name" lesson "$lesson" --out "worksheet-$name" --no-pdf --no-answers
done
run "animate-tetras" animate comp261-a-tetras.txt --out animate-tetras.gif
run "diff-tetras" diff render-comp261-a-tetras render-comp261-a-tetras-turned --out diff-tetras
cd / && mv "$work" "$out"
