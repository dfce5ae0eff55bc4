// The viewer logic behind a smooth `facet view`: the coarse mesh drawn while moving
// (frontends/viewer/coarse_mesh.h), the choice of detail per frame
// (frontends/viewer/frame_detail.h) and the loading progress bar
// (frontends/viewer/load_progress.h).
#include "frontends/viewer/coarse_mesh.h"
#include "frontends/viewer/frame_detail.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/load_progress.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <set>
#include <tuple>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

// A smooth, welded height field over [-1, 1]^2 (one vertex per grid point, its own normal and
// a colour ramp over x): cells x cells quads, 2 triangles each.
Mesh bumpyGrid(int cells) {
    Mesh mesh;
    for (int i = 0; i <= cells; ++i)
        for (int j = 0; j <= cells; ++j) {
            const float x = -1.0f + 2.0f * float(j) / float(cells);
            const float y = -1.0f + 2.0f * float(i) / float(cells);
            const float z = 0.2f * std::sin(3.0f * x) * std::cos(2.0f * y);
            mesh.positions.push_back({x, y, z});
            mesh.normals.push_back(
                glm::normalize(glm::vec3(-0.6f * std::cos(3.0f * x) * std::cos(2.0f * y),
                                         0.4f * std::sin(3.0f * x) * std::sin(2.0f * y), 1.0f)));
            mesh.colors.push_back({std::uint8_t(j * 255 / cells), 128, 64, 255});
        }
    auto at = [&](int i, int j) { return std::uint32_t(i * (cells + 1) + j); };
    for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j)
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i, j + 1), at(i + 1, j + 1),
                                                     at(i, j), at(i + 1, j + 1), at(i + 1, j)});
    return mesh;
}

Bounds meshBounds(const Mesh& mesh) {
    Bounds b;
    for (std::uint32_t i : mesh.indices) b.extend(mesh.positions[i]);
    return b;
}

void expectBoundsKept(const Bounds& coarse, const Bounds& full, float fraction) {
    for (int k = 0; k < 3; ++k) {
        EXPECT_GE(coarse.min[k], full.min[k]) << k;
        EXPECT_LE(coarse.max[k], full.max[k]) << k;
        EXPECT_GE(coarse.max[k] - coarse.min[k], fraction * (full.max[k] - full.min[k])) << k;
    }
}

std::set<std::tuple<int, int, int, int>> colorSet(const Mesh& mesh) {
    std::set<std::tuple<int, int, int, int>> colors;
    for (glm::u8vec4 c : mesh.colors) colors.insert({c.r, c.g, c.b, c.a});
    return colors;
}

TEST(CoarseMesh, ASmoothMeshIsSimplifiedWithinItsBudgetKeepingBoundsAndColours) {
    const Mesh full = bumpyGrid(200); // 80,000 triangles
    const Mesh coarse = simplifyMesh(full, 5000);
    EXPECT_LE(coarse.triangleCount(), 5000u);
    EXPECT_GE(coarse.triangleCount(), 1000u); // simplified, not emptied
    EXPECT_NO_THROW(checkMesh(coarse));
    expectBoundsKept(meshBounds(coarse), meshBounds(full), 0.99f);
    // Welded and smooth: each vertex kept with its own normal and colour.
    ASSERT_EQ(coarse.colors.size(), coarse.positions.size());
    const auto fullColors = colorSet(full);
    for (const auto& c : colorSet(coarse)) EXPECT_TRUE(fullColors.count(c));
    // No triangle turned over: each faces where its corners' normals point.
    for (std::size_t t = 0; t < coarse.triangleCount(); ++t) {
        const std::uint32_t a = coarse.indices[3 * t], b = coarse.indices[3 * t + 1],
                            c = coarse.indices[3 * t + 2];
        const glm::vec3 n = glm::cross(coarse.positions[b] - coarse.positions[a],
                                       coarse.positions[c] - coarse.positions[a]);
        EXPECT_GE(glm::dot(n, coarse.normals[a] + coarse.normals[b] + coarse.normals[c]), 0.0f);
    }
    for (std::size_t v = 0; v < coarse.positions.size(); ++v) {
        const auto it =
            std::find(full.positions.begin(), full.positions.end(), coarse.positions[v]);
        ASSERT_NE(it, full.positions.end());
        const auto i = std::size_t(it - full.positions.begin());
        EXPECT_EQ(coarse.normals[v], full.normals[i]);
        EXPECT_EQ(coarse.colors[v], full.colors[i]);
    }
}

TEST(CoarseMesh, AFlatFacetedModelGetsFaceNormalsAndKeepsItsBounds) {
    const Scene scene = loadModel(kSample, StlOptions{});
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& full = scene.meshes.front();
    const Mesh coarse = simplifyMesh(full, 5000);
    EXPECT_LE(coarse.triangleCount(), 5000u);
    EXPECT_GE(coarse.triangleCount(), 500u);
    EXPECT_NO_THROW(checkMesh(coarse));
    EXPECT_EQ(coarse.positions.size(), coarse.indices.size()); // a vertex per corner
    for (std::size_t t = 0; t < coarse.triangleCount(); ++t) {
        const glm::vec3 a = coarse.positions[3 * t], b = coarse.positions[3 * t + 1],
                        c = coarse.positions[3 * t + 2];
        const glm::vec3 n = glm::cross(b - a, c - a);
        if (glm::length(n) == 0.0f) continue;
        EXPECT_NEAR(glm::dot(glm::normalize(n), coarse.normals[3 * t]), 1.0f, 1e-4f);
    }
    expectBoundsKept(meshBounds(coarse), meshBounds(full), 0.95f);
}

