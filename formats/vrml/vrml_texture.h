// formats/vrml/vrml_texture.h: VRML textures into the scene model (formats/scene.h): the texture
// nodes, their transforms, and the texture coordinates of indexed face sets.
//
// Contract
// - VRML97 Appearance.texture: ImageTexture (ISO/IEC 14772-1 6.22): the first url of the list
//   that reads and decodes (formats/vrml/vrml_url.h: local files only, relative to the file holding
//   the node, regular files of at most VrmlOptions::maxInlineBytes; formats/io/image_io.h: PNG,
//   JPEG, GIF, ...); repeatS / repeatT TRUE. PixelTexture (6.33): its SFImage. MovieTexture:
//   not supported (warning). None of the urls usable, a malformed image, texture files
//   disabled (VrmlOptions::allowTextureFiles): a warning, and the shape is drawn untextured.
//   An empty url list (or only "" in it) means no texture, without a warning.
// - VRML 1.0 Texture2: filename (as an ImageTexture url), else image (SFImage); both empty
//   turns texturing off. wrapS / wrapT REPEAT (default) or CLAMP.
// - SFImage (5.5, rules in parseSfImage): "0 0 0" is no image; malformed: warning, no image;
//   more pixels than needed: warning, the extra ones ignored.
// - One TextureImage per distinct file (canonical path) per read, shared across Inline files;
//   one SceneTexture per distinct (image, repeatS, repeatT).
// - Matrices act on (s, t, 0, 1) as GL's texture matrix does (2.10.2):
//   VRML97 TextureTransform (6.49): Tc' = -C x S x R x C x T x Tc (center C, scale S, rotation
//   R counter-clockwise in radians, translation T); VRML 1.0 Texture2Transform: scale about the
//   center, then rotation about it, then translation: Tc' = T x C x R x S x -C x Tc.
// - faceSetTexCoords(): one texture coordinate per triangle corner of `tri`. With texCoords
//   (TextureCoordinate.point): through `index` at each corner's place, or through coordIndex
//   when `index` is empty (6.23); a corner whose index is missing or outside texCoords gets
//   (0, 0), counted in one warning. Without texCoords: the bounding-box mapping
//   (formats/vrml/texture_coords.h) over the points the triangles use. Non-finite values become 0.
// - Thread-safety: as the Builder (one per read).
#pragma once

#include "formats/scene.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <variant>
#include <vector>

namespace facet::vrml {

struct Builder;
struct Node;
struct Triangulation;

struct TextureCache {
    // Canonical path -> index into Scene::textureImages, or why the file did not decode.
    std::map<std::string, std::variant<std::uint32_t, std::string>> files;
    std::map<std::tuple<std::uint32_t, bool, bool>, std::uint32_t> textures;
};

// nullopt: untextured (warned where the file is at fault).
std::optional<std::uint32_t> vrml97Texture(Builder& b, const Node& texture);
std::optional<std::uint32_t> vrml1Texture(Builder& b, const Node& texture2);

// nullopt for "0 0 0" (silently), a missing field, or a malformed value (warned).
std::optional<TextureImage> parseSfImage(Builder& b, const Node& node, const char* field);

glm::mat4 textureTransformMatrix(glm::vec2 translation, float rotation, glm::vec2 scale,
                                 glm::vec2 center);
glm::mat4 texture2TransformMatrix(glm::vec2 translation, float rotation, glm::vec2 scale,
                                  glm::vec2 center);
glm::mat4 vrml97TextureTransform(Builder& b, const Node& textureTransform);
glm::mat4 vrml1Texture2Transform(Builder& b, const Node& texture2Transform);

std::vector<glm::vec2> faceSetTexCoords(Builder& b, const Node& faceSet, const char* indexField,
                                        std::span<const glm::vec3> points,
                                        std::span<const double> coordIndex,
                                        const Triangulation& tri,
                                        const std::vector<glm::vec2>* texCoords,
                                        std::span<const double> index);

} // namespace facet::vrml
