// frontends/viewer/feature_edges.h: the edges of a mesh that a CAD user calls its edges.
//
// Contract
// - featureEdges() returns, as line segments (2 indices each into `positions`, in the mesh's
//   coordinates), every edge of the mesh's triangles that is
//     * a crease: shared by exactly two facets whose geometric normals (from the corner order,
//       formats/mesh_build.h computeFaceNormal) differ by more than angleDegrees (in float:
//       dot(n0, n1) < cos(angleDegrees); none at angleDegrees >= 180);
//     * open: used by one facet only (the boundary of an open mesh);
//     * non-manifold: used by three or more facets;
//   and not the other edges of the triangulation.
// - Edges are matched by position, not by vertex index: the mesh builder splits a vertex where
//   normals, colours or texture coordinates differ (formats/mesh_build.h), so corners are welded
//   again exactly (formats/position_welder.h) before the edges are paired. Zero-area triangles
//   have no normal and take no part (their neighbours' edges are judged without them).
// - Deterministic: segments in the order of their first corner's welded index, then the other's.
// - Pure function; allocates its result. Thread-safe on distinct outputs.
#pragma once

#include "formats/scene.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace facet {

struct FeatureEdges {
    std::vector<glm::vec3> positions;    // welded corner positions
    std::vector<std::uint32_t> segments; // 2 per edge, into positions
    std::size_t edgeCount() const { return segments.size() / 2; }
};

FeatureEdges featureEdges(const Mesh& mesh, float angleDegrees);

} // namespace facet
