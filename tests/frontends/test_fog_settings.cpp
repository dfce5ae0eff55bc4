// Tests of frontends/viewer/fog_settings.h: the --fog defaults and what the options replace.
#include "frontends/viewer/fog_settings.h"

#include <cmath>
#include <gtest/gtest.h>

namespace facet {
namespace {

Bounds cube() {
    Bounds b;
    b.extend(glm::vec3(-1, -1, -1));
    b.extend(glm::vec3(1, 1, 1));
    return b;
}

Camera lookingAtOrigin(glm::vec3 eye) {
    Camera c;
    c.position = eye;
    c.focalPoint = {0, 0, 0};
    return c;
}

TEST(FogDefaults, NearestAndFarthestPointsOfTheBoundingSphere) {
    const float r = std::sqrt(3.0f); // half the cube's diagonal
    const FogDistances d = defaultFogDistances(lookingAtOrigin({0, 0, 10}), cube());
    EXPECT_FLOAT_EQ(d.start, 10 - r);
    EXPECT_FLOAT_EQ(d.end, 10 + r);
    EXPECT_FLOAT_EQ(d.density, 1 / (10 + r));
    // f = 1/e at the far point for exp; exp2 likewise.
    Fog exp;
    exp.mode = FogMode::Exp;
    exp.density = d.density;
    EXPECT_NEAR(fogFactor(exp, d.end), std::exp(-1.0f), 1e-6f);
}

TEST(FogDefaults, DepthIsAlongTheViewDirectionNotTheDistance) {
    // The sphere's centre 10 ahead and 3 to the side: its depth is 10 (GL's |z_eye|).
    Camera c;
    c.position = {3, 0, 10};
    c.focalPoint = {3, 0, 0};
    const FogDistances d = defaultFogDistances(c, cube());
    EXPECT_FLOAT_EQ(d.start, 10 - std::sqrt(3.0f));
}

TEST(FogDefaults, EyeInsideOrModelBehind) {
    const float r = std::sqrt(3.0f);
    const FogDistances inside = defaultFogDistances(lookingAtOrigin({0, 0, 0.5f}), cube());
    EXPECT_EQ(inside.start, 0.0f);
    EXPECT_FLOAT_EQ(inside.end, 0.5f + r);
    Camera away;
    away.position = {0, 0, 10};
    away.focalPoint = {0, 0, 20}; // the model is 10 behind the eye
    const FogDistances behind = defaultFogDistances(away, cube());
    EXPECT_EQ(behind.start, 0.0f);
    EXPECT_FLOAT_EQ(behind.end, r);
}

TEST(ResolveFog, UnsetModeKeepsTheFileFogAndOptionsWin) {
    const Camera c = lookingAtOrigin({0, 0, 10});
    EXPECT_FALSE(resolveFog(FogSettings{}, c, cube(), glm::vec3(0.2f)));
    FogSettings s;
    s.mode = FogMode::Linear;
    std::optional<Fog> fog = resolveFog(s, c, cube(), glm::vec3(0.1f, 0.2f, 0.3f));
    ASSERT_TRUE(fog);
    EXPECT_TRUE(fog->enabled);
    EXPECT_EQ(fog->mode, FogMode::Linear);
    EXPECT_EQ(fog->color, glm::vec4(0.1f, 0.2f, 0.3f, 1));
    EXPECT_EQ(fog->start, defaultFogDistances(c, cube()).start);
    s.mode = FogMode::Exp2;
    s.start = 1;
    s.end = 2;
    s.density = 0.5f;
    s.color = glm::vec3(1, 0, 0);
    fog = resolveFog(s, c, cube(), glm::vec3(0.2f));
    EXPECT_EQ(fog->mode, FogMode::Exp2);
    EXPECT_EQ(fog->start, 1.0f);
    EXPECT_EQ(fog->end, 2.0f);
    EXPECT_EQ(fog->density, 0.5f);
    EXPECT_EQ(fog->color, glm::vec4(1, 0, 0, 1));
}

} // namespace
} // namespace facet
