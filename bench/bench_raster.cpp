// bench_raster: frame times of facet::Renderer (1 and 2 threads) and of Mesa llvmpipe through
// OSMesa (LP_NUM_THREADS threads, 2 unless set) on the same scenes with the same state, in one
// run, and a table of Mesa time / facet time per scene at the end.
//
// A frame is clear + draw + finish (Mesa: glClear + glDrawElements from buffer objects
// uploaded once + glFinish). Scenes: a lit UV sphere of 100k, 1M and 5M triangles
// (tests/reference/test_scenes.h: makeStandardState, i.e. camera fitted, headlight, brass
// material, depth test GL_LESS, smooth shading, no culling) and a fill-bound stack of 8
// screen-covering quads drawn back to front with the depth test on; each at 1920x1080 and
// 800x600; the 1M sphere also as a red/cyan anaglyph (two eyes through colour masks) and cut by
// three clip planes under linear fog. Counters: items_per_second = triangles/s; pixels/s = frame
// pixels/s; fragments/s = pixels/s times the depth complexity (the quads).
//
// The process re-executes itself once with GLIBC_TUNABLES set (glibc reads it at start-up
// only): without it glibc hands llvmpipe's per-frame memory back to the kernel and Mesa runs
// several times slower on these machines. Set FACET_BENCH_NO_REEXEC=1 to measure without.
// GALLIUM_DRIVER=softpipe in the environment measures softpipe instead (slow; filter scenes).
#include "raster/renderer.h"
#include "tests/reference/osmesa_renderer.h"
#include "tests/reference/test_scenes.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using facet::Framebuffer;
using facet::PipelineState;
using facet::Renderer;
using facet::test::MesaContext;
using facet::test::Mesh;
using facet::test::ReferenceScene;

constexpr const char* kTunables =
    "glibc.malloc.trim_threshold=4294967295:glibc.malloc.mmap_threshold=33554432";

struct SceneSpec {
    std::string label; // "sphere_1M/1920x1080"
    int width, height;
    int sphereTriangles; // 0: the screen quads
    int quadLayers;
    bool wireframe = false; // the sphere in glPolygonMode(GL_LINE), back faces culled
    bool textured = false;  // the sphere with a mipmapped texture (LINEAR_MIPMAP_LINEAR, MODULATE)
    // Red/cyan anaglyph: the sphere twice, from eyes 0.06 radii apart, through glColorMask
    // (red, then green + blue) with a depth clear between them, as facet render --stereo does.
    bool anaglyph = false;
    // A cut section with fog: three user clip planes (2.12) cutting a corner off the sphere
    // and linear fog (3.10) from its front to its back.
    bool cutFog = false;
};

// Meshes are big (5M triangles: 120 MB): build each once, keep it for the whole run.
const Mesh& sphereMesh(int triangles) {
    static std::map<int, std::unique_ptr<Mesh>> cache;
    auto& slot = cache[triangles];
    if (!slot) slot = std::make_unique<Mesh>(facet::test::makeSphere(triangles));
    return *slot;
}

const Mesh& quadMesh(int layers) {
    static std::map<int, std::unique_ptr<Mesh>> cache;
    auto& slot = cache[layers];
    if (!slot) slot = std::make_unique<Mesh>(facet::test::makeScreenQuads(layers));
    return *slot;
}

// The textured sphere's texture: 256x256 RGBA with its mip chain, built once.
const facet::Texture& benchTexture() {
    static const facet::Texture texture = [] {
        facet::Texture t = facet::test::makeCheckerTexture(256, 256, 16);
        facet::buildMipmaps(t);
        return t;
    }();
    return texture;
}

