// tests/formats/test_vrml_extrusion.cpp: the VRML97 Extrusion (formats/vrml/vrml_extrusion.h):
// spine-aligned cross-section planes for straight, bent, closed, collinear, coincident and
// zig-zag spines; scale and orientation; caps (non-convex too); ccw; crease angle; texture
// coordinates (sides by accumulated length, seams of closed crossSections and spines, caps by
// the bounding box); the reader's fields, defaults, warnings and textured Extrusions.
#include "formats/vrml/vrml.h"
#include "formats/vrml/vrml_extrusion.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>
#include <string>

namespace facet {
namespace {

using vrml::ExtrusionFields;

Scene read(const std::string& body) {
    std::string text = "#VRML V2.0 utf8\n" + body;
    return readVrml({reinterpret_cast<const std::byte*>(text.data()), text.size()}, "e.wrl", {});
}

std::string allWarnings(const Scene& s) {
    std::string out;
    for (const std::string& w : s.warnings) out += w + "\n";
    return out;
}

void expectVec(glm::vec3 got, glm::vec3 want, float tolerance = 0) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tolerance) << "component " << i;
}

// Signed volume of a closed triangle mesh (positive when the faces point outwards).
double volume(const Mesh& m) {
    double v = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]),
            c(m.positions[m.indices[t + 2]]);
        v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
    return v;
}

TEST(ExtrusionFrames, StraightSpineIsTheIdentityFrame) {
    std::vector<glm::vec3> spine{{0, 0, 0}, {0, 1, 0}, {0, 3, 0}};
    for (const glm::mat3& f : vrml::extrusionFrames(spine)) EXPECT_EQ(f, glm::mat3(1.0f));
}

