// frontends/viewer/walk_motion.h: one walkthrough step at a time, exactly.
#include "frontends/viewer/walk_motion.h"
#include "tests/support/test_bounds.h"

#include <cmath>
#include <gtest/gtest.h>

namespace facet {
namespace {

using test::box;

Camera level() {
    Camera c;
    c.position = {10, 3, 30};
    c.focalPoint = {10, 3, 2};
    c.viewUp = {0, 1, 0};
    c.nearPlane = 0.5f;
    c.farPlane = 80.0f;
    return c;
}

constexpr glm::vec3 kUp{0, 1, 0};

TEST(WalkMotion, StepIsATwentiethOfTheFloorGridsModelSize) {
    // Footprint 20 (x) by 4 (z) with +Y up: L = 20.
    EXPECT_EQ(walkStepLength(box({0, 0, 0}, {20, 10, 4}), UpAxis::PosY), 1.0f);
    // +Z up: the footprint is x and y, 20 by 10.
    EXPECT_EQ(walkStepLength(box({0, 0, 0}, {20, 10, 40}), UpAxis::PosZ), 1.0f);
    EXPECT_EQ(walkStepLength(box({0, 0, 0}, {2, 40, 8}), UpAxis::PosY), 0.4f);
}

TEST(WalkMotion, ForwardAndBackMoveEyeAndFocalPointOverTheFloor) {
    const Camera c = level();
    const Camera f = walkMotion(c, kUp, WalkMove::Forward, 1.0f);
    EXPECT_EQ(f.position, glm::vec3(10, 3, 29));
    EXPECT_EQ(f.focalPoint, glm::vec3(10, 3, 1));
    EXPECT_EQ(f.viewUp, c.viewUp);
    EXPECT_EQ(f.nearPlane, c.nearPlane);
    EXPECT_EQ(f.farPlane, c.farPlane);
    const Camera b = walkMotion(f, kUp, WalkMove::Back, 1.0f);
    EXPECT_EQ(b.position, c.position);
    EXPECT_EQ(b.focalPoint, c.focalPoint);

    // Looking down at 53 degrees: the step is along the floor, the eye keeps its height.
    Camera down = c;
    down.position = {0, 5, 0};
    down.focalPoint = {0, 1, -3};
    const Camera d = walkMotion(down, kUp, WalkMove::Forward, 2.0f);
    EXPECT_EQ(d.position, glm::vec3(0, 5, -2));
    EXPECT_EQ(d.focalPoint, glm::vec3(0, 1, -5));

    // Straight down: the view-up's floor direction (the top of the screen) is forward.
    Camera plumb = c;
    plumb.position = {0, 5, 0};
    plumb.focalPoint = {0, 0, 0};
    plumb.viewUp = {0, 0, -1};
    EXPECT_EQ(walkMotion(plumb, kUp, WalkMove::Forward, 1.0f).position, glm::vec3(0, 5, -1));
    EXPECT_EQ(walkMotion(plumb, kUp, WalkMove::Back, 1.0f).position, glm::vec3(0, 5, 1));

    // +Z up: the floor is x, y.
    Camera z;
    z.position = {0, -10, 2};
    z.focalPoint = {0, 0, 2};
    z.viewUp = {0, 0, 1};
    EXPECT_EQ(walkMotion(z, {0, 0, 1}, WalkMove::Forward, 0.5f).position, glm::vec3(0, -9.5f, 2));
}

TEST(WalkMotion, TurnsAreAboutTheVerticalThroughTheEye) {
    const Camera c = level();
    const Camera left = walkMotion(c, kUp, WalkMove::TurnLeft, 1.0f);
    EXPECT_EQ(left.position, c.position);
    EXPECT_EQ(left.focalPoint,
              c.position + rotateAboutAxis(c.focalPoint - c.position, kUp, kWalkTurnDegrees));
    EXPECT_EQ(left.focalPoint.y, 3.0f); // level
    // Looking along -z, left is -x.
    EXPECT_FLOAT_EQ(left.focalPoint.x, 10.0f - 28.0f * std::sin(glm::radians(5.0f)));
    EXPECT_FLOAT_EQ(left.focalPoint.z, 30.0f - 28.0f * std::cos(glm::radians(5.0f)));
    EXPECT_EQ(left.viewUp, kUp);
    const Camera right = walkMotion(c, kUp, WalkMove::TurnRight, 1.0f);
    EXPECT_FLOAT_EQ(right.focalPoint.x, 10.0f + 28.0f * std::sin(glm::radians(5.0f)));
    // 18 turns make a quarter turn: looking along -x.
    Camera quarter = c;
    for (int i = 0; i < 18; ++i) quarter = walkMotion(quarter, kUp, WalkMove::TurnLeft, 1.0f);
    EXPECT_NEAR(quarter.focalPoint.x, 10.0f - 28.0f, 1e-4f);
    EXPECT_NEAR(quarter.focalPoint.z, 30.0f, 1e-4f);
}

TEST(WalkMotion, LookingUpAndDownStopsAtEightyDegrees) {
    const Camera c = level();
    const Camera up = walkMotion(c, kUp, WalkMove::LookUp, 1.0f);
    // About the right axis (+x here) through the eye: the focal point rises.
    EXPECT_EQ(up.position, c.position);
    EXPECT_EQ(up.focalPoint,
              c.position + rotateAboutAxis(c.focalPoint - c.position, {1, 0, 0}, kWalkLookDegrees));
    EXPECT_GT(up.focalPoint.y, 3.0f);
    EXPECT_NEAR(glm::dot(up.viewUp, glm::normalize(up.focalPoint - up.position)), 0.0f, 1e-6f);
    for (WalkMove move : {WalkMove::LookUp, WalkMove::LookDown}) {
        Camera turned = c;
        for (int i = 0; i < 16; ++i) turned = walkMotion(turned, kUp, move, 1.0f);
        const glm::vec3 forward = glm::normalize(turned.focalPoint - turned.position);
        EXPECT_NEAR(std::abs(forward.y), std::sin(glm::radians(80.0f)), 1e-5f);
        const Camera refused = walkMotion(turned, kUp, move, 1.0f);
        EXPECT_EQ(refused.focalPoint, turned.focalPoint);
        EXPECT_EQ(refused.viewUp, turned.viewUp);
        // The other way is allowed again.
        const WalkMove back = move == WalkMove::LookUp ? WalkMove::LookDown : WalkMove::LookUp;
        EXPECT_NE(walkMotion(turned, kUp, back, 1.0f).focalPoint, turned.focalPoint);
    }
    // Looking straight up there is no right axis: refused.
    Camera plumb = c;
    plumb.focalPoint = c.position + glm::vec3(0, 5, 0);
    plumb.viewUp = {0, 0, -1};
    EXPECT_EQ(walkMotion(plumb, kUp, WalkMove::LookDown, 1.0f).focalPoint, plumb.focalPoint);
}

} // namespace
} // namespace facet
