#include "frontends/viewer/coarse_mesh.h"

#include <algorithm>
#include <cstdint>
#include <meshoptimizer.h>
#include <vector>

namespace facet {

namespace {

constexpr float kSimplifyError = 0.05f; // relative to the mesh's extent (meshoptimizer's unit)

glm::vec3 faceNormal(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 fallback) {
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    return length > 0.0f ? n / length : fallback;
}

} // namespace

Mesh simplifyMesh(const Mesh& mesh, std::size_t targetTriangles) {
    targetTriangles = std::max<std::size_t>(targetTriangles, 1);
    if (mesh.triangleCount() <= targetTriangles) return mesh;
    const std::size_t vertexCount = mesh.positions.size();
    const std::size_t indexCount = mesh.triangleCount() * 3;

    // Weld by position: the topology the simplifier collapses edges on.
    std::vector<unsigned> remap(vertexCount);
    const std::size_t welded =
        meshopt_generateVertexRemap(remap.data(), mesh.indices.data(), indexCount,
                                    mesh.positions.data(), vertexCount, sizeof(glm::vec3));
    std::vector<glm::vec3> positions(welded);
    meshopt_remapVertexBuffer(positions.data(), mesh.positions.data(), vertexCount,
                              sizeof(glm::vec3), remap.data());
    std::vector<unsigned> indices(indexCount);
    meshopt_remapIndexBuffer(indices.data(), mesh.indices.data(), indexCount, remap.data());
    // The first original vertex of each welded one gives its attributes.
    std::vector<std::uint32_t> first(welded, UINT32_MAX);
    for (std::size_t i = 0; i < vertexCount; ++i)
        if (remap[i] != UINT32_MAX && first[remap[i]] == UINT32_MAX)
            first[remap[i]] = static_cast<std::uint32_t>(i);

    std::vector<unsigned> kept(indexCount);
    const std::size_t targetIndices = targetTriangles * 3;
    std::size_t count =
        meshopt_simplify(kept.data(), indices.data(), indexCount, &positions[0].x, welded,
                         sizeof(glm::vec3), targetIndices, kSimplifyError, 0, nullptr);
    if (count > targetIndices)
        count = meshopt_simplifySloppy(kept.data(), indices.data(), indexCount, &positions[0].x,
                                       welded, sizeof(glm::vec3), targetIndices, 1.0f, nullptr);
    kept.resize(std::min(count, targetIndices) / 3 * 3);

    Mesh out;
    const bool hasColors = !mesh.colors.empty(), hasTexcoords = !mesh.texcoords.empty();
    auto copyAttributes = [&](std::uint32_t from) {
        if (hasColors) out.colors.push_back(mesh.colors[from]);
        if (hasTexcoords) out.texcoords.push_back(mesh.texcoords[from]);
    };
    // An edge collapse may leave a sliver turned over (about 2 % of the triangles of a
    // sphere taken from 2M to 300k): turn it back so that it faces where its corners' normals
    // point, or it shows as a dark speck.
    for (std::size_t t = 0; t < kept.size(); t += 3) {
        const std::uint32_t a = first[kept[t]], b = first[kept[t + 1]], c = first[kept[t + 2]];
        const glm::vec3 n = glm::cross(mesh.positions[b] - mesh.positions[a],
                                       mesh.positions[c] - mesh.positions[a]);
        if (glm::dot(n, mesh.normals[a] + mesh.normals[b] + mesh.normals[c]) < 0.0f)
            std::swap(kept[t + 1], kept[t + 2]);
    }
    if (welded * 10 >= vertexCount * 9) {
        // Smooth (at most a tenth of the vertices split by a crease or a seam): the kept
        // vertices with their own normals, renumbered densely.
        std::vector<std::uint32_t> renumber(welded, UINT32_MAX);
        out.indices.reserve(kept.size());
        for (unsigned v : kept) {
            if (renumber[v] == UINT32_MAX) {
                renumber[v] = static_cast<std::uint32_t>(out.positions.size());
                const std::uint32_t from = first[v];
                out.positions.push_back(mesh.positions[from]);
                out.normals.push_back(mesh.normals[from]);
                copyAttributes(from);
            }
            out.indices.push_back(renumber[v]);
        }
        return out;
    }
    // Flat facets: a vertex per corner, the face's normal.
    out.positions.reserve(kept.size());
    out.normals.reserve(kept.size());
    for (std::size_t t = 0; t < kept.size(); t += 3) {
        const std::uint32_t a = first[kept[t]], b = first[kept[t + 1]], c = first[kept[t + 2]];
        const glm::vec3 n =
            faceNormal(mesh.positions[a], mesh.positions[b], mesh.positions[c], mesh.normals[a]);
        for (std::uint32_t from : {a, b, c}) {
            out.indices.push_back(static_cast<std::uint32_t>(out.positions.size()));
            out.positions.push_back(mesh.positions[from]);
            out.normals.push_back(n);
            copyAttributes(from);
        }
    }
    return out;
}

std::optional<Scene> coarseScene(const Scene& scene, std::size_t triangleBudget) {
    const std::size_t total = scene.triangleCount();
    if (total <= triangleBudget) return std::nullopt;
    std::size_t meshTriangles = 0;
    for (const Mesh& mesh : scene.meshes) meshTriangles += mesh.triangleCount();
    Scene coarse;
    coarse.format = scene.format;
    coarse.materials = scene.materials;
    coarse.shapes = scene.shapes;
    coarse.lights = scene.lights;
    coarse.viewpoints = scene.viewpoints;
    coarse.lines = scene.lines;
    coarse.background = scene.background;
    coarse.fog = scene.fog;
    coarse.headlight = scene.headlight;
    coarse.avatarHeight = scene.avatarHeight;
    coarse.viewNodes = scene.viewNodes;
    coarse.textures = scene.textures;
    coarse.textureImages = scene.textureImages;
    coarse.meshes.reserve(scene.meshes.size());
    for (const Mesh& mesh : scene.meshes) {
        if (mesh.triangleCount() <= kCoarseKeepTriangles) {
            coarse.meshes.push_back(mesh);
            continue;
        }
        // Its share of the budget, by triangles (instances are not counted twice: a bound).
        const double share =
            double(mesh.triangleCount()) / double(std::max<std::size_t>(1, meshTriangles));
        const auto target = static_cast<std::size_t>(double(triangleBudget) * share);
        coarse.meshes.push_back(simplifyMesh(mesh, std::max(target, kCoarseKeepTriangles)));
    }
    return coarse;
}

} // namespace facet
