// formats/check/mesh_check.h: every rule broken on its own on a hand-made mesh (the cube of
// tests/formats/check_meshes.h, damaged one way), then in combination; exact counts and places.
#include "formats/check/mesh_check.h"
#include "tests/formats/check_meshes.h"

#include <cmath>
#include <gtest/gtest.h>

namespace facet::test {
namespace {

PartReport check(const std::vector<TestFacet>& facets, const MeshCheckOptions& options = {},
                 bool withNormals = true) {
    return checkFacetPart(part(facets, withNormals), options);
}

// Every rule's count but those listed is 0.
void expectOnly(const PartReport& report, std::initializer_list<Rule> broken) {
    for (std::size_t r = 0; r < kRuleCount; ++r) {
        bool listed = false;
        for (Rule b : broken) listed |= b == Rule(r);
        if (!listed) {
            EXPECT_EQ(report[Rule(r)].count, 0u) << ruleName(Rule(r));
        }
    }
}

TEST(MeshCheck, CubeKeepsEveryRule) {
    const PartReport r = check(cube());
    EXPECT_EQ(r.facets, 12u);
    EXPECT_EQ(r.vertices, 8u);
    EXPECT_EQ(r.edges, 18u);
    EXPECT_TRUE(r.closed);
    EXPECT_EQ(r.components, 1u);
    EXPECT_EQ(r.holes, 0u);
    ASSERT_TRUE(r.volume.has_value());
    EXPECT_DOUBLE_EQ(*r.volume, 8.0);
    EXPECT_DOUBLE_EQ(r.area, 24.0);
    EXPECT_EQ(r.bounds.min, glm::vec3(1));
    EXPECT_EQ(r.bounds.max, glm::vec3(3));
    expectOnly(r, {});
    EXPECT_TRUE(rulesHold(r, false));
    EXPECT_TRUE(rulesHold(r, true));
    EXPECT_TRUE(r.hasFileNormals);
    EXPECT_FALSE(r.selfIntersectionsChecked);
}

TEST(MeshCheck, NormalAgainstTheVertexOrder) {
    std::vector<TestFacet> facets = cube();
    facets[2].normal = -facets[2].normal; // 180 degrees off
    facets[5].normal = glm::vec3(0);      // no direction at all
    facets[7].normal *= 5.0f;             // not unit, but the right direction: fine
    const PartReport r = check(facets);
    expectOnly(r, {Rule::NormalDirection});
    ASSERT_EQ(r[Rule::NormalDirection].count, 2u);
    EXPECT_EQ(r.zeroNormals, 1u);
    const ProblemPlace& reversedNormal = r[Rule::NormalDirection].places[0];
    EXPECT_EQ(reversedNormal.facet, 3u);
    EXPECT_EQ(reversedNormal.point, facets[2].a);
    ASSERT_TRUE(reversedNormal.angleDegrees.has_value());
    EXPECT_NEAR(*reversedNormal.angleDegrees, 180.0, 1e-9);
    EXPECT_EQ(r[Rule::NormalDirection].places[1].facet, 6u);
    EXPECT_FALSE(r[Rule::NormalDirection].places[1].angleDegrees.has_value());
    EXPECT_FALSE(rulesHold(r, false));
}

TEST(MeshCheck, NormalAngleOption) {
    std::vector<TestFacet> facets = cube();
    const float a = 60.0f * 3.14159265f / 180.0f;
    facets[0].normal = glm::vec3(std::sin(a), 0, -std::cos(a)); // 60 degrees from (0, 0, -1)
    const PartReport strictAngle = check(facets);
    ASSERT_EQ(strictAngle[Rule::NormalDirection].count, 1u);
    EXPECT_NEAR(*strictAngle[Rule::NormalDirection].places[0].angleDegrees, 60.0, 1e-4);
    MeshCheckOptions wide;
    wide.normalAngleDegrees = 90;
    EXPECT_EQ(check(facets, wide)[Rule::NormalDirection].count, 0u);
}

TEST(MeshCheck, NormalsNotCheckedWithoutStoredNormals) {
    std::vector<TestFacet> facets = cube();
    facets[2].normal = -facets[2].normal;
    const PartReport r = check(facets, {}, false);
    EXPECT_FALSE(r.hasFileNormals);
    expectOnly(r, {});
}

TEST(MeshCheck, InconsistentNeighbours) {
    std::vector<TestFacet> facets = cube();
    facets[4] = reversed(facets[4]);
    const PartReport r = check(facets, {}, false);
    expectOnly(r, {Rule::Orientation});
    ASSERT_EQ(r[Rule::Orientation].count, 3u); // each edge of the turned facet
    for (const ProblemPlace& place : r[Rule::Orientation].places)
        EXPECT_TRUE(place.facet == 5 || place.otherFacet == 5) << place.facet;
    EXPECT_TRUE(r.closed);
    EXPECT_FALSE(r.volume.has_value()); // no volume for an inconsistent surface
}

// Facet 1's lower edge runs (0 0 0) -> (2 0 0); facets 2 and 3 below it meet at (1 0 0).
std::vector<TestFacet> tJunction(glm::vec3 middle = {1, 0, 0}) {
    const glm::vec3 n(0, 0, 1);
    return {{n, {0, 0, 0}, {2, 0, 0}, {1, 1, 0}},
            {n, {0, 0, 0}, {1, -1, 0}, middle},
            {n, middle, {1, -1, 0}, {2, 0, 0}}};
}

TEST(MeshCheck, VertexOnAnotherFacetsEdge) {
    const PartReport r = check(tJunction());
    ASSERT_EQ(r[Rule::VertexToVertex].count, 1u);
    const ProblemPlace& place = r[Rule::VertexToVertex].places[0];
    EXPECT_EQ(place.point, glm::vec3(1, 0, 0));
    EXPECT_EQ(place.facet, 1u);      // the edge's facet
    EXPECT_EQ(place.otherFacet, 2u); // the first facet with the vertex
    EXPECT_EQ(r[Rule::OpenEdges].count, 7u);
    EXPECT_EQ(r.holes, 1u);
    EXPECT_FALSE(r.closed);
    EXPECT_EQ(r[Rule::NormalDirection].count, 0u);
}

TEST(MeshCheck, ToleranceOption) {
    // 1e-3 off the edge: beyond 1e-6 of the diagonal (2.83), within 1e-3 of it.
    const std::vector<TestFacet> facets = tJunction({1, 0.001f, 0});
    EXPECT_EQ(check(facets)[Rule::VertexToVertex].count, 0u);
    MeshCheckOptions loose;
    loose.toleranceFraction = 1e-3;
    EXPECT_EQ(check(facets, loose)[Rule::VertexToVertex].count, 1u);
}

TEST(MeshCheck, OpenEdgesAndHoles) {
    std::vector<TestFacet> oneHole = cube();
    oneHole.erase(oneHole.begin());
    PartReport r = check(oneHole);
    expectOnly(r, {Rule::OpenEdges});
    EXPECT_EQ(r[Rule::OpenEdges].count, 3u);
    EXPECT_EQ(r.holes, 1u);
    EXPECT_FALSE(r.closed);
    EXPECT_FALSE(r.volume.has_value());
    const ProblemPlace& place = r[Rule::OpenEdges].places[0];
    ASSERT_TRUE(place.to.has_value());
    EXPECT_NE(place.facet, 0u);

    std::vector<TestFacet> square = cube();
    square.erase(square.begin(), square.begin() + 2); // the whole bottom face
    r = check(square);
    EXPECT_EQ(r[Rule::OpenEdges].count, 4u);
    EXPECT_EQ(r.holes, 1u);

    std::vector<TestFacet> twoHoles = cube();
    twoHoles.erase(twoHoles.begin() + 2); // a top triangle
    twoHoles.erase(twoHoles.begin());     // a bottom triangle
    r = check(twoHoles);
    EXPECT_EQ(r[Rule::OpenEdges].count, 6u);
    EXPECT_EQ(r.holes, 2u);
}

TEST(MeshCheck, NonManifoldEdge) {
    std::vector<TestFacet> facets = cube();
    // A fin on the cube's edge (1 1 1) - (3 1 1).
    facets.push_back({{0, -1, 1}, {3, 1, 1}, {1, 1, 1}, {2, 0.5f, 0.5f}});
    const PartReport r = check(facets, {}, false);
    expectOnly(r, {Rule::NonManifoldEdges, Rule::OpenEdges});
    ASSERT_EQ(r[Rule::NonManifoldEdges].count, 1u);
    const ProblemPlace& place = r[Rule::NonManifoldEdges].places[0];
    EXPECT_EQ(place.facetsOnEdge, 3u);
    EXPECT_EQ(r[Rule::OpenEdges].count, 2u);
    EXPECT_EQ(r.holes, 1u);
    EXPECT_EQ(r.components, 1u);
    EXPECT_FALSE(r.closed);
}

TEST(MeshCheck, DegenerateFacets) {
    std::vector<TestFacet> facets = cube();
    facets.push_back({{0, 0, 1}, {5, 5, 5}, {5, 5, 5}, {6, 5, 5}}); // a repeated vertex
    facets.push_back({{0, 0, 1}, {5, 6, 5}, {6, 6, 5}, {7, 6, 5}}); // collinear
    const PartReport r = check(facets);
    expectOnly(r, {Rule::DegenerateFacets, Rule::OpenEdges});
    ASSERT_EQ(r[Rule::DegenerateFacets].count, 2u);
    EXPECT_EQ(r[Rule::DegenerateFacets].places[0].facet, 13u);
    EXPECT_EQ(r[Rule::DegenerateFacets].places[1].facet, 14u);
    EXPECT_EQ(r.repeatedVertexFacets, 1u);
    // The repeated-vertex facet has no edges; the collinear one's three are open.
    EXPECT_EQ(r[Rule::OpenEdges].count, 3u);
    EXPECT_EQ(r.components, 2u);
    EXPECT_DOUBLE_EQ(r.area, 24.0);
}

TEST(MeshCheck, DuplicateFacets) {
    std::vector<TestFacet> facets = cube();
    facets.push_back(facets[0]);
    facets.push_back(reversed(facets[1])); // the same corners in another order
    const PartReport r = check(facets);
    expectOnly(r, {Rule::DuplicateFacets, Rule::NonManifoldEdges});
    ASSERT_EQ(r[Rule::DuplicateFacets].count, 2u);
    EXPECT_EQ(r[Rule::DuplicateFacets].places[0].facet, 13u);
    EXPECT_EQ(r[Rule::DuplicateFacets].places[0].otherFacet, 1u);
    EXPECT_EQ(r[Rule::DuplicateFacets].places[1].facet, 14u);
    EXPECT_EQ(r[Rule::DuplicateFacets].places[1].otherFacet, 2u);
    // The bottom face's four sides and its diagonal now have 3 or 4 facets.
    EXPECT_EQ(r[Rule::NonManifoldEdges].count, 5u);
}

TEST(MeshCheck, PositiveOctantBreaksOnlyWhenStrict) {
    const PartReport r = check(cube(glm::vec3(0), 1));
    expectOnly(r, {Rule::PositiveOctant});
    EXPECT_EQ(r[Rule::PositiveOctant].count, 12u); // every facet touches a 0 coordinate
    EXPECT_FALSE(ruleBroken(r, Rule::PositiveOctant, false));
    EXPECT_TRUE(ruleBroken(r, Rule::PositiveOctant, true));
    EXPECT_TRUE(rulesHold(r, false));
    EXPECT_FALSE(rulesHold(r, true));
    std::vector<TestFacet> negative = cube();
    negative[3].c.x = -1; // one corner out: only the facets using it
    EXPECT_EQ(check(negative, {}, false)[Rule::PositiveOctant].count, 1u);
}

TEST(MeshCheck, InsideOutPart) {
    std::vector<TestFacet> facets = cube();
    for (TestFacet& f : facets) f = reversed(f);
    PartReport r = check(facets);
    expectOnly(r, {Rule::InsideOut});
    ASSERT_EQ(r[Rule::InsideOut].count, 1u);
    EXPECT_EQ(r[Rule::InsideOut].places[0].facet, 1u);
    EXPECT_DOUBLE_EQ(*r.volume, -8.0);

    // Two parts, the second inside out.
    std::vector<TestFacet> two = cube();
    for (TestFacet f : cube(glm::vec3(10), 1)) two.push_back(reversed(f));
    r = check(two);
    EXPECT_EQ(r.components, 2u);
    ASSERT_EQ(r[Rule::InsideOut].count, 1u);
    EXPECT_EQ(r[Rule::InsideOut].places[0].facet, 13u);
    EXPECT_DOUBLE_EQ(*r.volume, 7.0);
}

TEST(MeshCheck, SelfIntersectionsOnlyWhenAsked) {
    const glm::vec3 n(0, 0, 1);
    const std::vector<TestFacet> facets = {
        {n, {0, 0, 0}, {2, 0, 0}, {0, 2, 0}},
        {n, {0.5f, 0.25f, -1}, {0.5f, 0.25f, 1}, {0.25f, 0.5f, 0}}, // crosses facet 1
        {n, {10, 10, 10}, {11, 10, 10}, {10, 11, 10}},              // far away
        {n, {0, 0, 0}, {1.5f, 0.2f, 1}, {1.5f, 0.2f, -1}}, // crosses facet 1, shares a vertex
    };
    PartReport r = check(facets, {}, false);
    EXPECT_FALSE(r.selfIntersectionsChecked);
    EXPECT_EQ(r[Rule::SelfIntersections].count, 0u);
    MeshCheckOptions options;
    options.selfIntersections = true;
    r = check(facets, options, false);
    EXPECT_TRUE(r.selfIntersectionsChecked);
    ASSERT_EQ(r[Rule::SelfIntersections].count, 1u);
    EXPECT_EQ(r[Rule::SelfIntersections].places[0].facet, 1u);
    EXPECT_EQ(r[Rule::SelfIntersections].places[0].otherFacet, 2u);
    EXPECT_TRUE(ruleBroken(r, Rule::SelfIntersections, false));
    // The closed cube does not intersect itself.
    EXPECT_EQ(check(cube(), options)[Rule::SelfIntersections].count, 0u);
}

TEST(MeshCheck, Combination) {
    std::vector<TestFacet> facets = cube();
    facets[4].normal = -facets[4].normal;
    facets.push_back(facets[6]);
    facets.push_back({{0, 0, 1}, {1, 1, 1}, {1, 1, 1}, {3, 3, 3}});
    facets.erase(facets.begin()); // facet 5 is now the 4th
    const PartReport r = check(facets);
    expectOnly(r, {Rule::NormalDirection, Rule::OpenEdges, Rule::DuplicateFacets,
                   Rule::NonManifoldEdges, Rule::DegenerateFacets});
    ASSERT_EQ(r[Rule::NormalDirection].count, 1u);
    EXPECT_EQ(r[Rule::NormalDirection].places[0].facet, 4u);
    EXPECT_EQ(r[Rule::OpenEdges].count, 3u);
    EXPECT_EQ(r.holes, 1u);
    ASSERT_EQ(r[Rule::DuplicateFacets].count, 1u);
    EXPECT_EQ(r[Rule::DuplicateFacets].places[0].facet, 12u);
    EXPECT_EQ(r[Rule::DuplicateFacets].places[0].otherFacet, 6u);
    EXPECT_EQ(r[Rule::NonManifoldEdges].count, 3u);
    EXPECT_EQ(r[Rule::DegenerateFacets].count, 1u);
    EXPECT_FALSE(r.closed);
}

TEST(MeshCheck, MaxPlacesKeepsTheFirst) {
    MeshCheckOptions options;
    options.maxPlaces = 2;
    const PartReport r = check(cube(glm::vec3(0), 1), options);
    EXPECT_EQ(r[Rule::PositiveOctant].count, 12u);
    ASSERT_EQ(r[Rule::PositiveOctant].places.size(), 2u);
    EXPECT_EQ(r[Rule::PositiveOctant].places[0].facet, 1u);
    EXPECT_EQ(r[Rule::PositiveOctant].places[1].facet, 2u);
}

TEST(MeshCheck, EmptyPart) {
    const PartReport r = checkFacetPart(FacetPart{});
    EXPECT_EQ(r.facets, 0u);
    EXPECT_FALSE(r.closed);
    EXPECT_TRUE(r.bounds.empty);
    EXPECT_TRUE(rulesHold(r, true));
}

TEST(MeshCheck, BadPartThrows) {
    FacetPart bad = part(cube());
    bad.indices[5] = 99;
    EXPECT_THROW(checkFacetPart(bad), std::invalid_argument);
    FacetPart normals = part(cube());
    normals.fileNormals.pop_back();
    EXPECT_THROW(checkFacetPart(normals), std::invalid_argument);
}

TEST(MeshCheck, RuleNames) {
    EXPECT_EQ(ruleName(Rule::VertexToVertex), "vertex-to-vertex");
    EXPECT_EQ(ruleName(Rule::SelfIntersections), "self-intersections");
    EXPECT_EQ(ruleUnit(Rule::OpenEdges), "edges");
}

} // namespace
} // namespace facet::test
