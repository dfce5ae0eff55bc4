// tests/formats/test_mesh_build.cpp: buildDisplayMesh and its helpers on hand-made inputs.
#include "formats/mesh_build.h"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <stdexcept>

namespace facet {
namespace {

TEST(ApproxAcos, WithinTolerance) {
    for (int i = -1000; i <= 1000; ++i) {
        float x = i / 1000.0f;
        EXPECT_NEAR(approxAcos(x), std::acos(x), 7e-5f) << x;
    }
    EXPECT_NEAR(approxAcos(2.0f), 0.0f, 1e-6f);
}

MeshBuildInput quad(const std::vector<glm::vec3>& p, const std::vector<std::uint32_t>& idx) {
    MeshBuildInput in;
    in.positions = p;
    in.indices = idx;
    return in;
}

TEST(BuildDisplayMesh, FoldedQuadSplitsAtTheCrease) {
    // Two triangles sharing edge 0-1, folded by 90 degrees.
    std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 0, -1}};
    std::vector<std::uint32_t> idx = {0, 1, 2, 1, 0, 3};
    MeshBuildInput in = quad(p, idx);
    in.creaseAngleDegrees = 60;
    Mesh sharp = buildDisplayMesh(in);
    checkMesh(sharp);
    EXPECT_EQ(sharp.positions.size(), 6u);
    in.creaseAngleDegrees = 91;
    Mesh smooth = buildDisplayMesh(in);
    EXPECT_EQ(smooth.positions.size(), 4u);
    // Shared vertices: the angle-weighted mean of (0,0,1) and (0,-1,0), equal weights (45+45).
    const glm::vec3 n = smooth.normals[smooth.indices[0]];
    EXPECT_NEAR(n.x, 0.0f, 1e-6f);
    EXPECT_NEAR(n.y, -std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(n.z, std::sqrt(0.5f), 1e-6f);
    EXPECT_EQ(smooth.normals[smooth.indices[2]], glm::vec3(0, 0, 1));
    EXPECT_EQ(smooth.normals[smooth.indices[5]], glm::vec3(0, -1, 0));
}

TEST(BuildDisplayMesh, FlippedNeighbourDoesNotSmooth) {
    // Coplanar, but the second triangle winds the other way: normals opposite, never merged.
    std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    std::vector<std::uint32_t> idx = {0, 1, 2, 0, 3, 2};
    MeshBuildInput in = quad(p, idx);
    in.creaseAngleDegrees = 179;
    Mesh m = buildDisplayMesh(in);
    EXPECT_EQ(m.positions.size(), 6u);
    EXPECT_EQ(m.normals[m.indices[0]], glm::vec3(0, 0, 1));
    EXPECT_EQ(m.normals[m.indices[3]], glm::vec3(0, 0, -1));
}

TEST(BuildDisplayMesh, TrianglesTouchingAtAVertexOnlyStaySeparate) {
    // Two coplanar triangles meeting at position 0 without a shared edge: no smoothing link,
    // but equal normals and colours, so they share the output vertex.
    std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
    std::vector<std::uint32_t> idx = {0, 1, 2, 0, 3, 4};
    Mesh m = buildDisplayMesh(quad(p, idx));
    EXPECT_EQ(m.positions.size(), 5u);
}

TEST(BuildDisplayMesh, CornerNormalsAndColours) {
    std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3};
    std::vector<glm::vec3> normals = {{0, 0, 2}, {0, 0, 1}, {0, 0, 1},
                                      {0, 0, 1}, {0, 0, 0}, {0, 1, 1}};
    std::vector<glm::u8vec4> colors(6, glm::u8vec4(1, 2, 3, 4));
    MeshBuildInput in = quad(p, idx);
    in.cornerNormals = normals;
    in.cornerColors = colors;
    Mesh m = buildDisplayMesh(in);
    checkMesh(m);
    // Position 0: (0,0,2) and (0,0,1) normalise to the same: 1 vertex. Position 2: explicit
    // (0,0,1) and zero (falls back to the face normal (0,0,1)): 1 vertex. Position 3: (0,1,1).
    EXPECT_EQ(m.positions.size(), 4u);
    EXPECT_EQ(m.normals[m.indices[0]], glm::vec3(0, 0, 1));
    EXPECT_NEAR(m.normals[m.indices[5]].y, std::sqrt(0.5f), 1e-6f);
    for (auto c : m.colors) EXPECT_EQ(c, glm::u8vec4(1, 2, 3, 4));
    colors[3] = glm::u8vec4(9, 9, 9, 9); // corner 3 is position 0 in the second triangle
    m = buildDisplayMesh(in);
    EXPECT_EQ(m.positions.size(), 5u);
    EXPECT_EQ(m.colors[m.indices[3]], glm::u8vec4(9, 9, 9, 9));
    EXPECT_EQ(m.colors[m.indices[0]], glm::u8vec4(1, 2, 3, 4));
}