TEST(ExtrusionFrames, BentSpineFollowsTheSpecRules) {
    // Interior point: Y = next - previous, Z = (next - here) x (previous - here); the open
    // ends take the neighbour's Z.
    std::vector<glm::vec3> spine{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    std::vector<glm::mat3> f = vrml::extrusionFrames(spine);
    const float h = float(1 / std::sqrt(2.0));
    expectVec(f[0][0], {-1, 0, 0});
    expectVec(f[0][1], {0, 1, 0});
    expectVec(f[0][2], {0, 0, -1});
    expectVec(f[1][0], {-h, h, 0}, 1e-7f);
    expectVec(f[1][1], {h, h, 0}, 1e-7f);
    expectVec(f[1][2], {0, 0, -1});
    expectVec(f[2][0], {0, 1, 0});
    expectVec(f[2][1], {1, 0, 0});
    expectVec(f[2][2], {0, 0, -1});
}

TEST(ExtrusionFrames, ClosedSpineUsesBothNeighboursAtTheSeam) {
    std::vector<glm::vec3> spine{{1, 0, 0}, {0, 0, -1}, {-1, 0, 0}, {0, 0, 1}, {1, 0, 0}};
    std::vector<glm::mat3> f = vrml::extrusionFrames(spine);
    // First point: Y = spine[1] - spine[3], Z = (spine[1] - spine[0]) x (spine[3] - spine[0]).
    expectVec(f[0][0], {1, 0, 0});
    expectVec(f[0][1], {0, 0, -1});
    expectVec(f[0][2], {0, 1, 0});
    expectVec(f[1][0], {0, 0, -1});
    expectVec(f[1][1], {-1, 0, 0});
    expectVec(f[1][2], {0, 1, 0});
    EXPECT_EQ(f[4], f[0]);
    // An open spine with the same first three points takes the first segment as Y.
    std::vector<glm::vec3> open{{1, 0, 0}, {0, 0, -1}, {-1, 0, 0}};
    const float h = float(1 / std::sqrt(2.0));
    expectVec(vrml::extrusionFrames(open)[0][1], {-h, 0, -h}, 1e-7f);
}

TEST(ExtrusionFrames, CollinearSpineRotatesPlusYOntoTheSpine) {
    auto frame = [](glm::vec3 direction) {
        std::vector<glm::vec3> spine{glm::vec3(0), direction, direction * 3.0f};
        return vrml::extrusionFrames(spine)[1];
    };
    glm::mat3 x = frame({2, 0, 0}); // Z stays +Z, X turns to -Y
    expectVec(x[0], {0, -1, 0});
    expectVec(x[1], {1, 0, 0});
    expectVec(x[2], {0, 0, 1});
    glm::mat3 z = frame({0, 0, 1}); // a quarter turn about X: Z to -Y
    expectVec(z[0], {1, 0, 0});
    expectVec(z[1], {0, 0, 1});
    expectVec(z[2], {0, -1, 0});
    glm::mat3 down = frame({0, -1, 0}); // the half turn about X
    expectVec(down[0], {1, 0, 0});
    expectVec(down[1], {0, -1, 0});
    expectVec(down[2], {0, 0, -1});
}

TEST(ExtrusionFrames, CollinearLeadingPointsTakeTheFirstDefinedZ) {
    std::vector<glm::vec3> spine{{0, 0, 0}, {0, 1, 0}, {0, 2, 0}, {1, 2, 0}};
    std::vector<glm::mat3> f = vrml::extrusionFrames(spine);
    for (int i = 0; i < 4; ++i) expectVec(f[std::size_t(i)][2], {0, 0, -1});
    // ... and trailing collinear points the previous one.
    std::vector<glm::vec3> tail{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {3, 1, 0}};
    for (const glm::mat3& g : vrml::extrusionFrames(tail)) expectVec(g[2], {0, 0, -1});
}

TEST(ExtrusionFrames, CoincidentPointsShareOneFrame) {
    std::vector<glm::vec3> spine{{0, 0, 0}, {0, 1, 0}, {0, 1, 0}, {1, 1, 0}};
    std::vector<glm::mat3> f = vrml::extrusionFrames(spine);
    std::vector<glm::vec3> distinct{{0, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    std::vector<glm::mat3> g = vrml::extrusionFrames(distinct);
    EXPECT_EQ(f[1], f[2]);
    EXPECT_EQ(f[0], g[0]);
    EXPECT_EQ(f[1], g[1]);
    EXPECT_EQ(f[3], g[2]);
    // All points coincident: the identity.
    std::vector<glm::vec3> one{{1, 2, 3}, {1, 2, 3}};
    EXPECT_EQ(vrml::extrusionFrames(one)[1], glm::mat3(1.0f));
}

TEST(ExtrusionFrames, ZigZagDoesNotFlipTheZAxis) {
    std::vector<glm::vec3> spine{{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}};
    std::vector<glm::mat3> f = vrml::extrusionFrames(spine);
    for (const glm::mat3& g : f) expectVec(g[2], {0, 0, -1});
}

TEST(Extrusion, DefaultIsTheUnitCubeSidesWithCapsFacingOut) {
    ExtrusionFields f;
    vrml::ExtrusionPolygons p = vrml::extrusionPolygons(f);
    ASSERT_EQ(p.points.size(), 10u);
    expectVec(p.points[0], {1, 0, 1});
    expectVec(p.points[1], {1, 0, -1});
    expectVec(p.points[2], {-1, 0, -1});
    expectVec(p.points[3], {-1, 0, 1});
    expectVec(p.points[5], {1, 1, 1});
    std::vector<double> want{0, 1, 6, 5, -1, 1, 2, 7, 6, -1, 2, 3, 8, 7, -1,
                             3, 4, 9, 8, -1, 3, 2, 1, 0, -1, 5, 6, 7, 8, -1};
    EXPECT_EQ(p.coordIndex, want);
    Mesh m = vrml::extrusionMesh(f);
    checkMesh(m);
    EXPECT_EQ(m.triangleCount(), 12u);
    EXPECT_NEAR(volume(m), 4.0, 1e-6); // 2 x 1 x 2, faces outwards
    f.ccw = false;
    EXPECT_NEAR(volume(vrml::extrusionMesh(f)), -4.0, 1e-6);
    f.beginCap = false;
    EXPECT_EQ(vrml::extrusionMesh(f).triangleCount(), 10u);
    f.endCap = false;
    EXPECT_EQ(vrml::extrusionMesh(f).triangleCount(), 8u);
}

TEST(Extrusion, BentSpinePointsAreExact) {
    ExtrusionFields f;
    f.spine = {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    vrml::ExtrusionPolygons p = vrml::extrusionPolygons(f);
    ASSERT_EQ(p.points.size(), 15u);
    // Cross-section (1, 1): X + Z of each frame, from the spine point.
    expectVec(p.points[0], {-1, 0, -1});
    expectVec(p.points[10], {1, 2, -1});
    const float h = float(1 / std::sqrt(2.0));
    expectVec(p.points[5], {-h, 1 + h, -1}, 1e-6f);
}

TEST(Extrusion, ScaleAndOrientationPerSpinePoint) {
    ExtrusionFields f;
    f.scale = {{1, 1}, {2, 3}};
    f.orientation = {{0, 0, 1, 0}, {0, 1, 0, 1.5707963f}};
    vrml::ExtrusionPolygons p = vrml::extrusionPolygons(f);
    expectVec(p.points[0], {1, 0, 1});
    // (1, 1) scaled to (2, 0, 3), a quarter turn about +Y: (3, 0, -2), at y = 1.
    expectVec(p.points[5], {3, 1, -2}, 1e-6f);
    expectVec(p.points[6], {-3, 1, -2}, 1e-6f); // (1, -1) -> (2, 0, -3) -> (-3, 0, -2)
    // One value applies to every point; a short list repeats its last value.
    f.spine = {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}};
    f.scale = {{0.5f, 0.5f}, {2, 2}};
    f.orientation = {{0, 0, 1, 0}};
    p = vrml::extrusionPolygons(f);
    expectVec(p.points[0], {0.5f, 0, 0.5f});
    expectVec(p.points[10], {2, 2, 2});
}

TEST(Extrusion, ClosedSpineTorusWeldsItsSeamsWhenSmooth) {
    ExtrusionFields f;
    f.spine.clear();
    f.crossSection.clear();
    const int n = 12;
    for (int i = 0; i <= n; ++i) {
        double a = 2 * 3.14159265358979 * (i % n) / n;
        f.spine.emplace_back(float(2 * std::cos(a)), 0.0f, float(-2 * std::sin(a)));
        f.crossSection.emplace_back(float(0.5 * std::cos(a)), float(-0.5 * std::sin(a)));
    }
    f.beginCap = f.endCap = false;
    f.creaseAngleRadians = 1.0f;
    vrml::ExtrusionPolygons p = vrml::extrusionPolygons(f);
    for (int k = 0; k <= n; ++k) EXPECT_EQ(p.points[std::size_t(n * (n + 1) + k)], p.points[k]);
    Mesh m = vrml::extrusionMesh(f);
    checkMesh(m);
    EXPECT_EQ(m.triangleCount(), std::size_t(2 * n * n));
    EXPECT_EQ(m.positions.size(), std::size_t(n * n)); // one vertex per torus point
    EXPECT_GT(volume(m), 0.0);
}

TEST(Extrusion, NonConvexCapIsEarClipped) {
    ExtrusionFields f;
    // An L outline, counter-clockwise seen from +Y: area 3.
    f.crossSection = {{0, 0}, {2, 0}, {2, -1}, {1, -1}, {1, -2}, {0, -2}, {0, 0}};
    Mesh m = vrml::extrusionMesh(f);
    checkMesh(m);
    EXPECT_EQ(m.triangleCount(), 6u * 2 + 4u * 2);
    EXPECT_NEAR(volume(m), 3.0, 1e-6); // a fan over the reflex corner would not give 3
    double capArea = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
        glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                  c = m.positions[m.indices[t + 2]];
        glm::vec3 n = glm::cross(b - a, c - a);
        if (a.y == 1 && b.y == 1 && c.y == 1) {
            EXPECT_GT(n.y, 0.0f); // the end cap faces along the spine
            capArea += 0.5 * double(n.y);
        }
    }
    EXPECT_NEAR(capArea, 3.0, 1e-6);
}

TEST(Extrusion, CreaseAngleSmoothsTheSides) {
    ExtrusionFields f;
    f.crossSection.clear();
    for (int i = 0; i <= 16; ++i) {
        double a = 2 * 3.14159265358979 * (i % 16) / 16;
        f.crossSection.emplace_back(float(std::cos(a)), float(-std::sin(a)));
    }
    Mesh flat = vrml::extrusionMesh(f);
    f.creaseAngleRadians = 0.5f;
    Mesh smooth = vrml::extrusionMesh(f);
    EXPECT_EQ(flat.positions.size(), flat.indices.size()); // creaseAngle 0: every facet alone
    // Smooth: the side shares a vertex per ring point; the caps stay sharp (2 x 16 + 2 x 16).
    EXPECT_EQ(smooth.positions.size(), 64u);
}

TEST(Extrusion, NothingForTooFewPointsOrNonFinitePoints) {
    ExtrusionFields f;
    f.spine = {{0, 0, 0}};
    EXPECT_TRUE(vrml::extrusionMesh(f).indices.empty());
    f = {};
    f.crossSection = {{1, 1}};
    EXPECT_TRUE(vrml::extrusionMesh(f).indices.empty());
    f = {};
    f.scale = {{3e38f, 3e38f}, {3e38f, 3e38f}};
    f.spine = {{3e38f, 0, 0}, {3e38f, 1, 0}};
    EXPECT_TRUE(vrml::extrusionPolygons(f).points.empty());
}

// --- texture coordinates (6.18.1) --------------------------------------------------------------

using TexCoordSet = std::set<std::pair<float, float>>;

// The texture coordinates of the mesh's vertices at position p (exactly).
TexCoordSet texcoordsAt(const Mesh& m, glm::vec3 p) {
    TexCoordSet out;
    for (std::size_t i = 0; i < m.positions.size(); ++i)
        if (m.positions[i] == p) out.emplace(m.texcoords[i].x, m.texcoords[i].y);
    return out;
}

// The texture coordinate of every coordIndex entry of point `point` in faces [first, last).
TexCoordSet polygonTexcoordsOf(const vrml::ExtrusionPolygons& p, double point,
                               std::size_t first = 0, std::size_t last = SIZE_MAX) {
    TexCoordSet out;
    for (std::size_t i = first; i < std::min(last, p.coordIndex.size()); ++i)
        if (p.coordIndex[i] == point) out.emplace(p.texCoords[i].x, p.texCoords[i].y);
    return out;
}

TEST(ExtrusionTexCoords, OpenExtrusionRunsByAccumulatedLength) {
    ExtrusionFields f;
    // crossSection segments 3 and 1: s = 0, 3/4, 1; spine segments 1 and 3: t = 0, 1/4, 1.
    f.crossSection = {{0, 0}, {3, 0}, {3, 1}};
    f.spine = {{0, 0, 0}, {0, 1, 0}, {0, 4, 0}};
    vrml::ExtrusionPolygons p = vrml::extrusionPolygons(f, true);
    ASSERT_EQ(p.texCoords.size(), p.coordIndex.size());
    const std::size_t sideEntries = 2 * 2 * 5;
    // Side point (j, k) at j * 3 + k.
    EXPECT_EQ(polygonTexcoordsOf(p, 0, 0, sideEntries), (TexCoordSet{{0, 0}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 1, 0, sideEntries), (TexCoordSet{{0.75f, 0}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 2, 0, sideEntries), (TexCoordSet{{1, 0}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 4, 0, sideEntries), (TexCoordSet{{0.75f, 0.25f}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 6, 0, sideEntries), (TexCoordSet{{0, 1}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 8, 0, sideEntries), (TexCoordSet{{1, 1}}));
    // The face ends carry (0, 0).
    for (std::size_t i = 0; i < p.coordIndex.size(); ++i)
        if (p.coordIndex[i] < 0) {
            EXPECT_EQ(p.texCoords[i], glm::vec2(0)) << i;
        }
    // The open outline is still capped; its box is 3 x 1, so d = 3: (3, 1) -> (1, 1/3).
    EXPECT_EQ(polygonTexcoordsOf(p, 8, sideEntries), (TexCoordSet{{1, float(1.0 / 3.0)}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 1, sideEntries), (TexCoordSet{{1, 0}}));
    // The mesh: side and cap vertices apart (their coordinates differ), flat facets.
    Mesh m = vrml::extrusionMesh(f, true);
    checkMesh(m);
    ASSERT_EQ(m.texcoords.size(), m.positions.size());
    EXPECT_EQ(texcoordsAt(m, {3, 0, 0}), (TexCoordSet{{0.75f, 0}, {1, 0}}));
    EXPECT_EQ(texcoordsAt(m, {3, 1, 1}), (TexCoordSet{{1, 0.25f}}));
    EXPECT_EQ(texcoordsAt(m, {3, 4, 1}), (TexCoordSet{{1, 1}, {1, float(1.0 / 3.0)}}));
    // ccw FALSE turns the faces, not the mapping.
    f.ccw = false;
    Mesh turned = vrml::extrusionMesh(f, true);
    for (glm::vec3 q : {glm::vec3(3, 0, 0), glm::vec3(3, 1, 1), glm::vec3(3, 4, 1)})
        EXPECT_EQ(texcoordsAt(turned, q), texcoordsAt(m, q));
}

TEST(ExtrusionTexCoords, ClosedCrossSectionHasASeamAndStaysSmooth) {
    ExtrusionFields f; // the default unit square: segments of 2, s = 0, 1/4, 1/2, 3/4, 1
    Mesh m = vrml::extrusionMesh(f, true);
    checkMesh(m);
    // (1, 0, 1) is the first and the closing point: s 0 and 1, and the begin cap's corner.
    EXPECT_EQ(texcoordsAt(m, {1, 0, 1}), (TexCoordSet{{0, 0}, {1, 0}, {1, 1}}));
    EXPECT_EQ(texcoordsAt(m, {1, 0, -1}), (TexCoordSet{{0.25f, 0}, {1, 0}}));
    EXPECT_EQ(texcoordsAt(m, {-1, 1, -1}), (TexCoordSet{{0.5f, 1}, {0, 0}}));
    EXPECT_EQ(texcoordsAt(m, {-1, 1, 1}), (TexCoordSet{{0.75f, 1}, {0, 1}}));

    // A smooth round tube: the seam doubles its column of side vertices, with one normal.
    f.crossSection.clear();
    for (int i = 0; i <= 16; ++i) {
        double a = 2 * 3.14159265358979 * (i % 16) / 16;
        f.crossSection.emplace_back(float(std::cos(a)), float(-std::sin(a)));
    }
    f.creaseAngleRadians = 0.5f;
    Mesh tube = vrml::extrusionMesh(f, true);
    checkMesh(tube);
    EXPECT_EQ(tube.positions.size(), 64u + 2u); // untextured: 64 (test above)
    for (float y : {0.0f, 1.0f}) {
        std::vector<std::size_t> seam;
        for (std::size_t i = 0; i < tube.positions.size(); ++i)
            if (tube.positions[i] == glm::vec3(1, y, 0) &&
                std::abs(tube.normals[i].y) < 0.5f) // side, not cap
                seam.push_back(i);
        ASSERT_EQ(seam.size(), 2u);
        EXPECT_EQ(tube.texcoords[seam[0]].x + tube.texcoords[seam[1]].x, 1.0f);
        EXPECT_EQ(tube.texcoords[seam[0]].y, y);
        EXPECT_EQ(tube.normals[seam[0]], tube.normals[seam[1]]);
        EXPECT_NEAR(tube.normals[seam[0]].x, 1.0f, 1e-6f);
    }
}

TEST(ExtrusionTexCoords, ClosedSpineHasASeamAndRunsZeroToOne) {
    ExtrusionFields f;
    // A square ring, segments of 2: t = 0, 1/4, 1/2, 3/4, 1 (the closing point).
    f.spine = {{1, 0, 1}, {1, 0, -1}, {-1, 0, -1}, {-1, 0, 1}, {1, 0, 1}};
    f.crossSection = {
        {0.25f, 0.25f}, {0.25f, -0.25f}, {-0.25f, -0.25f}, {-0.25f, 0.25f}, {0.25f, 0.25f}};
    f.beginCap = f.endCap = false;
    vrml::ExtrusionPolygons p = vrml::extrusionPolygons(f, true);
    ASSERT_EQ(p.points.size(), 25u);
    EXPECT_EQ(p.points[20], p.points[0]);
    EXPECT_EQ(polygonTexcoordsOf(p, 0), (TexCoordSet{{0, 0}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 5 + 1), (TexCoordSet{{0.25f, 0.25f}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 10 + 2), (TexCoordSet{{0.5f, 0.5f}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 15 + 3), (TexCoordSet{{0.75f, 0.75f}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 20 + 4), (TexCoordSet{{1, 1}}));
    Mesh m = vrml::extrusionMesh(f, true);
    checkMesh(m);
    // Where both seams meet, four vertices; on the spine's seam, t 0 and 1.
    EXPECT_EQ(texcoordsAt(m, p.points[0]), (TexCoordSet{{0, 0}, {1, 0}, {0, 1}, {1, 1}}));
    EXPECT_EQ(texcoordsAt(m, p.points[2]), (TexCoordSet{{0.5f, 0}, {0.5f, 1}}));

    // A smooth torus: (n + 1)^2 vertices instead of n^2, normals still smooth at the seams.
    f.spine.clear();
    f.crossSection.clear();
    const int n = 12;
    for (int i = 0; i <= n; ++i) {
        double a = 2 * 3.14159265358979 * (i % n) / n;
        f.spine.emplace_back(float(2 * std::cos(a)), 0.0f, float(-2 * std::sin(a)));
        f.crossSection.emplace_back(float(0.5 * std::cos(a)), float(-0.5 * std::sin(a)));
    }
    f.creaseAngleRadians = 1.0f;
    Mesh torus = vrml::extrusionMesh(f, true);
    checkMesh(torus);
    EXPECT_EQ(torus.positions.size(), std::size_t((n + 1) * (n + 1)));
    const glm::vec3 corner = vrml::extrusionPolygons(f).points[0];
    std::vector<std::size_t> at;
    for (std::size_t i = 0; i < torus.positions.size(); ++i)
        if (torus.positions[i] == corner) at.push_back(i);
    ASSERT_EQ(at.size(), 4u);
    for (std::size_t i : at) EXPECT_EQ(torus.normals[i], torus.normals[at[0]]);
    EXPECT_EQ(texcoordsAt(torus, corner), (TexCoordSet{{0, 0}, {1, 0}, {0, 1}, {1, 1}}));
}

TEST(ExtrusionTexCoords, CapsScaleTheBoundingBoxUniformly) {
    ExtrusionFields f;
    // Box x [1, 5], z [0, 2]: translated to 0, scaled by the larger side 4.
    f.crossSection = {{5, 2}, {5, 0}, {1, 0}, {1, 2}, {5, 2}};
    vrml::ExtrusionPolygons p = vrml::extrusionPolygons(f, true);
    const std::size_t caps = 4 * 5; // the cap entries start after the side's
    ASSERT_EQ(p.coordIndex.size(), caps + 2 * 5);
    std::vector<double> wantIndex{3, 2, 1, 0, -1, 5, 6, 7, 8, -1};
    EXPECT_EQ(std::vector<double>(p.coordIndex.begin() + caps, p.coordIndex.end()), wantIndex);
    std::vector<glm::vec2> want{{0, 0.5f}, {0, 0}, {1, 0}, {1, 0.5f}, {0, 0},
                                {1, 0.5f}, {1, 0}, {0, 0}, {0, 0.5f}, {0, 0}};
    EXPECT_EQ(std::vector<glm::vec2>(p.texCoords.begin() + caps, p.texCoords.end()), want);
    // Both caps alike, whatever the scale along the spine (the crossSection's own box).
    f.scale = {{1, 1}, {3, 0.5f}};
    p = vrml::extrusionPolygons(f, true);
    EXPECT_EQ(std::vector<glm::vec2>(p.texCoords.begin() + caps, p.texCoords.end()), want);
    Mesh m = vrml::extrusionMesh(f, true);
    checkMesh(m);
    EXPECT_EQ(texcoordsAt(m, {1, 0, 0}), (TexCoordSet{{0.5f, 0}, {0, 0}}));
    EXPECT_EQ(texcoordsAt(m, {15, 1, 1}), (TexCoordSet{{0, 1}, {1, 1}, {1, 0.5f}}));
    EXPECT_EQ(texcoordsAt(m, {3, 1, 1}), (TexCoordSet{{float(8.0 / 12.0), 1}, {0, 0.5f}}));
    // A taller box: d is its z side.
    f.crossSection = {{1, 8}, {1, 0}, {-1, 0}, {-1, 8}, {1, 8}};
    p = vrml::extrusionPolygons(f, true);
    EXPECT_EQ(polygonTexcoordsOf(p, 0, caps), (TexCoordSet{{0.25f, 1}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 2, caps), (TexCoordSet{{0, 0}}));
}

TEST(ExtrusionTexCoords, ZeroLengthsFallBackToTheIndexFraction) {
    ExtrusionFields f;
    f.spine = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    f.crossSection = {{1, 1}, {1, 1}, {1, 1}, {1, 1}, {1, 1}};
    vrml::ExtrusionPolygons p = vrml::extrusionPolygons(f, true);
    ASSERT_EQ(p.points.size(), 15u);
    const std::size_t sideEntries = 2 * 4 * 5;
    EXPECT_EQ(polygonTexcoordsOf(p, 0, 0, sideEntries), (TexCoordSet{{0, 0}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 5 + 2, 0, sideEntries), (TexCoordSet{{0.5f, 0.5f}}));
    EXPECT_EQ(polygonTexcoordsOf(p, 10 + 4, 0, sideEntries), (TexCoordSet{{1, 1}}));
    // A cap of one point repeated: a zero box, (0, 0).
    ASSERT_GT(p.coordIndex.size(), sideEntries);
    EXPECT_EQ(polygonTexcoordsOf(p, 0, sideEntries), (TexCoordSet{{0, 0}}));
    checkMesh(vrml::extrusionMesh(f, true));
}

TEST(ExtrusionTexCoords, UntexturedCarriesNone) {
    ExtrusionFields f;
    EXPECT_TRUE(vrml::extrusionPolygons(f).texCoords.empty());
    Mesh m = vrml::extrusionMesh(f);
    EXPECT_TRUE(m.texcoords.empty());
    EXPECT_EQ(m.positions.size(), 36u); // flat: 12 triangles alone
    EXPECT_EQ(vrml::extrusionMesh(f, true).positions.size(), 36u);
}

TEST(ExtrusionReader, FieldsDefaultsAndSolid) {
    Scene s = read("Shape { geometry Extrusion { } }\n"
                   "Shape { geometry Extrusion { solid FALSE spine [0 0 0, 0 0 2] "
                   "crossSection [1 1, 1 -1, -1 -1, -1 1, 1 1] scale 0.5 0.5 "
                   "orientation 0 0 1 0 beginCap FALSE endCap FALSE ccw FALSE convex FALSE "
                   "creaseAngle 0 } }\n");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.shapes.size(), 2u);
    EXPECT_TRUE(s.shapes[0].solid);
    EXPECT_FALSE(s.shapes[1].solid);
    const Mesh& cube = s.meshes[s.shapes[0].mesh];
    EXPECT_EQ(cube.triangleCount(), 12u);
    const Mesh& tube = s.meshes[s.shapes[1].mesh];
    EXPECT_EQ(tube.triangleCount(), 8u);
    Bounds b;
    for (glm::vec3 p : tube.positions) b.extend(p);
    // Spine along +Z: the SCP's Z is -Y, so the cross-section's z goes to -y.
    EXPECT_EQ(b.min, glm::vec3(-0.5f, -0.5f, 0));
    EXPECT_EQ(b.max, glm::vec3(0.5f, 0.5f, 2));
}

TEST(ExtrusionReader, WarningsForBadFieldSizes) {
    Scene s = read("Shape { geometry Extrusion { spine [0 0 0] } }\n");
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_EQ(s.warnings[0], "e.wrl:2:18: warning: Extrusion needs 2 or more spine and "
                             "crossSection points, has 1 and 5: not drawn");
    EXPECT_TRUE(s.shapes.empty());

    s = read("Shape { geometry Extrusion { spine [0 0 0, 0 1 0, 0 2 0]\n"
             "  scale [1 1, 2 2] orientation [0 0 1 0, 0 0 1 1, 0 1 0 1, 1 0 0 1]\n"
             "  crossSection [1 1, 1 -1, -1 -1, -1] } }\n");
    EXPECT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(allWarnings(s),
              "e.wrl:4:16: warning: crossSection of Extrusion has 7 numbers, not a multiple of "
              "2: the last incomplete value ignored\n"
              "e.wrl:3:9: warning: scale of Extrusion has 2 values for 3 spine points: the last "
              "one used for the points it lacks\n"
              "e.wrl:3:32: warning: orientation of Extrusion has 4 values for 3 spine points: "
              "the last one used for the points it lacks\n");

    s = read("Shape { geometry Extrusion { scale [] orientation [] } }\n");
    EXPECT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(allWarnings(s), "e.wrl:2:36: warning: Extrusion scale and orientation need a "
                              "value: default used\n");

    s = read("Shape { geometry Extrusion { spine [0 0 0, 0 1 0] scale [1e38 1e38] "
             "crossSection [1e38 1e38, -1e38 1e38] } }\n");
    EXPECT_TRUE(s.shapes.empty());
    EXPECT_EQ(allWarnings(s), "e.wrl:2:18: warning: Extrusion point not finite (spine, "
                              "crossSection or scale too large): not drawn\n");
}

TEST(ExtrusionReader, TexturedExtrusionHasTexCoordsAndTheTexture) {
    Scene s =
        read("Shape { appearance Appearance { texture PixelTexture { image 1 1 1 0 } "
             "textureTransform TextureTransform { scale 2 2 } } geometry DEF E Extrusion { } }\n"
             "Shape { geometry USE E }\n"
             "Shape { appearance Appearance { material Material { } } geometry USE E }\n");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.shapes.size(), 3u);
    ASSERT_TRUE(s.shapes[0].texture.has_value());
    EXPECT_NE(s.shapes[0].textureTransform, glm::mat4(1.0f));
    const Mesh& textured = s.meshes[s.shapes[0].mesh];
    ASSERT_EQ(textured.texcoords.size(), textured.positions.size());
    EXPECT_EQ(texcoordsAt(textured, {1, 0, 1}), (TexCoordSet{{0, 0}, {1, 0}, {1, 1}}));
    // Untextured uses share one mesh without texture coordinates.
    EXPECT_FALSE(s.shapes[1].texture.has_value());
    EXPECT_FALSE(s.shapes[2].texture.has_value());
    EXPECT_EQ(s.shapes[1].mesh, s.shapes[2].mesh);
    EXPECT_NE(s.shapes[0].mesh, s.shapes[1].mesh);
    EXPECT_TRUE(s.meshes[s.shapes[1].mesh].texcoords.empty());
}

} // namespace
} // namespace facet
