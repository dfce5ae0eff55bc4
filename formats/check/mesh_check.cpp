#include "formats/check/mesh_check.h"

#include "formats/check/edge_map.h"
#include "formats/check/facet_geometry.h"
#include "formats/check/self_intersections.h"
#include "formats/check/vertex_on_edge.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace facet {

namespace {

using DVec3 = glm::dvec3;

// Union-find over 0..n-1 with path halving; the smaller index is the root, so roots do not
// depend on the order of unions.
struct DisjointSets {
    std::vector<std::uint32_t> parent;
    explicit DisjointSets(std::size_t n) : parent(n) {
        for (std::size_t i = 0; i < n; ++i) parent[i] = std::uint32_t(i);
    }
    std::uint32_t find(std::uint32_t i) {
        while (parent[i] != i) {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        return i;
    }
    void join(std::uint32_t a, std::uint32_t b) {
        a = find(a);
        b = find(b);
        if (a < b)
            parent[b] = a;
        else if (b < a)
            parent[a] = b;
    }
};

void addPlace(ProblemCount& problem, const ProblemPlace& place, std::size_t maxPlaces) {
    ++problem.count;
    if (problem.places.size() < maxPlaces) problem.places.push_back(place);
}

void validate(const FacetPart& part) {
    if (part.indices.size() % 3 != 0)
        throw std::invalid_argument("checkFacetPart: indices are not 3 per facet");
    if (!part.fileNormals.empty() && part.fileNormals.size() != part.facetCount())
        throw std::invalid_argument("checkFacetPart: fileNormals are not 1 per facet");
    for (std::uint32_t i : part.indices)
        if (i >= part.positions.size())
            throw std::invalid_argument("checkFacetPart: index out of range");
}

} // namespace

PartReport checkFacetPart(const FacetPart& part, const MeshCheckOptions& options) {
    validate(part);
    const std::span<const std::uint32_t> indices = part.indices;
    const std::span<const glm::vec3> positions = part.positions;
    const std::size_t facets = part.facetCount();
    const std::size_t maxPlaces = options.maxPlaces;

    PartReport report;
    report.label = part.label;
    report.facets = facets;
    report.vertices = positions.size();
    report.hasFileNormals = !part.fileNormals.empty();
    for (glm::vec3 p : positions) report.bounds.extend(p);
    const DVec3 centre = report.bounds.empty ? DVec3(0) : DVec3(report.bounds.center());
    const double diagonal = report.bounds.empty
                                ? 0.0
                                : glm::length(DVec3(report.bounds.max) - DVec3(report.bounds.min));

    // Facets alone: area, degenerate facets, normals, the octant, each facet's volume term.
    const double cosLimit = std::cos(options.normalAngleDegrees * std::numbers::pi / 180.0);
    std::vector<std::uint8_t> repeated(facets, 0), zeroArea(facets, 0);
    std::vector<double> volumeTerm(facets, 0.0);
    for (std::size_t f = 0; f < facets; ++f) {
        const std::uint32_t ia = indices[3 * f], ib = indices[3 * f + 1], ic = indices[3 * f + 2];
        const glm::vec3 corners[3] = {positions[ia], positions[ib], positions[ic]};
        const DVec3 cross = facetCross(corners[0], corners[1], corners[2]);
        const double twiceArea = glm::length(cross);
        report.area += 0.5 * twiceArea;
        repeated[f] = ia == ib || ib == ic || ic == ia;
        zeroArea[f] = cross == DVec3(0);
        volumeTerm[f] = facetVolume(corners[0], corners[1], corners[2], centre);
        if (zeroArea[f]) {
            report.repeatedVertexFacets += repeated[f];
            addPlace(report[Rule::DegenerateFacets], {.facet = f + 1, .point = corners[0]},
                     maxPlaces);
        } else if (report.hasFileNormals) {
            const DVec3 stored(part.fileNormals[f]);
            const double storedLength = glm::length(stored);
            if (storedLength == 0) {
                ++report.zeroNormals;
                addPlace(report[Rule::NormalDirection], {.facet = f + 1, .point = corners[0]},
                         maxPlaces);
            } else {
                const double cosine =
                    std::clamp(glm::dot(stored, cross) / (storedLength * twiceArea), -1.0, 1.0);
                if (cosine < cosLimit)
                    addPlace(report[Rule::NormalDirection],
                             {.facet = f + 1,
                              .point = corners[0],
                              .angleDegrees = std::acos(cosine) * 180.0 / std::numbers::pi},
                             maxPlaces);
            }
        }
        for (const glm::vec3& corner : corners)
            if (corner.x <= 0 || corner.y <= 0 || corner.z <= 0) {
                addPlace(report[Rule::PositiveOctant], {.facet = f + 1, .point = corner},
                         maxPlaces);
                break;
            }
    }

    const EdgeMap edges = buildEdgeMap(indices, positions.size(), repeated);
    report.edges = edges.edgeCount();
    auto forward = [&](std::uint32_t side, std::size_t e) { return indices[side] == edges.low[e]; };
    auto sidePlace = [&](std::uint32_t side) {
        return ProblemPlace{.facet = side / 3 + 1,
                            .point = positions[sideStart(indices, side)],
                            .to = positions[sideEnd(indices, side)]};
    };
    // Edges: open, non-manifold, inconsistent neighbours; parts; then duplicates.
    DisjointSets parts(facets);
    std::vector<std::uint32_t> openEdges;
    for (std::size_t e = 0; e < edges.edgeCount(); ++e) {
        const std::uint32_t first = edges.firstSide[e], count = edges.sideCount(e);
        const std::uint32_t s0 = edges.sides[first];
        if (count == 1) {
            addPlace(report[Rule::OpenEdges], sidePlace(s0), maxPlaces);
            openEdges.push_back(std::uint32_t(e));
            continue;
        }
        for (std::uint32_t i = 1; i < count; ++i) parts.join(s0 / 3, edges.sides[first + i] / 3);
        if (count > 2) {
            ProblemPlace place = sidePlace(s0);
            place.otherFacet = edges.sides[first + 1] / 3 + 1;
            place.facetsOnEdge = count;
            addPlace(report[Rule::NonManifoldEdges], place, maxPlaces);
        } else if (forward(s0, e) == forward(edges.sides[first + 1], e)) {
            ProblemPlace place = sidePlace(s0);
            place.otherFacet = edges.sides[first + 1] / 3 + 1;
            addPlace(report[Rule::Orientation], place, maxPlaces);
        }
    }
    const std::vector<std::uint32_t> duplicateOf = duplicateFacets(indices, edges, zeroArea);
    for (std::size_t f = 0; f < facets; ++f)
        if (duplicateOf[f] != kNoFacet)
            addPlace(report[Rule::DuplicateFacets],
                     {.facet = f + 1,
                      .otherFacet = duplicateOf[f] + 1,
                      .point = positions[indices[3 * f]]},
                     maxPlaces);

    // Holes: the open edges joined at their vertices, one set per boundary loop.
    if (!openEdges.empty()) {
        DisjointSets loops(positions.size());
        for (std::uint32_t e : openEdges) loops.join(edges.low[e], edges.high[e]);
        std::vector<std::uint8_t> counted(positions.size(), 0);
        for (std::uint32_t e : openEdges) {
            const std::uint32_t root = loops.find(edges.low[e]);
            report.holes += counted[root] == 0;
            counted[root] = 1;
        }
    }

    // Connected parts: closed, consistently oriented, their volume.
    std::vector<std::uint8_t> partOpen(facets, 0), partInconsistent(facets, 0);
    std::vector<double> partVolume(facets, 0.0);
    for (std::size_t e = 0; e < edges.edgeCount(); ++e) {
        const std::uint32_t first = edges.firstSide[e], count = edges.sideCount(e);
        const std::uint32_t root = parts.find(edges.sides[first] / 3);
        if (count != 2)
            partOpen[root] = 1;
        else if (forward(edges.sides[first], e) == forward(edges.sides[first + 1], e))
            partInconsistent[root] = 1;
    }
    double volume = 0;
    for (std::size_t f = 0; f < facets; ++f) {
        if (repeated[f]) continue;
        const std::uint32_t root = parts.find(std::uint32_t(f));
        partVolume[root] += volumeTerm[f];
        volume += volumeTerm[f];
    }
    for (std::size_t f = 0; f < facets; ++f) {
        if (repeated[f] || parts.find(std::uint32_t(f)) != f) continue;
        ++report.components;
        if (!partOpen[f] && !partInconsistent[f] && partVolume[f] < 0)
            addPlace(report[Rule::InsideOut], {.facet = f + 1, .point = positions[indices[3 * f]]},
                     maxPlaces);
    }
    report.closed = report.components > 0 && report[Rule::OpenEdges].count == 0 &&
                    report[Rule::NonManifoldEdges].count == 0;
    if (report.closed && report[Rule::Orientation].count == 0) report.volume = volume;

    // The vertex-to-vertex rule.
    const VerticesOnEdges onEdges = findVerticesOnEdges(
        positions, indices, edges, options.toleranceFraction * diagonal, maxPlaces);
    ProblemCount& tJunctions = report[Rule::VertexToVertex];
    tJunctions.count = onEdges.count;
    for (const VertexOnEdge& hit : onEdges.first) {
        ProblemPlace place;
        place.facet = edges.sides[edges.firstSide[hit.edge]] / 3 + 1;
        const auto corner = std::find(indices.begin(), indices.end(), hit.vertex);
        place.otherFacet = std::uint64_t(corner - indices.begin()) / 3 + 1;
        place.point = positions[hit.vertex];
        tJunctions.places.push_back(place);
    }

    if (options.selfIntersections) {
        report.selfIntersectionsChecked = true;
        const FacetPairs crossing = findSelfIntersections(positions, indices, repeated, maxPlaces);
        ProblemCount& problem = report[Rule::SelfIntersections];
        problem.count = crossing.count;
        for (const FacetPair& pair : crossing.first)
            problem.places.push_back({.facet = pair.first + 1,
                                      .otherFacet = pair.second + 1,
                                      .point = positions[indices[3 * std::size_t(pair.first)]]});
    }
    return report;
}

} // namespace facet
