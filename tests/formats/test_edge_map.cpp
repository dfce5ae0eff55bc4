// formats/check/edge_map.h, vertex_on_edge.h and self_intersections.h: the adjacency and the
// geometric searches the rules are built on.
#include "formats/check/edge_map.h"
#include "formats/check/self_intersections.h"
#include "formats/check/vertex_on_edge.h"
#include "tests/formats/check_meshes.h"

#include <gtest/gtest.h>
#include <stdexcept>

namespace facet::test {
namespace {

TEST(EdgeMap, TwoFacetsSharingAnEdge) {
    // Facet 0: 0 1 2, facet 1: 2 1 3 (shares 1-2, runs it the other way).
    const std::vector<std::uint32_t> indices = {0, 1, 2, 2, 1, 3};
    const EdgeMap map = buildEdgeMap(indices, 4);
    ASSERT_EQ(map.edgeCount(), 5u);
    EXPECT_EQ(map.low, (std::vector<std::uint32_t>{0, 0, 1, 1, 2}));
    EXPECT_EQ(map.high, (std::vector<std::uint32_t>{1, 2, 2, 3, 3}));
    EXPECT_EQ(map.firstSide, (std::vector<std::uint32_t>{0, 1, 2, 4, 5, 6}));
    // Edge 1-2: side 1 (facet 0, 1 -> 2: forward) and side 3 (facet 1, 2 -> 1).
    EXPECT_EQ(map.sides[2], 1u);
    EXPECT_EQ(map.sides[3], 3u);
    EXPECT_EQ(map.sideEdge, (std::vector<std::uint32_t>{0, 2, 1, 2, 3, 4}));
    EXPECT_EQ(map.sideCount(2), 2u);
    EXPECT_EQ(sideStart(indices, 3), 2u);
    EXPECT_EQ(sideEnd(indices, 3), 1u);
    EXPECT_EQ(sideEnd(indices, 5), 2u);
}

TEST(EdgeMap, SkippedAndDegenerateSides) {
    const std::vector<std::uint32_t> indices = {0, 0, 1, 0, 1, 2};
    const EdgeMap all = buildEdgeMap(indices, 3);
    EXPECT_EQ(all.sideEdge[0], kNoEdge); // 0 -> 0 is no edge
    EXPECT_EQ(all.sideCount(0), 3u);     // 0-1: facet 0 twice, facet 1 once
    const std::vector<std::uint8_t> skip = {1, 0};
    const EdgeMap skipped = buildEdgeMap(indices, 3, skip);
    EXPECT_EQ(skipped.edgeCount(), 3u);
    EXPECT_EQ(skipped.sides.size(), 3u);
    EXPECT_EQ(skipped.sideEdge[1], kNoEdge);
}

TEST(EdgeMap, BadInputThrows) {
    const std::vector<std::uint32_t> indices = {0, 1, 5};
    EXPECT_THROW(buildEdgeMap(indices, 3), std::invalid_argument);
    const std::vector<std::uint8_t> skip = {0, 0};
    EXPECT_THROW(buildEdgeMap(std::vector<std::uint32_t>{0, 1, 2}, 3, skip), std::invalid_argument);
}

TEST(EdgeMap, DuplicateFacetsInAnyOrder) {
    const std::vector<std::uint32_t> indices = {0, 1, 2, 2, 0, 1, 3, 2, 1, 1, 0, 2, 0, 1, 3};
    const EdgeMap map = buildEdgeMap(indices, 4);
    const std::vector<std::uint32_t> dup = duplicateFacets(indices, map);
    EXPECT_EQ(dup, (std::vector<std::uint32_t>{kNoFacet, 0, kNoFacet, 0, kNoFacet}));
    const std::vector<std::uint8_t> skipFirst = {1, 0, 0, 0, 0};
    EXPECT_EQ(duplicateFacets(indices, map, skipFirst),
              (std::vector<std::uint32_t>{kNoFacet, kNoFacet, kNoFacet, 1, kNoFacet}));
}

// A long edge (0 0 0) -> (N 0 0) under a row of N small facets whose corners (i 0 0) lie on it:
// N - 1 T-junctions, each found once although the edge is walked in thousands of pieces. With
// N = 70000 the map has over 200000 edges, so both threads of findVerticesOnEdges work.
TEST(VertexOnEdge, EveryVertexOnALongEdgeOnce) {
    for (std::uint32_t n : {10u, 70000u}) {
        std::vector<TestFacet> facets;
        const glm::vec3 up(0, 0, 1);
        facets.push_back({up, {0, 0, 0}, {float(n) / 2, -float(n), 0}, {float(n), 0, 0}});
        for (std::uint32_t i = 0; i < n; ++i)
            facets.push_back({up, {float(i), 0, 0}, {float(i + 1), 0, 0}, {float(i) + 0.5f, 1, 0}});
        const FacetPart p = part(facets, false);
        const EdgeMap map = buildEdgeMap(p.indices, p.positions.size());
        const VerticesOnEdges found = findVerticesOnEdges(p.positions, p.indices, map, 1e-3, 3);
        EXPECT_EQ(found.count, n - 1) << n;
        ASSERT_EQ(found.first.size(), 3u);
        for (const VertexOnEdge& hit : found.first) {
            EXPECT_EQ(p.positions[hit.vertex].y, 0.0f);
            EXPECT_EQ(map.low[hit.edge], 0u); // all on the long edge, whose low vertex is 0
        }
    }
}

TEST(VertexOnEdge, NearTheEndIsNotOnTheEdge) {
    // (1e-4 0 0) is within the distance of the end (0 0 0): a near-duplicate, not a T.
    const glm::vec3 up(0, 0, 1);
    const FacetPart p = part({{up, {0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}},
                              {up, {1e-4f, 0, 0}, {0.5f, -1, 0}, {0.6f, -1, 0}}},
                             false);
    const EdgeMap map = buildEdgeMap(p.indices, p.positions.size());
    EXPECT_EQ(findVerticesOnEdges(p.positions, p.indices, map, 1e-3, 5).count, 0u);
    EXPECT_EQ(findVerticesOnEdges(p.positions, p.indices, map, 1e-5, 5).count, 1u);
}

TEST(SelfIntersections, TriangleTests) {
    using glm::dvec3;
    const dvec3 t[3] = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}};
    const dvec3 crossing[3] = {{0.5, 0.25, -1}, {0.5, 0.25, 1}, {0.25, 0.5, 0}};
    const dvec3 above[3] = {{0, 0, 1}, {2, 0, 1}, {0, 2, 1}};
    const dvec3 touching[3] = {{0.5, 0.5, 0}, {0.5, 0.5, 1}, {1, 0.5, 1}}; // a corner on t
    const dvec3 coplanarOverlap[3] = {{0.5, 0.5, 0}, {3, 0.5, 0}, {0.5, 3, 0}};
    const dvec3 coplanarInside[3] = {{0.2, 0.2, 0}, {0.6, 0.2, 0}, {0.2, 0.6, 0}};
    const dvec3 coplanarApart[3] = {{5, 5, 0}, {6, 5, 0}, {5, 6, 0}};
    EXPECT_TRUE(trianglesIntersect(t, crossing));
    EXPECT_TRUE(trianglesIntersect(crossing, t));
    EXPECT_FALSE(trianglesIntersect(t, above));
    EXPECT_FALSE(trianglesIntersect(t, touching));
    EXPECT_TRUE(trianglesIntersect(t, coplanarOverlap));
    EXPECT_TRUE(trianglesIntersect(t, coplanarInside));
    EXPECT_TRUE(trianglesIntersect(coplanarInside, t));
    EXPECT_FALSE(trianglesIntersect(t, coplanarApart));
}

TEST(SelfIntersections, TwoCubesThroughEachOther) {
    // Every pair through trianglesIntersect one by one gives these 4: A's facet 7 (0-based)
    // with B's 3 and 8, A's 10 with B's 2 and 5; the BVH must find the same.
    std::vector<TestFacet> facets = cube(glm::vec3(1), 2);
    for (const TestFacet& f : cube(glm::vec3(2.5f, 2.5f, 0.5f), 1)) facets.push_back(f);
    const FacetPart p = part(facets, false);
    const FacetPairs apart = findSelfIntersections(p.positions, p.indices, {}, 100);
    EXPECT_EQ(apart.count, 4u);
    for (const FacetPair& pair : apart.first) {
        EXPECT_LT(pair.first, 12u); // one facet of each cube
        EXPECT_GE(pair.second, 12u);
    }
    std::vector<std::uint8_t> skip(24, 0);
    for (int f = 12; f < 24; ++f) skip[std::size_t(f)] = 1;
    EXPECT_EQ(findSelfIntersections(p.positions, p.indices, skip, 100).count, 0u);
}

} // namespace
} // namespace facet::test
