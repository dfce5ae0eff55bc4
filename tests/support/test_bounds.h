// tests/support/test_bounds.h: the bounding box through two corners, as the tests build them.
#pragma once

#include "formats/scene.h"

#include <glm/glm.hpp>

namespace facet::test {

inline Bounds box(glm::vec3 lo, glm::vec3 hi) {
    Bounds b;
    b.extend(lo);
    b.extend(hi);
    return b;
}

} // namespace facet::test
