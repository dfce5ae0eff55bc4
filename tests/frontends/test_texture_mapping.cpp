// Tests of frontends/viewer/texture_mapping.h and model_texture.h: every mapping formula at
// known points, the GL state planar mapping becomes (through the raster's own texgen), the
// seam and axis rules, and the per-scene resources (which shapes keep their coordinates, what
// is generated, the image's orientation, reuse, errors).
#include "formats/io/image_io.h"
#include "formats/load_error.h"
#include "formats/texture_file.h"
#include "formats/vrml/vrml.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/model_texture.h"
#include "frontends/viewer/scene_draw.h"
#include "frontends/viewer/texture_mapping.h"
#include "raster/varyings.h"
#include "tests/support/test_bounds.h"
#include "tests/support/test_files.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <numbers>
#include <stdexcept>

namespace facet {
namespace {

constexpr double kPi = std::numbers::pi;
const std::string kWood = std::string(FACET_SOURCE_DIR) + "/tests/data/images/wood.png";

using test::box;

TEST(TextureMappingNames, RoundTripInOptionOrder) {
    const std::vector<std::string> expected{"planar-xy", "planar-xz", "planar-yz",
                                            "box",       "cylinder",  "sphere"};
    EXPECT_EQ(textureMappingNames(), expected);
    for (const std::string& name : expected)
        EXPECT_EQ(textureMappingName(*parseTextureMapping(name)), name);
    EXPECT_FALSE(parseTextureMapping("planar").has_value());
    EXPECT_FALSE(parseTextureMapping("Box").has_value());
    // The defaults draw as without the option.
    const ModelTexture none;
    EXPECT_TRUE(none.image.empty());
    EXPECT_FALSE(none.mapping.has_value());
    EXPECT_EQ(none.repeat, 1.0f);
}

TEST(TextureMapping, Atan2DeterministicMatchesLibmAndIsExactOnTheAxes) {
    EXPECT_EQ(atan2Deterministic(0, 0), 0.0);
    EXPECT_EQ(atan2Deterministic(0, 1), 0.0);
    EXPECT_EQ(atan2Deterministic(1, 0), kPi / 2);
    EXPECT_EQ(atan2Deterministic(-1, 0), -kPi / 2);
    EXPECT_EQ(atan2Deterministic(0, -1), kPi);
    EXPECT_NEAR(atan2Deterministic(1, 1), kPi / 4, 2e-16);
    double worst = 0;
    for (int i = -40; i <= 40; ++i)
        for (int j = -40; j <= 40; ++j) {
            const double y = i * 0.37 + 1e-3 * j, x = j * 0.53 - 1e-3 * i;
            worst = std::max(worst, std::fabs(atan2Deterministic(y, x) - std::atan2(y, x)));
        }
    EXPECT_LT(worst, 1e-15);
    EXPECT_LT(std::fabs(atan2Deterministic(1e-300, 1) - 1e-300), 1e-310);
    EXPECT_NEAR(atan2Deterministic(1, 1e-300), kPi / 2, 1e-15);
}

TEST(TextureMapping, DefaultPlanarIsTheTwoLongestAxesTiesXThenYThenZ) {
    EXPECT_EQ(defaultPlanarMapping(box({0, 0, 0}, {4, 2, 1})), TextureMapping::PlanarXY);
    EXPECT_EQ(defaultPlanarMapping(box({0, 0, 0}, {4, 1, 2})), TextureMapping::PlanarXZ);
    EXPECT_EQ(defaultPlanarMapping(box({0, 0, 0}, {1, 4, 2})), TextureMapping::PlanarYZ);
    EXPECT_EQ(defaultPlanarMapping(box({0, 0, 0}, {2, 2, 2})), TextureMapping::PlanarXY);
    EXPECT_EQ(defaultPlanarMapping(box({0, 0, 0}, {2, 1, 2})), TextureMapping::PlanarXZ);
    EXPECT_EQ(defaultPlanarMapping(box({0, 0, 0}, {1, 2, 2})), TextureMapping::PlanarYZ);
    // The sample bracket: 120 x 50 x 50 mm, y wins the tie with z.
    EXPECT_EQ(defaultPlanarMapping(box({-60, -25, 0}, {60, 25, 50})), TextureMapping::PlanarXY);
}

TEST(TextureMapping, PlanarPlanesAreTheBoundingBoxFormula) {
    const Bounds b = box({-1, 2, 0}, {3, 4, 8});
    // planar-xy, K = 2: s = 2 (x + 1) / 4, t = 2 (y - 2) / 2.
    auto xy = planarTexGenPlanes(b, TextureMapping::PlanarXY, 2.0f);
    EXPECT_EQ(xy[0], glm::vec4(0.5f, 0, 0, 0.5f));
    EXPECT_EQ(xy[1], glm::vec4(0, 1.0f, 0, -2.0f));
    auto xz = planarTexGenPlanes(b, TextureMapping::PlanarXZ, 1.0f);
    EXPECT_EQ(xz[0], glm::vec4(0.25f, 0, 0, 0.25f));
    EXPECT_EQ(xz[1], glm::vec4(0, 0, 0.125f, 0));
    auto yz = planarTexGenPlanes(b, TextureMapping::PlanarYZ, 4.0f);
    EXPECT_EQ(yz[0], glm::vec4(0, 2.0f, 0, -4.0f));
    EXPECT_EQ(yz[1], glm::vec4(0, 0, 0.5f, 0));
    // A flat axis maps to 0.
    auto flat = planarTexGenPlanes(box({0, 0, 1}, {2, 2, 1}), TextureMapping::PlanarXZ, 1.0f);
    EXPECT_EQ(flat[1], glm::vec4(0));
    EXPECT_EQ(planarAxes(TextureMapping::PlanarXY), (std::array<int, 2>{0, 1}));
    EXPECT_EQ(planarAxes(TextureMapping::PlanarXZ), (std::array<int, 2>{0, 2}));
    EXPECT_EQ(planarAxes(TextureMapping::PlanarYZ), (std::array<int, 2>{1, 2}));
}

// Planar mapping is GL state: the raster's OBJECT_LINEAR texgen (raster/varyings.h) gives the
// formula's values at the box's corners and centre, also through a shape's transform.
TEST(TextureMapping, PlanarThroughTheRastersTexGenGivesTheFormula) {
    Scene scene;
    scene.format = "vrml2";
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {4, 2, 8}, {2, 1, 4}};
    mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    mesh.indices = {0, 1, 2};
    scene.meshes.push_back(mesh);
    Shape shape;
    shape.transform =
        glm::translate(glm::mat4(1.0f), glm::vec3(-1, 2, 0)); // world (-1,2,0)..(3,4,8)
    scene.shapes.push_back(shape);
    const Bounds bounds = box({-1, 2, 0}, {3, 4, 8});
    ModelTextureResources r;
    prepareModelTexture(r, scene, bounds, {kWood, TextureMapping::PlanarXY, 2.0f}, UpAxis::PosZ);
    ASSERT_EQ(r.shapes.size(), 1u);
    EXPECT_EQ(r.shapes[0].kind, ShapeTextureMapping::Kind::TexGen);
    EXPECT_TRUE(r.generatedMeshes.empty());

