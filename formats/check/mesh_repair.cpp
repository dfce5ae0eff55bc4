#include "formats/check/mesh_repair.h"

#include "formats/check/edge_map.h"
#include "formats/check/facet_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace facet {

PartRepair repairFacetPart(const FacetPart& part, double normalAngleDegrees) {
    const std::size_t facets = part.facetCount();
    const std::span<const std::uint32_t> input = part.indices;
    const std::span<const glm::vec3> positions = part.positions;
    PartRepair result;
    auto corner = [&](std::span<const std::uint32_t> indices, std::size_t f, int k) {
        return positions[indices[3 * f + std::size_t(k)]];
    };

    // Degenerate and duplicate facets out.
    std::vector<std::uint8_t> zeroArea(facets, 0);
    for (std::size_t f = 0; f < facets; ++f)
        zeroArea[f] = facetCross(corner(input, f, 0), corner(input, f, 1), corner(input, f, 2)) ==
                      glm::dvec3(0);
    const std::vector<std::uint32_t> duplicateOf =
        duplicateFacets(input, buildEdgeMap(input, positions.size(), zeroArea), zeroArea);
    std::vector<std::uint32_t> indices;
    std::vector<std::uint32_t> sourceFacet; // kept facet -> input facet
    indices.reserve(input.size());
    for (std::size_t f = 0; f < facets; ++f) {
        if (zeroArea[f]) {
            ++result.degenerateRemoved;
        } else if (duplicateOf[f] != kNoFacet) {
            ++result.duplicatesRemoved;
        } else {
            indices.insert(indices.end(), input.begin() + std::ptrdiff_t(3 * f),
                           input.begin() + std::ptrdiff_t(3 * f + 3));
            sourceFacet.push_back(std::uint32_t(f));
        }
    }
    const std::size_t kept = sourceFacet.size();

    // Orientation, part by part.
    const EdgeMap edges = buildEdgeMap(indices, positions.size());
    auto forward = [&](std::uint32_t side) {
        return indices[side] == edges.low[edges.sideEdge[side]];
    };
    std::vector<std::uint8_t> turn(kept, 0), visited(kept, 0);
    std::vector<std::uint32_t> members;
    glm::dvec3 origin(0);
    if (!positions.empty()) {
        glm::dvec3 lo(positions[0]), hi(positions[0]);
        for (glm::vec3 p : positions) {
            lo = glm::min(lo, glm::dvec3(p));
            hi = glm::max(hi, glm::dvec3(p));
        }
        origin = (lo + hi) * 0.5;
    }
    for (std::size_t start = 0; start < kept; ++start) {
        if (visited[start]) continue;
        members.assign(1, std::uint32_t(start));
        visited[start] = 1;
        bool closed = true;
        for (std::size_t next = 0; next < members.size(); ++next) {
            const std::uint32_t f = members[next];
            for (std::uint32_t side = 3 * f; side < 3 * f + 3; ++side) {
                const std::uint32_t e = edges.sideEdge[side];
                if (edges.sideCount(e) != 2) {
                    closed = false;
                    continue;
                }
                const std::uint32_t s0 = edges.sides[edges.firstSide[e]];
                const std::uint32_t other = s0 == side ? edges.sides[edges.firstSide[e] + 1] : s0;
                const std::uint32_t g = other / 3;
                // Alike when exactly one runs the edge forward, after the turns.
                const std::uint8_t wanted =
                    std::uint8_t(turn[f] ^ (forward(side) == forward(other) ? 1 : 0));
                if (!visited[g]) {
                    visited[g] = 1;
                    turn[g] = wanted;
                    members.push_back(g);
                } else if (turn[g] != wanted && f < g) {
                    ++result.conflicts;
                }
            }
        }
        std::size_t turned = 0;
        double volume = 0;
        for (std::uint32_t f : members) {
            turned += turn[f];
            const glm::vec3 a = corner(indices, f, 0), b = corner(indices, f, 1),
                            c = corner(indices, f, 2);
            volume += turn[f] ? facetVolume(a, c, b, origin) : facetVolume(a, b, c, origin);
        }
        const bool flipAll = closed ? volume < 0 : 2 * turned > members.size();
        if (closed && volume < 0) ++result.partsTurnedOutward;
        if (flipAll)
            for (std::uint32_t f : members) turn[f] ^= 1;
    }

    // The repaired facets, their normals from the vertex order.
    const double cosLimit = std::cos(normalAngleDegrees * std::numbers::pi / 180.0);
    FacetPart& out = result.repaired;
    out.label = part.label;
    std::vector<std::uint32_t> newIndex(positions.size(), kNoFacet);
    for (std::uint32_t i : indices) newIndex[i] = 0;
    for (std::size_t v = 0; v < positions.size(); ++v)
        if (newIndex[v] == 0) {
            newIndex[v] = std::uint32_t(out.positions.size());
            out.positions.push_back(positions[v]);
        }
    for (std::uint32_t& i : indices) i = newIndex[i];
    out.indices = std::move(indices);
    out.fileNormals.resize(kept);
    for (std::size_t f = 0; f < kept; ++f) {
        if (turn[f]) {
            std::swap(out.indices[3 * f + 1], out.indices[3 * f + 2]);
            ++result.facetsTurned;
        }
        const glm::vec3 a = out.positions[out.indices[3 * f]],
                        b = out.positions[out.indices[3 * f + 1]],
                        c = out.positions[out.indices[3 * f + 2]];
        // As formats/stl/stl_writer.h computes the normal it writes.
        const glm::vec3 n = glm::cross(b - a, c - a);
        const float length = glm::length(n);
        out.fileNormals[f] = length > 0 && std::isfinite(length) ? n / length : glm::vec3(0);
        if (!part.fileNormals.empty()) {
            const glm::dvec3 stored(part.fileNormals[sourceFacet[f]]);
            const glm::dvec3 cross = facetCross(a, b, c);
            const double storedLength = glm::length(stored);
            const bool agrees =
                storedLength > 0 &&
                glm::dot(stored, cross) >= cosLimit * storedLength * glm::length(cross);
            result.normalsChanged += !agrees;
        }
    }
    return result;
}

} // namespace facet
