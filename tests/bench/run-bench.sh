#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's Performance figures: spheres of about 1k, 10k, 100k and 1M triangles, fitted to
# 800x600 and 1920x1080 windows; then depth complexity at 1920x1080, unfitted: one quad (two
# triangles) covering the window, and 10 and 50 such quads back to front (every write passes)
# and front to back (only the first quad's do). Timed by pipestep-cli bench; build first
# (./build.sh build). Last, shiny against matte surfaces.
#   tests/bench/run-bench.sh [FRAMES]
#   tests/bench/run-bench.sh --short   each kind once, small and at one frame: that every
#                                      benchmark still runs and measures (a ctest does this)
set -euo pipefail
cd "$(dirname "$0")/../.."
frames=${1:-10}
sizes="800x600 1920x1080"
counts="1000 10000 100000 1000000"
layersList="1 10 50"
if [ "$frames" = --short ]; then
    frames=1 sizes=800x600 counts=1000 layersList="1 10"
fi
spheres=${TMPDIR:-/tmp}/pipestep-bench
mkdir -p "$spheres"
big=$spheres/sphere-$(echo "$counts" | tr ' ' '\n' | sed -n '$p').obj
for n in $counts; do
    [ -f "$spheres/sphere-$n.obj" ] || ./build/tests/bench/makesphere "$n" "$spheres/sphere-$n.obj"
done
for size in $sizes; do
    for n in $counts; do
        ./build/src/cli/pipestep-cli bench "$spheres/sphere-$n.obj" --size "$size" --frames "$frames"
    done
done
for layers in $layersList; do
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
        ./build/src/cli/pipestep-cli bench "$big" --size 1920x1080 \
            --frames "$frames" --shading "$shading" $specular
    done
done
# Animations for slides (the README's figures): the course's 968-triangle monkey at 600x600,
# the whole run a frame per polygon in the image view and in all three views, and a 36-frame
# turntable; wall time of pipestep-cli animate, the GIF written.
monkey=tests/data/scenes/comp261-a-monkey.txt
animations=("" "--view all" "--turntable 0:350:36" "--turntable 0:350:36 --view all")
[ "$frames" = 1 ] && animations=("" "--turntable 0:350:36")
if [ -f "$monkey" ]; then
    for args in "${animations[@]}"; do
        start=$(date +%s.%N)
        # shellcheck disable=SC2086 # the options are words
        ./build/src/cli/pipestep-cli animate "$monkey" --out "$spheres/monkey.gif" $args
        echo "animate ${args:-by polygon}: $(awk "BEGIN { print $(date +%s.%N) - $start }") s"
    done
fi
