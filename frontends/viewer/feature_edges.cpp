#include "frontends/viewer/feature_edges.h"

#include "formats/mesh_build.h"
#include "formats/position_welder.h"

#include <algorithm>
#include <cmath>

namespace facet {

FeatureEdges featureEdges(const Mesh& mesh, float angleDegrees) {
    FeatureEdges out;
    const std::size_t triangles = mesh.triangleCount();
    PositionWelder welder(mesh.positions.size());
    std::vector<std::uint32_t> welded(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        welded[i] = welder.add(mesh.positions[i]);

    // Every edge of every facet with a normal: (low corner << 32 | high corner, facet), sorted
    // so that the facets of one edge are neighbours.
    std::vector<glm::vec3> normals(triangles);
    std::vector<std::pair<std::uint64_t, std::uint32_t>> edges;
    edges.reserve(3 * triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
        const std::uint32_t c[3] = {welded[mesh.indices[3 * t]], welded[mesh.indices[3 * t + 1]],
                                    welded[mesh.indices[3 * t + 2]]};
        const std::vector<glm::vec3>& p = welder.positions;
        normals[t] = computeFaceNormal(p[c[0]], p[c[1]], p[c[2]], glm::vec3(0.0f)).geometric;
        if (normals[t] == glm::vec3(0.0f)) continue;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = c[k], b = c[(k + 1) % 3];
            if (a == b) continue;
            const std::uint64_t key = std::uint64_t(std::min(a, b)) << 32 | std::max(a, b);
            edges.push_back({key, static_cast<std::uint32_t>(t)});
        }
    }
    std::sort(edges.begin(), edges.end());

    // Normals differing by more than the angle: cos(between) < cos(angle). No pair differs by
    // more than 180 degrees, even where rounding puts the dot product of opposite normals
    // below cos(180) = -1.
    const bool creases = angleDegrees < 180.0f;
    const float cosLimit = std::cos(angleDegrees * 3.14159265358979f / 180.0f);
    out.positions = std::move(welder.positions);
    for (std::size_t i = 0; i < edges.size();) {
        std::size_t j = i;
        while (j < edges.size() && edges[j].first == edges[i].first) ++j;
        bool feature = j - i != 2; // open (1) or non-manifold (3+)
        if (!feature) {
            const glm::vec3 &n0 = normals[edges[i].second], &n1 = normals[edges[i + 1].second];
            feature = creases && glm::dot(n0, n1) < cosLimit;
        }
        if (feature) {
            out.segments.push_back(static_cast<std::uint32_t>(edges[i].first >> 32));
            out.segments.push_back(static_cast<std::uint32_t>(edges[i].first & 0xFFFFFFFFu));
        }
        i = j;
    }
    return out;
}

} // namespace facet
