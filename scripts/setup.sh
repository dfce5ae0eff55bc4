#!/usr/bin/env bash
# scripts/setup.sh: install the Debian 12 packages Facet needs to build, test and fuzz.
#
# Checks each package with dpkg-query and calls apt-get (update + install) only when one is
# missing, so a machine that has everything needs no network. Needs root (or sudo) only then.
# scripts/demo.sh and scripts/test.sh run it first; running it again is harmless.
set -euo pipefail

# Why each one is there: see README.md, "Dependencies".
packages=(
    cmake ninja-build pkg-config g++       # the build (GCC is the release and sanitizer compiler)
    clang libclang-rt-14-dev               # the fuzz build: clang 14 and its libFuzzer runtime
    libglm-dev libstb-dev libfast-float-dev libcli11-dev zlib1g-dev
    libgif-dev                             # animated GIFs (facet render --turntable)
    libgtest-dev libbenchmark-dev          # tests and benchmarks
    libosmesa6-dev                         # Mesa: the conformance oracle and the speed baseline
    libsdl2-dev                            # the interactive window, facet view
    xvfb xdotool                           # the `window` tests: an X server without a display,
                                           # and mouse and keys sent to facet view on it
    libimgui-dev                           # the window's menus (Dear ImGui), drawn by Facet
    libmeshoptimizer-dev                   # facet view's simplified mesh while the camera moves
    admesh                                 # the reference the corpus test of facet check and
                                           # bench/check_vs_admesh.sh compare with
)

missing=()
for package in "${packages[@]}"; do
    status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
    [[ "$status" == "install ok installed" ]] || missing+=("$package")
done

if ((${#missing[@]} == 0)); then
    echo "setup: all ${#packages[@]} packages are installed"
    exit 0
fi

echo "setup: installing ${missing[*]}"
as_root=()
if ((EUID != 0)); then
    if command -v sudo >/dev/null; then
        as_root=(sudo)
    else
        echo "setup: not root and no sudo; run as root: apt-get install ${missing[*]}" >&2
        exit 1
    fi
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update
"${as_root[@]}" apt-get install -y --no-install-recommends "${missing[@]}" </dev/null
