#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Sets up a Debian 12 machine for PipeStep, builds it, and then runs it or its tests.
#
#   ./build.sh run       install what is missing, build, open the debugger on a lesson scene
#   ./build.sh test      install what is missing, build, run the whole test suite
#   ./build.sh build     install what is missing and build, nothing more
#   ./build.sh sanitize  the whole test suite again, built with AddressSanitizer and
#                        UndefinedBehaviorSanitizer, in build-sanitize/
#   ./build.sh package   build, then the Debian package: build/pipestep_VERSION_ARCH.deb
#   ./build.sh web       core and the readers compiled to WebAssembly, in build-web/
#
# Works as root or as a user with sudo. The build goes to build/ (Ninja, Release).
set -euo pipefail
cd "$(dirname "$0")"

packages=(cmake ninja-build g++ qt6-base-dev libglm-dev nlohmann-json3-dev libfmt-dev
          libfast-float-dev libgif-dev libgl-dev fonts-dejavu-core
          python3) # the lesson-oracle test
# The tests also run under a comma-decimal locale, check the desktop entry, the AppStream
# metainfo and the manual pages with the distributions' own tools, and stop a write part way
# with strace (a kill at a chosen rename, a signal at a chosen fsync), and compile the Java
# class students write their numbers with against a Java renderer of the test's own.
test_packages=(locales desktop-file-utils appstream man-db strace default-jdk-headless)

as_root() {
    if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

install_missing() {
    local missing=()
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
            missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return
    echo "Installing: ${missing[*]}"
    as_root apt-get update -qq
    as_root env DEBIAN_FRONTEND=noninteractive \
        apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# de_DE.UTF-8, for the tests that prove no number depends on the locale.
ensure_test_locale() {
    locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$' && return
    echo "Generating the de_DE.UTF-8 locale"
    as_root localedef -i de_DE -f UTF-8 de_DE.UTF-8
}

build() {
    cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPIPESTEP_WERROR=ON >/dev/null
    # Two jobs: the machines this is built on have two cores and the GUI sources are heavy.
    cmake --build build --parallel 2
}

case "${1:-}" in
run)
    install_missing "${packages[@]}"
    build
    exec ./build/src/app/pipestep lessons/08-z-buffer/blocks.txt
    ;;
test)
    install_missing "${packages[@]}" "${test_packages[@]}"
    ensure_test_locale
    build
    cd build && ctest --output-on-failure --timeout 600
    ;;
sanitize)
    install_missing "${packages[@]}" "${test_packages[@]}"
    ensure_test_locale
    cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Debug -DPIPESTEP_SANITIZE=ON \
        -DPIPESTEP_WERROR=ON >/dev/null
    cmake --build build-sanitize --parallel 2
    cd build-sanitize && ctest --output-on-failure --timeout 1200
    ;;
package)
    install_missing "${packages[@]}" dpkg-dev
    build
    cd build && rm -f pipestep_*.deb && cpack -G DEB
    ;;
build)
    install_missing "${packages[@]}"
    build
    ;;
web)
    install_missing emscripten cmake ninja-build libglm-dev libfmt-dev libfast-float-dev \
        nlohmann-json3-dev
    # Emscripten's optimizer finds Debian's acorn here, whichever Node runs it.
    export NODE_PATH=/usr/share/nodejs
    emcmake cmake -S . -B build-web -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build build-web --parallel 2
    ;;
*)
    sed -n '3,13p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
