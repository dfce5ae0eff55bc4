// tests/formats/test_scene_view.cpp: the view-dependent step (formats/scene_view.h) and what
// the readers store for it: Billboard turning, LOD levels by distance, viewer-independent
// bounds; Collision and Anchor children; DirectionalLight scoping (VRML97) and VRML 1.0
// lights as traversal state, through groups and Inline.
#include "formats/scene_view.h"
#include "formats/vrml/vrml.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

namespace facet {
namespace {

Scene read(const std::string& text, const std::string& name = "v.wrl") {
    return readVrml({reinterpret_cast<const std::byte*>(text.data()), text.size()}, name, {});
}

Scene read2(const std::string& body) {
    return read("#VRML V2.0 utf8\n" + body);
}

std::string allWarnings(const Scene& s) {
    std::string out;
    for (const std::string& w : s.warnings) out += w + "\n";
    return out;
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

void expectVec(glm::vec3 got, glm::vec3 want, float tolerance) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tolerance) << "component " << i;
}

SceneViewer eyeAt(glm::vec3 position, glm::vec3 target = glm::vec3(0)) {
    SceneViewer v;
    v.position = position;
    v.viewDirection = glm::normalize(target - position);
    glm::vec3 up = glm::vec3(0, 1, 0) - v.viewDirection * v.viewDirection.y;
    v.up = glm::length(up) > 0 ? glm::normalize(up) : glm::vec3(0, 0, -1);
    return v;
}

std::vector<bool> drawnOf(const std::vector<ShapeView>& views) {
    std::vector<bool> out;
    for (const ShapeView& v : views) out.push_back(v.drawn);
    return out;
}

TEST(SceneView, LodLevelByRange) {
    SceneViewNode lod;
    lod.kind = SceneViewNode::Kind::Lod;
    lod.range = {10, 20};
    lod.levels = 3;
    EXPECT_EQ(lodLevel(lod, 0), 0u);
    EXPECT_EQ(lodLevel(lod, 9.99f), 0u);
    EXPECT_EQ(lodLevel(lod, 10), 1u);
    EXPECT_EQ(lodLevel(lod, 19), 1u);
    EXPECT_EQ(lodLevel(lod, 20), 2u);
    EXPECT_EQ(lodLevel(lod, 1e9f), 2u);
    lod.levels = 2; // fewer levels than ranges + 1: the last one goes on
    EXPECT_EQ(lodLevel(lod, 25), 1u);
    lod.range.clear(); // the browser's choice: the first
    EXPECT_EQ(lodLevel(lod, 25), 0u);
}

TEST(SceneView, BillboardRotationAboutAnAxisAndScreenAligned) {
    // About +Y: +Z turns towards the eye's side.
    glm::mat4 r = billboardRotation({0, 1, 0}, {10, 3, 0}, {-1, 0, 0}, {0, 1, 0});
    expectVec(apply(r, {0, 0, 1}), {1, 0, 0}, 1e-6f);
    expectVec(apply(r, {0, 1, 0}), {0, 1, 0}, 1e-6f);
    r = billboardRotation({0, 2, 0}, {-1, 0, -1}, {1, 0, 1}, {0, 1, 0});
    const float h = float(1 / std::sqrt(2.0));
    expectVec(apply(r, {0, 0, 1}), {-h, 0, -h}, 1e-6f);
    // Undefined: the eye on the axis, or the axis along Z: no rotation.
    EXPECT_EQ(billboardRotation({0, 1, 0}, {0, 5, 0}, {0, -1, 0}, {0, 0, -1}), glm::mat4(1.0f));
    EXPECT_EQ(billboardRotation({0, 0, 1}, {5, 0, 0}, {-1, 0, 0}, {0, 1, 0}), glm::mat4(1.0f));
    // 0 0 0: the viewer's axes, whatever the eye position.
    EXPECT_EQ(billboardRotation({0, 0, 0}, {3, 0, 10}, {0, 0, -1}, {0, 1, 0}), glm::mat4(1.0f));
    r = billboardRotation({0, 0, 0}, {10, 0, 0}, {-1, 0, 0}, {0, 0, 1});
    expectVec(apply(r, {0, 0, 1}), {1, 0, 0}, 1e-6f);
    expectVec(apply(r, {0, 1, 0}), {0, 0, 1}, 1e-6f);
    expectVec(apply(r, {1, 0, 0}), {0, 1, 0}, 1e-6f);
}

TEST(SceneView, BillboardTurnsItsChildrenForTheViewer) {
    Scene s = read2("Transform { translation 5 0 0 children Billboard { children\n"
                    "  Transform { translation 0 0 1 children Shape { geometry Box {} } } } }\n");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.viewNodes.size(), 1u);
    EXPECT_EQ(s.viewNodes[0].kind, SceneViewNode::Kind::Billboard);
    EXPECT_EQ(s.viewNodes[0].axisOfRotation, glm::vec3(0, 1, 0));
    ASSERT_EQ(s.shapes.size(), 1u);
    EXPECT_EQ(s.shapes[0].viewNode, 0u);
    // Without a viewer: unrotated.
    EXPECT_EQ(apply(s.shapes[0].transform, glm::vec3(0)), glm::vec3(5, 0, 1));
    EXPECT_EQ(apply(resolveView(s, std::nullopt)[0].transform, glm::vec3(0)), glm::vec3(5, 0, 1));
    // An eye at +X of the Billboard turns its +Z (where the box sits) towards +X.
    std::vector<ShapeView> v = resolveView(s, eyeAt({20, 0, 0}));
    ASSERT_EQ(v.size(), 1u);
    EXPECT_TRUE(v[0].drawn);
    expectVec(apply(v[0].transform, glm::vec3(0)), {6, 0, 0}, 1e-5f);
    v = resolveView(s, eyeAt({5, 0, -7}));
    expectVec(apply(v[0].transform, glm::vec3(0)), {5, 0, -1}, 1e-5f);
}

