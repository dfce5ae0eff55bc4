// tests/raster/raster_test_util.h: small scenes for the raster tests, drawn in window units.
#pragma once

#include "raster/renderer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <vector>

namespace facet::test {

// State whose modelview/projection map object (x, y) directly to window pixels of a w x h
// framebuffer (an orthographic projection, like glOrtho(0, w, 0, h, -1, 1)).
inline PipelineState windowState(int w, int h) {
    PipelineState s;
    s.projection = glm::ortho(0.0f, float(w), 0.0f, float(h), -1.0f, 1.0f);
    s.viewport = {0, 0, w, h};
    return s;
}

struct TriangleSoup {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
    void add(glm::vec2 a, glm::vec2 b, glm::vec2 c, float z = 0.0f) {
        auto base = static_cast<std::uint32_t>(positions.size());
        positions.push_back({a, z});
        positions.push_back({b, z});
        positions.push_back({c, z});
        indices.insert(indices.end(), {base, base + 1, base + 2});
    }
};

} // namespace facet::test
