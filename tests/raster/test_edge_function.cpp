// raster/edge_function.h: the 24.8 grid, the pixel-centre box and the top-left fill rule, scalar
// and lanes alike (the binner tests eight triangles at a time with the lane forms).
#include "raster/edge_function.h"
#include "raster/simd.h"

#include <gtest/gtest.h>

namespace facet::test {
namespace {

TEST(EdgeFunction, SnapRoundsToNearestSubpixel) {
    EXPECT_EQ(snapToSubpixel(1.0f), 256);
    EXPECT_EQ(snapToSubpixel(0.5f / 256), 0); // a tie goes to even
    EXPECT_EQ(snapToSubpixel(1.5f / 256), 2); // a tie goes to even
    EXPECT_EQ(snapToSubpixel(-0.7f / 256), -1);
}

TEST(EdgeFunction, PixelCentreBoxIncludesCentresOnTheBoundary) {
    // Pixel p has its centre at p * 256 + 128.
    EXPECT_EQ(firstPixelCentre(128), 0);
    EXPECT_EQ(firstPixelCentre(129), 1);
    EXPECT_EQ(firstPixelCentre(-128), -1);
    EXPECT_EQ(lastPixelCentre(128), 0);
    EXPECT_EQ(lastPixelCentre(127), -1);
    EXPECT_EQ(lastPixelCentre(3 * 256 + 128), 3);
    // The lane forms give the same integers.
    const IntLanes v = {128, 129, -128, 127, 0, 255, 256 * 7 + 128, -1};
    const IntLanes first = firstPixelCentre(v), last = lastPixelCentre(v);
    for (int k = 0; k < kLanes; ++k) {
        EXPECT_EQ(first[k], firstPixelCentre(v[k])) << k;
        EXPECT_EQ(last[k], lastPixelCentre(v[k])) << k;
    }
}

TEST(EdgeFunction, TopLeftRuleInGlWindowCoordinates) {
    // The counter-clockwise (y up) triangle (0, 0), (4, 0), (0, 4) in pixels: a -> b is its bottom
    // edge, b -> c its right edge, c -> a (running down) its left edge.
    const glm::ivec2 a{0, 0}, b{4 * 256, 0}, c{0, 4 * 256};
    EXPECT_GT(twiceSignedArea(a, b, c), 0);
    EXPECT_LT(twiceSignedArea(a, c, b), 0);
    const Edge ab = makeEdge(a, b), bc = makeEdge(b, c), ca = makeEdge(c, a);
    EXPECT_EQ(fillRuleBias(ab.a, ab.b), 1); // bottom edge: not ours
    EXPECT_EQ(fillRuleBias(bc.a, bc.b), 1); // right edge: not ours
    EXPECT_EQ(fillRuleBias(ca.a, ca.b), 0); // left edge: ours
    // A top edge: horizontal, running in -x.
    const Edge top = makeEdge(glm::ivec2{4 * 256, 4 * 256}, glm::ivec2{0, 4 * 256});
    EXPECT_EQ(fillRuleBias(top.a, top.b), 0);
    // The bias is in C: E(p) of a point on the bottom edge is -1, on the left edge 0.
    EXPECT_EQ(ab.a * 128 + ab.b * 0 + ab.c, -1);
    EXPECT_EQ(ca.a * 0 + ca.b * 128 + ca.c, 0);
    // The lane form, as the binner uses it.
    const IntLanes A = {1, 0, 0, -1, 0, 5, -5, 0}, B = {0, -1, 1, 0, 0, -3, 3, -7};
    const IntLanes bias = fillRuleBias(A, B);
    for (int k = 0; k < kLanes; ++k) EXPECT_EQ(bias[k], fillRuleBias(A[k], B[k])) << k;
}

TEST(EdgeFunction, SharedEdgeThroughAPixelCentreCoversItOnce) {
    // Two counter-clockwise triangles share the vertical edge x = 128 (the centre column of pixel
    // 0), which passes through the centre (128, 128): it is the left edge of the first, which
    // covers the centre, and the right edge of the second, which does not.
    const glm::ivec2 a{128, 0}, b{384, 128}, c{128, 256};
    const glm::ivec2 d{128, 0}, e{128, 256}, f{-128, 128};
    ASSERT_GT(twiceSignedArea(a, b, c), 0);
    ASSERT_GT(twiceSignedArea(d, e, f), 0);
    EXPECT_TRUE(coversPixelCentre(a, b, c, 0, 0, 0, 0));
    EXPECT_FALSE(coversPixelCentre(d, e, f, 0, 0, 0, 0));
}

// The candidate pixels are the centres in the vertex box, cut to the clip rectangle; the micro
// decision is taken from the whole box, so a tile that cuts the triangle does not change it.
TEST(EdgeFunction, TriangleCandidatesClipTheBoxButNotTheMicroRule) {
    const int one = kSubpixelOne;
    // Vertex box from pixel corner (2, 3) to (4, 5): centres of pixels 2..3 x 3..4, 4 in all.
    const glm::ivec2 a{2 * one, 3 * one}, b{4 * one, 3 * one}, c{2 * one, 5 * one};
    const TriangleCandidates whole = triangleCandidates(a, b, c, PixelRect{0, 0, 64, 64});
    EXPECT_EQ(whole.x0, 2);
    EXPECT_EQ(whole.x1, 3);
    EXPECT_EQ(whole.y0, 3);
    EXPECT_EQ(whole.y1, 4);
    EXPECT_TRUE(whole.micro());
    EXPECT_FALSE(whole.empty());

    const TriangleCandidates cut = triangleCandidates(a, b, c, PixelRect{3, 0, 64, 4});
    EXPECT_EQ(cut.x0, 3);
    EXPECT_EQ(cut.x1, 3);
    EXPECT_EQ(cut.y0, 3);
    EXPECT_EQ(cut.y1, 3);
    EXPECT_TRUE(cut.micro());

    EXPECT_TRUE(triangleCandidates(a, b, c, PixelRect{10, 10, 20, 20}).empty());
    // One more column of centres: 6 candidates, not micro.
    const TriangleCandidates wider =
        triangleCandidates(a, {5 * one, 3 * one}, c, PixelRect{0, 0, 64, 64});
    EXPECT_EQ(wider.x1, 4);
    EXPECT_FALSE(wider.micro());
    EXPECT_TRUE(wider.small());
    // A vertex box 65 pixels wide (x from 2 to 67) is not small; 64 wide (to 66) still is.
    EXPECT_TRUE(triangleCandidates(a, {66 * one, 3 * one}, c, PixelRect{0, 0, 64, 64}).small());
    EXPECT_FALSE(triangleCandidates(a, {67 * one, 3 * one}, c, PixelRect{0, 0, 64, 64}).small());
}

} // namespace
} // namespace facet::test