TEST(SceneView, LodShowsOneLevelByDistanceInItsOwnCoordinates) {
    Scene s =
        read2("Transform { scale 2 2 2 children LOD { range [10] center 1 0 0 level [\n"
              "  Shape { geometry Box {} }\n"
              "  Group { children [ Shape { geometry Sphere {} } Shape { geometry Box {} } ] }\n"
              "] } }\n");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.viewNodes.size(), 1u);
    EXPECT_EQ(s.viewNodes[0].levels, 2u);
    EXPECT_EQ(s.viewNodes[0].center, glm::vec3(1, 0, 0));
    ASSERT_EQ(s.shapes.size(), 3u);
    EXPECT_EQ(s.shapes[0].viewLevel, 0u);
    EXPECT_EQ(s.shapes[1].viewLevel, 1u);
    EXPECT_EQ(s.shapes[2].viewLevel, 1u);
    // Without a viewer: the first level; the count follows.
    EXPECT_EQ(drawnOf(resolveView(s, std::nullopt)), (std::vector<bool>{true, false, false}));
    EXPECT_EQ(s.triangleCount(), 12u);
    // The eye at world (2, 0, 19) is local (1, 0, 9.5): 9.5 from the centre, level 0; at
    // world (2, 0, 21) it is 10.5 away: level 1.
    EXPECT_EQ(drawnOf(resolveView(s, eyeAt({2, 0, 19}))), (std::vector<bool>{true, false, false}));
    EXPECT_EQ(drawnOf(resolveView(s, eyeAt({2, 0, 21}))), (std::vector<bool>{false, true, true}));
    // Every level counts for the viewer-independent bounds.
    Bounds b = sceneBounds(s);
    EXPECT_EQ(b.min, glm::vec3(-2, -2, -2));
    EXPECT_EQ(b.max, glm::vec3(2, 2, 2));
}