TEST(CoarseMesh, SmallMeshesAndScenesStayExact) {
    const Mesh grid = bumpyGrid(10); // 200 triangles
    EXPECT_EQ(simplifyMesh(grid, 500).indices, grid.indices);
    const Scene scene = loadModel(kSample, StlOptions{});
    EXPECT_FALSE(coarseScene(scene, scene.triangleCount()).has_value());
    const std::optional<Scene> coarse = coarseScene(scene, 4000);
    ASSERT_TRUE(coarse.has_value());
    EXPECT_LE(coarse->triangleCount(), 4000u);
    EXPECT_EQ(coarse->shapes.size(), scene.shapes.size());
    EXPECT_EQ(coarse->meshes.size(), scene.meshes.size());
    const Bounds full = sceneBounds(scene), kept = sceneBounds(*coarse);
    expectBoundsKept(kept, full, 0.95f);
}

TEST(FrameDetail, CoarseOnlyWhileMovingWhenTheExactFrameIsSlowAndNothingNeedsIt) {
    DetailInput moving;
    moving.sinceMotionMilliseconds = 5.0;
    moving.coarseAvailable = true;
    moving.lastExactMilliseconds = 40.0;
    EXPECT_EQ(chooseDetail(moving), FrameDetail::Coarse);
    DetailInput in = moving;
    in.sinceMotionMilliseconds = kMotionQuietMilliseconds; // stopped
    EXPECT_EQ(chooseDetail(in), FrameDetail::Exact);
    in = moving;
    in.lastExactMilliseconds = kSmoothFrameMilliseconds; // fast enough
    EXPECT_EQ(chooseDetail(in), FrameDetail::Exact);
    in.lastExactMilliseconds = 0.0; // not measured yet
    EXPECT_EQ(chooseDetail(in), FrameDetail::Exact);
    in = moving;
    in.coarseAvailable = false;
    EXPECT_EQ(chooseDetail(in), FrameDetail::Exact);
    in = moving;
    in.exactRequired = true; // a screenshot is pending
    EXPECT_EQ(chooseDetail(in), FrameDetail::Exact);
    EXPECT_EQ(chooseDetail(DetailInput{}), FrameDetail::Exact);
    EXPECT_FALSE(motionStopped(kMotionQuietMilliseconds - 1.0));
    EXPECT_TRUE(motionStopped(kMotionQuietMilliseconds));
}

TEST(LoadProgress, FractionAndTextFollowTheFilesOfTheBatch) {
    EXPECT_EQ(loadFraction(LoadProgress{}), 0.0f);
    EXPECT_EQ(loadFraction(LoadProgress{"a.stl", 0, 2}), 0.0f);
    EXPECT_EQ(loadFraction(LoadProgress{"b.stl", 1, 2}), 0.5f);
    EXPECT_EQ(loadFraction(LoadProgress{"b.stl", 2, 2}), 1.0f);
    EXPECT_EQ(loadProgressText(LoadProgress{"/x/y/part.stl", 0, 1}), "loading part.stl ...");
    EXPECT_EQ(loadProgressText(LoadProgress{"b.wrl", 1, 3}), "loading b.wrl ... (2 of 3)");
}

int countColor(const Framebuffer& fb, glm::vec3 color) {
    const std::uint32_t want = packRgba8(glm::vec4(color, 1.0f));
    return int(std::count(fb.color.begin(), fb.color.end(), want));
}

TEST(LoadProgress, TheBarIsDrawnFilledToTheFractionWithTheSweepInTheCurrentFile) {
    Renderer renderer(2);
    const ProgressBarLayout bar = progressBarLayout(400, 300);
    EXPECT_EQ(bar.width, 300);
    EXPECT_EQ(bar.height, 12);
    EXPECT_EQ(bar.x, 50);
    auto draw = [&](LoadProgress progress, double seconds) {
        Framebuffer fb;
        fb.resize(400, 300);
        renderer.clear(fb, kClearColor | kClearDepth, glm::vec4(1, 1, 1, 1));
        drawLoadProgress(renderer, fb, progress, seconds);
        return fb;
    };
    const int inner = bar.width - 2, rows = bar.height - 2;
    const Framebuffer half = draw(LoadProgress{"b.stl", 1, 2}, 0.0);
    EXPECT_EQ(countColor(half, kBarFill), inner / 2 * rows);
    EXPECT_EQ(countColor(half, kBarSweep), inner / 2 / 4 * rows);
    EXPECT_GT(countColor(half, glm::vec3(1.0f)), 0); // the text (and the background around)
    const Framebuffer none = draw(LoadProgress{"a.stl", 0, 1}, 0.75);
    EXPECT_EQ(countColor(none, kBarFill), 0);
    EXPECT_EQ(countColor(none, kBarSweep), inner / 4 * rows);
    // The sweep moves with the time, within the current file's share.
    EXPECT_NE(draw(LoadProgress{"a.stl", 0, 1}, 0.1).color, none.color);
    // The same pixels for any thread count.
    Renderer one(1);
    Framebuffer single;
    single.resize(400, 300);
    one.clear(single, kClearColor | kClearDepth, glm::vec4(1, 1, 1, 1));
    drawLoadProgress(one, single, LoadProgress{"b.stl", 1, 2}, 0.0);
    EXPECT_EQ(single.color, half.color);
}

} // namespace
} // namespace facet
