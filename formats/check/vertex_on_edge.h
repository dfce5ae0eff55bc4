// formats/check/vertex_on_edge.h: vertices lying on another facet's edge (T-junctions), the
// break of the STL vertex-to-vertex rule ("each triangle must share two vertices with each of
// its adjacent triangles": a vertex on an edge's interior leaves that edge half-matched).
//
// Contract
// - A pair (vertex v, edge e) is reported when v is within `distance` (model units) of e's
//   segment, more than `distance` from both of its ends along it (a vertex that close to an
//   end is a near-duplicate vertex, not a T-junction), and v is not a corner of any facet on e
//   (a zero-area facet's middle vertex lies on its own edge: formats/check reports it as
//   degenerate). Distances in double from the float positions.
// - The edges tested are those without exactly two facets (open or non-manifold): a T-junction
//   always leaves its long edge so (one facet on it, two shorter edges across from it). A vertex
//   touching an edge that has its two facets is a contact of two surfaces, not a T-junction,
//   and is not looked for. So a closed manifold mesh costs nothing here.
// - Every vertex is tested against those edges through a hashed uniform grid of the vertices
//   (cells about two mean edges long), each edge walked in pieces no longer than a cell, each
//   pair tested at most once: O(edges + vertices) for meshes of even density, never O(n^2).
//   Many edges (a triangle soup) are split between two threads, merged in edge order.
// - `count` is exact; `first` holds the first maxFirst pairs in edge order (formats/check/
//   edge_map.h), then along the edge: the same result on every run.
// - Thread-safety: pure function of its arguments.
#pragma once

#include "formats/check/edge_map.h"

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace facet {

struct VertexOnEdge {
    std::uint32_t vertex = 0;
    std::uint32_t edge = 0;
};

struct VerticesOnEdges {
    std::uint64_t count = 0;
    std::vector<VertexOnEdge> first;
};

VerticesOnEdges findVerticesOnEdges(std::span<const glm::vec3> positions,
                                    std::span<const std::uint32_t> indices, const EdgeMap& edges,
                                    double distance, std::size_t maxFirst);

} // namespace facet
