// Tests of formats/vrml/vrml_texture_transform.h: the TextureTransform fields fitted to the texture
// matrices the readers make come back bit for bit; what 6.49 cannot express is refused.
#include "formats/vrml/vrml_texture.h"
#include "formats/vrml/vrml_texture_transform.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace facet::vrml {
namespace {

glm::mat4 matrixOf(const TextureTransformFields& f) {
    return textureTransformMatrix(f.translation, f.rotation, f.scale, f.center);
}

// The six entries that reach a 2D texture (s' and t' rows; s, t and constant columns).
void expectSameOnTexture(const glm::mat4& a, const glm::mat4& b, const std::string& what) {
    for (int column : {0, 1, 3})
        for (int row : {0, 1})
            EXPECT_EQ(a[column][row], b[column][row])
                << what << " [" << column << "][" << row << "]";
}

// A deterministic spread of values in [-range, range] (no <random>: the same on every library).
float spread(int i, int salt, float range) {
    const double x = std::sin(double(i) * 12.9898 + double(salt) * 78.233) * 43758.5453;
    return float((x - std::floor(x)) * 2.0 - 1.0) * range;
}

TEST(VrmlTextureTransformFit, EveryReaderMatrixComesBackExactly) {
    int tried = 0;
    for (int i = 0; i < 3000; ++i) {
        const glm::vec2 translation(spread(i, 1, 30), spread(i, 2, 3));
        const glm::vec2 scale(spread(i, 3, 40), spread(i, 4, 0.5f));
        glm::vec2 center(spread(i, 5, 3), spread(i, 6, 3));
        float rotation = spread(i, 7, 10); // beyond pi: whole turns are searched
        if (i % 5 == 1) center = glm::vec2(0);
        if (i % 5 == 2) rotation = 0;
        // VRML97 TextureTransform, and VRML 1.0 Texture2Transform with a uniform scale (the
        // only kind 6.49 can express: the VRML 1.0 order scales after rotating).
        const glm::mat4 m =
            i % 2 ? textureTransformMatrix(translation, rotation, scale, center)
                  : texture2TransformMatrix(translation, rotation, glm::vec2(scale.x), center);
        std::optional<TextureTransformFields> f = textureTransformFields(m);
        ASSERT_TRUE(f) << i;
        expectSameOnTexture(matrixOf(*f), m, "case " + std::to_string(i));
        ++tried;
        if (::testing::Test::HasFailure()) return;
    }
    EXPECT_EQ(tried, 3000);
}

TEST(VrmlTextureTransformFit, AxisAlignedMapsKeepRotationZeroAndExactValues) {
    const glm::mat4 m =
        textureTransformMatrix(glm::vec2(0.25f, -0.5f), 0, glm::vec2(-2, 3), glm::vec2(0.5f));
    std::optional<TextureTransformFields> f = textureTransformFields(m);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->rotation, 0.0f);
    EXPECT_EQ(f->scale, glm::vec2(-2, 3));
    expectSameOnTexture(matrixOf(*f), m, "mirror");

    std::optional<TextureTransformFields> identity = textureTransformFields(glm::mat4(1.0f));
    ASSERT_TRUE(identity);
    EXPECT_EQ(identity->translation, glm::vec2(0));
    EXPECT_EQ(identity->rotation, 0.0f);
    EXPECT_EQ(identity->scale, glm::vec2(1));
    EXPECT_EQ(identity->center, glm::vec2(0));

    // An offset alone stays a translation alone.
    std::optional<TextureTransformFields> moved = textureTransformFields(
        textureTransformMatrix(glm::vec2(0.1f, 0.7f), 0, glm::vec2(1), glm::vec2(0)));
    ASSERT_TRUE(moved);
    EXPECT_EQ(moved->translation, glm::vec2(0.1f, 0.7f));
    EXPECT_EQ(moved->center, glm::vec2(0));
}

TEST(VrmlTextureTransformFit, WhatTextureTransformCannotSayIsRefused) {
    glm::mat4 shear(1.0f);
    shear[1][0] = 0.5f; // s' = s + 0.5 t
    EXPECT_FALSE(textureTransformFields(shear));
    // VRML 1.0: a non-uniform scale, then a rotation: rows no longer orthogonal.
    EXPECT_FALSE(textureTransformFields(
        texture2TransformMatrix(glm::vec2(0), 0.5f, glm::vec2(2, 1), glm::vec2(0))));
    glm::mat4 projective(1.0f);
    projective[0][3] = 0.25f; // q' = 1 + s / 4
    EXPECT_FALSE(textureTransformFields(projective));
    glm::mat4 q2(1.0f);
    q2[3][3] = 2.0f;
    EXPECT_FALSE(textureTransformFields(q2));
    glm::mat4 nan(1.0f);
    nan[3][0] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(textureTransformFields(nan));
    // The r column and the r' row do not reach a 2D texture: they do not matter.
    glm::mat4 r(1.0f);
    r[2][0] = 5.0f;
    r[0][2] = 3.0f;
    EXPECT_TRUE(textureTransformFields(r));
}

} // namespace
} // namespace facet::vrml
