// formats/vrml/vrml_texture_transform.h: the VRML97 TextureTransform fields that reproduce a
// texture matrix, the inverse of vrml::textureTransformMatrix() (formats/vrml/vrml_texture.h),
// for the writer.
//
// Contract
// - m acts on (s, t, 0, 1) as GL's texture matrix does (2.10.2). Only six entries reach a 2D
//   texture (the s, t and constant terms of s' and t'); q' must stay 1 (m[0][3] = m[1][3] = 0,
//   m[3][3] = 1).
// - ISO/IEC 14772-1 6.49: Tc' = -C x S x R x C x T x Tc, whose linear part S x R has orthogonal
//   rows. textureTransformFields() returns nullopt for any other matrix (projective q', a
//   non-finite entry, a shear, or a non-uniform scale applied after a rotation as a VRML 1.0
//   Texture2Transform makes it), else the fields whose textureTransformMatrix(), evaluated in
//   float as the reader evaluates it, comes closest to m in those six entries: exactly m for
//   every matrix the readers make from a VRML97 TextureTransform (rotation within 5 pi) or a
//   uniformly scaled Texture2Transform (tests/formats/test_vrml_texture_transform.cpp),
//   otherwise within float rounding.
// - An axis-aligned map gets rotation 0 (a mirror is a negative scale); the identity gives the
//   fields' defaults.
// - Thread-safety: pure function.
#pragma once

#include <glm/glm.hpp>
#include <optional>

namespace facet::vrml {

struct TextureTransformFields {
    glm::vec2 translation{0.0f};
    float rotation = 0; // radians, counter-clockwise
    glm::vec2 scale{1.0f};
    glm::vec2 center{0.0f};
};

std::optional<TextureTransformFields> textureTransformFields(const glm::mat4& m);

} // namespace facet::vrml
