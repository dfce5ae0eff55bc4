// frontends/viewer/coarse_mesh.h: a simplified copy of a scene, drawn by the window while the
// camera moves when the exact frame is too slow (frontends/viewer/frame_detail.h).
//
// Contract
// - simplifyMesh(): the mesh welded by position (meshopt_generateVertexRemap on the positions
//   only: an STL's triangle soup becomes a connected surface), simplified with meshoptimizer's
//   meshopt_simplify (edge collapse, 5 % relative error at most), or meshopt_simplifySloppy
//   when that stops above the target; at most max(targetTriangles, 1) triangles unless the
//   mesh already has fewer (then it is returned unchanged). Every vertex kept is one of the
//   mesh's positions, so the result lies inside the mesh's bounds; its colour and texture
//   coordinate are those of the first original vertex at that position. A triangle facing
//   away from its corners' normals (a collapse turned it over) has its winding turned back.
//   Normals: a smooth mesh (at most a tenth more vertices than distinct positions) keeps the
//   kept vertices' normals; one with more shared positions (flat facets, creases) gets 3
//   vertices per triangle with the face normal.
//   polygonEdges is empty (every triangle edge is drawn as an edge).
// - coarseScene(): nullopt when the scene has at most triangleBudget triangles (it is drawn
//   exactly); else the scene with every mesh of more than kCoarseKeepTriangles triangles
//   simplified to its share of the budget (by triangle count), everything else (shapes,
//   materials, lights, lines, textures) copied.
// - Pure functions of their arguments: thread-safe; seconds for millions of triangles.
#pragma once

#include "formats/scene.h"

#include <cstddef>
#include <optional>

namespace facet {

inline constexpr std::size_t kCoarseTriangleBudget = 200'000;
inline constexpr std::size_t kCoarseKeepTriangles = 1'000;

Mesh simplifyMesh(const Mesh& mesh, std::size_t targetTriangles);

std::optional<Scene> coarseScene(const Scene& scene,
                                 std::size_t triangleBudget = kCoarseTriangleBudget);

} // namespace facet
