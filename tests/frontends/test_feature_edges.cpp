// Tests of frontends/viewer/feature_edges.h (creases, open and non-manifold edges, matched by
// position across split vertices) and frontends/viewer/display_geometry.h (edge flags from
// Mesh::polygonEdges).
#include "formats/mesh_build.h"
#include "formats/position_welder.h"
#include "frontends/viewer/display_geometry.h"
#include "frontends/viewer/feature_edges.h"
#include "frontends/viewer/load_model.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>
#include <set>

namespace facet {
namespace {

// A display mesh of the unit cube's 12 triangles, built as the readers build (welded, then
// buildDisplayMesh), dropping the faces whose number is in `without`.
Mesh cube(float creaseAngle, std::set<int> without = {}) {
    const glm::vec3 p[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                            {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {2, 3, 7, 6}, {1, 2, 6, 5}, {3, 0, 4, 7}};
    PositionWelder welder;
    std::vector<std::uint32_t> indices;
    for (int f = 0; f < 6; ++f) {
        if (without.count(f)) continue;
        const int* q = quads[f];
        for (int k : {q[0], q[1], q[2], q[0], q[2], q[3]}) indices.push_back(welder.add(p[k]));
    }
    MeshBuildInput in;
    in.positions = welder.positions;
    in.indices = indices;
    in.creaseAngleDegrees = creaseAngle;
    return buildDisplayMesh(in);
}

// The edge's two ends as a sorted pair of positions.
std::set<std::pair<std::array<float, 3>, std::array<float, 3>>> edgeSet(const FeatureEdges& e) {
    std::set<std::pair<std::array<float, 3>, std::array<float, 3>>> out;
    for (std::size_t i = 0; i < e.edgeCount(); ++i) {
        const glm::vec3 a = e.positions[e.segments[2 * i]], b = e.positions[e.segments[2 * i + 1]];
        std::array<float, 3> x{a.x, a.y, a.z}, y{b.x, b.y, b.z};
        out.insert(x < y ? std::pair{x, y} : std::pair{y, x});
    }
    return out;
}

TEST(FeatureEdges, CubeHasItsTwelveEdgesAndNoDiagonals) {
    for (float crease : {0.0f, 60.0f, 180.0f}) { // flat split vertices, split at creases, smooth
        const Mesh mesh = cube(crease);
        if (crease == 0.0f) {
            EXPECT_EQ(mesh.positions.size(), 36u); // 3 per triangle
        }
        const FeatureEdges edges = featureEdges(mesh, 30.0f);
        EXPECT_EQ(edges.edgeCount(), 12u) << crease;
        EXPECT_EQ(edgeSet(edges).size(), 12u);
        for (std::size_t i = 0; i < edges.edgeCount(); ++i) {
            // A cube edge changes one coordinate; a face diagonal two.
            const glm::vec3 d =
                edges.positions[edges.segments[2 * i]] - edges.positions[edges.segments[2 * i + 1]];
            EXPECT_EQ(int(d.x != 0) + int(d.y != 0) + int(d.z != 0), 1);
        }
    }
    // Above 90 degrees no cube edge is a crease.
    EXPECT_EQ(featureEdges(cube(60.0f), 95.0f).edgeCount(), 0u);
}

TEST(FeatureEdges, OpenBoxShowsItsBoundary) {
    const Mesh mesh = cube(60.0f, {1}); // no top face (z = 1)
    const FeatureEdges edges = featureEdges(mesh, 30.0f);
    EXPECT_EQ(edges.edgeCount(), 12u); // 8 creases + 4 open edges around the top
    std::size_t top = 0;
    for (std::size_t i = 0; i < edges.edgeCount(); ++i)
        top += edges.positions[edges.segments[2 * i]].z == 1 &&
               edges.positions[edges.segments[2 * i + 1]].z == 1;
    EXPECT_EQ(top, 4u);
    // Only boundary: a single face has its 4 edges, not its diagonal, whatever the angle.
    const Mesh face = cube(60.0f, {1, 2, 3, 4, 5});
    EXPECT_EQ(featureEdges(face, 30.0f).edgeCount(), 4u);
    EXPECT_EQ(featureEdges(face, 179.0f).edgeCount(), 4u);
}

TEST(FeatureEdges, SmoothSphereHasNone) {
    // An octahedron subdivided three times onto the unit sphere: neighbours differ by ~10
    // degrees, and the mesh is closed.
    std::vector<glm::vec3> tris = {{1, 0, 0},  {0, 1, 0},  {0, 0, 1},  {0, 1, 0},  {-1, 0, 0},
                                   {0, 0, 1},  {-1, 0, 0}, {0, -1, 0}, {0, 0, 1},  {0, -1, 0},
                                   {1, 0, 0},  {0, 0, 1},  {0, 1, 0},  {1, 0, 0},  {0, 0, -1},
                                   {-1, 0, 0}, {0, 1, 0},  {0, 0, -1}, {0, -1, 0}, {-1, 0, 0},
                                   {0, 0, -1}, {1, 0, 0},  {0, -1, 0}, {0, 0, -1}};
    for (int level = 0; level < 3; ++level) {
        std::vector<glm::vec3> next;
        for (std::size_t t = 0; t < tris.size(); t += 3) {
            const glm::vec3 a = tris[t], b = tris[t + 1], c = tris[t + 2];
            const glm::vec3 ab = glm::normalize(a + b), bc = glm::normalize(b + c),
                            ca = glm::normalize(c + a);
            next.insert(next.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
        }
        tris = next;
    }
    PositionWelder welder;
    std::vector<std::uint32_t> indices;
    for (const glm::vec3& p : tris) indices.push_back(welder.add(p));
    MeshBuildInput in;
    in.positions = welder.positions;
    in.indices = indices;
    const Mesh sphere = buildDisplayMesh(in);
    ASSERT_EQ(sphere.triangleCount(), 512u);
    EXPECT_EQ(featureEdges(sphere, 30.0f).edgeCount(), 0u);
    // At 1 degree nearly all of its 768 edges are creases (the test can fail).
    EXPECT_GT(featureEdges(sphere, 1.0f).edgeCount(), 700u);
}

TEST(FeatureEdges, NonManifoldAndDegenerate) {
    // Three triangles on one edge: a feature; a zero-area triangle takes no part.
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {2, 0, 0}};
    m.normals.assign(m.positions.size(), {0, 0, 1});
    m.indices = {0, 1, 2, 1, 0, 3, 0, 1, 4, 0, 1, 5};
    const auto edges = edgeSet(featureEdges(m, 30.0f));
    EXPECT_TRUE(edges.count({{0, 0, 0}, {1, 0, 0}}));
    EXPECT_EQ(edges.size(), 7u); // the shared edge and the 6 open ones of the three triangles
}

TEST(DisplayGeometry, VrmlPolygonsCarryEdgeFlagsWithoutDiagonals) {
    const Scene scene =
        loadModel(std::string(FACET_TEST_DATA_DIR) + "/vrml/polygons_v2.wrl", ModelOptions{});
    ASSERT_EQ(scene.meshes.size(), 3u);
    // The box: six quads as fans (0 1 2, 0 2 3): the last edge of the first triangle and the
    // first edge of the second are the diagonal.
    const Mesh& box = scene.meshes[0];
    ASSERT_EQ(box.polygonEdges.size(), 12u);
    for (std::size_t t = 0; t < 12; ++t) EXPECT_EQ(box.polygonEdges[t], t % 2 ? 0b110 : 0b011);
    std::size_t boundary = 0, diagonals = 0;
    for (const Mesh& mesh : scene.meshes)
        for (std::uint8_t bits : mesh.polygonEdges)
            for (int k = 0; k < 3; ++k) ((bits >> k) & 1 ? boundary : diagonals) += 1;
    // Edges drawn per face: box 6 * 4, prism 2 * 6 + 6 * 4, L 6; diagonals: box 6, prism
    // 2 * 3 + 6, L 3, each counted from both of its triangles.
    EXPECT_EQ(boundary, 24u + 36u + 6u);
    EXPECT_EQ(diagonals, 2u * (6u + 12u + 3u));

    const EdgeFlagMesh flagged = edgeFlagMesh(box);
    ASSERT_EQ(flagged.positions.size(), 36u);
    ASSERT_EQ(flagged.edgeFlags.size(), 36u);
    for (std::size_t c = 0; c < 36; ++c) {
        EXPECT_EQ(flagged.positions[c], box.positions[box.indices[c]]);
        EXPECT_EQ(flagged.indices[c], c);
        EXPECT_EQ(flagged.edgeFlags[c], (box.polygonEdges[c / 3] >> (c % 3)) & 1u);
    }
    // A mesh of triangles only has no flags and no copy.
    EXPECT_TRUE(edgeFlagMesh(cube(60.0f)).positions.empty());
}

// VRML97 Box and VRML 1.0 Cube: six quad faces, so a wireframe shows 12 edges, no diagonals.
TEST(DisplayGeometry, BoxAndCubeFacesAreQuads) {
    const std::string v2 = test::scratchPath("frontends_display", "box_v2.wrl");
    test::writeText(v2, "#VRML V2.0 utf8\nShape { geometry Box { size 2 3 4 } }\n");
    const std::string v1 = test::scratchPath("frontends_display", "cube_v1.wrl");
    test::writeText(v1, "#VRML V1.0 ascii\nSeparator { Cube { width 2 height 3 depth 4 } }\n");
    for (const std::string& path : {v2, v1}) {
        SCOPED_TRACE(path);
        const Scene scene = loadModel(path, ModelOptions{});
        ASSERT_EQ(scene.meshes.size(), 1u);
        const Mesh& box = scene.meshes[0];
        ASSERT_EQ(box.triangleCount(), 12u);
        ASSERT_EQ(box.polygonEdges.size(), 12u);
        const auto& p = box.positions;
        const auto& i = box.indices;
        for (std::size_t t = 0; t < 12; t += 2) {
            EXPECT_EQ(box.polygonEdges[t], 0b011);
            EXPECT_EQ(box.polygonEdges[t + 1], 0b110);
            // The cleared edges (2 -> 0 of the first, 0 -> 1 of the second) are one diagonal.
            EXPECT_EQ(p[i[3 * t + 2]], p[i[3 * t + 4]]);
            EXPECT_EQ(p[i[3 * t]], p[i[3 * t + 3]]);
        }
        int drawn = 0;
        for (std::uint8_t bits : box.polygonEdges)
            for (int k = 0; k < 3; ++k) drawn += (bits >> k) & 1;
        EXPECT_EQ(drawn, 24); // 12 edges, each from both of its faces
    }
}

TEST(DisplayGeometry, ElevationGridCellsAreQuads) {
    const std::string path = test::scratchPath("frontends_display", "grid_v2.wrl");
    test::writeText(path, "#VRML V2.0 utf8\nShape { geometry ElevationGrid { xDimension 3 "
                          "zDimension 2 height [ 0 1 0, 0 0.5 0 ] } }\n");
    const Scene scene = loadModel(path, ModelOptions{});
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& grid = scene.meshes[0];
    ASSERT_EQ(grid.triangleCount(), 4u);
    EXPECT_EQ(grid.polygonEdges, (std::vector<std::uint8_t>{0b011, 0b110, 0b011, 0b110}));
    // The diagonal of cell 0 is the edge corner 2 -> 0 of its first triangle and 0 -> 1 of its
    // second, the same two positions.
    const auto& p = grid.positions;
    const auto& i = grid.indices;
    EXPECT_EQ(p[i[0]], p[i[3]]);
    EXPECT_EQ(p[i[2]], p[i[4]]);
}

TEST(DisplayGeometry, PreparedOnlyForTheModesThatNeedThem) {
    Scene scene;
    scene.meshes.push_back(cube(60.0f));
    DisplayGeometry g;
    DisplayMode mode;
    prepareDisplayGeometry(g, scene, mode);
    EXPECT_FALSE(g.edgeFlagMeshesReady || g.featureEdgesReady);
    mode.style = DisplayStyle::SolidEdges;
    prepareDisplayGeometry(g, scene, mode);
    ASSERT_TRUE(g.featureEdgesReady);
    EXPECT_FALSE(g.edgeFlagMeshesReady);
    EXPECT_EQ(g.featureEdges[0].edgeCount(), 12u);
    mode.style = DisplayStyle::Wireframe;
    prepareDisplayGeometry(g, scene, mode);
    EXPECT_TRUE(g.edgeFlagMeshesReady);
    EXPECT_EQ(g.edgeFlagMeshes.size(), 1u);
}

} // namespace
} // namespace facet