ReferenceScene sceneOf(const SceneSpec& spec) {
    ReferenceScene scene;
    scene.name = spec.label;
    scene.width = spec.width;
    scene.height = spec.height;
    scene.clearColor = {0.1f, 0.12f, 0.2f, 1.0f};
    if (spec.sphereTriangles > 0) {
        PipelineState state = facet::test::makeStandardState(spec.width, spec.height);
        if (spec.wireframe) {
            state.polygonModeFront = state.polygonModeBack = facet::PolygonMode::Line;
            state.cull = facet::CullMode::Back;
        }
        if (spec.textured) {
            state.texture.enabled = true;
            state.texture.texture = &benchTexture();
            state.texture.sampler.minFilter = facet::TextureFilter::LinearMipmapLinear;
            state.texture.envMode = facet::TextureEnvMode::Modulate;
        }
        if (spec.cutFog) {
            // Eye-space planes through points half a radius from the centre: n . (x - c) >= -0.5.
            const glm::vec3 centre = glm::vec3(state.modelview * glm::vec4(0, 0, 0, 1));
            const glm::vec3 normals[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
            for (int k = 0; k < 3; ++k)
                state.clipPlanes[k] = {true,
                                       glm::vec4(normals[k], 0.5f - glm::dot(normals[k], centre))};
            state.fog.enabled = true;
            state.fog.mode = facet::FogMode::Linear;
            state.fog.color = scene.clearColor;
            state.fog.start = -centre.z - 1.0f;
            state.fog.end = -centre.z + 1.0f;
        }
        if (spec.anaglyph) {
            const glm::mat4 modelview = state.modelview;
            for (int eye = 0; eye < 2; ++eye) {
                const float shift = eye == 0 ? 0.03f : -0.03f;
                state.modelview =
                    glm::translate(glm::mat4(1.0f), glm::vec3(shift, 0, 0)) * modelview;
                state.colorMask = eye == 0 ? facet::ColorMask{true, false, false, true}
                                           : facet::ColorMask{false, true, true, true};
                scene.draws.push_back(facet::test::drawOf(sphereMesh(spec.sphereTriangles), state));
                if (eye == 1) scene.draws.back().clearBefore = facet::kClearDepth;
            }
        } else {
            scene.draws.push_back(facet::test::drawOf(sphereMesh(spec.sphereTriangles), state));
        }
    } else {
        PipelineState state; // identity matrices, lighting off, per-vertex colours
        state.viewport = {0, 0, spec.width, spec.height, 0.0f, 1.0f};
        state.depthTest = true;
        state.depthFunc = facet::CompareFunc::Less;
        scene.draws.push_back(facet::test::drawOf(quadMesh(spec.quadLayers), state));
    }
    return scene;
}

void setCounters(benchmark::State& state, const SceneSpec& spec, const ReferenceScene& scene) {
    const auto iterations = static_cast<std::int64_t>(state.iterations());
    state.SetItemsProcessed(iterations * static_cast<std::int64_t>(scene.triangleCount()));
    const double pixels = static_cast<double>(spec.width) * spec.height;
    state.counters["pixels/s"] =
        benchmark::Counter(pixels, benchmark::Counter::kIsIterationInvariantRate);
    if (spec.quadLayers > 0)
        state.counters["fragments/s"] = benchmark::Counter(
            pixels * spec.quadLayers, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["triangles"] = static_cast<double>(scene.triangleCount());
}

void facetFrame(benchmark::State& state, SceneSpec spec, int threads) {
    const ReferenceScene scene = sceneOf(spec);
    Renderer renderer(threads);
    Framebuffer fb;
    facet::test::renderWithFacet(renderer, fb, scene); // warm-up: buffers sized once
    for (auto _ : state) {
        facet::test::renderWithFacet(renderer, fb, scene);
        benchmark::DoNotOptimize(fb.color.data());
        benchmark::ClobberMemory();
    }
    setCounters(state, spec, scene);
}

MesaContext& mesaContext() {
    static MesaContext context;
    return context;
}

// Percentage of pixels whose channels all agree within 2/255 (the conformance criterion).
double agreementPercent(const Framebuffer& a, const Framebuffer& b) {
    if (a.color.size() != b.color.size() || a.color.empty()) return 0.0;
    std::size_t within = 0;
    for (std::size_t i = 0; i < a.color.size(); ++i) {
        const glm::ivec4 d = glm::abs(glm::ivec4(facet::unpackRgba8(a.color[i])) -
                                      glm::ivec4(facet::unpackRgba8(b.color[i])));
        within += std::max(std::max(d.x, d.y), std::max(d.z, d.w)) <= 2;
    }
    return 100.0 * static_cast<double>(within) / static_cast<double>(a.color.size());
}

void mesaFrame(benchmark::State& state, SceneSpec spec) {
    static std::string uploadedLabel;
    static double agreement = 0.0;
    const ReferenceScene scene = sceneOf(spec);
    MesaContext& context = mesaContext();
    // Google Benchmark calls this function several times while it settles the iteration count:
    // upload each scene's geometry once, not per call.
    if (uploadedLabel != spec.label) {
        context.upload(scene);
        uploadedLabel = spec.label;
        context.renderUploaded(); // warm-up: llvmpipe compiles its shaders on the first frame
        // The frames compared must be the same picture: check once against facet.
        Framebuffer mesaFb, facetFb;
        context.readBack(mesaFb);
        Renderer renderer(2);
        facet::test::renderWithFacet(renderer, facetFb, scene);
        agreement = agreementPercent(facetFb, mesaFb);
    }
    for (auto _ : state) context.renderUploaded();
    setCounters(state, spec, scene);
    state.counters["agree%"] = agreement;
}

// Frame times by benchmark name (real time, milliseconds), from the runs the console shows.
struct Timing {
    std::map<std::string, double> milliseconds;
};
Timing gTiming;

// "sphere_1M/800x600/facet_2t/min_time:0.500/real_time" -> "sphere_1M/800x600/facet_2t": the
// name without the suffixes Google Benchmark appends for the run options.
std::string sceneAndRenderer(const std::string& name) {
    std::string out;
    std::size_t start = 0;
    while (start <= name.size()) {
        std::size_t end = name.find('/', start);
        if (end == std::string::npos) end = name.size();
        const std::string part = name.substr(start, end - start);
        if (part != "real_time" && !part.starts_with("min_time:") && !part.starts_with("repeats:"))
            out += (out.empty() ? "" : "/") + part;
        start = end + 1;
    }
    return out;
}

class RecordingReporter : public benchmark::ConsoleReporter {
public:
    // Colours only on a terminal, as the default display reporter does.
    RecordingReporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_ColorTabular : OO_Tabular) {}

    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& run : runs) {
            if (run.error_occurred || run.run_type != Run::RT_Iteration) continue;
            const double ms =
                run.GetAdjustedRealTime() * 1e3 / benchmark::GetTimeUnitMultiplier(run.time_unit);
            const std::string name = sceneAndRenderer(run.benchmark_name());
            auto [it, inserted] = gTiming.milliseconds.emplace(name, ms);
            if (!inserted) it->second = std::min(it->second, ms); // repetitions: the best
        }
        ConsoleReporter::ReportRuns(runs);
    }
};

