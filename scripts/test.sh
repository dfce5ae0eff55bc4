#!/usr/bin/env bash
# scripts/test.sh: set up, then every build and every test; exits non-zero on any failure.
#
# Stages, in order (build directories under the repository, reused when present):
#   1. release  build/       GCC, Release               ctest -L 'unit|corpus|conformance'
#   2. asan     build-asan/  GCC, RelWithDebInfo,       ctest -L 'unit|corpus', then
#                            -DFACET_SANITIZE=ON        -L conformance with Mesa's own leaks
#                            (ASan + UBSan)             suppressed (scripts/lsan_mesa.supp)
#   3. fuzz     build-fuzz/  clang, -DFACET_FUZZ=ON     ctest -L fuzz: a bounded libFuzzer run
#                            -DFACET_MESA=OFF           of each reader (FACET_FUZZ_SECONDS);
#                                                       builds the fuzz targets only
# Every stage runs even when an earlier one failed; the last line is the summary.
#
# Environment: FACET_JOBS (default 2) for ninja and ctest; FACET_SHARED_DIR (default
# ../shared) holds corpus/ -- without it the corpus tests are SKIPPED, loudly;
# FACET_STAGES (default "release asan fuzz") picks stages.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$(pwd)
jobs=${FACET_JOBS:-2}
stages=${FACET_STAGES:-release asan fuzz}
shared_dir=${FACET_SHARED_DIR:-$root/../shared}

bash scripts/setup.sh || { echo "SUMMARY: FAILED (set-up)"; exit 1; }

if [[ -f "$shared_dir/corpus/MANIFEST.tsv" ]]; then
    corpus_note="corpus: $(cd "$shared_dir/corpus" && pwd)"
else
    corpus_note="corpus: SKIPPED ($shared_dir/corpus not found)"
    echo "########################################################################"
    echo "## SKIPPED: $shared_dir/corpus not found: the 'corpus' tests do not run"
    echo "########################################################################"
fi

results=()
failed=0
total_start=$SECONDS

banner() { printf '\n==== %s ====\n' "$*"; }

# run_ctest DIR LOG ARGS...: ctest with its normal output and closing summary, also kept in LOG.
run_ctest() {
    local dir=$1 log=$2
    shift 2
    ctest --test-dir "$dir" --output-on-failure --no-tests=error --timeout 900 -j "$jobs" "$@" \
        2>&1 | tee "$log"
}

# counts LOG: "P/T" from ctest's "N% tests passed, F tests failed out of T".
counts() {
    local line
    line=$(grep -E 'tests passed, [0-9]+ tests? failed out of [0-9]+' "$1" | tail -n 1)
    [[ -n "$line" ]] || { echo "?/?"; return; }
    local failed_count total
    failed_count=$(sed -E 's/.* ([0-9]+) tests? failed.*/\1/' <<<"$line")
    total=$(sed -E 's/.* out of ([0-9]+).*/\1/' <<<"$line")
    echo "$((total - failed_count))/$total"
}

loud_skips() {
    local names
    names=$(grep -oE '[A-Za-z0-9_]+_SKIPPED' "$1" | sort -u | tr '\n' ' ')
    [[ -z "$names" ]] || echo "!!!! SKIPPED (no corpus): $names"
}

# configure_and_build DIR [TARGETS...] -- CMAKE_ARGS...
configure_and_build() {
    local dir=$1 targets=()
    shift
    while (($#)) && [[ $1 != -- ]]; do targets+=("$1"); shift; done
    shift
    cmake -S . -B "$dir" -G Ninja -DFACET_SHARED_DIR="$shared_dir" "$@" &&
        ninja -C "$dir" -j "$jobs" "${targets[@]}"
}

stage_release() {
    banner "[release] GCC Release build in build/, ctest -L 'unit|corpus|conformance'"
    configure_and_build build -- -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ || { note="build failed"; return 1; }
    run_ctest build build/ctest-release.log -L 'unit|corpus|conformance'
    local rc=$?
    loud_skips build/ctest-release.log
    note="tests $(counts build/ctest-release.log)"
    return $rc
}

stage_asan() {
    banner "[asan] GCC RelWithDebInfo ASan+UBSan build in build-asan/, ctest -L 'unit|corpus', -L conformance"
    configure_and_build build-asan -- -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFACET_SANITIZE=ON \
        -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ || { note="build failed"; return 1; }
    local rc=0
    ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1} \
        run_ctest build-asan build-asan/ctest-asan.log -L 'unit|corpus' || rc=1
    loud_skips build-asan/ctest-asan.log
    # OSMesa keeps its context allocations past exit: LeakSanitizer ignores leaks that libOSMesa
    # allocated, and only those.
    banner "[asan] conformance under ASan+UBSan, Mesa's leaks suppressed (scripts/lsan_mesa.supp)"
    ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1} \
        LSAN_OPTIONS=suppressions=$root/scripts/lsan_mesa.supp \
        run_ctest build-asan build-asan/ctest-asan-conformance.log -L conformance || rc=1
    note="tests $(counts build-asan/ctest-asan.log) unit+corpus, $(counts build-asan/ctest-asan-conformance.log) conformance"
    return $rc
}

stage_fuzz() {
    banner "[fuzz] clang libFuzzer build in build-fuzz/, ctest -L fuzz"
    local args=(-DCMAKE_BUILD_TYPE=Release -DFACET_FUZZ=ON -DFACET_MESA=OFF
        -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++)
    # Configure once to learn the fuzz tests; each is named after its fuzz target (tests/fuzz).
    cmake -S . -B build-fuzz -G Ninja -DFACET_SHARED_DIR="$shared_dir" "${args[@]}" >/dev/null ||
        { note="configure failed"; return 1; }
    local targets
    targets=$(ctest --test-dir build-fuzz -N -L fuzz | sed -nE 's/^ *Test +#[0-9]+: +([A-Za-z0-9_]+)$/\1/p')
    [[ -n "$targets" ]] || { note="no fuzz tests"; return 1; }
    echo "fuzz targets: $(echo $targets)"
    # shellcheck disable=SC2086
    configure_and_build build-fuzz $targets -- "${args[@]}" || { note="build failed"; return 1; }
    run_ctest build-fuzz build-fuzz/ctest-fuzz.log -L fuzz
    local rc=$?
    note="tests $(counts build-fuzz/ctest-fuzz.log)"
    return $rc
}

for stage in $stages; do
    start=$SECONDS
    note=""
    if "stage_$stage"; then status=passed; else status=FAILED; failed=1; fi
    elapsed=$((SECONDS - start))
    results+=("$stage $status ($note, ${elapsed}s)")
    banner "[$stage] $status in ${elapsed}s: $note"
done

echo
for result in "${results[@]}"; do echo "  $result"; done
echo "  $corpus_note"
total=$((SECONDS - total_start))
summary=$(IFS=';'; echo "${results[*]}")
if ((failed)); then
    echo "SUMMARY: FAILED in ${total}s: ${summary//;/; }"
    exit 1
fi
echo "SUMMARY: all stages passed in ${total}s: ${summary//;/; }"
