// frontends/viewer/model_texture.h: the user's choice of an image wrapped around any model
// (`facet render --texture IMAGE`), as one ViewSettings member.
//
// Contract
// - ModelTexture is plain data: `image` empty (the default) draws exactly as without it. Set,
//   the image (any file formats/texture_file.h reads: PNG, JPEG, ...) replaces every file
//   texture and textures every shape, lit: GL_MODULATE with the shape's colour (3.8.13).
//   What the mapping formulas are, and which shapes keep their own texture coordinates, is
//   frontends/viewer/texture_mapping.h.
// - mapping unset: planar on the two longest bounding-box axes (defaultPlanarMapping()).
//   repeat is K of the formulas, > 0.
// - textureMappingName() / parseTextureMapping() are the option spellings, "planar-xy",
//   "planar-xz", "planar-yz", "box", "cylinder", "sphere" (textureMappingNames(), in that
//   order).
// - Thread-safety: plain data and pure functions.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facet {

enum class TextureMapping : std::uint8_t { PlanarXY, PlanarXZ, PlanarYZ, Box, Cylinder, Sphere };

struct ModelTexture {
    std::string image;                     // the image file; empty: no model texture
    std::optional<TextureMapping> mapping; // unset: planar on the two longest box axes
    float repeat = 1;                      // K: the image repeats K times across the mapping
};

std::string textureMappingName(TextureMapping mapping);
std::optional<TextureMapping> parseTextureMapping(std::string_view name);
const std::vector<std::string>& textureMappingNames();

} // namespace facet