std::string mesaThreads() {
    const char* value = std::getenv("LP_NUM_THREADS");
    return value ? value : "?";
}

std::string mesaDriver() {
    const char* value = std::getenv("GALLIUM_DRIVER");
    return value ? value : "llvmpipe";
}

void printRatios(const std::vector<SceneSpec>& specs) {
    const std::string mesaSuffix = "/mesa_" + mesaDriver() + "_" + mesaThreads() + "t";
    std::printf("\nMesa %s (LP_NUM_THREADS=%s) frame time / facet frame time (real time; > 1: "
                "facet is faster)\n",
                mesaDriver().c_str(), mesaThreads().c_str());
    std::printf("%-26s %12s %12s %12s %10s %10s\n", "scene", "facet 1t ms", "facet 2t ms",
                "mesa ms", "mesa/1t", "mesa/2t");
    for (const SceneSpec& spec : specs) {
        auto find = [&](const std::string& suffix) {
            auto it = gTiming.milliseconds.find(spec.label + suffix);
            return it == gTiming.milliseconds.end() ? -1.0 : it->second;
        };
        const double one = find("/facet_1t"), two = find("/facet_2t"), mesa = find(mesaSuffix);
        if (one < 0 && two < 0 && mesa < 0) continue; // filtered out
        auto ratio = [](double num, double den) { return num > 0 && den > 0 ? num / den : 0.0; };
        std::printf("%-26s %12.2f %12.2f %12.2f %10.2f %10.2f\n", spec.label.c_str(), one, two,
                    mesa, ratio(mesa, one), ratio(mesa, two));
    }
}

