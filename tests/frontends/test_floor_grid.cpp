// Tests of frontends/viewer/floor_grid.h (spacing, extent, lines, draw state) and
// frontends/viewer/walk.h (the eye), plus the VRML NavigationInfo avatarSize they read.
#include "frontends/viewer/floor_grid.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/walk.h"
#include "tests/support/test_bounds.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

namespace facet {
namespace {

using test::box;

TEST(FloorGrid, SpacingIsTheSmallestRoundUnitAtLeastATenth) {
    EXPECT_EQ(floorGridSpacing(47), 5.0f);
    EXPECT_EQ(floorGridSpacing(50), 5.0f);
    EXPECT_EQ(floorGridSpacing(51), 10.0f);
    EXPECT_EQ(floorGridSpacing(100), 10.0f);
    EXPECT_EQ(floorGridSpacing(12), 2.0f);
    EXPECT_EQ(floorGridSpacing(10), 1.0f);
    EXPECT_EQ(floorGridSpacing(150), 20.0f);
    EXPECT_EQ(floorGridSpacing(0.3f), 0.05f);
    EXPECT_EQ(floorGridSpacing(2000), 200.0f);
}

TEST(FloorGrid, ExtentIsFiveTimesTheFootprintOnLinesOfTheSpacing) {
    // Up +Z: R = +X, F = -Y. Footprint 10 x 4, so L = 10, spacing 1.
    const FloorGridLayout g = floorGridLayout(box({0, 0, 0.5f}, {10, 4, 3}), UpAxis::PosZ);
    EXPECT_EQ(g.modelSize, 10.0f);
    EXPECT_EQ(g.spacing, 1.0f);
    EXPECT_EQ(g.floorHeight, 0.5f);
    EXPECT_EQ(g.firstAcross, -20); // centre 5 -+ 25
    EXPECT_EQ(g.lastAcross, 30);
    EXPECT_EQ(g.firstDepth, -27); // along -Y the box is [-4, 0], centre -2
    EXPECT_EQ(g.lastDepth, 23);
    FloorGridLines lines;
    buildFloorGridLines(g, lines);
    EXPECT_EQ(lines.indices.size(), 2u * (51 + 51));
    EXPECT_EQ(lines.positions.front(), glm::vec3(-20, 27, 0.5f)); // across -20, depth -27
    EXPECT_EQ(lines.positions[1], glm::vec3(-20, -23, 0.5f));
    const Bounds square = floorGridBounds(g);
    EXPECT_EQ(square.min, glm::vec3(-20, -23, 0.5f));
    EXPECT_EQ(square.max, glm::vec3(30, 27, 0.5f));
    // Rebuilding reuses the scratch and gives the same lines.
    const auto before = lines.positions;
    buildFloorGridLines(g, lines);
    EXPECT_EQ(lines.positions, before);
}

TEST(FloorGrid, FloorIsTheBottomAlongTheUpAxis) {
    const Bounds b = box({-1, 2, -3}, {1, 5, 3});
    EXPECT_EQ(floorGridLayout(b, UpAxis::PosY).floorHeight, 2.0f);
    EXPECT_EQ(floorGridLayout(b, UpAxis::NegY).floorHeight, -5.0f); // p . (-Y) at y = 5
    // A flat footprint (a vertical stick) falls back to its height; nothing at all to 1.
    EXPECT_EQ(floorGridLayout(box({0, 0, 0}, {0, 7, 0}), UpAxis::PosY).modelSize, 7.0f);
    EXPECT_EQ(floorGridLayout(Bounds{}, UpAxis::PosY).modelSize, 1.0f);
}

TEST(FloorGrid, DrawStateIsUnlitUncutAndKeepsViewDepthAndFog) {
    PipelineState base;
    base.lighting = true;
    base.depthTest = true;
    base.fog.enabled = true;
    base.clipPlanes[2].enabled = true;
    base.modelview = glm::mat4(2.0f);
    const PipelineState s = floorGridState(base, {0.1f, 0.2f, 0.3f});
    EXPECT_FALSE(s.lighting);
    EXPECT_FALSE(s.texture.enabled);
    EXPECT_FALSE(s.clipPlanes[2].enabled);
    EXPECT_TRUE(s.depthTest);
    EXPECT_TRUE(s.fog.enabled);
    EXPECT_EQ(s.modelview, base.modelview);
    EXPECT_EQ(s.currentColor, glm::vec4(0.1f, 0.2f, 0.3f, 1));
    FloorGridLines scratch;
    EXPECT_FALSE(
        prepareFloorGrid(FloorGridSettings{}, box({0, 0, 0}, {1, 1, 1}), UpAxis::PosY, scratch)
            .lines);
}

TEST(Walk, EyeAtTheFrontEdgeAtAThirdOfTheHeightLookingLevel) {
    const Bounds b = box({0, 0, 0}, {10, 4, 3}); // up +Z: front edge at depth 23 = y -23
    EXPECT_EQ(walkEyeHeight(b, UpAxis::PosZ, std::nullopt), 1.0f);
    const Camera c = walkCamera(b, UpAxis::PosZ, std::nullopt, 30);
    EXPECT_EQ(c.position, glm::vec3(5, -23, 1));
    EXPECT_EQ(c.focalPoint, glm::vec3(5, 2, 1));
    EXPECT_EQ(c.viewUp, glm::vec3(0, 0, 1));
    EXPECT_EQ(c.viewAngle, 30.0f);
    EXPECT_GT(c.farPlane, 25.0f + 2.0f); // the box's back is 27 ahead
    // The file's avatar height wins.
    EXPECT_EQ(walkCamera(b, UpAxis::PosZ, 1.6f, 30).position, glm::vec3(5, -23, 1.6f));
    // Up +Y: F = +Z, the eye on the +Z side.
    const Camera y = walkCamera(box({0, 0, 0}, {10, 6, 10}), UpAxis::PosY, std::nullopt, 30);
    EXPECT_EQ(y.position, glm::vec3(5, 2, 30));
    EXPECT_EQ(y.focalPoint, glm::vec3(5, 2, 5));
}

TEST(Walk, NavigationInfoAvatarSizeIsRead) {
    const std::string path = test::scratchPath("frontends_scratch", "avatar_v2.wrl");
    test::writeText(path, "#VRML V2.0 utf8\nNavigationInfo { avatarSize [0.3, 1.75, 0.5] }\n"
                          "NavigationInfo { avatarSize [1, 9, 1] }\n"
                          "Shape { geometry Box {} }\n");
    EXPECT_EQ(loadModel(path, ModelOptions{}).avatarHeight, std::optional<float>(1.75f));
    test::writeText(path, "#VRML V2.0 utf8\nNavigationInfo { headlight TRUE }\n"
                          "Shape { geometry Box {} }\n");
    EXPECT_FALSE(loadModel(path, ModelOptions{}).avatarHeight); // VRML's default 1.6 is not assumed
}

} // namespace
} // namespace facet
