// raster/shaded_vertex.h: what the vertex stage hands to setup and rasterisation.
//
// Contract
// - x, y: window coordinates (GL: y up) snapped once to 24.8 fixed point, round to nearest
//   (snapToSubpixel(), raster/edge_function.h). Valid only for vertices inside the clip volume /
//   guard band.
// - z: window depth (2.11.1), invW: 1 / w_clip for perspective-correct interpolation (3.5.1).
// - front/back: the lit colours for a front- and a back-facing primitive, clamped to [0, 1].
#pragma once

#include "raster/edge_function.h"

#include <cstdint>
#include <glm/glm.hpp>

namespace facet {

struct ShadedVertex {
    std::int32_t x, y;
    float z;
    float invW;
    glm::vec4 front;
    glm::vec4 back;
};

inline glm::ivec2 windowPosition(const ShadedVertex& v) {
    return {v.x, v.y};
}

} // namespace facet
