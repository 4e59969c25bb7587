#!/usr/bin/env bash
# The README's Performance figures: spheres of about 1k, 10k, 100k and 1M triangles, fitted to
# 800x600 and 1920x1080 windows, timed by pipestep-cli bench. Build first (./build.sh build).
#   tests/bench/run-bench.sh [FRAMES]
set -euo pipefail
cd "$(dirname "$0")/../.."
frames=${1:-10}
spheres=${TMPDIR:-/tmp}/pipestep-bench
mkdir -p "$spheres"
for n in 1000 10000 100000 1000000; do
    [ -f "$spheres/sphere-$n.obj" ] || ./build/tests/bench/makesphere "$n" "$spheres/sphere-$n.obj"
done
for size in 800x600 1920x1080; do
    for n in 1000 10000 100000 1000000; do
        ./build/src/cli/pipestep-cli bench "$spheres/sphere-$n.obj" --size "$size" --frames "$frames"
    done
done
