#!/bin/sh
# bench/process_bench.sh: whole-process figures of loading (issue 10's second table): `facet info`
# of the generated models of bench/bench_models.h (a 1M-facet binary STL of 50 MB, its ASCII
# form of about 250 MB, a 100 MB VRML97 IndexedFaceSet), each file in the page cache, median
# wall time of RUNS runs and the peak RSS of `/usr/bin/time -v`.
#     bench/process_bench.sh BUILD_DIR [BUILD_DIR ...]   (RUNS=5, DIR=/tmp/facet-bench)
# Several build directories are measured interleaved, run by run, so their figures come from
# the same minute of a shared machine. The files are written once by the first build's
# write_bench_models.
set -eu
RUNS=${RUNS:-5}
DIR=${DIR:-/tmp/facet-bench}
[ $# -ge 1 ] || { echo "usage: $0 BUILD_DIR [BUILD_DIR ...]" >&2; exit 2; }
mkdir -p "$DIR"
[ -f "$DIR/sheet.wrl" ] || "$1/bench/write_bench_models" "$DIR" >/dev/null
for model in torus-binary.stl torus-ascii.stl sheet.wrl; do
    cat "$DIR/$model" >/dev/null # into the page cache
    for build in "$@"; do : >"$DIR/.times.$(echo "$build" | tr / _)"; done
    i=0
    while [ $i -lt "$RUNS" ]; do
        for build in "$@"; do
            log="$DIR/.times.$(echo "$build" | tr / _)"
            /usr/bin/time -f "%e %M" -o "$DIR/.one" "$build/frontends/facet" info "$DIR/$model" \
                >/dev/null
            cat "$DIR/.one" >>"$log"
        done
        i=$((i + 1))
    done
    size=$(stat -c %s "$DIR/$model")
    for build in "$@"; do
        log="$DIR/.times.$(echo "$build" | tr / _)"
        sort -n "$log" | awk -v n="$RUNS" -v model="$model" -v build="$build" -v size="$size" '
            { t[NR] = $1; if ($2 > rss) rss = $2 }
            END { printf "%-18s %-28s median %.2f s  peak RSS %.0f MB (%.2fx the file)\n",
                  model, build, t[int((n + 1) / 2)], rss / 1024, rss * 1024 / size }'
        rm -f "$log"
    done
done
rm -f "$DIR/.one"
