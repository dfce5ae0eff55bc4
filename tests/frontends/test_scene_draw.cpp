// Tests of frontends/viewer/scene_draw.h: the viewer's GL state and the per-shape draw calls, with
// lit pixel values worked out from the lighting equation (2.14.1).
#include "frontends/viewer/materials.h"
#include "frontends/viewer/scene_draw.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace facet {
namespace {

// A unit square in the z = 0 plane; `facingViewer` chooses the winding and normal (+z or -z).
Mesh square(bool facingViewer) {
    Mesh m;
    m.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
    glm::vec3 n = facingViewer ? glm::vec3(0, 0, 1) : glm::vec3(0, 0, -1);
    m.normals.assign(4, n);
    m.indices = facingViewer ? std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}
                             : std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2};
    return m;
}

// Camera on +z looking at the origin; at z = 0 the 40x20 image spans x in [-3, 3], y in
// [-1.5, 1.5], so a square centred at x = -1 covers pixel (13, 10) and one at x = +1 pixel (26,
// 10).
Camera testCamera() {
    Camera c;
    c.position = {0, 0, 3};
    c.focalPoint = {0, 0, 0};
    c.viewUp = {0, 1, 0};
    c.viewAngle = glm::degrees(2.0f * std::atan(0.5f));
    c.nearPlane = 1;
    c.farPlane = 10;
    return c;
}

Scene twoSquares(bool facingViewer) {
    Scene s;
    s.meshes.push_back(square(facingViewer));
    SceneMaterial orange;
    orange.ambient = {0.5f, 0, 0, 1};
    orange.diffuse = {0.5f, 0.25f, 0, 1};
    orange.specular = {0, 0, 0, 1};
    s.materials.push_back(orange);
    Shape left;
    left.mesh = 0;
    left.material = 0;
    left.transform = glm::translate(glm::mat4(1.0f), glm::vec3(-1, 0, 0));
    Shape right;
    right.mesh = 0; // the same mesh again: instancing
    right.transform = glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0));
    s.shapes = {left, right};
    return s;
}

glm::u8vec4 pixel(const Framebuffer& fb, int x, int y) {
    return unpackRgba8(fb.colorAt(x, y));
}

Framebuffer render(const Scene& scene, const DrawSettings& settings) {
    Renderer renderer(1);
    Framebuffer fb;
    fb.resize(40, 20);
    DrawScratch scratch;
    renderScene(renderer, fb, scene, testCamera(), settings, scratch);
    return fb;
}

