// frontends/viewer/measure.h: the snapped pick and the distance, exactly; and the overlay
// (frontends/viewer/measure_overlay.h) drawn where the points are.
#include "frontends/viewer/measure.h"
#include "frontends/viewer/measure_overlay.h"
#include "frontends/viewer/view_controller.h"

#include <algorithm>
#include <gtest/gtest.h>

namespace facet {
namespace {

constexpr int kSize = 64;

// An orthographic camera on which world (x, y, 0) is window (x, y) of a 64 x 64 cell exactly:
// every factor a power of two.
Camera pixelCamera() {
    Camera c;
    c.position = {32, 32, 10};
    c.focalPoint = {32, 32, 0};
    c.viewUp = {0, 1, 0};
    c.orthographic = true;
    c.orthographicHalfHeight = 32;
    c.nearPlane = 2;
    c.farPlane = 18;
    return c;
}

Scene pointsScene(std::vector<glm::vec3> positions) {
    Scene scene;
    Mesh mesh;
    mesh.positions = std::move(positions);
    mesh.normals.assign(mesh.positions.size(), glm::vec3(0, 0, 1));
    scene.meshes.push_back(std::move(mesh));
    scene.shapes.push_back(Shape{});
    return scene;
}

Framebuffer depthBuffer(float depth) {
    Framebuffer fb;
    fb.resize(kSize, kSize);
    std::fill(fb.depth.begin(), fb.depth.end(), depth);
    return fb;
}

const CellRect kCell{0, 0, kSize, kSize};

std::optional<glm::vec3> nearest(const Scene& scene, const Framebuffer& fb, glm::vec2 at,
                                 std::span<const glm::vec4> planes = {}) {
    return nearestVertexOnScreen(scene, pixelCamera(), fb, kCell, at, kSnapRadiusPixels, planes);
}

TEST(MeasureProjection, WorldUnitsArePixelsOnThePixelCamera) {
    const std::optional<CellPoint> p =
        projectToCell(pixelCamera(), kSize, kSize, {10.5f, 20.25f, 0});
    ASSERT_TRUE(p);
    EXPECT_EQ(p->window, glm::vec2(10.5f, 20.25f));
    EXPECT_GT(p->depth, 0.0f);
    EXPECT_LT(p->depth, 1.0f);
    Camera perspective = pixelCamera();
    perspective.orthographic = false;
    EXPECT_FALSE(projectToCell(perspective, kSize, kSize, {32, 32, 11})); // behind the eye
}

TEST(MeasureSnap, TheNearestVertexWithinTheRadius) {
    const Framebuffer fb = depthBuffer(1.0f); // background everywhere: every vertex is seen
    const Scene scene = pointsScene({{15.5f, 10.5f, 0}, {13.5f, 10.5f, 0}, {10.5f, 14.5f, 0}});
    EXPECT_EQ(nearest(scene, fb, {10.5f, 10.5f}), glm::vec3(13.5f, 10.5f, 0)); // 3 px, not 4 or 5
    // Exactly 8 pixels away is in; a quarter pixel more is out.
    EXPECT_EQ(nearest(pointsScene({{18.5f, 10.5f, 0}}), fb, {10.5f, 10.5f}),
              glm::vec3(18.5f, 10.5f, 0));
    EXPECT_FALSE(nearest(pointsScene({{18.75f, 10.5f, 0}}), fb, {10.5f, 10.5f}));
    EXPECT_FALSE(nearest(pointsScene({{10.5f, 2.25f, 0}}), fb, {10.5f, 10.5f}));
    EXPECT_FALSE(nearest(pointsScene({}), fb, {10.5f, 10.5f}));
}

TEST(MeasureSnap, TiesGoToTheNearerVertexThenTheFirst) {
    const Framebuffer fb = depthBuffer(1.0f);
    // Same window position: the one nearer the eye (z = 1), whatever the order.
    EXPECT_EQ(nearest(pointsScene({{12.5f, 10.5f, -1}, {12.5f, 10.5f, 1}}), fb, {10.5f, 10.5f}),
              glm::vec3(12.5f, 10.5f, 1));
    EXPECT_EQ(nearest(pointsScene({{12.5f, 10.5f, 1}, {12.5f, 10.5f, -1}}), fb, {10.5f, 10.5f}),
              glm::vec3(12.5f, 10.5f, 1));
    // Same distance and depth: the first.
    EXPECT_EQ(nearest(pointsScene({{12.5f, 10.5f, 0}, {8.5f, 10.5f, 0}}), fb, {10.5f, 10.5f}),
              glm::vec3(12.5f, 10.5f, 0));
}

TEST(MeasureSnap, HiddenClippedAndOffCellVerticesAreNotSnappedTo) {
    const Scene scene = pointsScene({{12.5f, 10.5f, 0}});
    const std::optional<CellPoint> p =
        projectToCell(pixelCamera(), kSize, kSize, {12.5f, 10.5f, 0});
    ASSERT_TRUE(p);
    // A surface in front of it (a flat depth buffer nearer than the vertex): hidden.
    EXPECT_FALSE(nearest(scene, depthBuffer(p->depth - 0.01f), {10.5f, 10.5f}));
    // The surface it lies on: seen.
    EXPECT_TRUE(nearest(scene, depthBuffer(p->depth), {10.5f, 10.5f}));
    // A slope over its 3x3 pixels lets a vertex a little behind its own pixel's depth through.
    Framebuffer slope = depthBuffer(p->depth - 0.01f);
    slope.depth[std::size_t(10) * kSize + 13] = p->depth + 0.01f;
    EXPECT_TRUE(nearest(scene, slope, {10.5f, 10.5f}));
    // Removed by a cut plane (kept where x <= 12): not seen.
    const glm::vec4 keepLeft(-1, 0, 0, 12);
    const Framebuffer background = depthBuffer(1.0f);
    EXPECT_FALSE(nearest(scene, background, {10.5f, 10.5f}, std::span(&keepLeft, 1)));
    const glm::vec4 keepRight(1, 0, 0, -12);
    EXPECT_TRUE(nearest(scene, background, {10.5f, 10.5f}, std::span(&keepRight, 1)));
    // Outside the cell, or beyond the far plane: not drawn.
    EXPECT_FALSE(nearest(pointsScene({{-1.0f, 10.5f, 0}}), background, {2.5f, 10.5f}));
    EXPECT_FALSE(nearest(pointsScene({{12.5f, 10.5f, -9}}), background, {10.5f, 10.5f}));
}

TEST(MeasureSnap, ShapeTransformsPlaceTheVertices) {
    Scene scene = pointsScene({{0, 0, 0}});
    scene.shapes[0].transform[3] = glm::vec4(20.5f, 30.5f, 0, 1);
    Shape second;
    second.transform[3] = glm::vec4(40.5f, 30.5f, 0, 1);
    scene.shapes.push_back(second); // an instance of the same mesh
    const Framebuffer fb = depthBuffer(1.0f);
    EXPECT_EQ(nearest(scene, fb, {21.5f, 30.5f}), glm::vec3(20.5f, 30.5f, 0));
    EXPECT_EQ(nearest(scene, fb, {39.5f, 31.5f}), glm::vec3(40.5f, 30.5f, 0));
    EXPECT_FALSE(nearest(scene, fb, {0.5f, 0.5f}));
}

TEST(MeasurePick, SnapOrTheSurfaceUnderThePixel) {
    const Scene scene = pointsScene({{12.5f, 10.5f, 0}});
    const Camera camera = pixelCamera();
    const std::optional<CellPoint> p = projectToCell(camera, kSize, kSize, {12.5f, 10.5f, 0});
    ASSERT_TRUE(p);
    const Framebuffer fb = depthBuffer(p->depth);
    EXPECT_EQ(pickMeasurePoint(scene, camera, fb, kCell, {10, 10}, true),
              glm::vec3(12.5f, 10.5f, 0));
    // Without snapping (Shift), or with no vertex near: the surface point drawn at the pixel.
    const std::optional<glm::vec3> surface = unprojectDepth(camera, 10, 10, p->depth, kSize, kSize);
    ASSERT_TRUE(surface);
    EXPECT_EQ(pickMeasurePoint(scene, camera, fb, kCell, {10, 10}, false), surface);
    EXPECT_EQ(pickMeasurePoint(scene, camera, fb, kCell, {40, 40}, true),
              unprojectDepth(camera, 40, 40, p->depth, kSize, kSize));
    // The background: nothing, snapped or not when no vertex is near; outside the cell too.
    const Framebuffer empty = depthBuffer(1.0f);
    EXPECT_FALSE(pickMeasurePoint(scene, camera, empty, kCell, {40, 40}, true));
    EXPECT_FALSE(pickMeasurePoint(scene, camera, empty, kCell, {10, 10}, false));
    EXPECT_EQ(pickMeasurePoint(scene, camera, empty, kCell, {10, 10}, true),
              glm::vec3(12.5f, 10.5f, 0)); // a vertex by the model's edge is snapped to
    EXPECT_FALSE(pickMeasurePoint(scene, camera, fb, kCell, {64, 10}, true));
    EXPECT_FALSE(pickMeasurePoint(scene, camera, fb, kCell, {-1, 10}, true));
}

TEST(MeasurePick, ACellInsideALargerFramebufferReadsItsOwnDepth) {
    const Scene scene = pointsScene({{12.5f, 10.5f, 0}});
    Framebuffer fb;
    fb.resize(2 * kSize, kSize);
    std::fill(fb.depth.begin(), fb.depth.end(), 0.0f); // the left cell: a wall at the near plane
    for (int y = 0; y < kSize; ++y)
        for (int x = kSize; x < 2 * kSize; ++x) fb.depth[std::size_t(y) * fb.width + x] = 1.0f;
    const CellRect right{kSize, 0, kSize, kSize};
    EXPECT_EQ(
        nearestVertexOnScreen(scene, pixelCamera(), fb, right, {10.5f, 10.5f}, kSnapRadiusPixels),
        glm::vec3(12.5f, 10.5f, 0));
    EXPECT_FALSE(
        nearestVertexOnScreen(scene, pixelCamera(), fb, kCell, {10.5f, 10.5f}, kSnapRadiusPixels));
}

TEST(MeasureDistance, ExactComponentsAndSixSignificantDigits) {
    const MeasuredDistance m = measureDistance({1, 2, 3}, {4, 6, 15});
    EXPECT_EQ(m.delta, glm::dvec3(3, 4, 12));
    EXPECT_EQ(m.distance, 13.0);
    EXPECT_EQ(measurementText({1, 2, 3}, {4, 6, 15}),
              "distance 13 (3, 4, 12) from (1, 2, 3) to (4, 6, 15)");
    EXPECT_EQ(measurementLabel({1, 2, 3}, {4, 6, 15}), "13 (3, 4, 12)");
    // In double: the floats' exact difference, then 6 digits.
    EXPECT_EQ(measureDistance({0.3f, 0, 0}, {0.1f, 0, 0}).delta.x, double(0.1f) - double(0.3f));
    EXPECT_EQ(measurementText({0.3f, 0, 0}, {0.1f, 0, 1.0f / 3.0f}),
              "distance 0.38873 (-0.2, 0, 0.333333) from (0.3, 0, 0) to (0.1, 0, 0.333333)");
    EXPECT_EQ(measurementText({0, 0, 0}, {1e7f, 0, 0}),
              "distance 1e+07 (1e+07, 0, 0) from (0, 0, 0) to (1e+07, 0, 0)");
}

TEST(MeasureOverlay, TheLineAndTheMarkersAreWhereThePointsAre) {
    Renderer renderer(1);
    Framebuffer fb;
    fb.resize(kSize, kSize);
    renderer.clear(fb, kClearColor | kClearDepth, glm::vec4(0, 0, 0.5f, 1), 1.0f);
    renderer.finish();
    const std::vector<glm::vec3> points{{8.5f, 8.5f, 0}, {56.5f, 8.5f, 0}};
    drawMeasureOverlay(renderer, fb, kCell, pixelCamera(), points);
    const std::uint32_t yellow = packRgba8(glm::vec4(kMeasureColor, 1));
    const std::uint32_t dark = packRgba8(glm::vec4(kLabelBackground, 1));
    EXPECT_EQ(fb.colorAt(8, 8), yellow);  // a marker
    EXPECT_EQ(fb.colorAt(32, 8), yellow); // the line between them
    EXPECT_EQ(fb.colorAt(32, 9), dark);   // its dark border
    EXPECT_EQ(fb.colorAt(56, 8), yellow);
    EXPECT_EQ(fb.colorAt(32, 30), packRgba8(glm::vec4(0, 0, 0.5f, 1))); // nothing elsewhere
    // The label's box above the line's middle, moved inside the cell.
    bool label = false;
    for (int y = 15; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) label = label || fb.colorAt(x, y) == dark;
    EXPECT_TRUE(label);
    // One point: its marker only.
    renderer.clear(fb, kClearColor, glm::vec4(0, 0, 0.5f, 1), 1.0f);
    renderer.finish();
    drawMeasureOverlay(renderer, fb, kCell, pixelCamera(), std::span(points).first(1));
    EXPECT_EQ(fb.colorAt(8, 8), yellow);
    EXPECT_EQ(fb.colorAt(32, 8), packRgba8(glm::vec4(0, 0, 0.5f, 1)));
}

} // namespace
} // namespace facet
