// formats/vrml/texture_coords.h: texture coordinates a reader computes when the file gives none.
//
// Contract
// - The bounding-box mapping of VRML97 6.23 IndexedFaceSet (and VRML 1.0 IndexedFaceSet, same
//   words): the box's longest dimension carries S, the second longest T (ties: X before Y
//   before Z); S runs 0 .. 1 from the box's minimum to its maximum along its axis, T runs
//   0 .. (second dimension / longest dimension) along its own, the same scale as S so the
//   texture is not distorted. A box of zero size maps every point to (0, 0).
// - Arithmetic in double, rounded once to float: deterministic.
// - Thread-safety: pure functions.
#pragma once

#include "formats/scene.h"

#include <glm/glm.hpp>

namespace facet {

struct BoxTexCoordMapping {
    glm::dvec3 origin{0.0}; // the box's minimum corner
    int sAxis = 0, tAxis = 1;
    double size = 0; // the longest dimension (0: degenerate box)
};

BoxTexCoordMapping boxTexCoordMapping(const Bounds& box);
glm::vec2 boxTexCoord(const BoxTexCoordMapping& mapping, glm::vec3 point);

} // namespace facet
