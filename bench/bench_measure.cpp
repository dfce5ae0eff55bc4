// bench_measure: the measure mode's snap (frontends/viewer/measure.h nearestVertexOnScreen) over
// 1,000,000 vertices (a 1000 x 1000 grid filling a 1280 x 720 picture, seen at an angle), the
// pass a click in `facet view` costs on a model that size.
#include "frontends/viewer/measure.h"

#include <algorithm>
#include <benchmark/benchmark.h>

namespace facet {
namespace {

void BM_SnapToNearestVertex(benchmark::State& state) {
    const int n = static_cast<int>(state.range(0));
    Scene scene;
    Mesh mesh;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            mesh.positions.emplace_back(float(i) / float(n - 1) - 0.5f,
                                        float(j) / float(n - 1) - 0.5f, 0.0f);
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0, 0, 1));
    scene.meshes.push_back(std::move(mesh));
    scene.shapes.push_back(Shape{});
    Camera camera;
    camera.position = {0.0f, -1.2f, 1.2f};
    camera.focalPoint = {0, 0, 0};
    camera.viewUp = {0, 0, 1};
    camera.nearPlane = 0.5f;
    camera.farPlane = 4.0f;
    Framebuffer fb;
    fb.resize(1280, 720);
    std::fill(fb.depth.begin(), fb.depth.end(), 1.0f);
    const CellRect cell{0, 0, 1280, 720};
    for (auto _ : state)
        benchmark::DoNotOptimize(nearestVertexOnScreen(
            scene, camera, fb, cell, glm::vec2(640.5f, 360.5f), kSnapRadiusPixels));
    state.SetItemsProcessed(state.iterations() * std::int64_t(n) * n);
}
BENCHMARK(BM_SnapToNearestVertex)->Arg(1000)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace facet

BENCHMARK_MAIN();
