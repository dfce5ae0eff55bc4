#!/bin/sh
# bench/process_bench.sh: whole-process figures (issue 10's second table), each file in the page
# cache, median wall time of RUNS runs and the peak RSS of `/usr/bin/time`:
# - `facet info` of the generated models of bench/bench_models.h (a 1M-facet binary STL of 50 MB,
#   its ASCII form of about 250 MB, a 100 MB VRML97 IndexedFaceSet);
# - `facet render` to a 1920x1080 PNG of the 1024-triangle torus (the fixed cost of a process:
#   start-up, framebuffer, PNG) and of the 1M-facet binary STL;
# - `facet render` at 1000x600 of every model of CORPUS (default ../shared/corpus beside the
#   repository; skipped when absent): the median of each and the slowest of those medians.
#     bench/process_bench.sh BUILD_DIR [BUILD_DIR ...]   (RUNS=5, DIR=/tmp/facet-bench)
# Several build directories are measured interleaved, run by run, so their figures come from
# the same minute of a shared machine. The files are written once by the first build's
# write_bench_models.
set -eu
RUNS=${RUNS:-5}
DIR=${DIR:-/tmp/facet-bench}
CORPUS=${CORPUS:-$(dirname "$0")/../../shared/corpus}
[ $# -ge 1 ] || { echo "usage: $0 BUILD_DIR [BUILD_DIR ...]" >&2; exit 2; }
mkdir -p "$DIR"
[ -f "$DIR/torus-1k.stl" ] || "$1/bench/write_bench_models" "$DIR" >/dev/null

# measure LABEL FILE ARGS...: `BUILD/frontends/facet ARGS...` RUNS times per build, interleaved;
# prints one line per build (median seconds, peak RSS, RSS / FILE's size). QUIET=1: only the
# medians, one per build, for the corpus summary.
measure() {
    label=$1 file=$2
    shift 2
    cat "$file" >/dev/null # into the page cache
    for build in $BUILDS; do : >"$DIR/.times.$(echo "$build" | tr / _)"; done
    i=0
    while [ $i -lt "$RUNS" ]; do
        for build in $BUILDS; do
            log="$DIR/.times.$(echo "$build" | tr / _)"
            /usr/bin/time -f "%e %M" -o "$DIR/.one" "$build/frontends/facet" "$@" >/dev/null 2>&1 ||
                true
            cat "$DIR/.one" >>"$log"
        done
        i=$((i + 1))
    done
    size=$(stat -c %s "$file")
    for build in $BUILDS; do
        log="$DIR/.times.$(echo "$build" | tr / _)"
        sort -n "$log" | awk -v n="$RUNS" -v label="$label" -v build="$build" -v size="$size" \
            -v quiet="${QUIET:-0}" '
            { t[NR] = $1; if ($2 > rss) rss = $2 }
            END {
                if (quiet) { printf "%s %.3f\n", build, t[int((n + 1) / 2)]; exit }
                printf "%-26s %-28s median %.3f s  peak RSS %.0f MB (%.2fx the file)\n",
                       label, build, t[int((n + 1) / 2)], rss / 1024, rss * 1024 / size }'
        rm -f "$log"
    done
}

BUILDS="$*"
for model in torus-binary.stl torus-ascii.stl sheet.wrl; do
    measure "info $model" "$DIR/$model" info "$DIR/$model"
done
for model in torus-1k.stl torus-binary.stl; do
    measure "render $model 1080p" "$DIR/$model" render "$DIR/$model" -o "$DIR/out.png" \
        --resolution 1920,1080
done

if [ -f "$CORPUS/MANIFEST.tsv" ]; then
    : >"$DIR/.corpus"
    for file in "$CORPUS"/*; do
        case $file in */MANIFEST.tsv | */README.md) continue ;; esac
        QUIET=1 measure corpus "$file" render "$file" -o "$DIR/out.png" --resolution 1000,600 |
            sed "s|\$| $(basename "$file")|" >>"$DIR/.corpus"
    done
    for build in $BUILDS; do
        grep "^$build " "$DIR/.corpus" | sort -k2 -n | awk -v build="$build" '
            { t[NR] = $2; name[NR] = $3 }
            END { printf "%-26s %-28s %d models: median of medians %.3f s, slowest %.3f s (%s)\n",
                  "render corpus 1000x600", build, NR, t[int((NR + 1) / 2)], t[NR], name[NR] }'
    done
    rm -f "$DIR/.corpus"
else
    echo "render corpus: SKIPPED ($CORPUS/MANIFEST.tsv not found; set CORPUS=DIR)"
fi
rm -f "$DIR/.one" "$DIR/out.png"
