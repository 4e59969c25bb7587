#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Core and the readers as the web page runs them (WebAssembly, under Node) against the native
# build: every course scene and every lesson's scene read and run, the counts compared line for
# line. Run after ./build.sh build and ./build.sh web.
set -euo pipefail
cd "$(dirname "$0")/.."
native=build/tests/webcheck_native
web=build-web/web/pipestep_web_check.js
status=0
for scene in tests/data/scenes/*.txt lessons/*/*.txt; do
    expected=$("$native" "$scene")
    # Emscripten 3.1.6's glue wants Node's own fetch off.
    got=$(node --no-experimental-fetch "$web" "$scene")
    if [ "$expected" != "$got" ]; then
        echo "$scene: native '$expected', web '$got'"
        status=1
    fi
done
[ $status -eq 0 ] && echo "core and the readers agree, native and WebAssembly, on every scene"
exit $status