std::string loadAverage() {
    std::FILE* file = std::fopen("/proc/loadavg", "r");
    if (!file) return "?\n";
    char line[128] = {};
    const bool ok = std::fgets(line, sizeof line, file) != nullptr;
    std::fclose(file);
    return ok ? line : "?\n";
}

// glibc reads GLIBC_TUNABLES only at start-up: set it and start again.
void reexecWithTunables(char** argv) {
    const char* current = std::getenv("GLIBC_TUNABLES");
    if (std::getenv("FACET_BENCH_NO_REEXEC")) return;
    if (current && std::strstr(current, "glibc.malloc.trim_threshold")) return;
    setenv("GLIBC_TUNABLES", kTunables, 1);
    execv("/proc/self/exe", argv);
    std::perror("bench_raster: re-exec with GLIBC_TUNABLES failed, continuing without");
}

} // namespace

int main(int argc, char** argv) {
    reexecWithTunables(argv);
    // Mesa reads LP_NUM_THREADS once, when the first context creates its screen.
    if (!std::getenv("LP_NUM_THREADS")) facet::test::configureMesa("", 2);

    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

    std::vector<SceneSpec> specs;
    for (auto [w, h] : {std::pair{1920, 1080}, std::pair{800, 600}}) {
        const std::string size = "/" + std::to_string(w) + "x" + std::to_string(h);
        specs.push_back({"sphere_100k" + size, w, h, 100'000, 0});
        if (w == 1920)
            specs.push_back({"textured_sphere_100k" + size, w, h, 100'000, 0, false, true});
        specs.push_back({"sphere_1M" + size, w, h, 1'000'000, 0});
        specs.push_back({"sphere_5M" + size, w, h, 5'000'000, 0});
        specs.push_back({"quads_8deep" + size, w, h, 0, 8});
        specs.push_back({"wire_1M" + size, w, h, 1'000'000, 0, true});
        specs.push_back({"anaglyph_1M" + size, w, h, 1'000'000, 0, false, false, true});
        specs.push_back({"cut_fog_1M" + size, w, h, 1'000'000, 0, false, false, false, true});
    }
    const std::string mesaName = "/mesa_" + mesaDriver() + "_" + mesaThreads() + "t";
    for (const SceneSpec& spec : specs) {
        // Frames of the 5M sphere take up to a second: give them a few iterations.
        const double minTime = spec.sphereTriangles >= 5'000'000 ? 2.0 : 0.5;
        for (int threads : {1, 2})
            benchmark::RegisterBenchmark(
                (spec.label + "/facet_" + std::to_string(threads) + "t").c_str(), facetFrame, spec,
                threads)
                ->UseRealTime()
                ->MinTime(minTime)
                ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark((spec.label + mesaName).c_str(), mesaFrame, spec)
            ->UseRealTime()
            ->MinTime(minTime)
            ->Unit(benchmark::kMillisecond);
    }

    std::printf("GLIBC_TUNABLES=%s\n",
                std::getenv("GLIBC_TUNABLES") ? std::getenv("GLIBC_TUNABLES") : "(unset)");
    std::printf("Mesa: %s, LP_NUM_THREADS=%s\n", mesaContext().rendererName().c_str(),
                mesaThreads().c_str());
    std::printf("load average at start: %s", loadAverage().c_str());
    RecordingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    printRatios(specs);
    // The machine's two cores are shared: a busy neighbour shows here and in the figures.
    std::printf("load average at end: %s", loadAverage().c_str());
    return 0;
}
