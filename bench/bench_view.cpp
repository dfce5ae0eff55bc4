// bench/bench_view.cpp: `facet view` while the user drags: 120 motion events of a left-drag
// rotation (4 pixels each, 480 pixels in all) replayed over the UV sphere of
// tests/reference/test_scenes.h (1M and 2M triangles) in a 1280x720 window, through the code the
// window runs: frontends/window/view_session.h dragSession(), a frame job on the render thread
// (frontends/window/frame_worker.h, 2 renderer threads), adoptFrame() and composeWindow() into
// the window's framebuffer, and a top-down RGBA copy of it standing in for presentFrame()'s
// row blit (the same bytes moved; no SDL window).
// Each event waits for the frame before it (the window folds events into the next frame
// instead), then its job is handed over and the frame before it composed and copied meanwhile,
// as the window's loop does: fps = 120 / the replay's wall time, worst_ms the longest time
// between two frames, draw_ms the render thread's mean drawSession() time, first_ms that of
// the detail's first frame (drawn before the replay: it allocates its buffers).
// exact: every frame of the full mesh; coarse: of frontends/viewer/coarse_mesh.h's simplified
// mesh (kCoarseTriangleBudget), what the window draws while moving when the exact frame is slow.
//
//   nice -n 19 build/bench/bench_view --benchmark_repetitions=3
#include "frontends/viewer/coarse_mesh.h"
#include "frontends/window/frame_worker.h"
#include "tests/reference/test_scenes.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <chrono>
#include <map>
#include <memory>

namespace facet {
namespace {

constexpr int kWidth = 1280, kHeight = 720, kSteps = 120, kStepPixels = 4, kThreads = 2;

// The sphere as a one-shape Scene, built once per size (seconds for 2M triangles).
std::shared_ptr<const Scene> sphereScene(int triangles) {
    static std::map<int, std::shared_ptr<const Scene>> cache;
    std::shared_ptr<const Scene>& slot = cache[triangles];
    if (slot) return slot;
    test::Mesh sphere = test::makeSphere(triangles);
    Scene scene;
    scene.format = "bench";
    Mesh mesh;
    mesh.positions = std::move(sphere.positions);
    mesh.normals = std::move(sphere.normals);
    mesh.indices = std::move(sphere.indices);
    scene.meshes.push_back(std::move(mesh));
    scene.shapes.push_back(Shape{});
    slot = std::make_shared<const Scene>(std::move(scene));
    return slot;
}

std::shared_ptr<const Scene> coarseSphere(int triangles) {
    static std::map<int, std::shared_ptr<const Scene>> cache;
    std::shared_ptr<const Scene>& slot = cache[triangles];
    if (!slot) slot = std::make_shared<const Scene>(*coarseScene(*sphereScene(triangles)));
    return slot;
}

void BM_Drag(benchmark::State& state, int triangles, bool coarse) {
    ViewRequest request;
    request.start.width = kWidth;
    request.start.height = kHeight;
    ViewSession session = makeViewSession(request);
    auto model = std::make_unique<ViewModel>();
    model->path = "sphere.stl";
    model->scene = sphereScene(triangles);
    *model->resources = prepareFrameResources(*model->scene);
    model->coarseScene = coarseSphere(triangles);
    model->coarseResources =
        std::make_shared<FrameResources>(prepareFrameResources(*model->coarseScene));
    model->coarseResources->bounds = model->resources->bounds;
    std::vector<std::unique_ptr<ViewModel>> models;
    models.push_back(std::move(model));
    addModels(session, std::move(models), true);

    FrameWorker worker(kThreads);
    std::uint64_t serial = 0;
    std::vector<std::uint8_t> pixels;
    double renderMs = 0.0;
    auto submit = [&](bool useCoarse) {
        worker.submit(
            FrameJob{frameSnapshot(session, useCoarse), kWidth, kHeight, ++serial, useCoarse});
    };
    // As the window's loop: wait for the frame, take it into the session, hand the next job to
    // the render thread, then compose and copy the window while that frame is drawn.
    auto take = [&] {
        worker.waitIdle();
        std::optional<FinishedFrame> done = worker.takeFinished();
        if (!done || !done->error.empty() || !adoptFrame(session, done->session))
            state.SkipWithError("the frame was not drawn");
        if (done) renderMs += done->milliseconds;
        if (done) worker.recycle(std::move(*done));
    };
    auto present = [&] {
        composeWindow(session);
        pixels = topDownRgba(session.window);
        benchmark::DoNotOptimize(pixels.data());
    };
    submit(false); // the start frame: the camera the drag starts from
    take();
    renderMs = 0.0;
    submit(coarse); // and one of the detail measured (its buffers allocated once, as in a window)
    take();
    const double firstMs = renderMs;
    double worst = 0.0, total = 0.0;
    for (auto _ : state) {
        worst = 0.0;
        renderMs = 0.0;
        const auto start = std::chrono::steady_clock::now();
        auto last = start;
        dragSession(session, CameraMotion::Rotate, glm::vec2(float(kStepPixels), 0.0f));
        submit(coarse);
        for (int step = 1; step <= kSteps; ++step) {
            take();
            const auto now = std::chrono::steady_clock::now();
            worst = std::max(worst, std::chrono::duration<double, std::milli>(now - last).count());
            last = now;
            if (step < kSteps) {
                dragSession(session, CameraMotion::Rotate, glm::vec2(float(kStepPixels), 0.0f));
                submit(coarse);
            }
            present();
        }
        total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        state.SetIterationTime(total);
    }
    state.counters["fps"] = double(kSteps) / total;
    state.counters["worst_ms"] = worst;
    state.counters["first_ms"] = firstMs;          // the detail's first frame, before the replay
    state.counters["draw_ms"] = renderMs / kSteps; // the render thread's drawSession()
    state.counters["triangles_drawn"] = double(coarse ? coarseSphere(triangles)->triangleCount()
                                                      : sphereScene(triangles)->triangleCount());
}

void registerBenchmarks() {
    for (int triangles : {1'000'000, 2'000'000})
        for (bool coarse : {false, true}) {
            const std::string name = std::string("drag/sphere_") +
                                     (triangles == 1'000'000 ? "1M" : "2M") + "/1280x720/" +
                                     (coarse ? "coarse" : "exact");
            benchmark::RegisterBenchmark(name.c_str(), BM_Drag, triangles, coarse)
                ->Iterations(1)
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
        }
}

} // namespace
} // namespace facet

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    facet::registerBenchmarks();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
