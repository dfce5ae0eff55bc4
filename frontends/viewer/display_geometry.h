// frontends/viewer/display_geometry.h: what the display modes (frontends/viewer/display_mode.h)
// draw besides the meshes, computed once per loaded scene.
//
// Contract
// - DisplayGeometry lives in FrameResources (frontends/viewer/frame.h) and belongs to one
//   scene. prepareDisplayGeometry() fills what `mode` needs and was not filled before, so it
//   costs nothing in Solid mode and once per scene otherwise:
//     * Wireframe, Points, SolidWireframe: edgeFlagMeshes[mesh], for each mesh with
//       Mesh::polygonEdges: the mesh unindexed (3 vertices per triangle, each attribute copied)
//       with GL edge flags (2.6.2: a corner's flag is its triangle's bit for the edge starting
//       there), since indexed vertices shared by a polygon edge and a diagonal cannot carry both
//       flags. Meshes without diagonals get an empty entry and are drawn as they are.
//     * SolidEdges: featureEdges[mesh] (frontends/viewer/feature_edges.h) at the mode's
//       featureAngleDegrees, computed again only when that angle changes.
// - DisplayDraw is what the scene drawing reads: the mode, and the geometry (null: Solid only).
// - Not thread-safe while being prepared; read-only afterwards.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/display_mode.h"
#include "frontends/viewer/feature_edges.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace facet {

struct EdgeFlagMesh {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::u8vec4> colors;
    std::vector<glm::vec2> texcoords;
    std::vector<std::uint8_t> edgeFlags;
    std::vector<std::uint32_t> indices; // 0, 1, 2, ...
};

struct DisplayGeometry {
    bool edgeFlagMeshesReady = false;
    std::vector<EdgeFlagMesh> edgeFlagMeshes; // [mesh]; empty: the mesh has no diagonals
    bool featureEdgesReady = false;
    float featureAngleDegrees = 0;          // the angle featureEdges were computed with
    std::vector<FeatureEdges> featureEdges; // [mesh]
};

struct DisplayDraw {
    DisplayMode mode;
    const DisplayGeometry* geometry = nullptr;
};

EdgeFlagMesh edgeFlagMesh(const Mesh& mesh);

void prepareDisplayGeometry(DisplayGeometry& geometry, const Scene& scene, const DisplayMode& mode);

} // namespace facet