// Explicit corner normals: the face normal (the file's hint where it agrees) is computed only
// for the corners whose normal is unusable; the same as when the face normals are given.
TEST(BuildDisplayMesh, UnusableCornerNormalFallsBackToTheFaceNormalWithItsHint) {
    std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    std::vector<std::uint32_t> idx = {0, 1, 2, 1, 3, 2};
    std::vector<glm::vec3> normals = {{0, 0, 1}, {0, 0, 1},   {0, 0, 0},
                                      {0, 0, 1}, {NAN, 0, 1}, {0, 0, 1}};
    std::vector<glm::vec3> hints = {{0, 3, 4}, {0, -3, 4}};
    MeshBuildInput in = quad(p, idx);
    in.cornerNormals = normals;
    in.faceNormals = hints;
    Mesh m = buildDisplayMesh(in);
    checkMesh(m);
    const FaceNormal f0 = computeFaceNormal(p[0], p[1], p[2], hints[0]);
    const FaceNormal f1 = computeFaceNormal(p[1], p[3], p[2], hints[1]);
    EXPECT_EQ(f0.shading, glm::vec3(0, 0.6f, 0.8f));
    EXPECT_EQ(m.normals[m.indices[2]], f0.shading);
    EXPECT_EQ(m.normals[m.indices[4]], f1.shading);
    EXPECT_EQ(m.normals[m.indices[0]], glm::vec3(0, 0, 1));
    std::vector<glm::vec3> geometric = {f0.geometric, f1.geometric};
    std::vector<glm::vec3> shading = {f0.shading, f1.shading};
    in.geometricFaceNormals = geometric;
    in.shadingFaceNormals = shading;
    Mesh given = buildDisplayMesh(in);
    EXPECT_EQ(given.positions, m.positions);
    EXPECT_EQ(given.normals, m.normals);
    EXPECT_EQ(given.indices, m.indices);
}

