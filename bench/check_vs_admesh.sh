#!/bin/sh
# bench/check_vs_admesh.sh BUILD [RUNS]: `facet check` against `admesh --exact` on the same
# 1M-facet closed binary STL (the torus of bench/bench_models.h, written by
# `BUILD/bench/bench_check --write-stl`), RUNS times each (default 5), interleaved, in the same
# minute. Prints the wall time of every run and the best of each, in milliseconds. Both read
# the file from the page cache (one untimed run of each first). admesh --exact matches edges
# by exact vertex position, as facet check does; without it admesh also searches for nearby
# edges. Needs admesh (scripts/setup.sh installs it).
set -eu
build=${1:?usage: $0 BUILD [RUNS]}
runs=${2:-5}
command -v admesh >/dev/null || { echo "admesh is not installed (scripts/setup.sh)" >&2; exit 2; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
file="$dir/torus_1m.stl"
"$build/bench/bench_check" --write-stl "$file"

# Milliseconds of wall time of one run of the command (output discarded).
millis() {
    start=$(date +%s%N)
    "$@" >/dev/null 2>&1 || true
    end=$(date +%s%N)
    echo $(((end - start) / 1000000))
}

millis "$build/frontends/facet" check "$file" >/dev/null
millis admesh --exact "$file" >/dev/null
best_facet=999999
best_admesh=999999
i=1
while [ "$i" -le "$runs" ]; do
    f=$(millis "$build/frontends/facet" check "$file")
    a=$(millis admesh --exact "$file")
    echo "run $i: facet check $f ms, admesh --exact $a ms"
    [ "$f" -lt "$best_facet" ] && best_facet=$f
    [ "$a" -lt "$best_admesh" ] && best_admesh=$a
    i=$((i + 1))
done
echo "best: facet check $best_facet ms, admesh --exact $best_admesh ms ($(uptime | sed 's/.*load/load/'))"
