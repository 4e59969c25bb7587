#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Starts the real application under Xvfb, drives it with the keyboard as a user would, and
# saves screenshots into docs/screenshots/ (the README shows them). Needs xvfb, imagemagick
# and xdotool: apt-get install xvfb imagemagick xdotool. Build first: ./build.sh build
#   tools/screenshots.sh [SCENE]
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-lessons/08-z-buffer/blocks.txt}
lesson=lessons/06-lambert-shading
out=docs/screenshots
mkdir -p "$out"
display=:97
Xvfb "$display" -screen 0 1600x1000x24 -nolisten tcp &
xvfb=$!
config=$(mktemp -d)
trap 'kill $app $xvfb 2>/dev/null || true; rm -rf "$config"' EXIT
sleep 1
export DISPLAY=$display XDG_CONFIG_HOME=$config QT_QPA_PLATFORM=xcb
start() { # ARGS...: the application, its window found and sized
    ./build/src/app/pipestep "$@" &
    app=$!
    window=""
    for _ in $(seq 50); do
        window=$(xdotool search --onlyvisible --name "PipeStep" 2>/dev/null | head -n 1) && [ -n "$window" ] && break
        sleep 0.2
    done
    [ -n "$window" ] || { echo "the window did not appear" >&2; exit 1; }
    xdotool windowsize --sync "$window" 1600 1000
    xdotool windowmove --sync "$window" 0 0
    sleep 1
}

shoot() { # NAME KEYS...
    local name=$1
    shift
    for key in "$@"; do
        xdotool windowfocus --sync "$window"
        xdotool key --window "$window" "$key"
        sleep 0.15
    done
    sleep 0.8
    import -window root "$out/$name.png"
    echo "$out/$name.png"
}

start "$scene"
shoot 01-input
shoot 02-cull F10 F10 F10
shoot 03-polygon F10 F10 F10
shoot 04-scanline ctrl+3 F10 F10 F10 F10 F10 F10 F10 F10
shoot 05-image F5
shoot 06-side-by-side alt+4 ctrl+2 Home F10 F10 F10 F10 F10 F10
shoot 07-presentation ctrl+shift+p
kill $app
sleep 0.5
rm -rf "$config"/*
start --lesson "$lesson"
shoot 08-lesson Page_Down Page_Down