TEST(BuildDisplayMesh, TexCoordSeamsSplitVerticesButNotNormals) {
    // A folded strip smoothed across its fold: positions 1 and 2 are shared by both
    // triangles. The second triangle gives position 2 another texture coordinate (a seam):
    // it becomes two vertices with the same smoothed normal; position 1 stays one vertex.
    std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.2f}};
    std::vector<std::uint32_t> idx = {0, 1, 2, 1, 3, 2};
    std::vector<glm::vec2> st = {{0, 0}, {1, 0}, {0, 1}, {1, 0}, {1, 1}, {0.5f, 1}};
    MeshBuildInput in = quad(p, idx);
    in.creaseAngleDegrees = 90;
    Mesh plain = buildDisplayMesh(in);
    in.cornerTexCoords = st;
    Mesh m = buildDisplayMesh(in);
    checkMesh(m);
    EXPECT_TRUE(plain.texcoords.empty());
    EXPECT_EQ(plain.positions.size(), 4u);
    ASSERT_EQ(m.positions.size(), 5u);
    ASSERT_EQ(m.texcoords.size(), 5u);
    for (std::size_t k = 0; k < idx.size(); ++k) {
        EXPECT_EQ(m.positions[m.indices[k]], p[idx[k]]) << k;
        EXPECT_EQ(m.texcoords[m.indices[k]], st[k]) << k;
    }
    EXPECT_NE(m.indices[2], m.indices[5]); // the seam at position 2
    EXPECT_EQ(m.indices[1], m.indices[3]); // position 1: same texcoord, one vertex
    EXPECT_EQ(m.normals[m.indices[2]], m.normals[m.indices[5]]);
    EXPECT_EQ(m.normals[m.indices[2]], plain.normals[plain.indices[2]]);
    // Flat: one vertex per corner, each with its own texcoord.
    in.creaseAngleDegrees = 0;
    Mesh flat = buildDisplayMesh(in);
    checkMesh(flat);
    ASSERT_EQ(flat.texcoords.size(), 6u);
    for (std::size_t k = 0; k < idx.size(); ++k) EXPECT_EQ(flat.texcoords[flat.indices[k]], st[k]);
    // -0 and +0 are one texture coordinate.
    std::vector<glm::vec2> signedZero = st;
    signedZero[5] = glm::vec2(-0.0f, 1);
    signedZero[2] = glm::vec2(0.0f, 1);
    in.cornerTexCoords = signedZero;
    in.creaseAngleDegrees = 90;
    EXPECT_EQ(buildDisplayMesh(in).positions.size(), 4u);
    std::vector<glm::vec2> short5(5);
    in.cornerTexCoords = short5;
    EXPECT_THROW(buildDisplayMesh(in), std::invalid_argument);
}

