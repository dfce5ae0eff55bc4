// formats/check/facet_geometry.h: the per-facet quantities the check and the repair share, in
// double from the stored float corners.
//
// Contract
// - facetCross(a, b, c): (b - a) x (c - a), the right-hand-rule normal of the vertex order
//   times twice the area. A facet has zero area (is degenerate) exactly when it is (0, 0, 0):
//   float differences and their products are exact in double for coordinates of similar size,
//   so no tolerance is needed to tell a flat facet.
// - facetVolume(a, b, c, origin): the signed volume of the tetrahedron (origin, a, b, c); summed
//   over a closed, consistently oriented surface it is the enclosed volume (divergence theorem),
//   positive when the facets face outward. The origin (the box centre) only keeps the terms
//   small.
// - Thread-safety: pure functions.
#pragma once

#include <glm/glm.hpp>

namespace facet {

inline glm::dvec3 facetCross(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::dvec3 da(a);
    return glm::cross(glm::dvec3(b) - da, glm::dvec3(c) - da);
}

inline double facetVolume(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::dvec3 origin) {
    const glm::dvec3 da = glm::dvec3(a) - origin, db = glm::dvec3(b) - origin,
                     dc = glm::dvec3(c) - origin;
    return glm::dot(da, glm::cross(db, dc)) / 6.0;
}

} // namespace facet
