#!/usr/bin/env bash
# scripts/test.sh: set up, then every build and every test; exits non-zero on any failure.
#
# Stages, in order (build directories under the repository, reused when present):
#   1. release  build/       GCC, Release               ctest -L 'unit|corpus|conformance|window|
#                                                       headless' (window: `facet view` on Xvfb,
#                                                       here only; headless: --script on SDL's
#                                                       dummy driver)
#   2. clang    build-clang/ clang 14, Release,         the whole tree (warnings are errors
#                            -DFACET_ARCH=x86-64-v3     with clang too), then the same ctest
#                                                       without window
#   3. portable build-x86-64/ GCC, -DFACET_ARCH=x86-64  facet_render_scenes (every golden scene)
#                            (SSE2 only), plus build/   and test_conformance's facet pictures,
#                            (native) and build-clang/  each at 1, 2 and 8 threads: PNG bytes
#                            (AVX2)                     equal across threads and builds (cmp)
#   4. asan     build-asan/  GCC, -O1 -g1,              ctest -L 'unit|corpus', then
#                            -DFACET_SANITIZE=ON        -L conformance with Mesa's own leaks
#                            (ASan + UBSan)             suppressed (scripts/lsan_mesa.supp)
#   5. fuzz     build-fuzz/  clang, -DFACET_FUZZ=ON     ctest -L fuzz: a bounded libFuzzer run
#                            -DFACET_MESA=OFF           of each reader (FACET_FUZZ_SECONDS);
#                                                       builds the fuzz targets only
# Every stage runs even when an earlier one failed; the last line is the summary.
#
# Why the portable stage has three builds and not four: native (build/, GCC) runs the widest
# vector paths the CPU has (AVX-512 on an AVX-512 machine, reported in the banner),
# build-x86-64/ (GCC) the SSE2 and scalar fallbacks of raster/simd.h and raster/texture_lanes.h,
# and the clang stage's build at x86-64-v3 the AVX2 paths -- built by the other compiler, so one
# extra build covers an -march level and the compiler at once. A difference between clang/v3
# and native alone, with x86-64 equal to native, then points at the compiler or the AVX2 path:
# rebuild with GCC at x86-64-v3 to tell which. Each build builds only what the stage needs
# (facet_render_scenes and test_conformance; Mesa is there for the latter's own checks).
#
# Environment: FACET_JOBS (default 2) for ninja and ctest; FACET_SHARED_DIR (default
# ../shared) holds corpus/ -- without it the corpus tests are SKIPPED, loudly;
# FACET_STAGES (default "release clang portable asan fuzz") picks stages.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$(pwd)
jobs=${FACET_JOBS:-2}
stages=${FACET_STAGES:-release clang portable asan fuzz}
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
    banner "[release] GCC Release build in build/, ctest -L 'unit|corpus|conformance|window|headless'"
    configure_and_build build -- -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ || { note="build failed"; return 1; }
    run_ctest build build/ctest-release.log -L 'unit|corpus|conformance|window|headless'
    local rc=$?
    loud_skips build/ctest-release.log
    note="tests $(counts build/ctest-release.log)"
    return $rc
}

stage_clang() {
    banner "[clang] clang 14 Release build of the whole tree at x86-64-v3 in build-clang/, ctest -L 'unit|corpus|conformance|headless'"
    configure_and_build build-clang -- -DCMAKE_BUILD_TYPE=Release -DFACET_ARCH=x86-64-v3 \
        -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ || { note="build failed"; return 1; }
    run_ctest build-clang build-clang/ctest-clang.log -L 'unit|corpus|conformance|headless'
    local rc=$?
    loud_skips build-clang/ctest-clang.log
    note="tests $(counts build-clang/ctest-clang.log)"
    return $rc
}

portable_targets=(facet_render_scenes test_conformance)

