// Tests of frontends/viewer/camera.h's azimuth / elevation turn, orthographic projection and box
// coverage, and of frontends/viewer/view_settings.h chooseViewpoint (the viewpoint check).
#include "frontends/viewer/camera.h"
#include "frontends/viewer/turntable.h"
#include "frontends/viewer/view_settings.h"
#include "tests/support/test_bounds.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace facet {
namespace {

using test::box;

Camera frontCamera(float distance) {
    Camera c;
    c.position = {0, 0, distance};
    c.focalPoint = {0, 0, 0};
    c.viewUp = {0, 1, 0};
    return c;
}

void expectVecNear(glm::vec3 a, glm::vec3 b, float tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(CameraTurn, QuarterTurnsAreExact) {
    // f3d / vtkCamera::Azimuth: right-handed about view-up; the eye at +Z goes to +X.
    Camera a = turnCamera(frontCamera(5), 90, 0);
    EXPECT_EQ(a.position, glm::vec3(5, 0, 0));
    EXPECT_EQ(a.viewUp, glm::vec3(0, 1, 0));
    EXPECT_EQ(a.focalPoint, glm::vec3(0));
    EXPECT_EQ(turnCamera(frontCamera(5), 180, 0).position, glm::vec3(0, 0, -5));
    EXPECT_EQ(turnCamera(frontCamera(5), -90, 0).position, glm::vec3(-5, 0, 0));
    EXPECT_EQ(turnCamera(frontCamera(5), 450, 0).position, glm::vec3(5, 0, 0));
    // vtkCamera::Elevation + OrthogonalizeViewUp: the eye rises to +Y, up becomes -Z (the top
    // view's up, frontends/viewer/camera.h).
    Camera e = turnCamera(frontCamera(5), 0, 90);
    EXPECT_EQ(e.position, glm::vec3(0, 5, 0));
    EXPECT_EQ(e.viewUp, glm::vec3(0, 0, -1));
    // Azimuth first, then elevation about the turned camera's right axis (-Z after the turn).
    Camera both = turnCamera(frontCamera(5), 90, 90);
    EXPECT_EQ(both.position, glm::vec3(0, 5, 0));
    EXPECT_EQ(both.viewUp, glm::vec3(-1, 0, 0));
}

TEST(CameraTurn, AzimuthThirtyElevationTwentyIsTheSphericalDirection) {
    const float d = 5, az = glm::radians(30.0f), el = glm::radians(20.0f);
    Camera c = turnCamera(frontCamera(d), 30, 20);
    expectVecNear(
        c.position,
        d * glm::vec3(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el)),
        1e-5f);
    expectVecNear(
        c.viewUp,
        glm::vec3(-std::sin(az) * std::sin(el), std::cos(el), -std::cos(az) * std::sin(el)), 1e-6f);
    EXPECT_NEAR(glm::dot(c.viewUp, glm::normalize(c.focalPoint - c.position)), 0.0f, 1e-6f);
    // Around the focal point, not the origin.
    Camera moved = frontCamera(d);
    moved.focalPoint = {1, 2, 3};
    moved.position += glm::vec3(1, 2, 3);
    expectVecNear(turnCamera(moved, 30, 20).position, c.position + glm::vec3(1, 2, 3), 1e-5f);
}

TEST(CameraTurn, ResolveCameraTurnsTheFittedCameraAfterTheOtherOptions) {
    const Bounds b = box({-1, -1, -1}, {1, 1, 1});
    const Camera fitted = fitCamera(b, ViewName::Front, UpAxis::PosY, 30, 1.5f);
    CameraOverrides o;
    o.azimuthDegrees = 90;
    Camera turned = resolveCamera(b, ViewName::Front, UpAxis::PosY, o, 1.5f);
    // The front view's eye on +Z turned to +X: the right view's direction, same distance.
    const glm::vec3 offset = fitted.position - fitted.focalPoint;
    EXPECT_EQ(turned.position - turned.focalPoint, glm::vec3(offset.z, offset.y, -offset.x));
    // near/far refitted from the turned camera: the box is inside them.
    EXPECT_GT(turned.farPlane, glm::length(offset));
    // No turn given: exactly the fitted camera.
    const Camera plain = resolveCamera(b, ViewName::Front, UpAxis::PosY, {}, 1.5f);
    EXPECT_EQ(plain.position, fitted.position);
    EXPECT_FALSE(plain.orthographic);
}

TEST(CameraTurn, RotateAboutAxisIsRodrigues) {
    const glm::vec3 axis = glm::normalize(glm::vec3(1, 1, 1));
    // A third of a turn about the diagonal cycles the axes.
    expectVecNear(rotateAboutAxis({1, 0, 0}, axis, 120), {0, 1, 0}, 1e-6f);
    expectVecNear(rotateAboutAxis({0, 1, 0}, axis, 120), {0, 0, 1}, 1e-6f);
    EXPECT_EQ(rotateAboutAxis({0, 0, 2}, {0, 1, 0}, 270), glm::vec3(-2, 0, 0));
}

TEST(CameraOrthographic, ProjectionIsGlOrthoWrittenOut) {
    Camera c = frontCamera(4);
    c.orthographic = true;
    c.orthographicHalfHeight = 2;
    c.nearPlane = 1;
    c.farPlane = 9;
    const float aspect = 1.5f, h = 2, w = h * aspect, n = 1, f = 9;
    // glOrtho(l, r, b, t, n, f) (2.11.1): diag(2/(r-l), 2/(t-b), -2/(f-n)), translation
    // (-(r+l)/(r-l), -(t+b)/(t-b), -(f+n)/(f-n)).
    glm::mat4 expected(0.0f);
    expected[0][0] = 2 / (w - -w);
    expected[1][1] = 2 / (h - -h);
    expected[2][2] = -2 / (f - n);
    expected[3][2] = -(f + n) / (f - n);
    expected[3][3] = 1;
    EXPECT_EQ(projectionMatrix(c, aspect), expected);
}

TEST(CameraOrthographic, ExplicitCameraShowsTheFocalPlaneAsThePerspective) {
    const Bounds b = box({-1, -1, -1}, {1, 1, 1});
    CameraOverrides o;
    o.position = glm::vec3(0, 0, 8);
    o.focalPoint = glm::vec3(0, 0, 0);
    o.viewAngle = 40;
    o.orthographic = true;
    const Camera c = resolveCamera(b, ViewName::Front, UpAxis::PosY, o, 2.0f);
    EXPECT_TRUE(c.orthographic);
    EXPECT_EQ(c.orthographicHalfHeight, 8 * std::tan(glm::radians(40.0f) * 0.5f));
    // A point at the top right of the focal plane is at the corner in both projections.
    Camera perspective = c;
    perspective.orthographic = false;
    const glm::vec4 corner(2.0f * c.orthographicHalfHeight, c.orthographicHalfHeight, 0, 1);
    for (const Camera& cam : {c, perspective}) {
        const glm::vec4 clip = projectionMatrix(cam, 2.0f) * viewMatrix(cam) * corner;
        EXPECT_NEAR(clip.x / clip.w, 1.0f, 1e-5f);
        EXPECT_NEAR(clip.y / clip.w, 1.0f, 1e-5f);
    }
}

TEST(CameraOrthographic, AGivenHalfHeightReplacesTheExplicitAndTheFittedOne) {
    const Bounds b = box({-1, -1, -1}, {1, 1, 1});
    CameraOverrides o;
    o.position = glm::vec3(0, 0, 8);
    o.focalPoint = glm::vec3(0, 0, 0);
    o.orthographic = true;
    o.orthographicHalfHeight = 0.75f;
    const Camera explicitCamera = resolveCamera(b, ViewName::Front, UpAxis::PosY, o, 2.0f);
    EXPECT_TRUE(explicitCamera.orthographic);
    EXPECT_EQ(explicitCamera.orthographicHalfHeight, 0.75f);
    EXPECT_EQ(explicitCamera.position, glm::vec3(0, 0, 8));
    CameraOverrides fitted;
    fitted.orthographic = true;
    const Camera plain = resolveCamera(b, ViewName::Iso, UpAxis::PosY, fitted, 1.0f);
    fitted.orthographicHalfHeight = 3.0f;
    const Camera scaled = resolveCamera(b, ViewName::Iso, UpAxis::PosY, fitted, 1.0f);
    EXPECT_EQ(scaled.orthographicHalfHeight, 3.0f);
    EXPECT_EQ(scaled.focalPoint, plain.focalPoint); // still centred by the fit
    EXPECT_EQ(scaled.position, plain.position);
    // Without --camera-orthographic it changes nothing.
    CameraOverrides perspective = o;
    perspective.orthographic = false;
    const Camera p = resolveCamera(b, ViewName::Front, UpAxis::PosY, perspective, 2.0f);
    EXPECT_FALSE(p.orthographic);
    EXPECT_EQ(p.orthographicHalfHeight, Camera{}.orthographicHalfHeight);
}

TEST(CameraOrthographic, FittedCameraFramesTheBoxWithTheMargin) {
    const Bounds b = box({0, 0, 0}, {4, 1, 2});
    CameraOverrides o;
    o.orthographic = true;
    for (ViewName view : {ViewName::Front, ViewName::Iso, ViewName::Top}) {
        const Camera c = resolveCamera(b, view, UpAxis::PosY, o, 1.5f);
        EXPECT_TRUE(c.orthographic);
        float maxX = 0, maxY = 0;
        for (int k = 0; k < 8; ++k) {
            const glm::vec4 p(k & 1 ? 4 : 0, k & 2 ? 1 : 0, k & 4 ? 2 : 0, 1);
            const glm::vec4 clip = projectionMatrix(c, 1.5f) * viewMatrix(c) * p;
            maxX = std::max(maxX, std::fabs(clip.x / clip.w));
            maxY = std::max(maxY, std::fabs(clip.y / clip.w));
            EXPECT_GT(clip.z / clip.w, -1.0f); // inside near/far
            EXPECT_LT(clip.z / clip.w, 1.0f);
        }
        // Centred and filling the limiting direction up to the 4 % margin.
        EXPECT_NEAR(std::max(maxX, maxY), 1 / 1.04f, 1e-5f);
    }
    // Front view of a 4 x 1 box at aspect 1.5: the width decides, h = 2 / 1.5 * 1.04.
    const Camera front = resolveCamera(b, ViewName::Front, UpAxis::PosY, o, 1.5f);
    EXPECT_NEAR(front.orthographicHalfHeight, 2 / 1.5f * 1.04f, 1e-6f);
}

TEST(CameraCoverage, OutsideTinyAndSurrounding) {
    const Bounds b = box({-1, -1, -1}, {1, 1, 1});
    Camera c = frontCamera(10);
    c.viewAngle = 45;
    fitClippingRange(c, b);
    EXPECT_GT(boxCoverage(c, b, 1.0f), 0.05f);
    Camera far = frontCamera(5000); // metres seen from millimetres
    far.viewAngle = 45;
    EXPECT_LT(boxCoverage(far, b, 1.0f), 0.01f);
    EXPECT_GT(boxCoverage(far, b, 1.0f), 0.0f);
    Camera aside = frontCamera(10);
    aside.focalPoint = {10, 0, 0}; // 45 degrees off the box, which is 10 degrees wide
    EXPECT_EQ(boxCoverage(aside, b, 1.0f), 0.0f);
    Camera away = frontCamera(10);
    away.focalPoint = {0, 0, 20}; // the box behind the eye
    EXPECT_EQ(boxCoverage(aside, b, 1.0f), 0.0f);
    EXPECT_EQ(boxCoverage(away, b, 1.0f), 0.0f);
    Camera inside = frontCamera(0.5f); // the eye in the box
    EXPECT_EQ(boxCoverage(inside, b, 1.0f), 1.0f);
}

Scene sceneWithViewpoint(float distance) {
    Scene s;
    s.format = "vrml2";
    SceneViewpoint vp;
    vp.description = "Home";
    vp.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, distance));
    s.viewpoints.push_back(vp);
    return s;
}

TEST(ViewpointChoice, AViewpointThatMissesTheModelFallsBackUnlessAskedFor) {
    const Bounds b = box({-1, -1, -1}, {1, 1, 1});
    ViewSettings settings;
    ViewpointChoice good = chooseViewpoint(sceneWithViewpoint(6), b, settings, 1.5f);
    EXPECT_EQ(good.viewpoint, std::optional<std::size_t>(0));
    EXPECT_FALSE(good.warning);

    ViewpointChoice far = chooseViewpoint(sceneWithViewpoint(5000), b, settings, 1.5f);
    EXPECT_FALSE(far.viewpoint);
    ASSERT_TRUE(far.warning);
    EXPECT_NE(far.warning->find("viewpoint 1 \"Home\""), std::string::npos) << *far.warning;
    EXPECT_NE(far.warning->find("fitted camera"), std::string::npos) << *far.warning;

    settings.viewpoint = "Home";
    ViewpointChoice asked = chooseViewpoint(sceneWithViewpoint(5000), b, settings, 1.5f);
    EXPECT_EQ(asked.viewpoint, std::optional<std::size_t>(0));
    ASSERT_TRUE(asked.warning);
    EXPECT_NE(asked.warning->find("as --viewpoint asks"), std::string::npos) << *asked.warning;

    // Looking away from the model: outside the view.
    Scene away = sceneWithViewpoint(6);
    away.viewpoints[0].cameraToWorld =
        glm::rotate(away.viewpoints[0].cameraToWorld, 3.14159265f, glm::vec3(0, 1, 0));
    ViewpointChoice behind = chooseViewpoint(away, b, ViewSettings{}, 1.5f);
    EXPECT_FALSE(behind.viewpoint);
    ASSERT_TRUE(behind.warning);
    EXPECT_NE(behind.warning->find("outside the view"), std::string::npos) << *behind.warning;
}

TEST(Turntable, FrameKIsTheAzimuthPlusKSteps) {
    ViewSettings s;
    EXPECT_EQ(turntableAzimuth(s, 0, 4), 0.0f);
    EXPECT_EQ(turntableAzimuth(s, 3, 4), 270.0f);
    s.camera.azimuthDegrees = 10;
    EXPECT_EQ(turntableAzimuth(s, 1, 8), 55.0f);
    EXPECT_EQ(turntableFrame(s, 2, 8).camera.azimuthDegrees, std::optional<float>(100.0f));
}

} // namespace
} // namespace facet