TEST(SceneView, NestedLodAndBillboardLevels) {
    Scene s = read2("LOD { range [5] level [\n"
                    "  Billboard { children LOD { range [2] level [\n"
                    "    Shape { geometry Box {} } Shape { geometry Box { size 1 1 1 } } ] } }\n"
                    "  Shape { geometry Sphere {} } ] }\n");
    ASSERT_EQ(s.viewNodes.size(), 3u);
    EXPECT_EQ(s.viewNodes[1].parent, 0u);
    EXPECT_EQ(s.viewNodes[2].parent, 1u);
    EXPECT_EQ(s.viewNodes[2].parentLevel, 0u);
    ASSERT_EQ(s.shapes.size(), 3u);
    EXPECT_EQ(drawnOf(resolveView(s, eyeAt({0, 0, 1}))), (std::vector<bool>{true, false, false}));
    EXPECT_EQ(drawnOf(resolveView(s, eyeAt({0, 0, 3}))), (std::vector<bool>{false, true, false}));
    EXPECT_EQ(drawnOf(resolveView(s, eyeAt({0, 0, 9}))), (std::vector<bool>{false, false, true}));
    EXPECT_TRUE(drawnWithoutViewer(s, s.shapes[0]));
    EXPECT_FALSE(drawnWithoutViewer(s, s.shapes[1]));
    EXPECT_FALSE(drawnWithoutViewer(s, s.shapes[2]));
}

TEST(SceneView, BillboardBoundsAreTheSphereItTurnsIn) {
    Scene s = read2("Transform { translation 10 0 0 scale 1 2 1 children Billboard { children\n"
                    "  Transform { translation 3 0 0 children Shape { geometry Box {} } } } }\n");
    // Farthest corner (4, 1, 1): radius sqrt(18); through scale 1 2 1 an ellipsoid.
    const float r = std::sqrt(18.0f);
    Bounds b = sceneBounds(s);
    expectVec(b.min, {10 - r, -2 * r, -r}, 1e-5f);
    expectVec(b.max, {10 + r, 2 * r, r}, 1e-5f);
    // Whatever the viewer, the turned box stays inside.
    for (glm::vec3 eye : {glm::vec3(30, 0, 0), glm::vec3(10, 0, -30), glm::vec3(-5, 3, 7)}) {
        std::vector<ShapeView> v = resolveView(s, eyeAt(eye, {10, 0, 0}));
        for (glm::vec3 p : s.meshes[0].positions) {
            glm::vec3 q = apply(v[0].transform, p);
            for (int i = 0; i < 3; ++i) {
                EXPECT_GE(q[i], b.min[i] - 1e-5f);
                EXPECT_LE(q[i], b.max[i] + 1e-5f);
            }
        }
    }
}

TEST(SceneView, LodWarnings) {
    Scene s = read2("LOD { range [10 5] level [ Shape { geometry Box {} } ] }\n"
                    "LOD { range [1] level [ Group {} Group {} Group {} ] }\n"
                    "LOD { }\n");
    EXPECT_EQ(allWarnings(s),
              "v.wrl:2:13: warning: LOD range is not increasing: the level shown at some "
              "distances is undefined (levels taken in list order)\n"
              "v.wrl:3:13: warning: LOD has 3 levels for 1 range values: levels past 2 are never "
              "shown\n");
    EXPECT_EQ(s.viewNodes.size(), 2u); // the LOD without levels is not kept
}

TEST(SceneView, CollisionDrawsChildrenNotProxyAnchorDrawsChildren) {
    Scene s = read2("Collision { proxy Shape { geometry Sphere {} } children Shape { geometry Box "
                    "{} } }\n"
                    "Anchor { url \"x.wrl\" children Shape { geometry Box { size 1 1 1 } } }\n");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.shapes.size(), 2u);
    EXPECT_EQ(s.meshes[s.shapes[0].mesh].triangleCount(), 12u);
    EXPECT_EQ(s.meshes[s.shapes[1].mesh].triangleCount(), 12u);
    EXPECT_TRUE(s.viewNodes.empty());
}