TEST(SceneDraw, ViewerStateIsGlsWithAHeadlight) {
    DrawSettings settings;
    settings.cull = CullMode::Back;
    settings.shading = ShadeModel::Flat;
    PipelineState s = viewerPipelineState(testCamera(), 40, 20, settings);
    EXPECT_TRUE(s.depthTest);
    EXPECT_EQ(s.depthFunc, CompareFunc::Less);
    EXPECT_TRUE(s.lighting);
    EXPECT_TRUE(s.normalize);
    EXPECT_TRUE(s.lights[0].enabled);
    EXPECT_EQ(s.lights[0].position, glm::vec4(0, 0, 1, 0));
    EXPECT_EQ(s.lights[0].diffuse, glm::vec4(1, 1, 1, 1));
    EXPECT_EQ(s.lights[0].specular, glm::vec4(1, 1, 1, 1));
    for (int i = 1; i < kMaxLights; ++i) EXPECT_FALSE(s.lights[i].enabled);
    EXPECT_EQ(s.lightModel.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
    EXPECT_TRUE(s.lightModel.twoSide);
    EXPECT_EQ(s.cull, CullMode::Back);
    EXPECT_EQ(s.shadeModel, ShadeModel::Flat);
    EXPECT_EQ(s.viewport.width, 40);
    EXPECT_EQ(s.viewport.height, 20);
    EXPECT_EQ(s.modelview, viewMatrix(testCamera()));
    EXPECT_EQ(s.projection, projectionMatrix(testCamera(), 2.0f));
}

TEST(SceneDraw, FileMaterialsPerShapeAndViewerMaterialForTheRest) {
    DrawSettings settings; // GL default material, background 0.2 grey
    Framebuffer fb = render(twoSquares(true), settings);
    // Left: file material: a_m * 0.2 + d_m * (n.L = 1) = (0.1 + 0.5, 0.25, 0).
    EXPECT_EQ(pixel(fb, 13, 10), glm::u8vec4(153, 64, 0, 255));
    // Right: no material: GL default, 0.2 * 0.2 + 0.8 = 0.84.
    EXPECT_EQ(pixel(fb, 26, 10), glm::u8vec4(214, 214, 214, 255));
    EXPECT_EQ(pixel(fb, 1, 1), glm::u8vec4(51, 51, 51, 255));   // background
    EXPECT_EQ(pixel(fb, 20, 10), glm::u8vec4(51, 51, 51, 255)); // between the squares
}

TEST(SceneDraw, ChosenMaterialOverridesTheFile) {
    DrawSettings settings;
    settings.material = *findMaterial("red-plastic");
    settings.overrideFileMaterials = true;
    Framebuffer fb = render(twoSquares(true), settings);
    // red plastic: diffuse (0.5, 0, 0), specular (0.7, 0.6, 0.6), n.H = 1:
    // (0.5 + 0.7, 0.6, 0.6) clamped.
    EXPECT_EQ(pixel(fb, 13, 10), glm::u8vec4(255, 153, 153, 255));
    EXPECT_EQ(pixel(fb, 26, 10), glm::u8vec4(255, 153, 153, 255));
}

TEST(SceneDraw, UnlitFileMaterialDrawsItsDiffuseColour) {
    Scene s = twoSquares(true);
    s.materials[0].lit = false;
    s.materials[0].diffuse = {0.2f, 0.6f, 1.0f, 1};
    DrawSettings settings;
    Framebuffer fb = render(s, settings);
    EXPECT_EQ(pixel(fb, 13, 10), glm::u8vec4(51, 153, 255, 255));  // no lighting: diffuse as is
    EXPECT_EQ(pixel(fb, 26, 10), glm::u8vec4(214, 214, 214, 255)); // the other shape is lit
    PipelineState base = viewerPipelineState(testCamera(), 40, 20, settings);
    EXPECT_FALSE(shapePipelineState(base, s, s.shapes[0], settings).lighting);
    EXPECT_TRUE(shapePipelineState(base, s, s.shapes[1], settings).lighting);
    // A chosen material is lit whatever the file says.
    settings.overrideFileMaterials = true;
    EXPECT_TRUE(shapePipelineState(base, s, s.shapes[0], settings).lighting);
}

// A horizontal line through the image centre row 10 (y = 0 at z = 0) and a point above it.
Scene linesAndPoint() {
    Scene s;
    s.format = "vrml2";
    SceneMaterial emissive;
    emissive.diffuse = {1, 0, 1, 1};
    emissive.emission = {0, 1, 1, 1};
    s.materials.push_back(emissive);
    SceneLines line;
    line.positions = {{-2.0f, 0.01f, 0}, {2.0f, 0.01f, 0}};
    line.indices = {0, 1};
    line.material = 0;
    SceneLines point;
    point.points = true;
    point.positions = {{0.01f, 1.0f, 0}};
    point.colors = {{255, 128, 0, 255}};
    point.transform = glm::translate(glm::mat4(1.0f), glm::vec3(-1, 0, 0));
    s.lines = {line, point};
    return s;
}

TEST(SceneDraw, LinesAndPointsAreUnlitInEmissiveOrVertexColours) {
    const Scene s = linesAndPoint();
    DrawSettings settings;
    settings.background = {0, 0, 0, 1};
    Framebuffer fb = render(s, settings);
    // The line, in the material's emissiveColor (VRML97 6.24), not its diffuse colour.
    for (int x = 7; x <= 32; ++x) EXPECT_EQ(pixel(fb, x, 10), glm::u8vec4(0, 255, 255, 255)) << x;
    EXPECT_EQ(pixel(fb, 20, 9), glm::u8vec4(0, 0, 0, 255));
    // The point at (-1, 1) in its own colour: pixel (13, 16).
    EXPECT_EQ(pixel(fb, 13, 16), glm::u8vec4(255, 128, 0, 255));
    std::size_t lit = 0;
    for (auto p : fb.color) lit += p != packRgba8({0, 0, 0, 1});
    // x in [-2, 2] is window x in [6.67, 33.33]: the 26 columns 7..32, one pixel each, + the point.
    EXPECT_EQ(lit, 26u + 1u);
    PipelineState base = viewerPipelineState(testCamera(), 40, 20, settings);
    const PipelineState line = linesPipelineState(base, s, s.lines[0], settings);
    EXPECT_FALSE(line.lighting);
    EXPECT_EQ(line.currentColor, glm::vec4(0, 1, 1, 1));
    // VRML 1.0 uses the emissive colour too, the diffuse one where the emissive is black; an
    // unlit material (no Material node) its white diffuse.
    Scene v1 = s;
    v1.format = "vrml1";
    EXPECT_EQ(linesPipelineState(base, v1, v1.lines[0], settings).currentColor,
              glm::vec4(0, 1, 1, 1));
    v1.materials[0].emission = {0, 0, 0, 1};
    EXPECT_EQ(linesPipelineState(base, v1, v1.lines[0], settings).currentColor,
              glm::vec4(1, 0, 1, 1));
    EXPECT_EQ(linesPipelineState(base, s, v1.lines[0], settings).currentColor,
              glm::vec4(0, 1, 1, 1));
    Scene unlit = s;
    unlit.materials[0].lit = false;
    unlit.materials[0].diffuse = glm::vec4(1);
    EXPECT_EQ(linesPipelineState(base, unlit, unlit.lines[0], settings).currentColor, glm::vec4(1));
    // A chosen colour replaces the file's, vertex colours included.
    settings.overrideFileMaterials = true;
    settings.material.diffuse = {0.2f, 0.4f, 0.6f, 1};
    fb = render(s, settings);
    EXPECT_EQ(pixel(fb, 20, 10), glm::u8vec4(51, 102, 153, 255));
    EXPECT_EQ(pixel(fb, 13, 16), glm::u8vec4(51, 102, 153, 255));
}

TEST(SceneDraw, VertexColoursReplaceAmbientAndDiffuse) {
    Scene s = twoSquares(true);
    s.meshes[0].colors.assign(4, glm::u8vec4(0, 102, 255, 255)); // (0, 0.4, 1)
    DrawSettings settings;
    Framebuffer fb = render(s, settings);
    // colour * 0.2 + colour = 1.2 * colour: (0, 0.48, 1.2 -> 1).
    EXPECT_EQ(pixel(fb, 26, 10), glm::u8vec4(0, 122, 255, 255));
    EXPECT_EQ(pixel(fb, 13, 10), glm::u8vec4(0, 122, 255, 255));
}

TEST(SceneDraw, TwoSidedLightingCullingAndOneSided) {
    Scene away = twoSquares(false); // normals and winding face away from the camera
    DrawSettings settings;
    Framebuffer twoSided = render(away, settings);
    EXPECT_EQ(pixel(twoSided, 26, 10), glm::u8vec4(214, 214, 214, 255)); // lit with -n

    settings.twoSidedLighting = false;
    Framebuffer oneSided = render(away, settings);
    // n.L < 0: only a_m * scene ambient = 0.04.
    EXPECT_EQ(pixel(oneSided, 26, 10), glm::u8vec4(10, 10, 10, 255));

    settings.cull = CullMode::Back;
    Framebuffer culled = render(away, settings);
    EXPECT_EQ(pixel(culled, 26, 10), glm::u8vec4(51, 51, 51, 255));
    settings.cull = CullMode::Front;
    Framebuffer front = render(away, settings);
    EXPECT_EQ(pixel(front, 26, 10), glm::u8vec4(10, 10, 10, 255));
}

TEST(SceneLights, DirectionalLightIsAGlDirectionInEyeSpace) {
    SceneLight l;
    l.direction = {1, 0, 0}; // shining towards +x: GL position is the direction TO the light
    l.color = {1, 0.5f, 0.25f};
    l.intensity = 0.5f;
    l.ambientIntensity = 0.25f;
    glm::mat4 view = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0));
    Light g = toGlLight(l, view);
    EXPECT_TRUE(g.enabled);
    // view maps world -x to eye +z (rotation by 90 degrees about y: x -> -z).
    EXPECT_NEAR(g.position.x, 0.0f, 1e-6f);
    EXPECT_NEAR(g.position.z, 1.0f, 1e-6f);
    EXPECT_EQ(g.position.w, 0.0f);
    EXPECT_EQ(g.diffuse, glm::vec4(0.5f, 0.25f, 0.125f, 1));
    EXPECT_EQ(g.specular, g.diffuse);
    EXPECT_EQ(g.ambient, glm::vec4(0.25f, 0.125f, 0.0625f, 1));
    EXPECT_EQ(g.spotCutoff, 180.0f);
}

