// bench/bench_check.cpp: `facet check` on the closed 1M-facet torus of bench/bench_models.h: the
// reading of the facets as stored (formats/stl/stl.h readStlFacets), the rules
// (formats/check/mesh_check.h) and both together, which is what `facet check FILE` does after
// reading the file's bytes. `bench_check --write-stl PATH` writes the torus as a binary STL file
// instead, for bench/check_vs_admesh.sh (the same file through `facet check` and
// `admesh --exact`, in the same run).
#include "bench/bench_models.h"
#include "formats/check/mesh_check.h"
#include "formats/check/stored_facets.h"
#include "formats/io/atomic_file.h"
#include "formats/stl/stl.h"

#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstring>

namespace {

using bench::binaryStl;

void BM_ReadStlFacets(benchmark::State& state) {
    const auto& bytes = binaryStl();
    for (auto _ : state) {
        facet::StlFacets facets = facet::readStlFacets(bytes, "torus.stl");
        benchmark::DoNotOptimize(facets.indices.data());
    }
    state.counters["facets"] = double(bytes.size() / 50);
}
BENCHMARK(BM_ReadStlFacets)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CheckRules(benchmark::State& state) {
    const facet::StoredFacets stored = facet::readStoredFacets(binaryStl(), "torus.stl");
    facet::PartReport report;
    for (auto _ : state) {
        report = facet::checkFacetPart(stored.parts[0]);
        benchmark::DoNotOptimize(report.facets);
    }
    if (!report.closed || !facet::rulesHold(report, false))
        state.SkipWithError("the torus should be closed and keep every rule");
}
BENCHMARK(BM_CheckRules)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CheckFile(benchmark::State& state) {
    const auto& bytes = binaryStl();
    for (auto _ : state) {
        const facet::StoredFacets stored = facet::readStoredFacets(bytes, "torus.stl");
        facet::PartReport report = facet::checkFacetPart(stored.parts[0]);
        benchmark::DoNotOptimize(report.facets);
    }
}
BENCHMARK(BM_CheckFile)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

int main(int argc, char** argv) {
    if (argc == 3 && std::strcmp(argv[1], "--write-stl") == 0) {
        facet::writeFileAtomically(argv[2], binaryStl());
        return 0;
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
