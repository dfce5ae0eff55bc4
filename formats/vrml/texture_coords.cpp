#include "formats/vrml/texture_coords.h"

#include <algorithm>
#include <array>

namespace facet {

BoxTexCoordMapping boxTexCoordMapping(const Bounds& box) {
    BoxTexCoordMapping m;
    if (box.empty) return m;
    const glm::dvec3 size = glm::dvec3(box.max) - glm::dvec3(box.min);
    std::array<int, 3> axes{0, 1, 2};
    // Stable: equal dimensions keep the X, Y, Z order of preference.
    std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return size[a] > size[b]; });
    m.origin = glm::dvec3(box.min);
    m.sAxis = axes[0];
    m.tAxis = axes[1];
    m.size = size[axes[0]];
    return m;
}

glm::vec2 boxTexCoord(const BoxTexCoordMapping& m, glm::vec3 point) {
    if (!(m.size > 0.0)) return glm::vec2(0.0f);
    const glm::dvec3 p(point);
    return glm::vec2(float((p[m.sAxis] - m.origin[m.sAxis]) / m.size),
                     float((p[m.tAxis] - m.origin[m.tAxis]) / m.size));
}

} // namespace facet