TEST(SceneLightScope, DirectionalLightLightsItsGroupWhereverItStands) {
    Scene s = read2("Group { children [\n"
                    "  Shape { geometry Box {} }\n"
                    "  Transform { children Shape { geometry Box {} } }\n"
                    "  DirectionalLight { direction 1 0 0 }\n"
                    "  PointLight {}\n"
                    "] }\n"
                    "Shape { geometry Sphere {} }\n"
                    "DirectionalLight { direction 0 -1 0 }\n");
    ASSERT_EQ(s.lights.size(), 3u);
    // Each group's DirectionalLights are read first: the root's one is the first light.
    EXPECT_EQ(s.lights[0].direction, glm::vec3(0, -1, 0));
    EXPECT_EQ(s.lights[1].direction, glm::vec3(1, 0, 0));
    EXPECT_FALSE(s.lights[0].global);
    EXPECT_FALSE(s.lights[1].global);
    EXPECT_TRUE(s.lights[2].global); // PointLight: everything
    ASSERT_EQ(s.shapes.size(), 3u);
    EXPECT_EQ(s.shapes[0].scopedLights, (std::vector<std::uint32_t>{0, 1}));
    EXPECT_EQ(s.shapes[1].scopedLights, (std::vector<std::uint32_t>{0, 1}));
    EXPECT_EQ(s.shapes[2].scopedLights, (std::vector<std::uint32_t>{0}));
}

TEST(SceneLightScope, InlinedShapesAreLitByTheGroupAroundTheInline) {
    auto dir = std::filesystem::temp_directory_path() / "facet_light_scope";
    std::filesystem::create_directories(dir);
    {
        std::ofstream(dir / "part.wrl") << "#VRML V2.0 utf8\nShape { geometry Box {} }\n";
        std::ofstream(dir / "part1.wrl") << "#VRML V1.0 ascii\nSeparator { Cube {} }\n";
    }
    Scene s = read("#VRML V2.0 utf8\nGroup { children [ DirectionalLight {} "
                   "Inline { url \"part.wrl\" } Inline { url \"part1.wrl\" } ] }\n"
                   "Inline { url \"part.wrl\" }\n",
                   (dir / "main.wrl").string());
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.shapes.size(), 3u);
    EXPECT_EQ(s.shapes[0].scopedLights, (std::vector<std::uint32_t>{0}));
    EXPECT_EQ(s.shapes[1].scopedLights, (std::vector<std::uint32_t>{0}));
    EXPECT_TRUE(s.shapes[2].scopedLights.empty());
    std::filesystem::remove_all(dir);
}

TEST(SceneLightScope, Vrml1LightsLightWhatFollowsInTheirSeparator) {
    Scene s = read("#VRML V1.0 ascii\n"
                   "Separator {\n"
                   "  Cube {}\n"
                   "  DirectionalLight { direction 0 0 1 }\n"
                   "  Cube {}\n"
                   "  Separator { PointLight {} Sphere {} }\n"
                   "  Cone {}\n"
                   "}\n"
                   "Cylinder {}\n"
                   "LOD { range [3] Cube {} Sphere {} }\n");
    EXPECT_TRUE(s.warnings.empty()) << allWarnings(s);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_FALSE(s.lights[0].global);
    EXPECT_FALSE(s.lights[1].global);
    ASSERT_EQ(s.shapes.size(), 7u);
    EXPECT_TRUE(s.shapes[0].scopedLights.empty());
    EXPECT_EQ(s.shapes[1].scopedLights, (std::vector<std::uint32_t>{0}));
    EXPECT_EQ(s.shapes[2].scopedLights, (std::vector<std::uint32_t>{0, 1}));
    EXPECT_EQ(s.shapes[3].scopedLights, (std::vector<std::uint32_t>{0}));
    EXPECT_TRUE(s.shapes[4].scopedLights.empty());
    // VRML 1.0 LOD: each child a level.
    ASSERT_EQ(s.viewNodes.size(), 1u);
    EXPECT_EQ(s.viewNodes[0].range, (std::vector<float>{3}));
    EXPECT_EQ(drawnOf(resolveView(s, eyeAt({0, 0, 2}))),
              (std::vector<bool>{true, true, true, true, true, true, false}));
    EXPECT_EQ(drawnOf(resolveView(s, eyeAt({0, 0, 4}))),
              (std::vector<bool>{true, true, true, true, true, false, true}));
}

} // namespace
} // namespace facet
