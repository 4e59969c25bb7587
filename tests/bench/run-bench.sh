#!/usr/bin/env bash
# The README's Performance figures: spheres of about 1k, 10k, 100k and 1M triangles, fitted to
# 800x600 and 1920x1080 windows; then depth complexity at 1920x1080, unfitted: one quad (two
# triangles) covering the window, and 10 and 50 such quads back to front (every write passes)
# and front to back (only the first quad's do). Timed by pipestep-cli bench; build first
# (./build.sh build). Last, shiny against matte surfaces.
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
for layers in 1 10 50; do
    for order in back-to-front front-to-back; do
        [ "$layers" = 1 ] && [ "$order" = front-to-back ] && continue
        file=$spheres/layers-$layers-$order.obj
        [ -f "$file" ] || ./build/tests/bench/makelayers "$layers" "$order" 1920 1080 "$file"
        ./build/src/cli/pipestep-cli bench "$file" --no-fit --size 1920x1080 --frames "$frames"
    done
done
# Shiny surfaces against matte ones, taking turns, on the 100k sphere: flat (once a polygon)
# and Phong (at every pixel).
for shading in flat phong; do
    for specular in "" "--specular 0.6,20"; do
        # shellcheck disable=SC2086 # the option and its value are two words
        ./build/src/cli/pipestep-cli bench "$spheres/sphere-100000.obj" --size 1920x1080 \
            --frames "$frames" --shading "$shading" $specular
    done
done
