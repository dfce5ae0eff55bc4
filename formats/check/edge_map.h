// formats/check/edge_map.h: the edges of a triangle list and the facets on each (facet
// adjacency), built once and read by every rule of formats/check/.
//
// Contract
// - Input: 3 vertex indices per facet (each < vertexCount), over exactly welded positions
//   (formats/position_welder.h), so one index is one position. A facet's side k is its edge
//   from corner k to corner k + 1 (mod 3); side s = 3 * facet + k.
// - Facets listed in `skipFacet` (empty, or one flag per facet) contribute no side: the
//   checks leave out facets with a repeated vertex, which have no proper edges (as admesh
//   removes them before matching). A side whose two ends are one vertex is never an edge.
// - Edge e joins vertices low[e] < high[e]; edges are sorted by (low, high). Its sides are
//   sides[firstSide[e] .. firstSide[e + 1]), in ascending side order (so in facet order).
//   sideEdge[s] is the edge of side s, kNoEdge for a skipped or degenerate side. A side runs
//   low -> high when indices[s] == low[e] ("forward"): two facets on one edge are oriented
//   alike when exactly one of them runs it forward.
// - duplicateFacets(): for each facet, the earliest facet with the same three vertices (in any
//   order), kNoFacet when it has none or is skipped; found on the facet's edge from its
//   lowest to its middle vertex, so in O(facets) for a map built over the same facets.
// - O(facets + vertices): a counting sort by the low vertex, then a small sort per vertex.
//   Deterministic: the result depends only on the input.
// - Thread-safety: a plain value; buildEdgeMap has no shared state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace facet {

inline constexpr std::uint32_t kNoEdge = 0xFFFFFFFFu;
inline constexpr std::uint32_t kNoFacet = 0xFFFFFFFFu;

struct EdgeMap {
    std::vector<std::uint32_t> low, high; // one per edge
    std::vector<std::uint32_t> firstSide; // one per edge, plus the end
    std::vector<std::uint32_t> sides;     // grouped by edge
    std::vector<std::uint32_t> sideEdge;  // one per side (3 per facet)

    std::size_t edgeCount() const { return low.size(); }
    std::uint32_t sideCount(std::size_t edge) const {
        return firstSide[edge + 1] - firstSide[edge];
    }
};

EdgeMap buildEdgeMap(std::span<const std::uint32_t> indices, std::size_t vertexCount,
                     std::span<const std::uint8_t> skipFacet = {});

// skipFacet: empty, or one flag per facet (those facets are never duplicates nor originals).
std::vector<std::uint32_t> duplicateFacets(std::span<const std::uint32_t> indices,
                                           const EdgeMap& edges,
                                           std::span<const std::uint8_t> skipFacet = {});

// The vertex a side starts at and the one it ends at.
inline std::uint32_t sideStart(std::span<const std::uint32_t> indices, std::uint32_t side) {
    return indices[side];
}
inline std::uint32_t sideEnd(std::span<const std::uint32_t> indices, std::uint32_t side) {
    return indices[side % 3 == 2 ? side - 2 : side + 1];
}

} // namespace facet