    PipelineState state;
    VertexArrays arrays;
    arrays.positions = scene.meshes[0].positions;
    arrays.normals = scene.meshes[0].normals;
    std::span<const std::uint32_t> indices = scene.meshes[0].indices;
    applyModelTexture(r, scene, 0, state, arrays, indices);
    EXPECT_TRUE(state.texture.enabled);
    for (const TexGen& g : state.texture.texGen) {
        EXPECT_TRUE(g.enabled);
        EXPECT_EQ(g.mode, TexGenMode::ObjectLinear);
    }
    EXPECT_TRUE(arrays.texCoords.empty());
    EXPECT_EQ(indices.data(), scene.meshes[0].indices.data());
    VertexVaryings v[3];
    computeVaryings(state, arrays, v, 0, 3);
    EXPECT_EQ(v[0].s, 0.0f); // world (-1, 2): the minimum corner
    EXPECT_EQ(v[0].t, 0.0f);
    EXPECT_EQ(v[1].s, 2.0f); // world (3, 4): the maximum, K = 2
    EXPECT_EQ(v[1].t, 2.0f);
    EXPECT_EQ(v[2].s, 1.0f); // the centre
    EXPECT_EQ(v[2].t, 1.0f);
}

TEST(TextureMapping, BoxPicksThePlaneMostPerpendicularToTheNormal) {
    EXPECT_EQ(boxPlane({1, 0, 0}), TextureMapping::PlanarYZ);
    EXPECT_EQ(boxPlane({-3, 1, 2}), TextureMapping::PlanarYZ);
    EXPECT_EQ(boxPlane({0, -1, 0}), TextureMapping::PlanarXZ);
    EXPECT_EQ(boxPlane({0.5, 2, -1}), TextureMapping::PlanarXZ);
    EXPECT_EQ(boxPlane({0, 0, 1}), TextureMapping::PlanarXY);
    EXPECT_EQ(boxPlane({0.1, -0.2, -0.9}), TextureMapping::PlanarXY);
    // Ties: x before y before z.
    EXPECT_EQ(boxPlane({1, 1, 0}), TextureMapping::PlanarYZ);
    EXPECT_EQ(boxPlane({1, -1, 1}), TextureMapping::PlanarYZ);
    EXPECT_EQ(boxPlane({0, 1, -1}), TextureMapping::PlanarXZ);
    EXPECT_EQ(boxPlane({0, 0, 0}), TextureMapping::PlanarYZ);
}

TEST(TextureMapping, BoxCornersGetTheirPlanesFormula) {
    const Bounds b = box({0, 0, 0}, {4, 2, 8});
    // A facet in the plane x = 4 (normal +x): planar-yz, s = y / 2, t = z / 8.
    auto yz = generatedTexCoords(TextureMapping::Box, b, UpAxis::PosZ, 1.0f,
                                 {glm::dvec3(4, 0, 0), {4, 2, 0}, {4, 1, 8}});
    EXPECT_EQ(yz[0], glm::vec2(0, 0));
    EXPECT_EQ(yz[1], glm::vec2(1, 0));
    EXPECT_EQ(yz[2], glm::vec2(0.5f, 1));
    // A facet facing -z (clockwise seen from above): planar-xy, K = 3.
    auto xy = generatedTexCoords(TextureMapping::Box, b, UpAxis::PosZ, 3.0f,
                                 {glm::dvec3(0, 0, 0), {2, 2, 0}, {4, 0, 0}});
    EXPECT_EQ(xy[0], glm::vec2(0, 0));
    EXPECT_EQ(xy[1], glm::vec2(1.5f, 3));
    EXPECT_EQ(xy[2], glm::vec2(3, 0));
    // A facet tilted towards y: planar-xz, s = x / 4, t = z / 8.
    auto xz = generatedTexCoords(TextureMapping::Box, b, UpAxis::PosZ, 1.0f,
                                 {glm::dvec3(0, 2, 0), {1, 1.5, 8}, {4, 2, 0}});
    EXPECT_EQ(xz[0], glm::vec2(0, 0));
    EXPECT_EQ(xz[1], glm::vec2(0.25f, 1));
    EXPECT_EQ(xz[2], glm::vec2(1, 0));
}

TEST(TextureMapping, CylinderAngleAboutUpAndHeightAlongIt) {
    const Bounds b = box({-1, -1, 0}, {1, 1, 4}); // centre (0, 0, 2)
    auto st = generatedTexCoords(TextureMapping::Cylinder, b, UpAxis::PosZ, 1.0f,
                                 {glm::dvec3(1, 0, 0), {0, 1, 2}, {-1, 0, 4}});
    EXPECT_EQ(st[0], glm::vec2(0, 0));        // +x: theta 0, bottom
    EXPECT_EQ(st[1], glm::vec2(0.25f, 0.5f)); // +y: a quarter turn counter-clockwise
    EXPECT_EQ(st[2], glm::vec2(0.5f, 1));     // -x, top
    // K = 2 scales both.
    auto k2 = generatedTexCoords(TextureMapping::Cylinder, b, UpAxis::PosZ, 2.0f,
                                 {glm::dvec3(1, 0, 0), {0, 1, 2}, {-1, 0, 4}});
    EXPECT_EQ(k2[1], glm::vec2(0.5f, 1));
    EXPECT_EQ(k2[2], glm::vec2(1, 2));
    // The radius does not matter, only the angle: (1, 1) is an eighth of a turn.
    auto eighth = generatedTexCoords(TextureMapping::Cylinder, b, UpAxis::PosZ, 1.0f,
                                     {glm::dvec3(0.5, 0.5, 1), {1, 1, 1}, {0.2, 0.2, 3}});
    for (const glm::vec2& c : eighth) EXPECT_EQ(c.x, 0.125f);
    EXPECT_EQ(eighth[0].y, 0.25f);
    EXPECT_EQ(eighth[2].y, 0.75f);
}

TEST(TextureMapping, CylinderSeamIsCrossedTheShortWay) {
    const Bounds b = box({-1, -1, 0}, {1, 1, 4});
    // theta / 2 pi = 0.75, 0 and 0.25: spread 0.75 > 1/2, so 0 and 0.25 get + 1.
    auto st = generatedTexCoords(TextureMapping::Cylinder, b, UpAxis::PosZ, 1.0f,
                                 {glm::dvec3(0, -1, 0), {1, 0, 0}, {0, 1, 0}});
    EXPECT_EQ(st[0].x, 0.75f);
    EXPECT_EQ(st[1].x, 1.0f);
    EXPECT_EQ(st[2].x, 1.25f);
    // Spread exactly 1/2: unchanged.
    auto half = generatedTexCoords(TextureMapping::Cylinder, b, UpAxis::PosZ, 1.0f,
                                   {glm::dvec3(1, 0, 0), {0, 1, 0}, {-1, 0, 0}});
    EXPECT_EQ(half[0].x, 0.0f);
    EXPECT_EQ(half[2].x, 0.5f);
    // With K = 4 the unwrapped values are scaled after the unwrap.
    auto k4 = generatedTexCoords(TextureMapping::Cylinder, b, UpAxis::PosZ, 4.0f,
                                 {glm::dvec3(0, -1, 0), {1, 0, 0}, {0, 1, 0}});
    EXPECT_EQ(k4[0].x, 3.0f);
    EXPECT_EQ(k4[1].x, 4.0f);
    EXPECT_EQ(k4[2].x, 5.0f);
}

TEST(TextureMapping, CornersOnTheAxisTakeTheMeanOfTheOthers) {
    const Bounds b = box({-1, -1, 0}, {1, 1, 4});
    auto st = generatedTexCoords(TextureMapping::Cylinder, b, UpAxis::PosZ, 1.0f,
                                 {glm::dvec3(0, 0, 4), {1, 0, 0}, {0, 1, 0}});
    EXPECT_EQ(st[0], glm::vec2(0.125f, 1));
    // Across the seam: 0.75 and 1.0 (0 unwrapped) give 0.875.
    auto seam = generatedTexCoords(TextureMapping::Cylinder, b, UpAxis::PosZ, 1.0f,
                                   {glm::dvec3(0, -1, 0), {1, 0, 0}, {0, 0, 2}});
    EXPECT_EQ(seam[1].x, 1.0f);
    EXPECT_EQ(seam[2].x, 0.875f);
    auto all = generatedTexCoords(TextureMapping::Sphere, b, UpAxis::PosZ, 1.0f,
                                  {glm::dvec3(0, 0, 0), {0, 0, 2}, {0, 0, 4}});
    for (const glm::vec2& c : all) EXPECT_EQ(c.x, 0.0f);
    EXPECT_EQ(all[0].y, 0.0f); // the bottom pole
    EXPECT_EQ(all[1].y, 0.5f); // the centre itself: latitude 0
    EXPECT_EQ(all[2].y, 1.0f); // the top pole
}

TEST(TextureMapping, SphereLongitudeAndLatitudeAboutTheCentre) {
    const Bounds b = box({-1, -1, -1}, {1, 1, 1});
    auto st = generatedTexCoords(TextureMapping::Sphere, b, UpAxis::PosZ, 1.0f,
                                 {glm::dvec3(1, 0, 0), {0, 1, 1}, {-1, 0, -1}});
    EXPECT_EQ(st[0], glm::vec2(0, 0.5f));      // equator at +x
    EXPECT_EQ(st[1], glm::vec2(0.25f, 0.75f)); // 45 degrees north, a quarter turn
    EXPECT_EQ(st[2], glm::vec2(0.5f, 0.25f));  // 45 degrees south, half a turn
    auto k3 = generatedTexCoords(TextureMapping::Sphere, b, UpAxis::PosZ, 3.0f,
                                 {glm::dvec3(1, 0, 0), {0, 1, 1}, {-1, 0, -1}});
    EXPECT_EQ(k3[1], glm::vec2(0.75f, 2.25f));
}

// The frames of the six up axes: (u, v, h) with u x v = h = up.
TEST(TextureMapping, EveryUpAxisHasItsRightHandedFrame) {
    const Bounds b = box({-1, -1, -1}, {1, 1, 1});
    struct Case {
        UpAxis up;
        glm::dvec3 u, v, h;
    };
    const Case cases[] = {
        {UpAxis::PosZ, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
        {UpAxis::NegZ, {0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {UpAxis::PosY, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
        {UpAxis::NegY, {1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
        {UpAxis::PosX, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}},
        {UpAxis::NegX, {0, 0, 1}, {0, 1, 0}, {-1, 0, 0}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(static_cast<int>(c.up));
        EXPECT_EQ(glm::cross(c.u, c.v), c.h);
        // +u at the bottom, +v half way up, +h on top.
        auto cyl =
            generatedTexCoords(TextureMapping::Cylinder, b, c.up, 1.0f, {c.u - c.h, c.v, c.h});
        EXPECT_EQ(cyl[0], glm::vec2(0, 0));
        EXPECT_EQ(cyl[1], glm::vec2(0.25f, 0.5f));
        EXPECT_EQ(cyl[2].y, 1.0f);
        auto sph = generatedTexCoords(TextureMapping::Sphere, b, c.up, 1.0f, {c.u, c.v, c.h});
        EXPECT_EQ(sph[0], glm::vec2(0, 0.5f));
        EXPECT_EQ(sph[1], glm::vec2(0.25f, 0.5f));
        EXPECT_EQ(sph[2].y, 1.0f);
    }
}

// A scene of an STL-like mesh (no texture coordinates) and a textured VRML-like one.
Scene twoShapeScene() {
    Scene scene;
    scene.format = "vrml2";
    Mesh plain;
    plain.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 2}};
    plain.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    plain.colors = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {9, 9, 9, 255}};
    plain.indices = {0, 1, 2, 0, 2, 3};
    Mesh textured = plain;
    textured.colors.clear();
    textured.texcoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    scene.meshes = {plain, textured};
    Shape a;
    a.mesh = 0;
    Shape b;
    b.mesh = 1;
    b.texture = 0;
    b.textureTransform = glm::scale(glm::mat4(1.0f), glm::vec3(3, 2, 1));
    scene.shapes = {a, b};
    return scene;
}

TEST(ModelTextureResources, GeneratedMappingsGiveEveryTriangleItsOwnVertices) {
    const Scene scene = twoShapeScene();
    const Bounds bounds = sceneBounds(scene);
    ModelTextureResources r;
    prepareModelTexture(r, scene, bounds, {kWood, TextureMapping::Box, 1.0f}, UpAxis::PosZ);
    ASSERT_EQ(r.shapes.size(), 2u);
    EXPECT_EQ(r.shapes[0].kind, ShapeTextureMapping::Kind::Generated);
    EXPECT_EQ(r.shapes[1].kind, ShapeTextureMapping::Kind::OwnCoords);
    ASSERT_EQ(r.generatedMeshes.size(), 1u);
    const Mesh& g = r.generatedMeshes[0];
    ASSERT_EQ(g.positions.size(), 6u);
    EXPECT_EQ(g.indices, (std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(g.positions[3], glm::vec3(0, 0, 0));
    EXPECT_EQ(g.positions[5], glm::vec3(0, 2, 2));
    EXPECT_EQ(g.colors[5], glm::u8vec4(9, 9, 9, 255)); // colours and normals follow the corner
    EXPECT_EQ(g.normals.size(), 6u);
    // The first triangle lies in z = 0: planar-xy over the 2 x 2 x 2 box.
    EXPECT_EQ(g.texcoords[1], glm::vec2(1, 0));
    EXPECT_EQ(g.texcoords[2], glm::vec2(1, 1));
    // The second's normal (4, -4, 4) ties all three axes: x wins, planar-yz.
    EXPECT_EQ(g.texcoords[3], glm::vec2(0, 0));
    EXPECT_EQ(g.texcoords[4], glm::vec2(1, 0));
    EXPECT_EQ(g.texcoords[5], glm::vec2(1, 1));

    PipelineState state;
    VertexArrays arrays;
    arrays.positions = scene.meshes[0].positions;
    arrays.colors = scene.meshes[0].colors;
    std::span<const std::uint32_t> indices = scene.meshes[0].indices;
    applyModelTexture(r, scene, 0, state, arrays, indices);
    EXPECT_EQ(arrays.positions.data(), g.positions.data());
    EXPECT_EQ(arrays.colors.data(), g.colors.data());
    EXPECT_EQ(arrays.texCoords.data(), g.texcoords.data());
    EXPECT_EQ(indices.data(), g.indices.data());
    EXPECT_EQ(state.texture.texture, &r.texture);
    EXPECT_EQ(state.texture.envMode, TextureEnvMode::Modulate);
    EXPECT_EQ(state.texture.sampler.minFilter, TextureFilter::LinearMipmapLinear);
    EXPECT_EQ(state.texture.sampler.magFilter, TextureFilter::Linear);
    EXPECT_EQ(state.texture.sampler.wrapS, TextureWrap::Repeat);
    EXPECT_EQ(state.texture.sampler.wrapT, TextureWrap::Repeat);
    EXPECT_FALSE(state.texture.texGen[0].enabled);

    // The textured shape keeps its coordinates and its texture transform.
    PipelineState own;
    VertexArrays ownArrays;
    std::span<const std::uint32_t> ownIndices = scene.meshes[1].indices;
    applyModelTexture(r, scene, 1, own, ownArrays, ownIndices);
    EXPECT_EQ(ownArrays.texCoords.data(), scene.meshes[1].texcoords.data());
    EXPECT_EQ(own.textureMatrix, scene.shapes[1].textureTransform);
    EXPECT_EQ(ownIndices.data(), scene.meshes[1].indices.data());
    EXPECT_EQ(own.texture.texture, &r.texture);
}

TEST(ModelTextureResources, ShapeDrawUsesTheModelTextureInsteadOfTheFilesTexture) {
    const Scene scene = twoShapeScene();
    FrameResources resources = prepareFrameResources(scene);
    ViewSettings settings;
    settings.texture = {kWood, TextureMapping::Sphere, 1.0f};
    const DrawSettings draw = frameDrawSettings(scene, settings, resources);
    ASSERT_EQ(draw.modelTexture, &resources.modelTexture);
    PipelineState state;
    VertexArrays arrays;
    std::span<const std::uint32_t> indices;
    ASSERT_TRUE(shapeDraw(scene, 0, PipelineState{}, draw, {}, state, arrays, indices));
    EXPECT_EQ(indices.size(), 6u);
    EXPECT_EQ(indices.data(), resources.modelTexture.generatedMeshes[0].indices.data());
    EXPECT_TRUE(state.colorMaterial); // the colours stay, modulated
    ASSERT_TRUE(shapeDraw(scene, 1, PipelineState{}, draw, {}, state, arrays, indices));
    EXPECT_EQ(state.texture.texture, &resources.modelTexture.texture); // not the file's
    EXPECT_EQ(indices.data(), scene.meshes[1].indices.data());

    // Without --texture nothing is prepared and the draw is as before.
    ViewSettings plain;
    FrameResources plainResources = prepareFrameResources(scene);
    const DrawSettings none = frameDrawSettings(scene, plain, plainResources);
    EXPECT_EQ(none.modelTexture, nullptr);
    ASSERT_TRUE(shapeDraw(scene, 0, PipelineState{}, none, {}, state, arrays, indices));
    EXPECT_FALSE(state.texture.enabled);
    EXPECT_EQ(indices.data(), scene.meshes[0].indices.data());
}

TEST(ModelTextureResources, ThePreparationIsReusedUntilTheSettingsChange) {
    const Scene scene = twoShapeScene();
    const Bounds bounds = sceneBounds(scene);
    ModelTextureResources r;
    const ModelTexture cylinder{kWood, TextureMapping::Cylinder, 1.0f};
    prepareModelTexture(r, scene, bounds, cylinder, UpAxis::PosZ);
    const void* texels = r.texture.levels[0].texels.data();
    const void* generated = r.generatedMeshes[0].texcoords.data();
    prepareModelTexture(r, scene, bounds, cylinder, UpAxis::PosZ);
    EXPECT_EQ(r.texture.levels[0].texels.data(), texels);
    EXPECT_EQ(r.generatedMeshes[0].texcoords.data(), generated);
    prepareModelTexture(r, scene, bounds, cylinder, UpAxis::PosY); // another up axis
    EXPECT_EQ(r.preparedUp, UpAxis::PosY);
    EXPECT_EQ(r.mapping, TextureMapping::Cylinder);
    prepareModelTexture(r, scene, bounds, {kWood, std::nullopt, 1.0f}, UpAxis::PosY);
    EXPECT_EQ(r.mapping, TextureMapping::PlanarXY); // the default for a 2 x 2 x 2 box
    EXPECT_TRUE(r.generatedMeshes.empty());
    prepareModelTexture(r, scene, bounds, ModelTexture{}, UpAxis::PosY);
    EXPECT_FALSE(modelTextureActive(r));
    EXPECT_TRUE(r.texture.levels.empty());
}

// A steady frame loop reuses what the first frame prepared: the same texture and generated
// arrays, the same pixels.
TEST(ModelTextureResources, RenderFrameReusesThePreparationFrameAfterFrame) {
    const Scene scene =
        loadModel(std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl", ModelOptions{});
    FrameResources resources = prepareFrameResources(scene);
    ViewSettings settings;
    settings.up = UpAxis::PosZ;
    settings.standardView = ViewName::Iso;
    settings.texture = {kWood, TextureMapping::Cylinder, 1.0f};
    Renderer renderer(2);
    Framebuffer first, second;
    renderFrame(renderer, scene, settings, 64, 48, resources, first);
    ASSERT_TRUE(modelTextureActive(resources.modelTexture));
    const void* texels = resources.modelTexture.texture.levels[0].texels.data();
    const void* coords = resources.modelTexture.generatedMeshes.at(0).texcoords.data();
    renderFrame(renderer, scene, settings, 64, 48, resources, second);
    EXPECT_EQ(resources.modelTexture.texture.levels[0].texels.data(), texels);
    EXPECT_EQ(resources.modelTexture.generatedMeshes.at(0).texcoords.data(), coords);
    EXPECT_EQ(first.color, second.color);
    // Turning it off draws as without it.
    settings.texture = ModelTexture{};
    Framebuffer off, plain;
    renderFrame(renderer, scene, settings, 64, 48, resources, off);
    FrameResources fresh = prepareFrameResources(scene);
    renderFrame(renderer, scene, settings, 64, 48, fresh, plain);
    EXPECT_FALSE(modelTextureActive(resources.modelTexture));
    EXPECT_EQ(off.color, plain.color);
    EXPECT_NE(off.color, first.color);
}

// The image's top row lies at t = 1; mipmaps as glGenerateMipmap; its components give the
// base format.
TEST(ModelTextureResources, TheImagesTopRowIsAtTOne) {
    const std::string path = test::scratchPath("texture_mapping", "two_rows.png");
    Image image;
    image.width = 2;
    image.height = 2;
    image.rgba = {255, 0, 0, 255, 255, 0, 0, 255, 0, 0, 255, 255, 0, 0, 255, 255}; // red on blue
    writePng(path, image);
    const Scene scene = twoShapeScene();
    ModelTextureResources r;
    prepareModelTexture(r, scene, sceneBounds(scene), {path, std::nullopt, 1.0f}, UpAxis::PosZ);
    ASSERT_EQ(r.texture.levels.size(), 2u);
    EXPECT_EQ(r.texture.format, TextureFormat::Rgba);                      // writePng writes RGBA
    EXPECT_EQ(r.texture.levels[0].texels[0], glm::u8vec4(0, 0, 255, 255)); // t = 0: blue
    EXPECT_EQ(r.texture.levels[0].texels[2], glm::u8vec4(255, 0, 0, 255)); // t = 1: red
    TextureSampler sampler;
    EXPECT_EQ(sampleNearest(r.texture, sampler, 0, 0.5f, 0.9f), glm::vec4(1, 0, 0, 1));
}

TEST(ModelTextureResources, AnUnreadableImageThrowsNamingItAndLeavesNothing) {
    const Scene scene = twoShapeScene();
    const Bounds bounds = sceneBounds(scene);
    ModelTextureResources r;
    prepareModelTexture(r, scene, bounds, {kWood, std::nullopt, 1.0f}, UpAxis::PosZ);
    const std::string missing = test::scratchPath("texture_mapping", "missing.png");
    try {
        prepareModelTexture(r, scene, bounds, {missing, std::nullopt, 1.0f}, UpAxis::PosZ);
        FAIL() << "no error";
    } catch (const LoadError& e) {
        EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
    }
    EXPECT_FALSE(modelTextureActive(r));
    EXPECT_TRUE(r.shapes.empty());
}

// --texture reads images by the rules of a VRML ImageTexture: one function, the same limits.
TEST(TextureFile, LimitsAreTheVrmlReadersDefaults) {
    const TextureFileLimits limits;
    const VrmlOptions vrml;
    EXPECT_EQ(limits.maxBytes, vrml.maxInlineBytes);
    EXPECT_EQ(limits.maxPixels, vrml.maxTexturePixels);
    const std::string path = test::scratchPath("texture_mapping", "wood_copy.png");
    test::writeText(path, test::readText(kWood));
    EXPECT_THROW(readTextureImageFile(path, {.maxBytes = 100, .maxPixels = 1u << 26}), LoadError);
    try {
        readTextureImageFile(path, {.maxBytes = 1u << 20, .maxPixels = 128 * 127});
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("image 128 x 128 has more than 16256 pixels"),
                  std::string::npos)
            << e.what();
    }
    const TextureImage wood = readTextureImageFile(path);
    EXPECT_EQ(wood.width, 128);
    EXPECT_EQ(wood.components, 3);
    EXPECT_TRUE(wood.fromFile);
}

} // namespace
} // namespace facet
