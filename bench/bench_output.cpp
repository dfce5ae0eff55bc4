// bench/bench_output.cpp: the fixed cost of a one-frame `facet render` besides drawing -- PNG
// encoding of a 1920x1080 frame and the first touch of a fresh framebuffer -- each beside its
// baseline in the same run:
// - png/facet_Nt: formats/io/png_writer.h encodePng on N threads; png/stb: stb_image_write's
//   stbi_write_png_to_func into a growing vector (the encoder and the code Facet used before),
//   same pixels.
// - first_touch/frame_memory: a Framebuffer resized to 1920x1080 from nothing (allocateFrameMemory:
//   2 MiB aligned, MADV_HUGEPAGE); first_touch/std_vector: the same two planes as plain
//   std::vectors (4 KiB pages). Each iteration allocates, fills and frees, as a process does once.
// The picture is a stand-in for a render: a flat background with a shaded disc and its edge.
#include "formats/io/png_writer.h"
#include "raster/framebuffer.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cmath>
#include <cstdint>
#include <malloc.h>
#include <stb_image_write.h>
#include <vector>

namespace {

constexpr int kWidth = 1920, kHeight = 1080;

const std::vector<std::uint8_t>& picture() {
    static const std::vector<std::uint8_t> rgba = [] {
        std::vector<std::uint8_t> p(std::size_t(kWidth) * kHeight * 4);
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                std::uint8_t* q = &p[(std::size_t(y) * kWidth + x) * 4];
                const float dx = (x - kWidth / 2) / 450.0f, dy = (y - kHeight / 2) / 450.0f;
                const float r2 = dx * dx + dy * dy;
                if (r2 < 1.0f) {
                    const float shade = std::sqrt(1.0f - r2) * 0.8f + 0.2f * dx;
                    const auto v = std::uint8_t(std::lround(std::clamp(shade, 0.0f, 1.0f) * 255));
                    q[0] = v, q[1] = std::uint8_t(v * 3 / 4), q[2] = std::uint8_t(v / 2);
                } else {
                    q[0] = 26, q[1] = 31, q[2] = 51;
                }
                q[3] = 255;
            }
        return p;
    }();
    return rgba;
}

void BM_PngFacet(benchmark::State& state) {
    const facet::ImageRows rows{kWidth, kHeight, picture().data(), kWidth * 4};
    std::size_t bytes = 0;
    for (auto _ : state) {
        const std::vector<std::uint8_t> png = facet::encodePng(rows, "bench", int(state.range(0)));
        bytes = png.size();
        benchmark::DoNotOptimize(png.data());
    }
    state.counters["png_KB"] = double(bytes) / 1e3;
}
BENCHMARK(BM_PngFacet)
    ->Name("png/facet")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void appendToVector(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

void BM_PngStb(benchmark::State& state) {
    std::size_t bytes = 0;
    for (auto _ : state) {
        std::vector<std::uint8_t> png;
        stbi_write_png_to_func(appendToVector, &png, kWidth, kHeight, 4, picture().data(),
                               kWidth * 4);
        bytes = png.size();
        benchmark::DoNotOptimize(png.data());
    }
    state.counters["png_KB"] = double(bytes) / 1e3;
}
BENCHMARK(BM_PngStb)->Name("png/stb")->Unit(benchmark::kMillisecond)->UseRealTime();

// A process touches its framebuffer's pages for the first time; a benchmark loop would get freed
// pages back from malloc. A fixed mmap threshold makes every big allocation fresh pages from the
// kernel (and returns them at free), as in a new process.
void freshPagesForBigAllocations() {
    static const bool once = [] { return mallopt(M_MMAP_THRESHOLD, 1 << 20) == 1; }();
    (void)once;
}

void BM_FirstTouchFrameMemory(benchmark::State& state) {
    freshPagesForBigAllocations();
    for (auto _ : state) {
        facet::Framebuffer fb;
        fb.resize(kWidth, kHeight);
        benchmark::DoNotOptimize(fb.color.data());
        benchmark::DoNotOptimize(fb.depth.data());
    }
}
BENCHMARK(BM_FirstTouchFrameMemory)
    ->Name("first_touch/frame_memory")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_FirstTouchStdVector(benchmark::State& state) {
    freshPagesForBigAllocations();
    for (auto _ : state) {
        std::vector<std::uint32_t> color(std::size_t(kWidth) * kHeight);
        std::vector<float> depth(std::size_t(kWidth) * kHeight);
        benchmark::DoNotOptimize(color.data());
        benchmark::DoNotOptimize(depth.data());
    }
}
BENCHMARK(BM_FirstTouchStdVector)
    ->Name("first_touch/std_vector")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace
