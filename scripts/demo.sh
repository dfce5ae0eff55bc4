#!/usr/bin/env bash
# scripts/demo.sh: set up, build `facet` (Release, GCC) in build/, render the sample model.
#
# Writes out/bracket.png (out/ is ignored by git) and prints its path. Extra arguments go to
# `facet render`, e.g. `bash scripts/demo.sh --view top --material gold`.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$(pwd)

bash scripts/setup.sh

echo "==== demo: Release build of facet in build/ ===="
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ >/dev/null
ninja -C build -j "${FACET_JOBS:-2}" facet

mkdir -p out
output="$root/out/bracket.png"
echo "==== demo: facet render samples/bracket.stl ===="
build/frontends/facet render samples/bracket.stl -o "$output" --up +Z --view iso "$@"
echo "demo: wrote $output"