TEST(SceneLights, SpotLightCutoffExponentAndAttenuation) {
    SceneLight l;
    l.kind = SceneLight::Kind::Spot;
    l.position = {0, 0, 5};
    l.direction = {0, 0, -1};
    l.attenuation = {0, 0, 0}; // VRML97: no attenuation
    l.beamWidth = 0.5f;
    l.cutOffAngle = 1.0f;
    glm::mat4 view = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -10));
    Light g = toGlLight(l, view);
    EXPECT_EQ(g.position, glm::vec4(0, 0, -5, 1));
    EXPECT_EQ(g.spotDirection, glm::vec3(0, 0, -1));
    EXPECT_FLOAT_EQ(g.spotCutoff, glm::degrees(1.0f));
    // Half intensity at the beam edge: cos(beamWidth)^e = 0.5.
    EXPECT_NEAR(std::pow(std::cos(0.5f), g.spotExponent), 0.5f, 1e-5f);
    EXPECT_EQ(g.constantAttenuation, 1.0f);
    l.beamWidth = 1.2f; // wider than the cutoff: a uniform cone
    EXPECT_EQ(toGlLight(l, view).spotExponent, 0.0f);
    l.kind = SceneLight::Kind::Point;
    l.attenuation = {1, 0.5f, 0.25f};
    Light p = toGlLight(l, view);
    EXPECT_EQ(p.spotCutoff, 180.0f);
    EXPECT_EQ(p.linearAttenuation, 0.5f);
    EXPECT_EQ(p.quadraticAttenuation, 0.25f);
}

