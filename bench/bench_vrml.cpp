// bench/bench_vrml.cpp: VRML97 read throughput (MB/s of file bytes) on the generated file of
// bench/bench_models.h (about 100 MB holding one big IndexedFaceSet), built in memory once per
// process.
//
// - BM_VrmlParse: vrml::parse() alone (tokenizer + parser -> node tree whose fields hold the
//   number arrays), no geometry; MB/s from wall-clock time (big arrays take two threads).
// - BM_VrmlLoad: readVrml() to a display-ready Scene (parse, triangulation, welding, per-corner
//   normals through formats/mesh_build); MB/s from wall-clock time (mesh_build smooths big
//   meshes on a second thread).
// Memory: global operator new/delete are counted in this binary; peak_MB is the highest number
// of live heap bytes during one iteration above what was live before it (the input text is
// allocated before and not counted). result_MB is what the stage produced: the parsed number
// arrays (8 bytes per number) for BM_VrmlParse, the Mesh (positions + normals + colours +
// indices) for BM_VrmlLoad; peak_per_result is their ratio.
#include "bench/bench_models.h"
#include "formats/vrml/vrml.h"
#include "formats/vrml/vrml_parser.h"

#include <atomic>
#include <benchmark/benchmark.h>
#include <cstdlib>
#include <malloc.h>
#include <new>
#include <string>
#include <vector>

namespace {

std::atomic<std::size_t> gLive{0};
std::atomic<std::size_t> gPeak{0};

void noteAlloc(void* p) {
    if (!p) return;
    std::size_t now =
        gLive.fetch_add(malloc_usable_size(p), std::memory_order_relaxed) + malloc_usable_size(p);
    std::size_t peak = gPeak.load(std::memory_order_relaxed);
    while (now > peak && !gPeak.compare_exchange_weak(peak, now, std::memory_order_relaxed)) {
    }
}

void noteFree(void* p) {
    if (p) gLive.fetch_sub(malloc_usable_size(p), std::memory_order_relaxed);
}

void* countedAlloc(std::size_t n) {
    void* p = std::malloc(n ? n : 1);
    if (!p) throw std::bad_alloc();
    noteAlloc(p);
    return p;
}

} // namespace

void* operator new(std::size_t n) {
    return countedAlloc(n);
}
void* operator new[](std::size_t n) {
    return countedAlloc(n);
}
void operator delete(void* p) noexcept {
    noteFree(p);
    std::free(p);
}
void operator delete[](void* p) noexcept {
    noteFree(p);
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    noteFree(p);
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    noteFree(p);
    std::free(p);
}

namespace {

using bench::vrmlText;

std::size_t numberBytes(const facet::vrml::Node& node) {
    std::size_t n = 0;
    for (const facet::vrml::Field& f : node.fields) {
        n += f.value.numbers.size() * sizeof(double);
        for (const facet::vrml::NodePtr& c : f.value.nodes)
            if (c) n += numberBytes(*c);
    }
    for (const facet::vrml::NodePtr& c : node.children)
        if (c) n += numberBytes(*c);
    return n;
}

std::size_t meshBytes(const facet::Scene& scene) {
    std::size_t n = 0;
    for (const facet::Mesh& m : scene.meshes)
        n += m.positions.size() * sizeof(m.positions[0]) + m.normals.size() * sizeof(m.normals[0]) +
             m.colors.size() * sizeof(m.colors[0]) + m.indices.size() * sizeof(m.indices[0]);
    return n;
}

void setMemoryCounters(benchmark::State& state, std::size_t peak, std::size_t result) {
    const std::size_t text = vrmlText().size();
    state.counters["file_MB"] = double(text) / 1e6;
    state.counters["peak_MB"] = double(peak) / 1e6;
    state.counters["result_MB"] = double(result) / 1e6;
    state.counters["peak_per_result"] = result ? double(peak) / double(result) : 0.0;
}

void BM_VrmlParse(benchmark::State& state) {
    const std::string& text = vrmlText();
    std::size_t peak = 0, result = 0;
    for (auto _ : state) {
        std::vector<std::string> warnings;
        const std::size_t before = gLive.load();
        gPeak.store(before);
        facet::vrml::Parsed parsed = facet::vrml::parse(text, "bench.wrl", warnings);
        peak = gPeak.load() - before;
        result = 0;
        for (const facet::vrml::NodePtr& root : parsed.roots) result += numberBytes(*root);
        benchmark::DoNotOptimize(parsed);
        if (!warnings.empty()) state.SkipWithError(warnings[0].c_str());
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(text.size()));
    setMemoryCounters(state, peak, result);
}
// Big number arrays are scanned on two threads (vrml_tokenizer.cpp): MB/s from wall-clock time.
BENCHMARK(BM_VrmlParse)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VrmlLoad(benchmark::State& state) {
    const std::string& text = vrmlText();
    std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(text.data()), text.size());
    std::size_t peak = 0, result = 0, triangles = 0;
    for (auto _ : state) {
        const std::size_t before = gLive.load();
        gPeak.store(before);
        facet::Scene scene = facet::readVrml(bytes, "bench.wrl");
        peak = gPeak.load() - before;
        result = meshBytes(scene);
        triangles = 0;
        for (const facet::Mesh& m : scene.meshes) triangles += m.indices.size() / 3;
        benchmark::DoNotOptimize(scene);
        if (!scene.warnings.empty()) state.SkipWithError(scene.warnings[0].c_str());
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(text.size()));
    setMemoryCounters(state, peak, result);
    state.counters["triangles"] = double(triangles);
}
// mesh_build smooths big meshes on two threads: MB/s from wall-clock time.
BENCHMARK(BM_VrmlLoad)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace
