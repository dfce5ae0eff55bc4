// Tests of frontends/viewer/camera.h: view conventions, bounding-box fitting, GLU matrices.
#include "frontends/viewer/camera.h"
#include "tests/support/test_bounds.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <vector>

namespace facet {
namespace {

const UpAxis kAllUps[] = {UpAxis::PosX, UpAxis::NegX, UpAxis::PosY,
                          UpAxis::NegY, UpAxis::PosZ, UpAxis::NegZ};
const ViewName kAllViews[] = {ViewName::Front, ViewName::Back,  ViewName::Top, ViewName::Bottom,
                              ViewName::Left,  ViewName::Right, ViewName::Iso};

using test::box;

std::vector<glm::vec3> corners(const Bounds& b) {
    std::vector<glm::vec3> c;
    for (int i = 0; i < 8; ++i)
        c.push_back(
            {i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z});
    return c;
}

glm::vec4 toClip(const Camera& cam, float aspect, glm::vec3 p) {
    return projectionMatrix(cam, aspect) * viewMatrix(cam) * glm::vec4(p, 1);
}

glm::vec3 toNdc(const Camera& cam, float aspect, glm::vec3 p) {
    glm::vec4 c = toClip(cam, aspect, p);
    return glm::vec3(c) / c.w;
}

// The GLU 1.3 formulas written out (4.1 gluPerspective, 4.2 gluLookAt), not through glm.
glm::mat4 gluPerspectiveFormula(float fovyDeg, float aspect, float n, float f) {
    double fc = 1.0 / std::tan(fovyDeg * 3.14159265358979323846 / 360.0);
    glm::mat4 m(0.0f); // m[column][row]
    m[0][0] = static_cast<float>(fc / aspect);
    m[1][1] = static_cast<float>(fc);
    m[2][2] = (f + n) / (n - f);
    m[3][2] = 2 * f * n / (n - f);
    m[2][3] = -1;
    return m;
}

glm::mat4 gluLookAtFormula(glm::vec3 eye, glm::vec3 center, glm::vec3 up) {
    glm::vec3 f = glm::normalize(center - eye);
    glm::vec3 s = glm::normalize(glm::cross(f, up));
    glm::vec3 u = glm::cross(s, f);
    glm::mat4 rot(1.0f);
    for (int c = 0; c < 3; ++c) {
        rot[c][0] = s[c];
        rot[c][1] = u[c];
        rot[c][2] = -f[c];
    }
    glm::mat4 translate(1.0f);
    translate[3] = glm::vec4(-eye, 1);
    return rot * translate;
}

void expectMatrixNear(const glm::mat4& a, const glm::mat4& b, float tol) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(a[c][r], b[c][r], tol) << "element [" << c << "][" << r << "]";
}

TEST(Camera, ParsesUpAxesAndViews) {
    EXPECT_EQ(parseUpAxis("+Z"), UpAxis::PosZ);
    EXPECT_EQ(parseUpAxis("z"), UpAxis::PosZ);
    EXPECT_EQ(parseUpAxis("-y"), UpAxis::NegY);
    EXPECT_EQ(parseUpAxis("-X"), UpAxis::NegX);
    EXPECT_FALSE(parseUpAxis("up").has_value());
    EXPECT_FALSE(parseUpAxis("+W").has_value());
    EXPECT_FALSE(parseUpAxis("").has_value());
    for (UpAxis u : kAllUps) EXPECT_EQ(parseUpAxis(upAxisName(u)), u);
    for (ViewName v : kAllViews) EXPECT_EQ(parseViewName(viewNameString(v)), v);
    EXPECT_EQ(parseViewName("ISO"), ViewName::Iso);
    EXPECT_FALSE(parseViewName("side").has_value());
}

TEST(Camera, ModelFramesAreRightHandedAndMatchTheDocumentedTable) {
    for (UpAxis u : kAllUps) {
        ModelFrame m = modelFrame(u);
        EXPECT_EQ(glm::cross(m.right, m.up), m.toward) << upAxisName(u);
        EXPECT_EQ(glm::dot(m.up, m.toward), 0.0f);
    }
    // GL: +Y up, the front view looks down -Z from +Z, X to the right.
    EXPECT_EQ(modelFrame(UpAxis::PosY).toward, glm::vec3(0, 0, 1));
    EXPECT_EQ(modelFrame(UpAxis::PosY).right, glm::vec3(1, 0, 0));
    // CAD: +Z up, the front view looks along +Y from -Y, X to the right.
    EXPECT_EQ(modelFrame(UpAxis::PosZ).toward, glm::vec3(0, -1, 0));
    EXPECT_EQ(modelFrame(UpAxis::PosZ).right, glm::vec3(1, 0, 0));
    // A negative axis is the positive one turned 180 degrees about the view direction.
    EXPECT_EQ(modelFrame(UpAxis::NegZ).toward, glm::vec3(0, -1, 0));
    EXPECT_EQ(modelFrame(UpAxis::NegZ).right, glm::vec3(-1, 0, 0));
}

TEST(Camera, ViewsPutTheEyeOnTheDocumentedSide) {
    Bounds b = box({-1, -2, -3}, {1, 2, 3});
    Camera front = fitCamera(b, ViewName::Front, UpAxis::PosZ, 30, 1.5f);
    EXPECT_LT(front.position.y, -3.0f); // looks along +Y from -Y
    EXPECT_FLOAT_EQ(front.position.x, 0);
    EXPECT_FLOAT_EQ(front.position.z, 0);
    Camera glFront = fitCamera(b, ViewName::Front, UpAxis::PosY, 30, 1.5f);
    EXPECT_GT(glFront.position.z, 3.0f); // looks along -Z from +Z
    Camera top = fitCamera(b, ViewName::Top, UpAxis::PosZ, 30, 1.5f);
    EXPECT_GT(top.position.z, 3.0f);
    Camera right = fitCamera(b, ViewName::Right, UpAxis::PosZ, 30, 1.5f);
    EXPECT_GT(right.position.x, 1.0f);
    Camera iso = fitCamera(b, ViewName::Iso, UpAxis::PosZ, 30, 1.5f);
    EXPECT_GT(iso.position.x, 0);
    EXPECT_LT(iso.position.y, 0);
    EXPECT_GT(iso.position.z, 0);
}

TEST(Camera, UpAxisPointsUpAndRightAxisPointsRightOnScreen) {
    Bounds b = box({-1, -1, -1}, {1, 1, 1});
    for (UpAxis u : kAllUps) {
        ModelFrame m = modelFrame(u);
        for (ViewName v :
             {ViewName::Front, ViewName::Back, ViewName::Left, ViewName::Right, ViewName::Iso}) {
            Camera cam = fitCamera(b, v, u, 30, 1.0f);
            glm::vec3 c = toNdc(cam, 1.0f, glm::vec3(0));
            glm::vec3 top = toNdc(cam, 1.0f, 0.5f * m.up);
            EXPECT_GT(top.y, c.y + 0.01f) << upAxisName(u) << " " << viewNameString(v);
            EXPECT_NEAR(top.x, c.x, 1e-5f) << upAxisName(u) << " " << viewNameString(v);
        }
        Camera front = fitCamera(b, ViewName::Front, u, 30, 1.0f);
        EXPECT_GT(toNdc(front, 1.0f, 0.5f * m.right).x, 0.01f) << upAxisName(u);
        // Top view: the front of the model (towards F) is at the bottom of the screen.
        Camera top = fitCamera(b, ViewName::Top, u, 30, 1.0f);
        EXPECT_LT(toNdc(top, 1.0f, 0.5f * m.toward).y, -0.01f) << upAxisName(u);
        EXPECT_GT(toNdc(top, 1.0f, 0.5f * m.right).x, 0.01f) << upAxisName(u);
    }
}

TEST(Camera, FittedCameraShowsEveryCornerInsideViewportAndDepthRange) {
    const Bounds boxes[] = {
        box({-1, -1, -1}, {1, 1, 1}),
        box({-60, -25, 0}, {60, 25, 40}),            // the sample bracket
        box({100, 200, 300}, {100.5f, 230, 300.1f}), // long, thin, far from the origin
        box({-5, -5, 0}, {5, 5, 0}),                 // flat
        box({1e-3f, 0, 0}, {2e-3f, 1e-3f, 1e-3f}),   // tiny
    };
    const float aspects[] = {1000.0f / 600.0f, 200.0f / 150.0f, 0.5f, 1.0f, 4.0f};
    const float fovs[] = {30.0f, 10.0f, 60.0f, 120.0f};
    int checked = 0;
    for (const Bounds& b : boxes)
        for (UpAxis u : kAllUps)
            for (ViewName v : kAllViews)
                for (float aspect : aspects)
                    for (float fov : fovs) {
                        Camera cam = fitCamera(b, v, u, fov, aspect);
                        ASSERT_GT(cam.nearPlane, 0.0f);
                        ASSERT_GT(cam.farPlane, cam.nearPlane);
                        for (glm::vec3 p : corners(b)) {
                            glm::vec4 c = toClip(cam, aspect, p);
                            ASSERT_GT(c.w, 0.0f);
                            // Inside the frustum: -w <= x, y, z <= w (2.12), a hair of slack
                            // for rounding.
                            float slack = 1e-5f * c.w;
                            EXPECT_LE(std::abs(c.x), c.w + slack)
                                << upAxisName(u) << " " << viewNameString(v) << " aspect " << aspect
                                << " fov " << fov;
                            EXPECT_LE(std::abs(c.y), c.w + slack)
                                << upAxisName(u) << " " << viewNameString(v) << " aspect " << aspect
                                << " fov " << fov;
                            EXPECT_LE(std::abs(c.z), c.w - slack)
                                << upAxisName(u) << " " << viewNameString(v) << " aspect " << aspect
                                << " fov " << fov;
                            ++checked;
                        }
                    }
    EXPECT_EQ(checked, 5 * 6 * 7 * 5 * 4 * 8);
}

TEST(Camera, FitUsesTheNarrowerFieldOfView) {
    // A cube seen from the front: its near face (z = 1 towards the eye, corners at +-1 across)
    // decides, with the 4 % margin: a wide image is limited by its height, a tall one by its
    // width, d = 1 + 1.04 / tan(half angle).
    Bounds b = box({-1, -1, -1}, {1, 1, 1});
    Camera wide = fitCamera(b, ViewName::Front, UpAxis::PosY, 30, 3.0f);
    Camera tall = fitCamera(b, ViewName::Front, UpAxis::PosY, 30, 1.0f / 3.0f);
    float distWide = glm::length(wide.position - wide.focalPoint);
    float distTall = glm::length(tall.position - tall.focalPoint);
    const float t = std::tan(glm::radians(15.0f));
    EXPECT_NEAR(distWide, 1.0f + 1.04f / t, 1e-4f);
    EXPECT_NEAR(distTall, 1.0f + 1.04f / (t / 3.0f), 1e-3f);
    EXPECT_EQ(wide.focalPoint, glm::vec3(0)); // symmetric: nothing to re-centre
    // The sphere fit (for a viewer that rotates the model) is farther: the sphere of radius
    // sqrt(3) in the narrower cone.
    Camera sphere = fitSphereCamera(b, ViewName::Front, UpAxis::PosY, 30, 3.0f);
    EXPECT_NEAR(glm::length(sphere.position - sphere.focalPoint),
                std::sqrt(3.0f) / std::sin(glm::radians(15.0f)), 1e-4f);
}

TEST(Camera, FitCentresALopsidedPerspectiveView) {
    // Seen from iso, the box's near corner looks larger than the far one: the fit moves the eye
    // across the view until the picture of the corners is centred, and they still all fit.
    Bounds b = box({-60, -25, 0}, {60, 25, 40});
    const float aspect = 1000.0f / 600.0f;
    Camera cam = fitCamera(b, ViewName::Iso, UpAxis::PosZ, 30, aspect);
    float minX = 2, maxX = -2, minY = 2, maxY = -2;
    for (glm::vec3 p : corners(b)) {
        glm::vec3 ndc = toNdc(cam, aspect, p);
        minX = std::min(minX, ndc.x), maxX = std::max(maxX, ndc.x);
        minY = std::min(minY, ndc.y), maxY = std::max(maxY, ndc.y);
    }
    EXPECT_NEAR(minX + maxX, 0.0f, 0.02f);
    EXPECT_NEAR(minY + maxY, 0.0f, 0.02f);
    // Tight: the limiting extent reaches the 4 % margin.
    EXPECT_NEAR(std::max(maxX - minX, maxY - minY), 2.0f / 1.04f, 0.03f);
}

TEST(Camera, DegenerateBoundsStillGiveAUsableCamera) {
    Bounds empty;
    Camera e = fitCamera(empty, ViewName::Front, UpAxis::PosY, 30, 1.0f);
    EXPECT_GT(e.nearPlane, 0.0f);
    EXPECT_GT(e.farPlane, e.nearPlane);
    EXPECT_NE(e.position, e.focalPoint);
    Bounds point;
    point.extend({5, 5, 5});
    Camera p = fitCamera(point, ViewName::Iso, UpAxis::PosZ, 30, 1.0f);
    EXPECT_GT(p.nearPlane, 0.0f);
    EXPECT_GT(p.farPlane, p.nearPlane);
    glm::vec3 ndc = toNdc(p, 1.0f, {5, 5, 5});
    EXPECT_NEAR(ndc.x, 0, 1e-4f);
    EXPECT_NEAR(ndc.y, 0, 1e-4f);
    EXPECT_LT(std::abs(ndc.z), 1.0f);
}

TEST(Camera, MatricesAreGluLookAtAndGluPerspective) {
    Camera cam;
    cam.position = {3, -7, 2.5f};
    cam.focalPoint = {0.5f, 1, -1};
    cam.viewUp = {0, 0.2f, 1};
    cam.viewAngle = 42;
    cam.nearPlane = 0.5f;
    cam.farPlane = 80;
    expectMatrixNear(viewMatrix(cam), gluLookAtFormula(cam.position, cam.focalPoint, cam.viewUp),
                     1e-5f);
    expectMatrixNear(projectionMatrix(cam, 1.6f), gluPerspectiveFormula(42, 1.6f, 0.5f, 80), 1e-5f);
}

TEST(Camera, ExplicitOptionsAreUsedAsGiven) {
    Bounds b = box({-1, -1, -1}, {1, 1, 1});
    CameraOverrides o;
    o.position = glm::vec3(10, 2, 3);
    o.focalPoint = glm::vec3(0.5f, 0, 0);
    o.viewUp = glm::vec3(0, 0, 1);
    o.viewAngle = 45;
    o.clippingRange = glm::vec2(0.25f, 99);
    Camera cam = resolveCamera(b, ViewName::Front, UpAxis::PosY, o, 2.0f);
    EXPECT_EQ(cam.position, *o.position);
    EXPECT_EQ(cam.focalPoint, *o.focalPoint);
    EXPECT_EQ(cam.viewUp, *o.viewUp);
    EXPECT_EQ(cam.viewAngle, 45);
    EXPECT_EQ(cam.nearPlane, 0.25f);
    EXPECT_EQ(cam.farPlane, 99);
    expectMatrixNear(viewMatrix(cam), gluLookAtFormula(*o.position, *o.focalPoint, *o.viewUp),
                     1e-5f);
    expectMatrixNear(projectionMatrix(cam, 2.0f), gluPerspectiveFormula(45, 2.0f, 0.25f, 99),
                     1e-5f);
}

TEST(Camera, PartialOptionsAreFilledFromTheFittedCamera) {
    Bounds b = box({-1, -1, -1}, {3, 1, 1});
    Camera fitted = fitCamera(b, ViewName::Right, UpAxis::PosZ, 30, 1.0f);

    CameraOverrides focalOnly;
    focalOnly.focalPoint = glm::vec3(2, 0, 0);
    Camera f = resolveCamera(b, ViewName::Right, UpAxis::PosZ, focalOnly, 1.0f);
    EXPECT_EQ(f.focalPoint, glm::vec3(2, 0, 0));
    EXPECT_EQ(f.position - f.focalPoint, fitted.position - fitted.focalPoint);
    EXPECT_EQ(f.viewUp, fitted.viewUp);

    CameraOverrides positionOnly;
    positionOnly.position = glm::vec3(1, -20, 5);
    Camera p = resolveCamera(b, ViewName::Right, UpAxis::PosZ, positionOnly, 1.0f);
    EXPECT_EQ(p.position, glm::vec3(1, -20, 5));
    EXPECT_EQ(p.focalPoint, b.center());
    EXPECT_EQ(p.viewAngle, 30);
    // Near/far fitted to the sphere as seen from there: every corner in the depth range.
    for (glm::vec3 c : corners(b)) EXPECT_LT(std::abs(toNdc(p, 1.0f, c).z), 1.0f);

    // A position at the box centre keeps the position and looks along the view.
    CameraOverrides atCentre;
    atCentre.position = b.center();
    Camera a = resolveCamera(b, ViewName::Right, UpAxis::PosZ, atCentre, 1.0f);
    EXPECT_EQ(a.position, b.center());
    EXPECT_EQ(a.position - a.focalPoint, fitted.position - fitted.focalPoint);
    EXPECT_GT(a.nearPlane, 0.0f);

    // A view-up along the view direction is replaced by one that works.
    CameraOverrides straightDown;
    straightDown.position = glm::vec3(1, 0, 50);
    straightDown.viewUp = glm::vec3(0, 0, 1);
    Camera d = resolveCamera(b, ViewName::Front, UpAxis::PosZ, straightDown, 1.0f);
    glm::vec3 dir = glm::normalize(d.focalPoint - d.position);
    EXPECT_GT(glm::length(glm::cross(dir, glm::normalize(d.viewUp))), 0.5f);
    glm::mat4 m = viewMatrix(d);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(m[c][r]));
}

