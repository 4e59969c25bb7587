#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Debian package as a lab's administrator meets it: installed with apt from the file
# ./build.sh package made, its programs run from where they were installed (a lesson's scene
# rendered, every lesson checked, the window opened on a lesson by name, offscreen), its
# manual pages read, then removed, leaving nothing behind. Needs root or sudo.
#   tools/check-package.sh [build/pipestep_VERSION_ARCH.deb]
set -euo pipefail
cd "$(dirname "$0")/.."
package=$(realpath "${1:-$(ls build/pipestep_*.deb | head -n 1)}")

as_root() {
    if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$package" >/dev/null
remove() { as_root env DEBIAN_FRONTEND=noninteractive apt-get remove -y -qq pipestep >/dev/null; }
trap remove EXIT

out=$(mktemp -d)
[ "$(command -v pipestep-cli)" = /usr/bin/pipestep-cli ]
[ "$(command -v pipestep)" = /usr/bin/pipestep ]
pipestep-cli --version
pipestep --version
pipestep-cli render /usr/share/pipestep/lessons/05-hidden-polygons/cube.txt --out "$out/cube"
[ -s "$out/cube/image.png" ]
pipestep-cli check /usr/share/pipestep/lessons/*
pipestep-cli lesson 08-z-buffer --out "$out/handout" --no-pdf
[ -s "$out/handout/step-01/animation.gif" ]
QT_QPA_PLATFORM=offscreen HOME="$out" XDG_CONFIG_HOME="$out/.config" \
    pipestep --lesson 05-hidden-polygons --quit-after-load
for page in pipestep pipestep-cli; do
    dpkg -L pipestep | grep "/man1/$page.1" >/dev/null
    # A minimal image's dpkg may leave manual pages out (path-exclude): then there is none to
    # read, though the package has it.
    if [ -e "/usr/share/man/man1/$page.1" ]; then
        MANPAGER=cat MANWIDTH=80 man "$page" | grep "^NAME" >/dev/null
    else
        echo "check-package: $page(1) is in the package; this machine's dpkg leaves it out"
    fi
done
desktop-file-validate /usr/share/applications/pipestep.desktop >/dev/null # hints, no errors
[ -f /usr/share/icons/hicolor/48x48/apps/pipestep.png ]
dpkg -L pipestep | grep /usr/share/doc/pipestep/copyright >/dev/null
rm -rf "$out"

trap - EXIT
remove
if [ -e /usr/bin/pipestep ] || [ -e /usr/share/pipestep ]; then
    echo "check-package: the package left files behind" >&2
    exit 1
fi
echo "check-package: $(basename "$package") installed, ran and was removed"
