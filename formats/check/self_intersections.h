// formats/check/self_intersections.h: pairs of facets of one part that cross each other.
//
// Contract
// - Pairs (first < second) of facets that share no vertex (by welded index: neighbours
//   across an edge or a corner are never tested) and properly intersect: an edge of one
//   crosses the other's interior from one side of its plane to the other, or, for coplanar
//   facets, their interiors overlap. Touching (a vertex on the other's plane, edges meeting
//   exactly) is not counted. Orientations in double from the float corners.
// - Facets flagged in skipFacet (empty, or one per facet: formats/check leaves out those with
//   a repeated vertex) take no part.
// - Candidates from a bounding volume hierarchy over the facets' boxes (median splits):
//   about O(n log n) for meshes whose facets do not all overlap.
// - `count` is exact; `first` holds the first maxFirst pairs in (first, second) order.
// - Thread-safety: pure function of its arguments.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace facet {

struct FacetPair {
    std::uint32_t first = 0, second = 0; // 0-based facet numbers
};

struct FacetPairs {
    std::uint64_t count = 0;
    std::vector<FacetPair> first;
};

FacetPairs findSelfIntersections(std::span<const glm::vec3> positions,
                                 std::span<const std::uint32_t> indices,
                                 std::span<const std::uint8_t> skipFacet, std::size_t maxFirst);

// The test alone, for two triangles given by their corners.
bool trianglesIntersect(const glm::dvec3 p[3], const glm::dvec3 q[3]);

} // namespace facet
