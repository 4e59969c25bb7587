#!/usr/bin/env bash
# Sets up a Debian 12 machine for PipeStep, builds it, and then runs it or its tests.
#
#   ./build.sh run     install what is missing, build, open the debugger on a lesson scene
#   ./build.sh test    install what is missing, build, run the whole test suite
#   ./build.sh build   install what is missing and build, nothing more
#
# Works as root or as a user with sudo. The build goes to build/ (Ninja, Release).
set -euo pipefail
cd "$(dirname "$0")"

packages=(cmake ninja-build g++ qt6-base-dev libglm-dev libtinyobjloader-dev libfmt-dev
          libfast-float-dev libgl-dev fonts-dejavu-core)

install_missing() {
    local missing=()
    for p in "${packages[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
            missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return
    local sudo=()
    [ "$(id -u)" -eq 0 ] || sudo=(sudo)
    echo "Installing: ${missing[*]}"
    "${sudo[@]}" apt-get update -qq
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
        apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

build() {
    cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
    # Two jobs: the machines this is built on have two cores and the GUI sources are heavy.
    cmake --build build --parallel 2
}

case "${1:-}" in
run)
    install_missing
    build
    exec ./build/src/app/pipestep lessons/08-z-buffer/blocks.txt
    ;;
test)
    install_missing
    build
    cd build && ctest --output-on-failure --timeout 600
    ;;
build)
    install_missing
    build
    ;;
*)
    sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