TEST(SceneLights, HeadlightFileLightsAndVrmlAmbient) {
    Scene s;
    s.format = "vrml2";
    SceneLight off;
    off.on = false;
    s.lights.assign(9, SceneLight{});
    s.lights.push_back(off);
    PipelineState state = viewerPipelineState(testCamera(), 40, 20, DrawSettings{});
    SceneLighting l = applySceneLights(state, s, glm::mat4(1.0f));
    EXPECT_TRUE(l.headlight);
    EXPECT_TRUE(state.lights[0].enabled);
    EXPECT_EQ(state.lights[0].position, glm::vec4(0, 0, 1, 0));
    EXPECT_EQ(l.fileLights, 7);
    EXPECT_EQ(l.dropped, 2); // 9 on, 7 slots after the headlight; the one off is not counted
    EXPECT_EQ(state.lightModel.ambient, glm::vec4(0, 0, 0, 1));

    s.headlight = false;
    s.lights.resize(1);
    state = viewerPipelineState(testCamera(), 40, 20, DrawSettings{});
    l = applySceneLights(state, s, glm::mat4(1.0f));
    EXPECT_FALSE(l.headlight);
    EXPECT_EQ(l.fileLights, 1);
    EXPECT_TRUE(state.lights[0].enabled); // the file's light took slot 0
    for (int i = 1; i < kMaxLights; ++i) EXPECT_FALSE(state.lights[i].enabled);
    EXPECT_FALSE(l.dark);
    s.lights.clear();
    EXPECT_TRUE(applySceneLights(state, s, glm::mat4(1.0f)).dark);

    Scene stl; // STL: headlight, GL's 0.2 ambient, nothing else
    state = viewerPipelineState(testCamera(), 40, 20, DrawSettings{});
    l = applySceneLights(state, stl, glm::mat4(1.0f));
    EXPECT_EQ(state.lightModel.ambient, glm::vec4(0.2f, 0.2f, 0.2f, 1));
    EXPECT_EQ(l.fileLights, 0);
}

