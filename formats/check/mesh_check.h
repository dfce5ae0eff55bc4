// formats/check/mesh_check.h: the rules a valid STL keeps, checked on one part's facets as
// stored (formats/check/stored_facets.h), into a PartReport (formats/check/check_report.h).
//
// Contract
// - The rules (what each counts: check_report.h Rule): the stored normal agrees with the
//   vertex order by the right-hand rule within normalAngleDegrees; neighbours are oriented
//   alike; the vertex-to-vertex rule (no vertex on another facet's edge, within
//   toleranceFraction of the bounding-box diagonal: formats/check/vertex_on_edge.h); every
//   edge has exactly two facets (no open, no non-manifold edges); facets have non-zero area
//   and are not repeated; coordinates in the positive octant; closed parts face outward;
//   with selfIntersections, no two facets that share no vertex cross (formats/check/
//   self_intersections.h, a BVH).
// - Topology is by welded index (exact positions): nearby but unequal vertices are distinct,
//   as admesh --exact matches them. Facets with a repeated vertex are degenerate and take no
//   part in the edge map, duplicates, orientation, parts or volume (admesh removes them).
//   A facet has zero area when the cross product of two of its edges, in double from the
//   stored floats, is exactly zero.
// - Also measured: holes (connected sets of open edges: one per boundary loop), connected
//   parts, closed (no open and no non-manifold edge), area (every facet's), the bounding box,
//   and the volume when the part is closed and consistently oriented (signed, the divergence
//   theorem over its facets about the box centre, in double; negative: it faces inward).
// - Deterministic: counts and first places depend only on the input.
// - Errors: std::invalid_argument when the part breaks FacetPart's rules (an index out of
//   range, fileNormals of the wrong size).
// - Thread-safety: pure function of its arguments.
#pragma once

#include "formats/check/check_report.h"
#include "formats/check/stored_facets.h"

#include <cstddef>

namespace facet {

struct MeshCheckOptions {
    double normalAngleDegrees = 45;  // [0, 180]
    double toleranceFraction = 1e-6; // of the bounding-box diagonal, >= 0
    bool selfIntersections = false;
    std::size_t maxPlaces = 5; // first places kept per rule
};

PartReport checkFacetPart(const FacetPart& part, const MeshCheckOptions& options = {});

} // namespace facet