TEST(Camera, ClippingRangeFromInsideTheSphereKeepsNearPositive) {
    Bounds b = box({-1, -1, -1}, {1, 1, 1});
    CameraOverrides inside;
    inside.position = glm::vec3(0.1f, 0.1f, 0.1f);
    inside.focalPoint = glm::vec3(0, 0, 0);
    Camera cam = resolveCamera(b, ViewName::Front, UpAxis::PosY, inside, 1.0f);
    EXPECT_GT(cam.nearPlane, 0.0f);
    EXPECT_GT(cam.farPlane, cam.nearPlane);
    // The far side of the sphere is inside the range.
    glm::vec3 dir = glm::normalize(cam.focalPoint - cam.position);
    float farthest = glm::dot(glm::vec3(0) - cam.position, dir) + std::sqrt(3.0f);
    EXPECT_GE(cam.farPlane, farthest);
}

TEST(ViewpointCamera, Vrml97FieldOfViewIsTheSmallerAngle) {
    SceneViewpoint v;
    v.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 10));
    v.fieldOfView = 0.8f;
    Bounds b;
    b.extend(glm::vec3(-1));
    b.extend(glm::vec3(1));
    Camera wide = viewpointCamera(v, false, b, 2.0f);
    EXPECT_EQ(wide.position, glm::vec3(0, 0, 10));
    EXPECT_EQ(wide.focalPoint, glm::vec3(0, 0, 0));
    EXPECT_EQ(wide.viewUp, glm::vec3(0, 1, 0));
    EXPECT_FLOAT_EQ(wide.viewAngle, glm::degrees(0.8f));
    Camera tall = viewpointCamera(v, false, b, 0.5f);
    float vertical = 2.0f * std::atan(std::tan(0.4f) / 0.5f);
    EXPECT_FLOAT_EQ(tall.viewAngle, glm::degrees(vertical));
    // The horizontal angle of the tall view is the file's angle again.
    EXPECT_NEAR(2.0f * std::atan(0.5f * std::tan(glm::radians(tall.viewAngle) / 2)), 0.8f, 1e-5f);
    // VRML 1.0 heightAngle: vertical whatever the aspect.
    EXPECT_FLOAT_EQ(viewpointCamera(v, true, b, 0.5f).viewAngle, glm::degrees(0.8f));
}

