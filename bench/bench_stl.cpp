// bench/bench_stl.cpp: STL parse throughput (ASCII and binary, MB/s of file bytes) and the cost
// of welding and smoothing alone, on the generated torus of bench/bench_models.h (about 1M
// triangles), built in memory once per process.
#include "bench/bench_models.h"
#include "formats/mesh_build.h"
#include "formats/position_welder.h"
#include "formats/stl/stl.h"

#include <benchmark/benchmark.h>
#include <cstring>
#include <string>
#include <vector>

namespace {

using bench::asciiStl;
using bench::binaryStl;
using bench::torus;
using bench::Torus;

void BM_ReadBinaryStl(benchmark::State& state) {
    const auto& bytes = binaryStl();
    facet::StlOptions options;
    options.creaseAngleDegrees = float(state.range(0));
    for (auto _ : state) {
        facet::Scene scene = facet::readStl(bytes, "torus.stl", options);
        benchmark::DoNotOptimize(scene.meshes[0].indices.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(bytes.size()));
    state.counters["triangles"] = double(torus().normals.size());
}
BENCHMARK(BM_ReadBinaryStl)->Arg(60)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadAsciiStl(benchmark::State& state) {
    const auto& text = asciiStl();
    std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(text.data()), text.size());
    for (auto _ : state) {
        facet::Scene scene = facet::readStl(bytes, "torus.stl");
        benchmark::DoNotOptimize(scene.meshes[0].indices.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(text.size()));
}
BENCHMARK(BM_ReadAsciiStl)->Unit(benchmark::kMillisecond)->UseRealTime();

// Welding alone: 3M corner positions into distinct positions + indices.
void BM_Weld(benchmark::State& state) {
    const Torus& t = torus();
    for (auto _ : state) {
        facet::PositionWelder welder(t.normals.size());
        std::vector<std::uint32_t> indices(t.corners.size());
        for (size_t c = 0; c < t.corners.size(); ++c) indices[c] = welder.add(t.corners[c]);
        benchmark::DoNotOptimize(indices.data());
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(t.corners.size()));
}
BENCHMARK(BM_Weld)->Unit(benchmark::kMillisecond)->UseRealTime();

// Normals and vertex splitting alone, on the welded torus (crease 60).
void BM_BuildDisplayMesh(benchmark::State& state) {
    const Torus& t = torus();
    facet::PositionWelder welder(t.normals.size());
    std::vector<std::uint32_t> indices(t.corners.size());
    for (size_t c = 0; c < t.corners.size(); ++c) indices[c] = welder.add(t.corners[c]);
    facet::MeshBuildInput input;
    input.positions = welder.positions;
    input.indices = indices;
    input.faceNormals = t.normals;
    input.creaseAngleDegrees = float(state.range(0));
    for (auto _ : state) {
        facet::Mesh mesh = facet::buildDisplayMesh(input);
        benchmark::DoNotOptimize(mesh.indices.data());
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(t.normals.size()));
}
BENCHMARK(BM_BuildDisplayMesh)->Arg(60)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