TEST(SceneLights, Vrml97SceneIsLitOnlyByItsLights) {
    Scene s = twoSquares(true);
    s.format = "vrml2";
    s.headlight = false;
    SceneLight l; // towards -z, the squares face +z: n.L = 1
    l.intensity = 0.8f;
    s.lights.push_back(l);
    Framebuffer fb = render(s, DrawSettings{});
    // No global ambient: diffuse * 0.8 = (0.4, 0.2, 0); GL default 0.8 * 0.8 = 0.64.
    EXPECT_EQ(pixel(fb, 13, 10), glm::u8vec4(102, 51, 0, 255));
    EXPECT_EQ(pixel(fb, 26, 10), glm::u8vec4(163, 163, 163, 255));
    s.lights[0].on = false; // dark: only emission (none)
    Framebuffer dark = render(s, DrawSettings{});
    EXPECT_EQ(pixel(dark, 13, 10), glm::u8vec4(0, 0, 0, 255));
}

TEST(SceneLights, ScopedLightLightsOnlyTheShapesListingIt) {
    Scene s = twoSquares(true);
    s.format = "vrml2";
    s.headlight = false;
    SceneLight l;
    l.intensity = 0.8f;
    l.global = false; // a DirectionalLight of the left square's group
    s.lights.push_back(l);
    s.shapes[0].scopedLights = {0};
    Framebuffer fb = render(s, DrawSettings{});
    EXPECT_EQ(pixel(fb, 13, 10), glm::u8vec4(102, 51, 0, 255));
    EXPECT_EQ(pixel(fb, 26, 10), glm::u8vec4(0, 0, 0, 255)); // not lit by it
    PipelineState base = viewerPipelineState(testCamera(), 40, 20, DrawSettings{});
    applySceneLights(base, s, base.modelview);
    EXPECT_FALSE(base.lights[0].enabled); // the scoped light is not global
    PipelineState left = shapePipelineState(base, s, s.shapes[0], DrawSettings{});
    EXPECT_TRUE(left.lights[0].enabled);
    EXPECT_FALSE(shapePipelineState(base, s, s.shapes[1], DrawSettings{}).lights[0].enabled);
    SceneLighting summary = lightingSummary(s);
    EXPECT_FALSE(summary.dark);
    s.shapes[0].scopedLights.clear();
    EXPECT_TRUE(lightingSummary(s).dark);
}

TEST(SceneLights, PerShapeLightsPastEightAreDroppedInFileOrder) {
    Scene s = twoSquares(true);
    s.format = "vrml2";
    for (int i = 0; i < 10; ++i) {
        SceneLight l;
        l.color = glm::vec3(float(i) / 10.0f);
        l.global = i < 3; // 3 global, 7 scoped to the left square
        s.lights.push_back(l);
    }
    s.shapes[0].scopedLights = {3, 4, 5, 6, 7, 8, 9};
    PipelineState base = viewerPipelineState(testCamera(), 40, 20, DrawSettings{});
    SceneLighting global = applySceneLights(base, s, base.modelview);
    EXPECT_EQ(global.fileLights, 3);
    EXPECT_EQ(global.dropped, 0);
    PipelineState state = base;
    SceneLighting left = applySceneLights(state, s, base.modelview, &s.shapes[0]);
    EXPECT_EQ(left.fileLights, 7); // headlight + lights 0..6; 7, 8, 9 dropped
    EXPECT_EQ(left.dropped, 3);
    EXPECT_EQ(state.lights[7].diffuse, glm::vec4(0.6f, 0.6f, 0.6f, 1));
    SceneLighting summary = lightingSummary(s);
    EXPECT_EQ(summary.dropped, 3);
    EXPECT_EQ(summary.shapesDropping, 1);
}

