// Tests of frontends/viewer/view_controller.h: the mouse maps, the camera motions of `facet view`
// (orbit about the pivot, pan, zoom toward the cursor), picking from the depth buffer and the
// view keys, without a display.
#include "frontends/viewer/frame.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/view_controller.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

void expectVec(glm::vec3 actual, glm::vec3 expected) {
    EXPECT_EQ(actual.x, expected.x);
    EXPECT_EQ(actual.y, expected.y);
    EXPECT_EQ(actual.z, expected.z);
}

Camera frontCamera() {
    Camera c;
    c.position = {0, 0, 10};
    c.focalPoint = {0, 0, 0};
    c.viewUp = {0, 1, 0};
    return c;
}

Camera orthoCamera(float halfHeight) {
    Camera c = frontCamera();
    c.orthographic = true;
    c.orthographicHalfHeight = halfHeight;
    return c;
}

TEST(ViewController, ParsesMouseMaps) {
    EXPECT_EQ(parseMouseMap("modern"), MouseMap::Modern);
    EXPECT_EQ(parseMouseMap("thesis"), MouseMap::Thesis);
    EXPECT_FALSE(parseMouseMap("Modern"));
    EXPECT_FALSE(parseMouseMap(""));
}

TEST(ViewController, ModernMouseMap) {
    const MouseMap m = MouseMap::Modern;
    EXPECT_EQ(dragMotion(m, {true, false, false}, false), CameraMotion::Rotate);
    EXPECT_EQ(dragMotion(m, {true, false, false}, true), CameraMotion::Pan);
    EXPECT_EQ(dragMotion(m, {false, true, false}, false), CameraMotion::Pan);
    EXPECT_EQ(dragMotion(m, {false, false, true}, false), CameraMotion::Zoom);
    EXPECT_EQ(dragMotion(m, {true, false, true}, false), CameraMotion::None);
    EXPECT_EQ(dragMotion(m, {false, false, false}, false), CameraMotion::None);
}

TEST(ViewController, ThesisMouseMap) {
    const MouseMap m = MouseMap::Thesis;
    EXPECT_EQ(dragMotion(m, {true, false, false}, false), CameraMotion::Pan);
    EXPECT_EQ(dragMotion(m, {false, false, true}, false), CameraMotion::Zoom);
    EXPECT_EQ(dragMotion(m, {true, false, true}, false), CameraMotion::Rotate);
    EXPECT_EQ(dragMotion(m, {false, true, false}, false), CameraMotion::Pan);
    EXPECT_EQ(dragMotion(m, {false, false, false}, false), CameraMotion::None);
}

// Half the height is 90 degrees: the eye goes to the model's left when the drag goes right
// (the model turns right), below it when the drag goes up.
TEST(ViewController, OrbitTurnsAboutThePivot) {
    Camera right = orbitCamera(frontCamera(), glm::vec3(0), {300, 0}, 600);
    expectVec(right.position, {-10, 0, 0});
    expectVec(right.focalPoint, {0, 0, 0});
    expectVec(right.viewUp, {0, 1, 0});

    Camera up = orbitCamera(frontCamera(), glm::vec3(0), {0, -300}, 600);
    expectVec(up.position, {0, -10, 0});
    expectVec(up.viewUp, {0, 0, 1});

    // About a pivot off the axis, the focal point turns too.
    Camera off = orbitCamera(frontCamera(), {1, 0, 0}, {300, 0}, 600);
    expectVec(off.position, {-9, 0, -1});
    expectVec(off.focalPoint, {1, 0, -1});
}

TEST(ViewController, OrbitOrthogonalizesTheViewUp) {
    Camera c = frontCamera();
    c.viewUp = {0, 1, 1}; // not perpendicular to the view direction
    Camera turned = orbitCamera(c, glm::vec3(0), {0, 0}, 600);
    expectVec(turned.viewUp, {0, 1, 0});
    expectVec(turned.position, {0, 0, 10});
}

