// formats/check/mesh_repair.h: the safe repairs, and that the repaired part keeps the rules.
#include "formats/check/mesh_check.h"
#include "formats/check/mesh_repair.h"
#include "tests/formats/check_meshes.h"

#include <gtest/gtest.h>

namespace facet::test {
namespace {

TEST(MeshRepair, CubeUnchanged) {
    const FacetPart input = part(cube());
    const PartRepair r = repairFacetPart(input);
    EXPECT_EQ(r.repaired.indices, input.indices);
    EXPECT_EQ(r.repaired.positions, input.positions);
    EXPECT_EQ(r.repaired.fileNormals, input.fileNormals);
    EXPECT_EQ(r.degenerateRemoved + r.duplicatesRemoved + r.facetsTurned + r.normalsChanged, 0u);
}

TEST(MeshRepair, EverySafeRepairAtOnce) {
    std::vector<TestFacet> facets = cube();
    facets[4] = reversed(facets[4]);                                // inconsistent facet
    facets[7].normal = -facets[7].normal;                           // wrong normal
    facets[9].normal = glm::vec3(0);                                // no normal
    facets.push_back(facets[0]);                                    // duplicate
    facets.push_back({{0, 0, 1}, {1, 1, 1}, {1, 1, 1}, {3, 3, 3}}); // degenerate
    facets.push_back({{0, 0, 1}, {1, 1, 1}, {2, 1, 1}, {3, 1, 1}}); // degenerate (collinear)
    const FacetPart input = part(facets);
    const PartRepair r = repairFacetPart(input);
    EXPECT_EQ(r.degenerateRemoved, 2u);
    EXPECT_EQ(r.duplicatesRemoved, 1u);
    EXPECT_EQ(r.facetsTurned, 1u);
    EXPECT_EQ(r.partsTurnedOutward, 0u);
    EXPECT_EQ(r.conflicts, 0u);
    // Facet 5 had its normal reversed with its corners: after turning, it is 180 off.
    EXPECT_EQ(r.normalsChanged, 3u);
    ASSERT_EQ(r.repaired.facetCount(), 12u);
    EXPECT_EQ(r.repaired.positions.size(), 8u); // (2 1 1) was the collinear facet's alone
    const PartReport after = checkFacetPart(r.repaired);
    EXPECT_TRUE(rulesHold(after, true));
    EXPECT_TRUE(after.closed);
    EXPECT_DOUBLE_EQ(*after.volume, 8.0);
    // The one turned facet is the cube's own again.
    const std::vector<std::uint32_t> original = part(cube()).indices;
    for (std::size_t i = 0; i < 36; ++i)
        EXPECT_EQ(r.repaired.positions[r.repaired.indices[i]], part(cube()).positions[original[i]]);
}

TEST(MeshRepair, InsideOutCubeTurnedOutward) {
    std::vector<TestFacet> facets = cube();
    for (TestFacet& f : facets) f = reversed(f);
    const PartRepair r = repairFacetPart(part(facets, false));
    EXPECT_EQ(r.partsTurnedOutward, 1u);
    EXPECT_EQ(r.facetsTurned, 12u);
    EXPECT_EQ(r.normalsChanged, 0u); // none stored
    const PartReport after = checkFacetPart(r.repaired);
    EXPECT_DOUBLE_EQ(*after.volume, 8.0);
    EXPECT_TRUE(rulesHold(after, true));
}

TEST(MeshRepair, OpenPartKeepsTheMajorityOrientation) {
    // The cube without its top face (ten facets), two of them reversed: the other eight win.
    std::vector<TestFacet> facets = cube();
    facets.erase(facets.begin() + 2, facets.begin() + 4);
    facets[0] = reversed(facets[0]);
    facets[5] = reversed(facets[5]);
    const PartRepair r = repairFacetPart(part(facets, false));
    EXPECT_EQ(r.facetsTurned, 2u);
    const PartReport after = checkFacetPart(r.repaired);
    EXPECT_EQ(after[Rule::Orientation].count, 0u);
    EXPECT_EQ(after[Rule::OpenEdges].count, 4u);

    // All ten reversed: the part is open, so nothing tells inward from outward; it stays.
    std::vector<TestFacet> all = cube();
    all.erase(all.begin() + 2, all.begin() + 4);
    for (TestFacet& f : all) f = reversed(f);
    EXPECT_EQ(repairFacetPart(part(all, false)).facetsTurned, 0u);
}

TEST(MeshRepair, MoebiusBandLeavesAConflict) {
    // A band of 4 quads (8 facets) with a half twist: no orientation is consistent.
    const glm::vec3 top[4] = {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const glm::vec3 bottom[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    std::vector<TestFacet> facets;
    for (int i = 0; i < 4; ++i) {
        const int j = (i + 1) % 4;
        // The last quad joins top to bottom crosswise: the twist.
        const glm::vec3 a = top[i], b = bottom[i];
        const glm::vec3 c = i == 3 ? top[j] : bottom[j], d = i == 3 ? bottom[j] : top[j];
        facets.push_back({{}, a, b, c});
        facets.push_back({{}, a, c, d});
    }
    const PartRepair r = repairFacetPart(part(facets, false));
    EXPECT_GE(r.conflicts, 1u);
}

} // namespace
} // namespace facet::test