# render_portable DIR: DIR/portable/golden/NAME.tT.png (facet_render_scenes) and
# DIR/portable/conformance-tT/test-output/conformance_NAME.facet.png (test_conformance with
# FACET_CONFORMANCE_THREADS=T, llvmpipe, which also checks each scene against Mesa again).
render_portable() {
    local dir=$1 rc=0 threads
    rm -rf "$dir/portable" && mkdir -p "$dir/portable"
    "$dir/tests/portable/facet_render_scenes" "$dir/portable/golden" || rc=1
    for threads in 1 2 8; do
        mkdir -p "$dir/portable/conformance-t$threads"
        (cd "$dir/portable/conformance-t$threads" &&
            FACET_CONFORMANCE_THREADS=$threads "$root/$dir/tests/conformance/test_conformance" \
                --gtest_brief=1 >log.txt 2>&1) || { echo "test_conformance failed in $dir at $threads threads:"; tail -n 30 "$dir/portable/conformance-t$threads/log.txt"; rc=1; }
        rm -f "$dir/portable/conformance-t$threads"/test-output/*.mesa.png \
            "$dir/portable/conformance-t$threads"/test-output/*.diff.png
    done
    return $rc
}

# compare_pictures A B: every PNG under A has a byte-identical twin under B and the other way
# round; prints the ones that differ or are missing. Returns 1 if any does.
compare_pictures() {
    local a=$1 b=$2 differ=0 file
    while IFS= read -r file; do
        if [[ ! -f "$b/$file" ]]; then
            echo "  only in $a: $file"; differ=1
        elif ! cmp -s "$a/$file" "$b/$file"; then
            echo "  differs: $a/$file $b/$file"; differ=1
        fi
    done < <(cd "$a" && find . -name '*.png' | sed 's|^\./||' | sort)
    while IFS= read -r file; do
        [[ -f "$a/$file" ]] || { echo "  only in $b: $file"; differ=1; }
    done < <(cd "$b" && find . -name '*.png' | sed 's|^\./||' | sort)
    return $differ
}

# compare_threads DIR: within one build, every picture at 2 and 8 threads equals the 1-thread one.
compare_threads() {
    local dir=$1/portable differ=0 file threads
    for threads in 2 8; do
        while IFS= read -r file; do
            local other=${file%.t1.png}.t$threads.png
            cmp -s "$file" "$other" || { echo "  differs: $file $other"; differ=1; }
        done < <(find "$dir/golden" -name '*.t1.png' | sort)
        compare_pictures "$dir/conformance-t1" "$dir/conformance-t$threads" || differ=1
    done
    return $differ
}

stage_portable() {
    local native_simd=AVX2
    grep -qw avx512f /proc/cpuinfo && native_simd=AVX-512
    grep -qw avx2 /proc/cpuinfo || native_simd="SSE/AVX (no AVX2)"
    banner "[portable] pixels of build/ (GCC, native: $native_simd), build-x86-64/ (GCC, SSE2) and build-clang/ (clang, x86-64-v3: AVX2), 1/2/8 threads"
    local rc=0 dir builds=(build build-x86-64 build-clang)
    configure_and_build build "${portable_targets[@]}" -- -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ || { note="native build failed"; return 1; }
    configure_and_build build-x86-64 "${portable_targets[@]}" -- -DCMAKE_BUILD_TYPE=Release \
        -DFACET_ARCH=x86-64 -DFACET_BENCH=OFF \
        -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ || { note="x86-64 build failed"; return 1; }
    configure_and_build build-clang "${portable_targets[@]}" -- -DCMAKE_BUILD_TYPE=Release \
        -DFACET_ARCH=x86-64-v3 \
        -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ || { note="clang build failed"; return 1; }
    for dir in "${builds[@]}"; do
        banner "[portable] rendering in $dir/portable/"
        render_portable "$dir" || rc=1
    done
    local pictures
    pictures=$(find build/portable -name '*.png' | wc -l)
    if ((pictures < 100)); then
        echo "portable: only $pictures pictures in build/portable: nothing much compared"
        rc=1
    fi
    # The comparison must be able to fail: one flipped byte in a copy is found.
    rm -rf build/portable-check && cp -r build/portable/golden build/portable-check
    local victim
    victim=$(find build/portable-check -name '*.png' | sort | head -n 1)
    printf '\xff' | dd of="$victim" bs=1 seek=100 conv=notrunc status=none
    if compare_pictures build/portable/golden build/portable-check >/dev/null; then
        echo "portable: a flipped byte in $victim went unnoticed"
        rc=1
    fi
    rm -rf build/portable-check
    local results=""
    for dir in "${builds[@]}"; do
        banner "[portable] $dir: 2 and 8 threads against 1 thread"
        if compare_threads "$dir"; then results+="$dir threads equal, "; else results+="$dir THREADS DIFFER, "; rc=1; fi
    done
    for dir in build-x86-64 build-clang; do
        banner "[portable] $dir against build/ (native, $native_simd)"
        if compare_pictures build/portable "$dir/portable"; then
            results+="$dir = native, "
        else
            results+="$dir DIFFERS FROM native, "; rc=1
        fi
    done
    # The goldens were written by the same encoder, so the native pictures equal their bytes too.
    banner "[portable] build/ at 1 thread against the PNG files in tests/golden/"
    local golden_differ=0 file
    for file in build/portable/golden/*.t1.png; do
        local golden=tests/golden/$(basename "$file" .t1.png).png
        cmp -s "$file" "$golden" || { echo "  differs: $file $golden"; golden_differ=1; }
    done
    if ((golden_differ)); then results+="native DIFFERS FROM tests/golden, "; rc=1; else results+="native = tests/golden, "; fi
    note="$pictures pictures per build, native $native_simd: ${results%, }"
    echo "portable: $note"
    return $rc
}

stage_asan() {
    banner "[asan] GCC RelWithDebInfo ASan+UBSan build in build-asan/, ctest -L 'unit|corpus', -L conformance"
    # -O1 -g1 (line tables): ASan's own advice for readable reports, and a third less compile
    # time than RelWithDebInfo's -O2 -g, which this stage spends most of its time on.
    configure_and_build build-asan -- -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFACET_SANITIZE=ON \
        -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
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
