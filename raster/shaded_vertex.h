// raster/shaded_vertex.h: what the vertex stage hands to setup and rasterisation.
//
// Contract
// - x, y: window coordinates (GL: y up) snapped once to 24.8 fixed point, round to nearest
//   (RASTERIZER.md rule 4). Valid only for vertices inside the clip volume / guard band.
// - z: window depth (2.11.1), invW: 1 / w_clip for perspective-correct interpolation (3.5.1).
// - front/back: the lit colours for a front- and a back-facing primitive, clamped to [0, 1].
#pragma once

#include <cstdint>
#include <glm/glm.hpp>

namespace facet {

constexpr int kSubpixelBits = 8;
constexpr int kSubpixelOne = 1 << kSubpixelBits;

struct ShadedVertex {
    std::int32_t x, y;
    float z;
    float invW;
    glm::vec4 front;
    glm::vec4 back;
};

} // namespace facet