// Powers of two make every step exact: 2 h / height = 1/64 model units per pixel.
TEST(ViewController, PanFollowsTheCursor) {
    Camera c = orthoCamera(4);
    Camera moved = panCamera(c, {64, 32}, 512);
    expectVec(moved.position, {-1, 0.5f, 10});
    expectVec(moved.focalPoint, {-1, 0.5f, 0});
    // The point under the cursor before is under the moved cursor after.
    expectVec(focalPlanePoint(c, {100, 200}, 512, 512),
              focalPlanePoint(moved, {164, 232}, 512, 512));
}

TEST(ViewController, PanInPerspectiveUsesTheFocalPlane) {
    Camera c = frontCamera();
    c.viewAngle = 60.0f;
    const float perPixel = 2.0f * focalPlaneHalfHeight(c) / 600.0f;
    Camera moved = panCamera(c, {10, 0}, 600);
    EXPECT_FLOAT_EQ(moved.position.x, -10.0f * perPixel);
    EXPECT_EQ(moved.position.y, 0.0f);
    EXPECT_EQ(moved.position.z, 10.0f);
}

TEST(ViewController, DollyScalesTheDistanceAndTheOrthographicHeight) {
    Camera c = dollyCamera(orthoCamera(4), 0.5f);
    expectVec(c.position, {0, 0, 5});
    expectVec(c.focalPoint, {0, 0, 0});
    EXPECT_EQ(c.orthographicHalfHeight, 2.0f);
    EXPECT_EQ(dragZoomFactor(150, 600), 2.0f); // a quarter of the height down: twice as far
    EXPECT_EQ(dragZoomFactor(-150, 600), 0.5f);
    EXPECT_EQ(dragZoomFactor(0, 600), 1.0f);
    EXPECT_EQ(wheelZoomFactor(1), kWheelZoomStep);
    EXPECT_EQ(wheelZoomFactor(0), 1.0f);
    EXPECT_FLOAT_EQ(wheelZoomFactor(-1), 1.0f / kWheelZoomStep);
}

TEST(ViewController, WheelZoomKeepsThePointUnderTheCursor) {
    Camera c = orthoCamera(4);
    const glm::vec2 cursor{384, 128};
    expectVec(focalPlanePoint(c, cursor, 512, 512), {2, 2, 0});
    Camera zoomed = zoomTowardCursor(c, 0.5f, cursor, 512, 512);
    expectVec(zoomed.position, {1, 1, 5});
    expectVec(zoomed.focalPoint, {1, 1, 0});
    EXPECT_EQ(zoomed.orthographicHalfHeight, 2.0f);
    expectVec(focalPlanePoint(zoomed, cursor, 512, 512), {2, 2, 0});

    // In perspective the focal-plane point projects to the same pixel (float rounding only).
    Camera p = frontCamera();
    p.viewAngle = 40.0f;
    const glm::vec3 fixed = focalPlanePoint(p, {100, 60}, 400, 300);
    Camera pz = zoomTowardCursor(p, kWheelZoomStep, {100, 60}, 400, 300);
    const glm::vec4 clip =
        projectionMatrix(pz, 400.0f / 300.0f) * viewMatrix(pz) * glm::vec4(fixed, 1.0f);
    EXPECT_NEAR((clip.x / clip.w + 1) * 200, 100, 1e-3);
    EXPECT_NEAR((1 - clip.y / clip.w) * 150, 60, 1e-3);
    EXPECT_LT(glm::length(pz.position - fixed), glm::length(p.position - fixed));
}

