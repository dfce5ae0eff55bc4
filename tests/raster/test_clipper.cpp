#include "raster/clipper.h"

#include <gtest/gtest.h>

namespace facet {
namespace {

ClipVertex cv(float x, float y, float z, float w) {
    ClipVertex v{};
    v.clip = {x, y, z, w};
    v.colorFront = {x, y, z, 1};
    return v;
}

const GuardBand kBand{-10, 10, -10, 10};

TEST(Clipper, InsideTriangleIsUnchanged) {
    ClipVertex in[3] = {cv(0, 0, 0, 1), cv(0.5f, 0, 0, 1), cv(0, 0.5f, 0, 1)};
    ClipVertex out[kMaxClippedVertices];
    ASSERT_EQ(clipTriangle(in, kClipNear | kClipFar, kBand, out), 3);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(out[i].clip, in[i].clip);
}

TEST(Clipper, NearPlaneCutsOneVertexIntoQuad) {
    // Vertex 2 is behind the near plane (z < -w).
    ClipVertex in[3] = {cv(0, 0, 0, 1), cv(1, 0, 0, 1), cv(0, 1, -3, 1)};
    EXPECT_EQ(clipOutcode(in[2], kClipNear | kClipFar, kBand), kClipNear);
    ClipVertex out[kMaxClippedVertices];
    int n = clipTriangle(in, kClipNear, kBand, out);
    ASSERT_EQ(n, 4);
    for (int i = 0; i < n; ++i) EXPECT_GE(out[i].clip.z + out[i].clip.w, -1e-6f);
    // The cut on edge (0 -> 2): z goes 0 -> -3, reaches -1 at t = 1/3.
    bool found = false;
    for (int i = 0; i < n; ++i)
        if (std::abs(out[i].clip.x) < 1e-6f && std::abs(out[i].clip.y - 1.0f / 3) < 1e-6f)
            found = true;
    EXPECT_TRUE(found);
}

TEST(Clipper, SharedEdgeIsCutIdenticallyInBothDirections) {
    // Two triangles share the edge a-b, which crosses the near plane; they traverse it in
    // opposite directions. The new vertex must be bit-identical.
    ClipVertex a = cv(0.123f, 0.77f, 0.3f, 1.1f), b = cv(-0.4f, 0.31f, -2.9f, 0.9f);
    ClipVertex c = cv(0.9f, -0.2f, 0.1f, 1), d = cv(-0.8f, 0.9f, 0.2f, 1.3f);
    ClipVertex t1[3] = {a, b, c}, t2[3] = {b, a, d};
    ClipVertex o1[kMaxClippedVertices], o2[kMaxClippedVertices];
    int n1 = clipTriangle(t1, kClipNear, kBand, o1), n2 = clipTriangle(t2, kClipNear, kBand, o2);
    ASSERT_GT(n1, 0);
    ASSERT_GT(n2, 0);
    int matches = 0;
    for (int i = 0; i < n1; ++i)
        for (int j = 0; j < n2; ++j)
            if (o1[i].clip == o2[j].clip && o1[i].clip != a.clip) ++matches;
    EXPECT_EQ(matches, 1);
}

TEST(Clipper, UserPlaneUsesDistances) {
    ClipVertex in[3] = {cv(0, 0, 0, 1), cv(1, 0, 0, 1), cv(0, 1, 0, 1)};
    in[0].userDistance[2] = 1;
    in[1].userDistance[2] = -1;
    in[2].userDistance[2] = 1;
    ClipVertex out[kMaxClippedVertices];
    int n = clipTriangle(in, kClipUser0 << 2, kBand, out);
    ASSERT_EQ(n, 4);
    for (int i = 0; i < n; ++i) EXPECT_GE(out[i].userDistance[2], 0.0f);
}

TEST(Clipper, EntirelyOutsideGivesNothing) {
    ClipVertex in[3] = {cv(0, 0, -5, 1), cv(1, 0, -5, 1), cv(0, 1, -5, 1)};
    ClipVertex out[kMaxClippedVertices];
    EXPECT_EQ(clipTriangle(in, kClipNear, kBand, out), 0);
}

} // namespace
} // namespace facet