TEST(SceneDraw, ViewsChooseTheDrawnShapesAndTheirTransforms) {
    Scene s = twoSquares(true);
    SceneViewNode lod;
    lod.kind = SceneViewNode::Kind::Lod;
    lod.range = {5};
    lod.levels = 2;
    s.viewNodes.push_back(lod);
    s.shapes[0].viewNode = 0;
    s.shapes[0].nodeTransform = s.shapes[0].transform;
    s.shapes[1].viewNode = 0;
    s.shapes[1].viewLevel = 1;
    s.shapes[1].nodeTransform = s.shapes[1].transform;
    // The camera is 3 from the LOD centre: level 0, the left square only.
    Framebuffer fb = render(s, DrawSettings{});
    EXPECT_NE(pixel(fb, 13, 10), pixel(fb, 0, 0));
    EXPECT_EQ(pixel(fb, 26, 10), pixel(fb, 0, 0));
    s.viewNodes[0].range = {2};
    fb = render(s, DrawSettings{});
    EXPECT_EQ(pixel(fb, 13, 10), pixel(fb, 0, 0));
    EXPECT_NE(pixel(fb, 26, 10), pixel(fb, 0, 0));
    // drawScene() without views: as without a viewer (level 0).
    Renderer renderer(1);
    PipelineState base = viewerPipelineState(testCamera(), 40, 20, DrawSettings{});
    renderer.clear(fb, kClearColor | kClearDepth, glm::vec4(0, 0, 0, 1), 1.0f);
    DrawScratch scratch;
    drawScene(renderer, fb, s, base, DrawSettings{}, scratch);
    renderer.finish();
    EXPECT_NE(pixel(fb, 13, 10), glm::u8vec4(0, 0, 0, 255));
    EXPECT_EQ(pixel(fb, 26, 10), glm::u8vec4(0, 0, 0, 255));
    SceneViewer v = sceneViewer(testCamera());
    EXPECT_EQ(v.position, glm::vec3(0, 0, 3));
    EXPECT_EQ(v.viewDirection, glm::vec3(0, 0, -1));
    EXPECT_EQ(v.up, glm::vec3(0, 1, 0));
}

TEST(SceneDraw, BadShapeMeshIndexThrows) {
    Scene s = twoSquares(true);
    s.shapes[1].mesh = 7;
    Renderer renderer(1);
    Framebuffer fb;
    fb.resize(8, 8);
    DrawScratch scratch;
    EXPECT_THROW(renderScene(renderer, fb, s, testCamera(), DrawSettings{}, scratch),
                 std::out_of_range);
}

} // namespace
} // namespace facet

namespace facet::test {
namespace {

TEST(SceneDraw, VrmlFogBecomesGlFog) {
    Scene scene;
    PipelineState none;
    applySceneFog(none, scene);
    EXPECT_FALSE(none.fog.enabled); // no Fog node
    scene.fog = SceneFog{{0.5f, 0.6f, 0.7f}, false, 0.0f};
    applySceneFog(none, scene);
    EXPECT_FALSE(none.fog.enabled); // visibilityRange 0: no fog (VRML97 6.19)
    scene.fog->visibilityRange = 20.0f;
    PipelineState linear;
    applySceneFog(linear, scene);
    EXPECT_TRUE(linear.fog.enabled);
    EXPECT_EQ(linear.fog.mode, FogMode::Linear);
    EXPECT_EQ(linear.fog.start, 0.0f);
    EXPECT_EQ(linear.fog.end, 20.0f);
    EXPECT_EQ(linear.fog.color, glm::vec4(0.5f, 0.6f, 0.7f, 1.0f));
    scene.fog->exponential = true;
    PipelineState exp;
    applySceneFog(exp, scene);
    EXPECT_EQ(exp.fog.mode, FogMode::Exp);
    EXPECT_FLOAT_EQ(exp.fog.density, 0.1f);
    // At half the range the GL factor equals VRML's exp(-d / (r - d)) = 1/e.
    EXPECT_NEAR(fogFactor(exp.fog, 10.0f), std::exp(-1.0f), 1e-5f);
}

} // namespace
} // namespace facet::test
