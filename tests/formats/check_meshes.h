// tests/formats/check_meshes.h: the hand-made meshes the tests of formats/check/ break one rule
// at a time: a cube as facets (corners and outward normals), ways to damage it, and its ASCII
// STL text.
//
// - cube(origin, size): 12 facets, 2 per face, counter-clockwise seen from outside, normals
//   outward, closed: every rule holds (in the positive octant when origin > 0).
// - asciiStl(facets): "solid test" ... "endsolid test", numbers as "%.9g" (exact floats).
// - part(facets, withNormals): the FacetPart formats/check/stored_facets.h would give for
//   them (positions welded exactly in order of first appearance, facets in order).
// - Header-only; thread-safety: pure functions.
#pragma once

#include "formats/check/stored_facets.h"
#include "formats/position_welder.h"

#include <cstdio>
#include <glm/glm.hpp>
#include <string>
#include <utility>
#include <vector>

namespace facet::test {

struct TestFacet {
    glm::vec3 normal{0};
    glm::vec3 a{0}, b{0}, c{0};
};

inline TestFacet reversed(TestFacet f) {
    std::swap(f.b, f.c);
    f.normal = -f.normal;
    return f;
}

inline std::vector<TestFacet> cube(glm::vec3 origin = glm::vec3(1), float size = 2) {
    std::vector<TestFacet> facets;
    // Per face: outward normal and its corners counter-clockwise seen from outside.
    auto face = [&](glm::vec3 n, glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3) {
        auto at = [&](glm::vec3 unit) { return origin + size * unit; };
        facets.push_back({n, at(p0), at(p1), at(p2)});
        facets.push_back({n, at(p0), at(p2), at(p3)});
    };
    face({0, 0, -1}, {0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0});
    face({0, 0, 1}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1});
    face({0, -1, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1});
    face({0, 1, 0}, {0, 1, 0}, {0, 1, 1}, {1, 1, 1}, {1, 1, 0});
    face({-1, 0, 0}, {0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0});
    face({1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1});
    return facets;
}

inline std::string asciiStl(const std::vector<TestFacet>& facets) {
    std::string s = "solid test\n";
    char line[160];
    auto v3 = [&](const char* prefix, glm::vec3 v) {
        std::snprintf(line, sizeof line, "%s %.9g %.9g %.9g\n", prefix, v.x, v.y, v.z);
        s += line;
    };
    for (const TestFacet& f : facets) {
        v3("  facet normal", f.normal);
        s += "    outer loop\n";
        v3("      vertex", f.a);
        v3("      vertex", f.b);
        v3("      vertex", f.c);
        s += "    endloop\n  endfacet\n";
    }
    return s + "endsolid test\n";
}

inline FacetPart part(const std::vector<TestFacet>& facets, bool withNormals = true) {
    FacetPart p;
    PositionWelder welder;
    for (const TestFacet& f : facets) {
        for (glm::vec3 v : {f.a, f.b, f.c}) p.indices.push_back(welder.add(v));
        if (withNormals) p.fileNormals.push_back(f.normal);
    }
    p.positions = welder.positions;
    return p;
}

} // namespace facet::test
