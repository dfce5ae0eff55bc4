// frontends/viewer/materials.h: the classic fixed-function material presets, compiled in.
//
// Contract
// - materialPresets() is ../shared/docs/MATERIALS.tsv as a table in the program (a user's clone
//   has no ../shared); a corpus-labelled test checks that the two agree value for value.
//   Presets keep the table's 0..1 shininess; toMaterial() gives the GL exponent
//   shininess * 128 (glMaterialf(GL_SHININESS), 2.14.2) and alpha 1.
// - "default" is not a preset: it is GL's default material (2.14.2, table 2.11: ambient 0.2,
//   diffuse 0.8, no specular, no emission), the neutral grey every front end starts with.
// - Read-only static data: thread-safe.
#pragma once

#include "raster/state.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace facet {

struct MaterialPreset {
    std::string_view name;
    glm::vec3 ambient;
    glm::vec3 diffuse;
    glm::vec3 specular;
    float shininess; // 0..1, as in MATERIALS.tsv
};

inline constexpr std::string_view kDefaultMaterialName = "default";

std::span<const MaterialPreset> materialPresets(); // in MATERIALS.tsv order

Material toMaterial(const MaterialPreset& preset);

// "default" or a preset name (exact, lower case); nullopt for anything else.
std::optional<Material> findMaterial(std::string_view name);

// "default" followed by every preset name, for --help and error messages.
std::vector<std::string> materialNames();

// Equal colours and shininess: the same material on screen.
bool sameMaterial(const Material& a, const Material& b);

} // namespace facet
