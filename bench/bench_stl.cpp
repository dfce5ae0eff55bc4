// bench/bench_stl.cpp: STL parse throughput (ASCII and binary, MB/s of file bytes) and the cost
// of welding and smoothing alone, on a generated torus of about 1M triangles (1000 x 500 quads,
// two triangles each), built in memory once per process.
#include "formats/mesh_build.h"
#include "formats/position_welder.h"
#include "formats/stl/stl.h"

#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace {

constexpr int kRing = 1000; // segments around the main ring
constexpr int kTube = 500;  // segments around the tube

struct Torus {
    std::vector<glm::vec3> corners; // 3 per triangle, a triangle soup as STL stores it
    std::vector<glm::vec3> normals; // 1 per triangle
};

const Torus& torus() {
    static const Torus t = [] {
        Torus r;
        auto at = [](int i, int j) {
            double u = 2 * std::numbers::pi * (i % kRing) / kRing;
            double v = 2 * std::numbers::pi * (j % kTube) / kTube;
            double R = 10, a = 3;
            return glm::vec3(float((R + a * std::cos(v)) * std::cos(u)),
                             float((R + a * std::cos(v)) * std::sin(u)), float(a * std::sin(v)));
        };
        r.corners.reserve(size_t(kRing) * kTube * 6);
        for (int i = 0; i < kRing; ++i)
            for (int j = 0; j < kTube; ++j) {
                glm::vec3 p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1),
                          p01 = at(i, j + 1);
                for (glm::vec3 q : {p00, p10, p11, p00, p11, p01}) r.corners.push_back(q);
            }
        for (size_t c = 0; c < r.corners.size(); c += 3)
            r.normals.push_back(glm::normalize(
                glm::cross(r.corners[c + 1] - r.corners[c], r.corners[c + 2] - r.corners[c])));
        return r;
    }();
    return t;
}

const std::vector<std::byte>& binaryStl() {
    static const std::vector<std::byte> bytes = [] {
        const Torus& t = torus();
        std::uint32_t count = std::uint32_t(t.normals.size());
        std::vector<std::byte> b(84 + 50 * size_t(count));
        std::memcpy(b.data(), "facet bench torus", 17);
        std::memcpy(b.data() + 80, &count, 4);
        for (size_t f = 0; f < count; ++f) {
            std::byte* p = b.data() + 84 + 50 * f;
            std::memcpy(p, &t.normals[f], 12);
            std::memcpy(p + 12, &t.corners[3 * f], 36);
        }
        return b;
    }();
    return bytes;
}

const std::string& asciiStl() {
    static const std::string text = [] {
        const Torus& t = torus();
        std::string s = "solid torus\n";
        char line[256];
        for (size_t f = 0; f < t.normals.size(); ++f) {
            const glm::vec3& n = t.normals[f];
            std::snprintf(line, sizeof line, "  facet normal %e %e %e\n    outer loop\n", n.x, n.y,
                          n.z);
            s += line;
            for (int k = 0; k < 3; ++k) {
                const glm::vec3& p = t.corners[3 * f + k];
                std::snprintf(line, sizeof line, "      vertex %e %e %e\n", p.x, p.y, p.z);
                s += line;
            }
            s += "    endloop\n  endfacet\n";
        }
        s += "endsolid torus\n";
        return s;
    }();
    return text;
}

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