TEST(ViewController, UnprojectInvertsTheProjection) {
    Camera c = frontCamera();
    c.nearPlane = 5;
    c.farPlane = 15;
    const glm::vec3 point{0.5f, -0.25f, 1.0f};
    const glm::vec4 clip = projectionMatrix(c, 2.0f) * viewMatrix(c) * glm::vec4(point, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    // The pixel whose centre is nearest to the point, and the point's window depth (2.12).
    const float wx = (ndc.x + 1) * 100, wy = (ndc.y + 1) * 50;
    const int px = int(wx), py = int(wy);
    auto picked = unprojectDepth(c, px, py, (ndc.z + 1) * 0.5f, 200, 100);
    ASSERT_TRUE(picked);
    EXPECT_NEAR(picked->z, 1.0f, 1e-4); // the depth is the point's
    EXPECT_NEAR(picked->x, 0.5f, 0.1f); // within the pixel
    EXPECT_NEAR(picked->y, -0.25f, 0.1f);
    EXPECT_FALSE(unprojectDepth(c, px, py, 1.0f, 200, 100)); // the background
}

// Double-click picking end to end: the depth buffer renderFrame() leaves, read back at the
// picture's centre, gives a point on the bracket's surface (inside its box); a background
// pixel picks nothing, and recentring moves the pivot there without moving the camera closer.
TEST(ViewController, PicksTheSurfaceFromTheDepthBuffer) {
    const Scene scene = loadModel(kSample, StlOptions{});
    FrameResources resources = prepareFrameResources(scene);
    ViewSettings view;
    view.standardView = ViewName::Iso;
    Renderer renderer(2);
    Framebuffer fb;
    renderFrame(renderer, scene, view, 160, 120, resources, fb);
    const Camera camera = frameCamera(scene, resources, view, 160, 120);

    int hitX = -1, hitY = -1;
    for (int y = 40; y < 80 && hitX < 0; ++y)
        for (int x = 60; x < 100 && hitX < 0; ++x)
            if (fb.depthAt(x, y) < 1.0f) hitX = x, hitY = y;
    ASSERT_GE(hitX, 0) << "nothing drawn near the centre";
    auto point = unprojectDepth(camera, hitX, hitY, fb.depthAt(hitX, hitY), 160, 120);
    ASSERT_TRUE(point);
    const Bounds& b = resources.bounds;
    const float slack = 1e-3f * glm::length(b.size());
    for (int i = 0; i < 3; ++i) {
        EXPECT_GE((*point)[i], b.min[i] - slack);
        EXPECT_LE((*point)[i], b.max[i] + slack);
    }
    EXPECT_FALSE(unprojectDepth(camera, 0, 0, fb.depthAt(0, 0), 160, 120)); // a corner: background

    ViewController controller = makeViewController(view, b);
    recentre(controller, camera, *point);
    expectVec(controller.pivot, *point);
    ASSERT_TRUE(controller.camera);
    const glm::vec3 forward = glm::normalize(camera.focalPoint - camera.position);
    EXPECT_NEAR(glm::dot(controller.camera->position - camera.position, forward), 0.0f, 1e-4f);
}

TEST(ViewController, RecentreMovesAcrossTheView) {
    ViewController controller;
    recentre(controller, frontCamera(), {1, 2, -3});
    ASSERT_TRUE(controller.camera);
    expectVec(controller.camera->position, {1, 2, 10});
    expectVec(controller.camera->focalPoint, {1, 2, 0});
    expectVec(controller.pivot, {1, 2, -3});
}

TEST(ViewController, DragsMoveTheControllerCamera) {
    Bounds b;
    b.extend({-1, -1, -1});
    b.extend({1, 1, 1});
    ViewController controller = makeViewController(ViewSettings{}, b);
    expectVec(controller.pivot, {0, 0, 0});
    EXPECT_FALSE(controller.camera);
    applyDrag(controller, frontCamera(), CameraMotion::None, {5, 5}, 600, 600);
    EXPECT_FALSE(controller.camera); // nothing moved: still the start state
    applyDrag(controller, frontCamera(), CameraMotion::Rotate, {300, 0}, 600, 600);
    ASSERT_TRUE(controller.camera);
    expectVec(controller.camera->position, {-10, 0, 0});
    applyDrag(controller, frontCamera(), CameraMotion::Zoom, {0, 150}, 600, 600);
    expectVec(controller.camera->position, {0, 0, 20});
    applyDrag(controller, orthoCamera(4), CameraMotion::Pan, {64, 32}, 512, 512);
    expectVec(controller.camera->position, {-1, 0.5f, 10});
    applyWheel(controller, orthoCamera(4), 1.0f, {256, 256}, 512, 512);
    expectVec(controller.camera->position, {0, 0, 10 * kWheelZoomStep});
}

TEST(ViewController, DrawCameraRefitsNearAndFar) {
    Bounds b;
    b.extend({-1, -1, -1});
    b.extend({1, 1, 1});
    ViewController controller = makeViewController(ViewSettings{}, b);
    Camera fitted = frontCamera();
    fitClippingRange(fitted, b);
    Camera drawn = drawCamera(controller, frontCamera());
    EXPECT_EQ(drawn.nearPlane, fitted.nearPlane);
    EXPECT_EQ(drawn.farPlane, fitted.farPlane);

    controller.settings.camera.clippingRange = glm::vec2(2, 30);
    drawn = drawCamera(controller, frontCamera());
    EXPECT_EQ(drawn.nearPlane, 2.0f);
    EXPECT_EQ(drawn.farPlane, 30.0f);
}

TEST(ViewController, ViewKeysAndResetGoBackToFittedCameras) {
    Bounds b;
    b.extend({0, 0, 0});
    b.extend({2, 4, 6});
    ViewSettings start;
    start.standardView = ViewName::Top;
    start.camera.viewAngle = 40.0f;
    start.camera.azimuthDegrees = 30.0f;
    start.camera.orthographic = true;
    ViewController controller = makeViewController(start, b);
    recentre(controller, frontCamera(), {1, 1, 1});

    chooseView(controller, ViewName::Iso);
    EXPECT_FALSE(controller.camera);
    expectVec(controller.pivot, {1, 2, 3});
    EXPECT_EQ(controller.settings.standardView, ViewName::Iso);
    EXPECT_FALSE(controller.settings.camera.azimuthDegrees);
    EXPECT_EQ(controller.settings.camera.viewAngle, 40.0f);
    EXPECT_TRUE(controller.settings.camera.orthographic);

    recentre(controller, frontCamera(), {1, 1, 1});
    resetView(controller);
    EXPECT_FALSE(controller.camera);
    expectVec(controller.pivot, {1, 2, 3});
    EXPECT_EQ(controller.settings.standardView, ViewName::Top);
    EXPECT_EQ(controller.settings.camera.azimuthDegrees, 30.0f);
}

TEST(ViewController, KeyActions) {
    const ViewName expected[] = {ViewName::Front, ViewName::Back,   ViewName::Left, ViewName::Right,
                                 ViewName::Top,   ViewName::Bottom, ViewName::Iso};
    for (int i = 0; i < 7; ++i) {
        const std::string digit(1, char('1' + i));
        auto action = keyAction(digit);
        ASSERT_TRUE(action) << digit;
        EXPECT_EQ(action->kind, KeyAction::Kind::View);
        EXPECT_EQ(action->view, expected[i]);
        auto keypad = keyAction("Keypad " + digit);
        ASSERT_TRUE(keypad);
        EXPECT_EQ(keypad->view, expected[i]);
    }
    EXPECT_EQ(keyAction("R")->kind, KeyAction::Kind::Reset);
    EXPECT_EQ(keyAction("Home")->kind, KeyAction::Kind::Reset);
    EXPECT_EQ(keyAction("S")->kind, KeyAction::Kind::Screenshot);
    EXPECT_EQ(keyAction("F2")->kind, KeyAction::Kind::Screenshot);
    EXPECT_EQ(keyAction("P")->kind, KeyAction::Kind::PrintCommand);
    EXPECT_EQ(keyAction("F5")->kind, KeyAction::Kind::Reload);
    EXPECT_EQ(keyAction("F12")->kind, KeyAction::Kind::WindowScreenshot);
    EXPECT_EQ(keyAction("F1")->kind, KeyAction::Kind::Help);
    EXPECT_EQ(keyAction("H")->kind, KeyAction::Kind::Help);
    EXPECT_FALSE(keyAction("F3"));
    EXPECT_EQ(keyAction("Escape")->kind, KeyAction::Kind::Quit);
    EXPECT_EQ(keyAction("Q")->kind, KeyAction::Kind::Quit);
    EXPECT_FALSE(keyAction("8"));
    EXPECT_FALSE(keyAction("0"));
    EXPECT_FALSE(keyAction("X"));
    EXPECT_FALSE(keyAction(""));
}

} // namespace
} // namespace facet