TEST(BuildDisplayMesh, UnusedPositionsAreDropped) {
    std::vector<glm::vec3> p = {{5, 5, 5}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    std::vector<std::uint32_t> idx = {1, 2, 3};
    Mesh m = buildDisplayMesh(quad(p, idx));
    EXPECT_EQ(m.positions.size(), 3u);
}

TEST(BuildDisplayMesh, HugeAndTinyCoordinatesGiveUnitNormals) {
    std::vector<glm::vec3> p = {{0, 0, 0},      {3e38f, 0, 0},       {0, 3e38f, 0},
                                {0, 0, 1e-30f}, {1e-30f, 0, 1e-30f}, {0, 1e-30f, 1e-30f}};
    std::vector<std::uint32_t> idx = {0, 1, 2, 3, 4, 5};
    Mesh m = buildDisplayMesh(quad(p, idx));
    checkMesh(m);
    for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(BuildDisplayMesh, LargeTorusTakesTheTwoThreadPathWithTheSameRules) {
    // 300 x 300 quads = 180000 triangles: above the two-thread threshold. Smooth everywhere
    // (adjacent faces differ by 1.2 degrees): one vertex per position, normals radial.
    const int n = 300;
    std::vector<glm::vec3> p;
    std::vector<glm::vec3> expectedNormal;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / n;
            p.emplace_back(float((4 + std::cos(v)) * std::cos(u)),
                           float((4 + std::cos(v)) * std::sin(u)), float(std::sin(v)));
            expectedNormal.emplace_back(float(std::cos(v) * std::cos(u)),
                                        float(std::cos(v) * std::sin(u)), float(std::sin(v)));
        }
    std::vector<std::uint32_t> idx;
    auto at = [&](int i, int j) { return std::uint32_t((i % n) * n + (j % n)); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (std::uint32_t k : {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                    at(i + 1, j + 1), at(i, j + 1)})
                idx.push_back(k);
    Mesh m = buildDisplayMesh(quad(p, idx));
    checkMesh(m);
    ASSERT_EQ(m.positions.size(), std::size_t(n * n));
    // Output order follows the input positions, across the split between the threads.
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_EQ(m.positions[i], p[i]);
        EXPECT_NEAR(glm::dot(m.normals[i], expectedNormal[i]), 1.0f, 1e-5f) << i;
    }
    for (std::size_t c = 0; c < idx.size(); ++c) ASSERT_EQ(m.indices[c], idx[c]);
    Mesh again = buildDisplayMesh(quad(p, idx));
    EXPECT_EQ(again.normals, m.normals);
}

TEST(BuildDisplayMesh, PrecomputedFaceNormalsAndWeightsGiveTheSameMesh) {
    // A folded strip with a file normal that disagrees, one that is unnormalised, and a
    // degenerate triangle: the precomputed path must match the computed one exactly.
    std::vector<glm::vec3> p = {{0, 0, 0},    {1, 0, 0},    {1, 1, 0},   {0, 1, 0},
                                {2, 0, 0.3f}, {2, 1, 1.7f}, {0.5f, 0, 0}};
    std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3, 1, 4, 5, 1, 5, 2, 0, 6, 1};
    std::vector<glm::vec3> hints = {{0, 0, 1}, {0, 0, -1}, {-3, 0, 3}, {0, 0, 0}, {0, 0, 2}};
    MeshBuildInput in = quad(p, idx);
    in.faceNormals = hints;
    in.creaseAngleDegrees = 50.0f;
    std::vector<glm::vec3> geometric, shading;
    std::vector<float> weights;
    for (std::size_t t = 0; t < hints.size(); ++t) {
        const glm::vec3 a = p[idx[3 * t]], b = p[idx[3 * t + 1]], c = p[idx[3 * t + 2]];
        FaceNormal n = computeFaceNormal(a, b, c, hints[t]);
        geometric.push_back(n.geometric);
        shading.push_back(n.shading);
        for (float w : {cornerWeight(a, b, c), cornerWeight(b, c, a), cornerWeight(c, a, b)})
            weights.push_back(w);
    }
    const Mesh computed = buildDisplayMesh(in);
    in.geometricFaceNormals = geometric;
    in.shadingFaceNormals = shading;
    in.cornerWeights = weights;
    const Mesh precomputed = buildDisplayMesh(in);
    EXPECT_EQ(precomputed.positions, computed.positions);
    EXPECT_EQ(precomputed.normals, computed.normals);
    EXPECT_EQ(precomputed.indices, computed.indices);
    EXPECT_GT(computed.positions.size(), 7u); // the fold is sharp at 50 degrees
    EXPECT_EQ(weights[12], 0.0f);        // degenerate: both edges leave p[0] the same way (angle 0)
    EXPECT_EQ(weights[13], 3.14159265f); // and at p[6] opposite ways (angle pi)
    in.cornerWeights = std::span<const float>(weights).first(3);
    EXPECT_THROW(buildDisplayMesh(in), std::invalid_argument);
    in.cornerWeights = weights;
    in.shadingFaceNormals = std::span<const glm::vec3>(shading).first(2);
    EXPECT_THROW(buildDisplayMesh(in), std::invalid_argument);
}

TEST(BuildDisplayMesh, RejectsInconsistentInput) {
    std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    std::vector<std::uint32_t> bad = {0, 1, 3};
    EXPECT_THROW(buildDisplayMesh(quad(p, bad)), std::invalid_argument);
    std::vector<std::uint32_t> partial = {0, 1};
    EXPECT_THROW(buildDisplayMesh(quad(p, partial)), std::invalid_argument);
    std::vector<std::uint32_t> ok = {0, 1, 2};
    MeshBuildInput in = quad(p, ok);
    std::vector<glm::vec3> twoNormals(2);
    in.faceNormals = twoNormals;
    EXPECT_THROW(buildDisplayMesh(in), std::invalid_argument);
}

} // namespace
} // namespace facet