TEST(ViewpointCamera, OrientationTurnsTheViewAndOverridesApply) {
    SceneViewpoint v; // at (5, 0, 0) turned +90 degrees about y: looks down -x
    v.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(5, 0, 0)) *
                      glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0));
    Bounds b;
    b.extend(glm::vec3(-1));
    b.extend(glm::vec3(1));
    Camera c = viewpointCamera(v, false, b, 1.0f);
    EXPECT_NEAR(c.focalPoint.x, 0.0f, 1e-5f);
    EXPECT_NEAR(c.focalPoint.z, 0.0f, 1e-5f);
    EXPECT_GT(c.nearPlane, 0.0f);
    EXPECT_GT(c.farPlane, 5.0f);
    CameraOverrides o;
    o.viewAngle = 20.0f;
    o.focalPoint = glm::vec3(0, 1, 0);
    Camera moved = overrideCamera(c, b, o);
    EXPECT_EQ(moved.viewAngle, 20.0f);
    EXPECT_EQ(moved.focalPoint, glm::vec3(0, 1, 0));
    EXPECT_NEAR(glm::length(moved.position - glm::vec3(5, 1, 0)), 0.0f, 1e-5f); // moved along
    CameraOverrides none;
    EXPECT_EQ(overrideCamera(c, b, none).position, c.position);
}

} // namespace
} // namespace facet
