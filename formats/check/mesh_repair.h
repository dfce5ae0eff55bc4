// formats/check/mesh_repair.h: the repairs of a part that are safe (`facet check --fix`): they
// never move a vertex, so the surface stays where the file put it.
//
// Contract
// - Removed: degenerate facets (zero area, formats/check/facet_geometry.h) and duplicates
//   (the same three vertices as an earlier facet, formats/check/edge_map.h duplicateFacets);
//   the others keep their order.
// - Orientation: each connected part (facets joined across edges with exactly two facets) is
//   walked breadth-first from its first facet, each neighbour turned (two corners swapped) to
//   run the shared edge the other way. Then a closed part (every edge of it has two facets)
//   whose signed volume is negative is turned as a whole, so it faces outward; an open part
//   keeps the orientation most of its facets had (ties: the first facet's). A part where no
//   consistent orientation exists (a Moebius band) keeps the walk's result; conflicts counts
//   the edges left inconsistent.
// - Normals: every facet's normal is the unit right-hand-rule normal of its (final) vertex
//   order, in float; normalsChanged counts the stored normals that differed from it by more
//   than normalAngleDegrees (a zero normal included), 0 when the part has none stored.
// - Positions are the input's, bit for bit, in their order; those no kept facet uses (a
//   removed facet's own) are dropped, so a vertex left over cannot lie on another's edge.
// - Thread-safety: pure function of its arguments.
#pragma once

#include "formats/check/stored_facets.h"

#include <cstdint>

namespace facet {

struct PartRepair {
    FacetPart repaired;
    std::uint64_t degenerateRemoved = 0;
    std::uint64_t duplicatesRemoved = 0;
    std::uint64_t facetsTurned = 0;       // corners swapped, for any reason
    std::uint64_t partsTurnedOutward = 0; // closed parts that were inside out
    std::uint64_t conflicts = 0;          // edges that no orientation could make consistent
    std::uint64_t normalsChanged = 0;
};

PartRepair repairFacetPart(const FacetPart& part, double normalAngleDegrees = 45);

} // namespace facet
