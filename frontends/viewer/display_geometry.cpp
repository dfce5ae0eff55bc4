#include "frontends/viewer/display_geometry.h"

namespace facet {

EdgeFlagMesh edgeFlagMesh(const Mesh& mesh) {
    EdgeFlagMesh out;
    if (mesh.polygonEdges.size() != mesh.triangleCount()) return out;
    const std::size_t corners = mesh.indices.size();
    out.positions.reserve(corners);
    out.normals.reserve(corners);
    out.edgeFlags.reserve(corners);
    out.indices.resize(corners);
    for (std::size_t c = 0; c < corners; ++c) {
        const std::uint32_t v = mesh.indices[c];
        out.positions.push_back(mesh.positions[v]);
        out.normals.push_back(mesh.normals[v]);
        if (!mesh.colors.empty()) out.colors.push_back(mesh.colors[v]);
        if (!mesh.texcoords.empty()) out.texcoords.push_back(mesh.texcoords[v]);
        out.edgeFlags.push_back((mesh.polygonEdges[c / 3] >> (c % 3)) & 1u);
        out.indices[c] = static_cast<std::uint32_t>(c);
    }
    return out;
}

void prepareDisplayGeometry(DisplayGeometry& geometry, const Scene& scene,
                            const DisplayMode& mode) {
    const DisplayStyle style = mode.style;
    const bool polygons = style == DisplayStyle::Wireframe || style == DisplayStyle::Points ||
                          style == DisplayStyle::SolidWireframe;
    if (polygons && !geometry.edgeFlagMeshesReady) {
        geometry.edgeFlagMeshes.clear();
        for (const Mesh& mesh : scene.meshes) geometry.edgeFlagMeshes.push_back(edgeFlagMesh(mesh));
        geometry.edgeFlagMeshesReady = true;
    }
    if (style == DisplayStyle::SolidEdges &&
        (!geometry.featureEdgesReady || geometry.featureAngleDegrees != mode.featureAngleDegrees)) {
        geometry.featureEdges.clear();
        for (const Mesh& mesh : scene.meshes)
            geometry.featureEdges.push_back(featureEdges(mesh, mode.featureAngleDegrees));
        geometry.featureAngleDegrees = mode.featureAngleDegrees;
        geometry.featureEdgesReady = true;
    }
}

} // namespace facet
