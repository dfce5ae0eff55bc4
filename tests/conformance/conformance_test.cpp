// Conformance: each scene is drawn by facet::Renderer and by Mesa (OSMesa, llvmpipe) with the
// same PipelineState, and the two pictures must agree: at least 99.5 % of the pixels within
// 2/255 in every channel. The figures of every scene are printed; both pictures go to
// BUILD/test-output/conformance_NAME.{facet,mesa}.png, and a failing scene adds .diff.png
// (differing pixels red over a grey copy of the Mesa picture). The reference is llvmpipe;
// GALLIUM_DRIVER=softpipe in the environment makes it softpipe (ctest runs both).
#include "formats/io/image_io.h"
#include "raster/renderer.h"
#include "tests/reference/osmesa_renderer.h"
#include "tests/reference/test_scenes.h"
#include "tests/support/image_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace facet::test {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kTolerance = 2;            // per channel, out of 255
constexpr double kRequiredWithin = 99.5; // percent of pixels
constexpr double kRequiredCovered = 5.0; // percent of pixels not the clear colour

// A scene and the meshes its draws point into.
struct Bundle {
    std::deque<Mesh> meshes; // a deque keeps references stable as meshes are added
    ReferenceScene scene;

    const Mesh& keep(Mesh mesh) { return meshes.emplace_back(std::move(mesh)); }
    void draw(const Mesh& mesh, const PipelineState& state) {
        scene.draws.push_back(drawOf(mesh, state));
    }
};

Bundle newBundle(const std::string& name) {
    Bundle bundle;
    bundle.scene.name = name;
    bundle.scene.width = kWidth;
    bundle.scene.height = kHeight;
    bundle.scene.clearColor = {0.1f, 0.12f, 0.2f, 1.0f};
    return bundle;
}

PipelineState cameraState(glm::vec3 eye, glm::vec3 target, float zNear, float zFar) {
    return makeLookAtState(kWidth, kHeight, eye, target, {0, 1, 0}, 30.0f, zNear, zFar);
}

// The camera's modelview with makeGrid's z = 0 plane laid down as the floor y = 0 (normal +y).
glm::mat4 floorModelview(const PipelineState& camera) {
    return glm::rotate(camera.modelview, glm::radians(-90.0f), glm::vec3(1, 0, 0));
}

// A white directional light from `towardsLight` (eye space), as light `index`.
Light directionalLight(glm::vec3 towardsLight, float diffuse, float specular) {
    Light light;
    light.enabled = true;
    light.diffuse = {diffuse, diffuse, diffuse, 1};
    light.specular = {specular, specular, specular, 1};
    light.position = glm::vec4(towardsLight, 0.0f);
    return light;
}

// The worker threads of the facet side of each comparison: 2, or FACET_CONFORMANCE_THREADS
// (scripts/test.sh's portable stage renders every scene with 1, 2 and 8 and compares the
// .facet.png pictures byte for byte across thread counts and builds).
int facetThreads() {
    const char* threads = std::getenv("FACET_CONFORMANCE_THREADS");
    return threads ? std::max(1, std::atoi(threads)) : 2;
}

// "conformance_" plus the driver when it is not the default llvmpipe, so that a softpipe run
// (GALLIUM_DRIVER=softpipe) does not overwrite the llvmpipe pictures.
std::string outputPrefix() {
    const char* driver = std::getenv("GALLIUM_DRIVER");
    if (!driver || std::string(driver) == "llvmpipe") return "conformance_";
    return std::string("conformance_") + driver + "_";
}

struct Agreement {
    double withinPercent = 0;
    ImageDiff diff;
};

Agreement agreement(const Framebuffer& facetFb, const Framebuffer& mesaFb) {
    Agreement result;
    result.diff = compareImages(toImage(facetFb), toImage(mesaFb), kTolerance);
    const double pixels = static_cast<double>(mesaFb.width) * mesaFb.height;
    result.withinPercent =
        100.0 * (pixels - static_cast<double>(result.diff.differingPixels)) / pixels;
    return result;
}

// Renders the scene both ways and checks the agreement; prints the figures. Returns facet's
// counters of the frame, so a test can check that its scene exercises what it claims.
// softpipeWithin: the bar when the reference is softpipe, for scenes where softpipe takes a
// different approximation that GL permits (each caller says which); llvmpipe always gets
// kRequiredWithin.
RenderStats expectMatchesMesa(const Bundle& bundle, double softpipeWithin = kRequiredWithin) {
    const ReferenceScene& scene = bundle.scene;
    Renderer renderer(facetThreads());
    Framebuffer facetFb;
    renderWithFacet(renderer, facetFb, scene);
    const Framebuffer mesaFb = renderWithMesa(scene);
    const RenderStats stats = renderer.lastFrameStats();
    EXPECT_EQ(facetFb.width, mesaFb.width);
    EXPECT_EQ(facetFb.height, mesaFb.height);
    if (facetFb.width != mesaFb.width || facetFb.height != mesaFb.height) return stats;

    const Image facetImage = toImage(facetFb);
    const Image mesaImage = toImage(mesaFb);
    writePng(testOutputPath(outputPrefix() + scene.name + ".facet.png"), facetImage);
    writePng(testOutputPath(outputPrefix() + scene.name + ".mesa.png"), mesaImage);

    const Agreement measured = agreement(facetFb, mesaFb);
    const ImageDiff& diff = measured.diff;
    const double within = measured.withinPercent;
    const double pixels = static_cast<double>(kWidth) * kHeight;

    // The reference picture must show something, or agreement would prove nothing.
    const std::uint32_t clear = packRgba8(scene.clearColor);
    std::size_t covered = 0;
    for (std::uint32_t p : mesaFb.color) covered += p != clear;
    const double coveredPercent = 100.0 * static_cast<double>(covered) / pixels;

    std::printf("[conformance] %-22s %7.3f %% within %d/255, max difference %3d, %6zu pixels "
                "differ, %5.1f %% covered, %llu triangles\n",
                scene.name.c_str(), within, kTolerance, diff.maxChannelDifference,
                diff.differingPixels, coveredPercent,
                static_cast<unsigned long long>(scene.triangleCount()));
    if (diff.differingPixels > 0) std::printf("%s", diff.firstDifferences.c_str());
    EXPECT_GE(coveredPercent, kRequiredCovered)
        << "the Mesa picture of " << scene.name << " is nearly empty";
    const char* driver = std::getenv("GALLIUM_DRIVER");
    const double required =
        driver && std::string(driver) == "softpipe" ? softpipeWithin : kRequiredWithin;
    EXPECT_GE(within, required) << scene.name << ": first differences (facet vs Mesa):\n"
                                << diff.firstDifferences;
    if (within < required)
        writePng(testOutputPath(outputPrefix() + scene.name + ".diff.png"),
                 diffImage(facetImage, mesaImage, kTolerance));
    return stats;
}

TEST(Conformance, MesaIsLlvmpipe) {
    MesaContext context;
    const std::string name = context.rendererName();
    std::printf("[conformance] Mesa renderer: %s\n", name.c_str());
    const char* driver = std::getenv("GALLIUM_DRIVER");
    const std::string expected = driver ? driver : "llvmpipe";
    EXPECT_NE(name.find(expected), std::string::npos) << name;
}

// The benchmark's path (geometry in buffer objects, drawn twice) gives the picture of the
// client-array path, byte for byte.
TEST(Conformance, MesaUploadedMatchesClientArrays) {
    const Mesh sphere = makeColoredSphere(3000);
    ReferenceScene scene = newBundle("uploaded").scene;
    PipelineState state = makeStandardState(kWidth, kHeight);
    state.colorMaterial = true;
    scene.draws.push_back(drawOf(sphere, state));
    const Framebuffer direct = renderWithMesa(scene);
    MesaContext context;
    context.upload(scene);
    context.renderUploaded();
    context.renderUploaded();
    Framebuffer uploaded;
    context.readBack(uploaded);
    EXPECT_EQ(uploaded.color, direct.color);
    EXPECT_EQ(uploaded.depth, direct.depth);
}

// The comparison has teeth: facet with a shininess of 10 instead of 76.8 against Mesa with the
// right one must fall below the threshold.
TEST(Conformance, ComparisonDetectsAWrongState) {
    const Mesh sphere = makeSphere(5000);
    ReferenceScene scene = newBundle("wrong_state").scene;
    PipelineState state = makeStandardState(kWidth, kHeight);
    state.frontMaterial = materialPreset("chrome");
    scene.draws.push_back(drawOf(sphere, state));
    const Framebuffer mesaFb = renderWithMesa(scene);
    scene.draws[0].state.frontMaterial.shininess = 10.0f;
    Renderer renderer(2);
    Framebuffer facetFb;
    renderWithFacet(renderer, facetFb, scene);
    const Agreement measured = agreement(facetFb, mesaFb);
    std::printf("[conformance] %-22s %7.3f %% within %d/255 (must be below %.1f)\n", "wrong_state",
                measured.withinPercent, kTolerance, kRequiredWithin);
    EXPECT_LT(measured.withinPercent, kRequiredWithin);
}

// Four spheres, four material presets, a headlight and a second directional light; each sphere
// placed and scaled by its own modelview (GL_NORMALIZE undoes the scale on the normals).
TEST(Conformance, LitSpheresMaterials) {
    Bundle b = newBundle("materials");
    const Mesh& sphere = b.keep(makeSphere(5000));
    const PipelineState camera = cameraState({0, 0, 8}, {0, 0, 0}, 4.0f, 12.0f);
    const char* materials[4] = {"emerald", "ruby", "gold", "chrome"};
    const glm::vec2 centres[4] = {{-1.45f, 1.0f}, {1.45f, 1.0f}, {-1.45f, -1.0f}, {1.45f, -1.0f}};
    for (int i = 0; i < 4; ++i) {
        PipelineState state = camera;
        state.modelview = glm::scale(glm::translate(camera.modelview, glm::vec3(centres[i], 0.0f)),
                                     glm::vec3(0.9f));
        state.frontMaterial = materialPreset(materials[i]);
        state.lights[1] = directionalLight({1, 1, 1}, 0.6f, 0.8f);
        b.draw(sphere, state);
    }
    expectMatchesMesa(b);
}

// A coarse sphere, flat shaded: each triangle takes the colour of its last vertex (2.14.7).
TEST(Conformance, FlatShading) {
    Bundle b = newBundle("flat_shading");
    const Mesh& sphere = b.keep(makeSphere(300));
    PipelineState state = makeStandardState(kWidth, kHeight);
    state.shadeModel = ShadeModel::Flat;
    state.frontMaterial = materialPreset("copper");
    state.lights[0] = directionalLight({-0.5f, 0.7f, 1.0f}, 1.0f, 1.0f);
    b.draw(sphere, state);
    expectMatchesMesa(b);
}

// The same coarse sphere with Gouraud shading.
TEST(Conformance, SmoothShading) {
    Bundle b = newBundle("smooth_shading");
    const Mesh& sphere = b.keep(makeSphere(300));
    PipelineState state = makeStandardState(kWidth, kHeight);
    state.frontMaterial = materialPreset("silver");
    state.lights[0] = directionalLight({-0.5f, 0.7f, 1.0f}, 1.0f, 1.0f);
    b.draw(sphere, state);
    expectMatchesMesa(b);
}

// A floor and a sphere under a positional light with constant, linear and quadratic
// attenuation (2.14.1).
TEST(Conformance, PositionalLightAttenuation) {
    Bundle b = newBundle("positional_light");
    const Mesh& floor = b.keep(makeGrid(40, 3.0f));
    const Mesh& sphere = b.keep(makeSphere(3000, 0.5f, {1.2f, 0.5f, 0.6f}));
    const PipelineState camera = cameraState({0, 3, 6}, {0, 0, 0}, 2.0f, 14.0f);
    Light light;
    light.enabled = true;
    light.diffuse = {1, 0.95f, 0.9f, 1};
    light.specular = {1, 1, 1, 1};
    light.position = eyeLightPosition(camera.modelview, {-0.3f, 1.0f, 0.2f, 1.0f});
    light.constantAttenuation = 1.0f;
    light.linearAttenuation = 0.3f;
    light.quadraticAttenuation = 0.15f;
    PipelineState floorState = camera;
    floorState.lights[0].enabled = false;
    floorState.lights[1] = light;
    floorState.modelview = floorModelview(camera);
    floorState.frontMaterial = materialPreset("white-plastic");
    b.draw(floor, floorState);
    PipelineState sphereState = floorState;
    sphereState.modelview = camera.modelview;
    sphereState.frontMaterial = materialPreset("ruby");
    b.draw(sphere, sphereState);
    expectMatchesMesa(b);
}

// A spotlight (cutoff 30 degrees, exponent 10) shining down on a finely tessellated floor.
TEST(Conformance, SpotLight) {
    Bundle b = newBundle("spot_light");
    const Mesh& floor = b.keep(makeGrid(64, 3.0f));
    const PipelineState camera = cameraState({0, 3, 6}, {0, 0, 0}, 2.0f, 14.0f);
    PipelineState state = camera;
    state.modelview = floorModelview(camera);
    state.lights[0].enabled = false;
    Light& spot = state.lights[2];
    spot.enabled = true;
    spot.diffuse = {1, 1, 1, 1};
    spot.specular = {1, 1, 1, 1};
    spot.position = eyeLightPosition(camera.modelview, {0.4f, 2.5f, 0.3f, 1.0f});
    spot.spotDirection = eyeSpotDirection(camera.modelview, {-0.2f, -1.0f, 0.0f});
    spot.spotCutoff = 30.0f;
    spot.spotExponent = 10.0f;
    state.frontMaterial = materialPreset("pearl");
    b.draw(floor, state);
    expectMatchesMesa(b);
}

// A sphere cut open by a user clip plane, seen from the open side: two-sided lighting lights
// the inside (back faces) with the back material and the reversed normal (2.14.1).
TEST(Conformance, TwoSidedLightingCutOpen) {
    Bundle b = newBundle("two_sided_cut");
    const Mesh& sphere = b.keep(makeSphere(6000));
    PipelineState state = cameraState({3.5f, 2.0f, 2.5f}, {0, 0, 0}, 2.0f, 9.0f);
    state.lightModel.twoSide = true;
    state.frontMaterial = materialPreset("gold");
    state.backMaterial = materialPreset("emerald");
    state.lights[1] = directionalLight({-0.3f, 0.8f, 0.5f}, 0.5f, 0.5f);
    state.clipPlanes[0] = {true, eyeClipPlane(state.modelview, {0.0f, 0.0f, -1.0f, 0.2f})};
    b.draw(sphere, state);
    expectMatchesMesa(b);
}

// The camera close above a floor that runs under and behind it (its triangles cross the near
// plane), and a box that reaches past the near plane on the left of the view, so the near
// plane cuts it open and its lit inside (two-sided lighting) shows; a sphere further away.
// Clipping happens in clip space (2.12).
TEST(Conformance, NearPlaneClipping) {
    Bundle b = newBundle("near_plane");
    const Mesh& floor = b.keep(makeGrid(20, 10.0f));
    const Mesh& box = b.keep(makeBox({-0.6f, 0.35f, -2.0f}, {-0.03f, 0.75f, 0.5f}));
    const Mesh& sphere = b.keep(makeSphere(4000, 0.6f, {0.7f, 0.5f, -2.5f}));
    const PipelineState camera = cameraState({0, 0.6f, 0}, {0, 0.45f, -5}, 0.3f, 30.0f);
    PipelineState floorState = camera;
    floorState.modelview = floorModelview(camera);
    floorState.frontMaterial = materialPreset("white-plastic");
    floorState.lights[1] = directionalLight({0.3f, 1.0f, 0.5f}, 0.7f, 0.3f);
    b.draw(floor, floorState);
    PipelineState sphereState = floorState;
    sphereState.modelview = camera.modelview;
    sphereState.frontMaterial = materialPreset("ruby");
    b.draw(sphere, sphereState);
    PipelineState boxState = sphereState;
    boxState.lightModel.twoSide = true;
    boxState.frontMaterial = materialPreset("cyan-plastic");
    boxState.backMaterial = materialPreset("gold");
    b.draw(box, boxState);
    const RenderStats stats = expectMatchesMesa(b);
    EXPECT_GT(stats.trianglesClipped, 0u) << "no triangle crossed the near plane";
}

// Two user clip planes at once on a sphere, one-sided lighting, and one on a box.
TEST(Conformance, UserClipPlanes) {
    Bundle b = newBundle("user_clip_planes");
    const Mesh& sphere = b.keep(makeSphere(5000, 1.0f, {-0.9f, 0, 0}));
    const Mesh& box = b.keep(makeBox({0.4f, -0.8f, -0.8f}, {2.0f, 0.8f, 0.8f}));
    const PipelineState camera = cameraState({1.0f, 1.5f, 7.0f}, {0.4f, 0, 0}, 3.0f, 12.0f);
    PipelineState sphereState = camera;
    sphereState.frontMaterial = materialPreset("jade");
    sphereState.clipPlanes[0] = {true, eyeClipPlane(camera.modelview, {1, 1, 0, 0.6f})};
    sphereState.clipPlanes[3] = {true, eyeClipPlane(camera.modelview, {0, -1, 0.4f, 0.5f})};
    b.draw(sphere, sphereState);
    PipelineState boxState = camera;
    boxState.frontMaterial = materialPreset("cyan-plastic");
    boxState.lights[1] = directionalLight({1, 0.5f, 0.3f}, 0.5f, 0.2f);
    boxState.clipPlanes[5] = {true, eyeClipPlane(camera.modelview, {-0.6f, 0.2f, -1.0f, 1.6f})};
    b.draw(box, boxState);
    expectMatchesMesa(b);
}

// Face culling: a sphere with its front cap clipped off and back faces culled (one sees the
// background through the hole), a sphere with front faces culled (only its far inside remains)
// and a box with clockwise front faces and back-face culling (its inside shows); the last two
// with two-sided lighting so the insides are lit.
TEST(Conformance, FaceCulling) {
    Bundle b = newBundle("face_culling");
    const Mesh& left = b.keep(makeSphere(4000, 0.9f, {-2.0f, 0, 0}));
    const Mesh& middle = b.keep(makeSphere(4000, 0.9f, {0, 0, 0}));
    const Mesh& box = b.keep(makeBox({1.3f, -0.7f, -0.7f}, {2.7f, 0.7f, 0.7f}));
    const PipelineState camera = cameraState({0.5f, 1.8f, 9.0f}, {0, 0, 0}, 4.0f, 14.0f);
    PipelineState state = camera;
    state.frontMaterial = materialPreset("brass");
    state.lights[1] = directionalLight({-0.4f, 0.8f, 0.6f}, 0.5f, 0.5f);
    state.cull = CullMode::Back;
    state.clipPlanes[0] = {true, eyeClipPlane(camera.modelview, {0, 0, -1, 0.5f})};
    b.draw(left, state);
    state.clipPlanes[0].enabled = false;
    state.lightModel.twoSide = true;
    state.cull = CullMode::Front;
    state.frontMaterial = materialPreset("chrome");
    b.draw(middle, state);
    state.cull = CullMode::Back;
    state.frontFace = FrontFace::CW;
    state.frontMaterial = materialPreset("copper");
    b.draw(box, state);
    const RenderStats stats = expectMatchesMesa(b);
    EXPECT_GT(stats.trianglesCulled, stats.trianglesSubmitted / 3) << "culling removed too little";
}

// Per-vertex colours: through GL_COLOR_MATERIAL (ambient and diffuse follow the colour, the
// specular stays the material's) and, on the right, with lighting off.
TEST(Conformance, VertexColorsColorMaterial) {
    Bundle b = newBundle("vertex_colors");
    const Mesh& lit = b.keep(makeColoredSphere(5000, 1.2f, {-1.35f, 0, 0}));
    const Mesh& unlit = b.keep(makeColoredSphere(5000, 1.2f, {1.35f, 0, 0}));
    PipelineState state = cameraState({0, 0, 9}, {0, 0, 0}, 5.0f, 13.0f);
    state.colorMaterial = true;
    state.frontMaterial = materialPreset("white-plastic");
    b.draw(lit, state);
    state.lighting = false;
    b.draw(unlit, state);
    expectMatchesMesa(b);
}

// Overlapping and interpenetrating objects drawn near-first and far-first: the depth test
// (GL_LESS) decides, not the order. The last draw uses GL_LEQUAL and no depth writes.
TEST(Conformance, DepthOrdering) {
    Bundle b = newBundle("depth_ordering");
    const Mesh& nearBox = b.keep(makeBox({-1.2f, -0.9f, 0.2f}, {0.3f, 0.3f, 1.0f}));
    const Mesh& farBox = b.keep(makeBox({-1.8f, -0.3f, -1.5f}, {1.0f, 1.2f, -0.6f}));
    const Mesh& sphereA = b.keep(makeSphere(4000, 0.9f, {0.9f, -0.2f, 0.0f}));
    const Mesh& sphereB = b.keep(makeSphere(4000, 0.7f, {1.4f, 0.3f, 0.4f}));
    const Mesh& sphereC = b.keep(makeSphere(2000, 0.5f, {-0.2f, 0.9f, 0.3f}));
    PipelineState state = cameraState({1.0f, 1.2f, 8.0f}, {0, 0, 0}, 5.0f, 11.0f);
    state.lights[1] = directionalLight({0.6f, 0.6f, 0.3f}, 0.4f, 0.4f);
    state.frontMaterial = materialPreset("red-plastic");
    b.draw(nearBox, state);
    state.frontMaterial = materialPreset("cyan-plastic");
    b.draw(farBox, state);
    state.frontMaterial = materialPreset("gold");
    b.draw(sphereA, state);
    state.frontMaterial = materialPreset("emerald");
    b.draw(sphereB, state);
    state.frontMaterial = materialPreset("pearl");
    state.depthFunc = CompareFunc::LessEqual;
    state.depthMask = false;
    state.cull = CullMode::Back; // without depth writes its own back faces would show through
    b.draw(sphereC, state);
    expectMatchesMesa(b);
}

// Specular highlights with GL_LIGHT_MODEL_LOCAL_VIEWER: H uses the direction to the eye at
// each vertex, so the highlight on the floor moves with the camera.
TEST(Conformance, LocalViewerSpecular) {
    Bundle b = newBundle("local_viewer");
    const Mesh& floor = b.keep(makeGrid(60, 3.0f));
    const Mesh& sphere = b.keep(makeSphere(5000, 0.8f, {0, 0.8f, 0}));
    const PipelineState camera = cameraState({0, 2.5f, 5.5f}, {0, 0.3f, 0}, 1.5f, 13.0f);
    PipelineState state = camera;
    state.lightModel.localViewer = true;
    state.lights[0] = directionalLight({0, 0, 1}, 0.5f, 0.6f);
    state.lights[1] =
        directionalLight(glm::mat3(camera.modelview) * glm::vec3(0, 1, -1.5f), 0.7f, 1.0f);
    Material shiny = materialPreset("chrome");
    shiny.shininess = 100.0f;
    state.frontMaterial = shiny;
    PipelineState floorState = state;
    floorState.modelview = floorModelview(camera);
    b.draw(floor, floorState);
    state.frontMaterial = materialPreset("silver");
    state.frontMaterial.shininess = 80.0f;
    b.draw(sphere, state);
    expectMatchesMesa(b);
}

// A red/blue anaglyph frame (glColorMask, 4.2.2): two overlapping lit spheres seen by the left
// eye with only red written, the depth buffer cleared (4.2.3: colour untouched), then seen by
// the right eye with only blue written. Green and alpha keep the clear colour everywhere, and
// where both eyes see a sphere the pixel mixes the two views.
TEST(Conformance, AnaglyphColorMasks) {
    Bundle b = newBundle("anaglyph_color_mask");
    const Mesh& back = b.keep(makeSphere(5000, 1.0f, {-0.5f, 0.1f, -0.6f}));
    const Mesh& front = b.keep(makeSphere(5000, 0.75f, {0.6f, -0.2f, 0.4f}));
    for (int eye = 0; eye < 2; ++eye) {
        const float x = eye == 0 ? -0.25f : 0.25f;
        PipelineState state = cameraState({x, 0.3f, 6.5f}, {0, 0, 0}, 3.0f, 10.0f);
        state.colorMask =
            eye == 0 ? ColorMask{true, false, false, false} : ColorMask{false, false, true, false};
        state.lights[1] = directionalLight({0.7f, 0.6f, 0.4f}, 0.5f, 0.7f);
        state.frontMaterial = materialPreset("pearl");
        b.draw(back, state);
        if (eye == 1) b.scene.draws.back().clearBefore = kClearDepth;
        state.frontMaterial = materialPreset("silver");
        b.draw(front, state);
    }
    expectMatchesMesa(b);
}

// Unlit screen-covering quads, eight deep, back to front with the depth test on: the last
// (nearest) layer must win everywhere; colours interpolated across each quad.
TEST(Conformance, ScreenQuadsDepthComplexity) {
    Bundle b = newBundle("screen_quads");
    const Mesh& quads = b.keep(makeScreenQuads(8));
    PipelineState state;
    state.viewport = {0, 0, kWidth, kHeight, 0.0f, 1.0f};
    state.depthTest = true;
    b.draw(quads, state);
    expectMatchesMesa(b);
}

// Lines and points (3.3, 3.4, 3.6.4). Mesa's rasterisers do not follow the diamond-exit rule
// exactly (llvmpipe draws a line as two triangles, lp_setup_line.c, with endpoint adjustments
// that approximate the rule; softpipe differs from it again), so these scenes are judged over
// the drawn pixels: the pixels that either picture changed from the clear colour, and how many
// of them agree within the tolerance. Both figures are printed with the all-pixel one. Measured
// against llvmpipe: 99.3-100 % of the drawn pixels. The differences are line ends and pixels
// where a line passes exactly through a diamond corner: llvmpipe decides the ends with float
// tests that ignore its pixel offset ("FIXME" in lp_setup_line.c) and the interior by the
// parallelogram's fill convention, where 3.4.1 decides by the (-e, -e^2) perturbation. softpipe
// places lines and points differently again (65-85 % of the drawn pixels agree, points
// included): under softpipe only the all-pixel figure is required (>= 95 %).
struct LineAgreement {
    double allPercent = 0;   // of all pixels, within the tolerance
    double drawnPercent = 0; // of the pixels drawn by either, within the tolerance
    std::size_t drawn = 0;
};

// softpipeAllPercent: the all-pixel bar under softpipe (95 % unless a scene says why not).
LineAgreement expectLinesMatchMesa(const Bundle& bundle, double requiredDrawnPercent,
                                   double softpipeAllPercent = 95.0) {
    const ReferenceScene& scene = bundle.scene;
    Renderer renderer(facetThreads());
    Framebuffer facetFb;
    renderWithFacet(renderer, facetFb, scene);
    const Framebuffer mesaFb = renderWithMesa(scene);
    LineAgreement result;
    EXPECT_EQ(facetFb.color.size(), mesaFb.color.size());
    if (facetFb.color.size() != mesaFb.color.size()) return result;
    const Image facetImage = toImage(facetFb);
    const Image mesaImage = toImage(mesaFb);
    writePng(testOutputPath(outputPrefix() + scene.name + ".facet.png"), facetImage);
    writePng(testOutputPath(outputPrefix() + scene.name + ".mesa.png"), mesaImage);
    const std::uint32_t clear = packRgba8(scene.clearColor);
    std::size_t agreeAll = 0, agreeDrawn = 0;
    for (std::size_t i = 0; i < facetFb.color.size(); ++i) {
        const glm::ivec4 a(unpackRgba8(facetFb.color[i])), m(unpackRgba8(mesaFb.color[i]));
        const glm::ivec4 d = glm::abs(a - m);
        const bool agree = std::max({d.r, d.g, d.b, d.a}) <= kTolerance;
        agreeAll += agree;
        if (facetFb.color[i] != clear || mesaFb.color[i] != clear) {
            ++result.drawn;
            agreeDrawn += agree;
        }
    }
    result.allPercent = 100.0 * double(agreeAll) / double(facetFb.color.size());
    result.drawnPercent = result.drawn ? 100.0 * double(agreeDrawn) / double(result.drawn) : 0.0;
    std::printf("[conformance] %-22s %7.3f %% of all pixels within %d/255, %7.3f %% of the %zu "
                "drawn pixels\n",
                scene.name.c_str(), result.allPercent, kTolerance, result.drawnPercent,
                result.drawn);
    EXPECT_GT(result.drawn, 500u) << scene.name << ": too few pixels drawn to judge";
    const char* driver = std::getenv("GALLIUM_DRIVER");
    const bool llvmpipe = !driver || std::string(driver) == "llvmpipe";
    if (llvmpipe)
        EXPECT_GE(result.drawnPercent, requiredDrawnPercent) << scene.name;
    else
        EXPECT_GE(result.allPercent, softpipeAllPercent) << scene.name;
    if (result.drawnPercent < requiredDrawnPercent)
        writePng(testOutputPath(outputPrefix() + scene.name + ".diff.png"),
                 diffImage(facetImage, mesaImage, kTolerance));
    return result;
}

// Window-unit state: object (x, y) is the window position, z in [-1, 1] maps to depth [1, 0].
PipelineState windowUnits() {
    PipelineState s;
    s.viewport = {0, 0, kWidth, kHeight, 0.0f, 1.0f};
    s.projection = glm::ortho(0.0f, float(kWidth), 0.0f, float(kHeight), -1.0f, 1.0f);
    return s;
}

// A fan of segments in every direction from sub-pixel centres, in per-vertex colours.
Mesh lineFan(glm::vec2 centre, float inner, float outer, int count, float z0, float z1) {
    Mesh m;
    for (int k = 0; k < count; ++k) {
        const float angle = 2.0f * 3.14159265f * (float(k) + 0.37f) / float(count);
        const glm::vec2 dir(std::cos(angle), std::sin(angle));
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        m.positions.push_back(glm::vec3(centre + inner * dir, z0));
        m.positions.push_back(glm::vec3(centre + outer * dir, z1));
        m.colors.push_back({255, std::uint8_t(40 * (k % 6)), 30, 255});
        m.colors.push_back({20, 200, std::uint8_t(255 - 9 * (k % 25)), 255});
        m.indices.insert(m.indices.end(), {base, base + 1});
    }
    return m;
}

TEST(Conformance, LinesWidthOne) {
    Bundle b = newBundle("lines_width1");
    const Mesh& fan = b.keep(lineFan({81.3f, 118.6f}, 6.0f, 75.0f, 64, 0.5f, -0.5f));
    const Mesh& fan2 = b.keep(lineFan({235.5f, 120.5f}, 3.0f, 70.0f, 40, -0.2f, 0.3f));
    PipelineState s = windowUnits();
    s.depthTest = true;
    b.scene.draws.push_back({s, fan.arrays(), fan.indices, ReferencePrimitive::Lines});
    s.shadeModel = ShadeModel::Flat;
    b.scene.draws.push_back({s, fan2.arrays(), fan2.indices, ReferencePrimitive::Lines});
    expectLinesMatchMesa(b, 98.5);
}

TEST(Conformance, WideLines) {
    Bundle b = newBundle("lines_wide");
    const Mesh& fan = b.keep(lineFan({80.4f, 120.2f}, 10.0f, 70.0f, 24, 0, 0));
    const Mesh& fan2 = b.keep(lineFan({240.6f, 119.7f}, 10.0f, 70.0f, 20, 0, 0));
    PipelineState s = windowUnits();
    s.lineWidth = 3;
    b.scene.draws.push_back({s, fan.arrays(), fan.indices, ReferencePrimitive::Lines});
    s.lineWidth = 6;
    b.scene.draws.push_back({s, fan2.arrays(), fan2.indices, ReferencePrimitive::Lines});
    expectLinesMatchMesa(b, 98.5);
}

TEST(Conformance, Points) {
    Bundle b = newBundle("points");
    Mesh grid;
    for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 14; ++i) {
            grid.positions.push_back(
                {12.3f + 21.7f * float(i), 10.6f + 25.1f * float(j), 0.1f * float(i % 3)});
            grid.colors.push_back({std::uint8_t(18 * i), std::uint8_t(28 * j), 200, 255});
            grid.indices.push_back(static_cast<std::uint32_t>(grid.indices.size()));
        }
    const Mesh& points = b.keep(grid);
    PipelineState s = windowUnits();
    s.depthTest = true;
    const std::span<const std::uint32_t> all(points.indices);
    const float sizes[] = {1, 2, 3, 4, 7, 10};
    for (int k = 0; k < 6; ++k) {
        s.pointSize = sizes[k];
        // Rows of the grid in ascending sizes: 21 points per size.
        b.scene.draws.push_back(
            {s, points.arrays(), all.subspan(std::size_t(21 * k), 21), ReferencePrimitive::Points});
    }
    expectLinesMatchMesa(b, 99.9);
}

TEST(Conformance, LitLinesInPerspective) {
    // The edges of a sphere as GL_LINES, lit (front colour) with smooth colours and the depth
    // test, seen in perspective; the far side hidden behind a filled copy.
    Bundle b = newBundle("lines_lit_sphere");
    const Mesh& sphere = b.keep(makeSphere(600));
    static std::vector<std::uint32_t> edges;
    edges = edgeIndices(sphere);
    PipelineState s = makeStandardState(kWidth, kHeight);
    s.frontMaterial = materialPreset("emerald");
    PipelineState fill = s;
    fill.lighting = false;
    fill.currentColor = {0.1f, 0.12f, 0.2f, 1.0f}; // the clear colour: only the depth shows
    fill.modelview = glm::scale(s.modelview, glm::vec3(0.985f));
    b.draw(sphere, fill);
    b.scene.draws.push_back({s, sphere.arrays(), edges, ReferencePrimitive::Lines});
    expectLinesMatchMesa(b, 99.0);
}

TEST(Conformance, WireframePolygonModeLine) {
    Bundle b = newBundle("wireframe_sphere");
    const Mesh& sphere = b.keep(makeSphere(800));
    PipelineState s = makeStandardState(kWidth, kHeight);
    s.frontMaterial = materialPreset("gold");
    s.polygonModeFront = s.polygonModeBack = PolygonMode::Line;
    s.cull = CullMode::Back;
    b.draw(sphere, s);
    const RenderStats stats = [&] {
        Renderer r(1);
        Framebuffer fb;
        renderWithFacet(r, fb, b.scene);
        return r.lastFrameStats();
    }();
    EXPECT_GT(stats.linesBinned, 600u);
    EXPECT_GT(stats.trianglesCulled, 300u);
    expectLinesMatchMesa(b, 99.0);
}

TEST(Conformance, FrontFilledBackWireframeTwoSided) {
    // A sphere cut open by a user plane: the outside filled, the inside (back faces) as lines in
    // the back material's colour (two-sided lighting).
    Bundle b = newBundle("fill_front_line_back");
    const Mesh& sphere = b.keep(makeSphere(1200));
    PipelineState s = makeStandardState(kWidth, kHeight);
    s.lightModel.twoSide = true;
    s.frontMaterial = materialPreset("brass");
    s.backMaterial = materialPreset("red-plastic");
    s.polygonModeBack = PolygonMode::Line;
    s.clipPlanes[0] = {true, eyeClipPlane(s.modelview, {0.3f, -1.0f, 0.4f, 0.2f})};
    b.draw(sphere, s);
    expectLinesMatchMesa(b, 99.9);
}

TEST(Conformance, PolygonModePoint) {
    Bundle b = newBundle("polygon_mode_point");
    const Mesh& sphere = b.keep(makeSphere(900));
    PipelineState s = makeStandardState(kWidth, kHeight);
    s.polygonModeFront = s.polygonModeBack = PolygonMode::Point;
    s.pointSize = 3;
    s.cull = CullMode::Back;
    b.draw(sphere, s);
    expectLinesMatchMesa(b, 99.9);
}

TEST(Conformance, LinesClippedByNearAndUserPlanes) {
    // Long segments from behind the camera to far away, and a user plane cutting them.
    Bundle b = newBundle("lines_clipped");
    Mesh m;
    for (int k = 0; k < 30; ++k) {
        const float x = -3.0f + 0.2f * float(k);
        const auto base = static_cast<std::uint32_t>(m.positions.size());
        m.positions.push_back({x, -0.6f + 0.04f * float(k), 4.0f});
        m.positions.push_back({x * 0.3f + 0.5f, 0.8f - 0.05f * float(k), -8.0f});
        m.colors.push_back({255, 255, 255, 255});
        m.colors.push_back({255, std::uint8_t(8 * k), 0, 255});
        m.indices.insert(m.indices.end(), {base, base + 1});
    }
    const Mesh& lines = b.keep(m);
    PipelineState s = cameraState({0, 0, 3}, {0, 0, 0}, 0.5f, 20.0f);
    s.lighting = false;
    s.depthTest = true;
    s.clipPlanes[1] = {true, eyeClipPlane(s.modelview, {1.0f, 0.3f, 0.0f, 1.2f})};
    s.lineWidth = 2;
    b.scene.draws.push_back({s, lines.arrays(), lines.indices, ReferencePrimitive::Lines});
    expectLinesMatchMesa(b, 99.0);
}

TEST(Conformance, WireframeQuadsWithEdgeFlags) {
    // A lit, tilted floor of quads, each split in two triangles with unshared vertices whose edge
    // flags hide the diagonals (glEdgeFlagPointer): Line mode shows the quads' outlines only.
    Bundle b = newBundle("wireframe_edge_flags");
    Mesh quads;
    static std::vector<std::uint8_t> flags;
    flags.clear();
    const int cells = 10;
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            auto corner = [&](int di, int dj) {
                return glm::vec3(-2.0f + 0.4f * float(i + di), -2.0f + 0.4f * float(j + dj), 0);
            };
            const glm::vec3 a = corner(0, 0), c1 = corner(1, 0), c2 = corner(1, 1),
                            d = corner(0, 1);
            for (const glm::vec3& p : {a, c1, c2, a, c2, d}) {
                quads.positions.push_back(p);
                quads.normals.push_back({0, 0, 1});
                quads.indices.push_back(static_cast<std::uint32_t>(quads.indices.size()));
            }
            flags.insert(flags.end(), {1, 1, 0, 0, 1, 1});
        }
    const Mesh& floor = b.keep(quads);
    PipelineState s = cameraState({0, 3, 4}, {0, 0, 0}, 1.0f, 20.0f);
    s.modelview = floorModelview(s);
    s.polygonModeFront = s.polygonModeBack = PolygonMode::Line;
    VertexArrays arrays = floor.arrays();
    arrays.edgeFlags = flags;
    b.scene.draws.push_back({s, arrays, floor.indices, ReferencePrimitive::Triangles});
    const LineAgreement measured = expectLinesMatchMesa(b, 99.0);
    // Without the flags the diagonals add pixels: the flags were honoured by both.
    b.scene.draws[0].vertices.edgeFlags = {};
    Renderer renderer(1);
    Framebuffer withDiagonals;
    renderWithFacet(renderer, withDiagonals, b.scene);
    const std::uint32_t clear = packRgba8(b.scene.clearColor);
    std::size_t drawn = 0;
    for (std::uint32_t p : withDiagonals.color) drawn += p != clear;
    EXPECT_GT(drawn, measured.drawn + 500);
}

// ---- Texturing (3.8) and fog (3.10). Textures are kept in the bundle like meshes; Mesa gets
// facet's own levels (osmesa_renderer.h), so these scenes compare sampling, not mip building.

struct TexturedBundle {
    Bundle bundle;
    std::deque<Texture> textures;
    const Texture& keep(Texture texture) { return textures.emplace_back(std::move(texture)); }
};

TexturedBundle newTexturedBundle(const std::string& name) {
    return {newBundle(name), {}};
}

// The floor of the lit scenes, unlit and white, textured with `texture` under `sampler`.
PipelineState texturedFloorState(const PipelineState& camera, const Texture& texture,
                                 TextureSampler sampler, TextureEnvMode mode) {
    PipelineState state = camera;
    state.modelview = floorModelview(camera);
    state.texture.enabled = true;
    state.texture.texture = &texture;
    state.texture.sampler = sampler;
    state.texture.envMode = mode;
    return state;
}

TextureSampler samplerOf(TextureFilter minFilter, TextureFilter magFilter,
                         TextureWrap wrap = TextureWrap::Repeat) {
    TextureSampler sampler;
    sampler.minFilter = minFilter;
    sampler.magFilter = magFilter;
    sampler.wrapS = sampler.wrapT = wrap;
    return sampler;
}

// A floor seen at a grazing angle, GL_NEAREST both ways, REPLACE: texel choice alone.
TEST(Conformance, TexturedFloorNearest) {
    TexturedBundle t = newTexturedBundle("tex_floor_nearest");
    const Mesh& floor = t.bundle.keep(makeGrid(8, 3.0f));
    const Texture& tex = t.keep(makeCheckerTexture(64, 64, 8));
    const PipelineState camera = cameraState({0, 2.0f, 5.5f}, {0, 0, 0}, 1.0f, 14.0f);
    PipelineState state =
        texturedFloorState(camera, tex, samplerOf(TextureFilter::Nearest, TextureFilter::Nearest),
                           TextureEnvMode::Replace);
    state.lighting = false;
    t.bundle.draw(floor, state);
    expectMatchesMesa(t.bundle);
}

// The same floor with GL_LINEAR both ways, lit, MODULATE: bilinear weights in perspective.
TEST(Conformance, TexturedFloorLinear) {
    TexturedBundle t = newTexturedBundle("tex_floor_linear");
    const Mesh& floor = t.bundle.keep(makeGrid(8, 3.0f));
    const Texture& tex = t.keep(makeCheckerTexture(16, 16, 4));
    const PipelineState camera = cameraState({0, 2.0f, 5.5f}, {0, 0, 0}, 1.0f, 14.0f);
    PipelineState state =
        texturedFloorState(camera, tex, samplerOf(TextureFilter::Linear, TextureFilter::Linear),
                           TextureEnvMode::Modulate);
    state.frontMaterial = materialPreset("white-plastic");
    state.lights[1] = directionalLight({0.3f, 1.0f, 0.4f}, 0.7f, 0.3f);
    t.bundle.draw(floor, state);
    expectMatchesMesa(t.bundle);
}

// A lit sphere with a mipmapped 256x256 texture (LINEAR_MIPMAP_LINEAR, MODULATE): level of
// detail from the derivatives, trilinear blending, the seam and the poles.
TEST(Conformance, TexturedSphereMipmaps) {
    TexturedBundle t = newTexturedBundle("tex_sphere_mipmaps");
    const Mesh& sphere = t.bundle.keep(makeSphere(20000));
    Texture texture = makeCheckerTexture(256, 256, 16);
    buildMipmaps(texture);
    const Texture& tex = t.keep(std::move(texture));
    // Close up, tilted to show the north pole.
    PipelineState state = cameraState({0, 0, 3.2f}, {0, 0, 0}, 1.5f, 6.0f);
    state.modelview = glm::rotate(state.modelview, glm::radians(35.0f), glm::vec3(1, 0, 0));
    state.frontMaterial = materialPreset("white-plastic");
    state.lights[1] = directionalLight({-0.5f, 0.7f, 1.0f}, 0.6f, 0.6f);
    state.texture.enabled = true;
    state.texture.texture = &tex;
    state.texture.sampler = samplerOf(TextureFilter::LinearMipmapLinear, TextureFilter::Linear);
    state.texture.envMode = TextureEnvMode::Modulate;
    t.bundle.draw(sphere, state);
    // softpipe's rho is the max-abs approximation 3.8.8 permits (max(|ds/dx|, |ds/dy|) w against
    // max(|dt/dx|, |dt/dy|) h) where llvmpipe's and facet's is the exact norm; at the silhouette,
    // where the derivatives are most anisotropic, the two pick levels up to 1/2 apart and ~0.9 %
    // of this picture's pixels differ (measured: 99.15 % within).
    expectMatchesMesa(t.bundle, 99.0);
}

// A mipmapped floor receding to the horizon under each of the other three mipmap filters: the
// level choice of NEAREST_MIPMAP_* (ceil(lambda + 1/2) - 1) and the c = 0.5 switch.
TEST(Conformance, TexturedFloorMipmapFilters) {
    TexturedBundle t = newTexturedBundle("tex_floor_mip_filters");
    const Mesh& floor = t.bundle.keep(makeGrid(16, 3.0f));
    Texture texture = makeCheckerTexture(128, 128, 8, TextureFormat::Rgb);
    buildMipmaps(texture);
    const Texture& tex = t.keep(std::move(texture));
    const PipelineState camera = cameraState({0, 1.2f, 6.0f}, {0, 0, -2.0f}, 0.5f, 20.0f);
    const TextureFilter filters[3] = {TextureFilter::NearestMipmapNearest,
                                      TextureFilter::LinearMipmapNearest,
                                      TextureFilter::NearestMipmapLinear};
    for (int i = 0; i < 3; ++i) {
        PipelineState state = texturedFloorState(
            camera, tex, samplerOf(filters[i], TextureFilter::Linear), TextureEnvMode::Replace);
        state.lighting = false;
        state.modelview = glm::translate(floorModelview(camera), glm::vec3(-6.2f + 6.2f * i, 0, 0));
        state.textureMatrix = glm::scale(glm::mat4(1.0f), glm::vec3(4.0f, 4.0f, 1.0f));
        t.bundle.draw(floor, state);
    }
    expectMatchesMesa(t.bundle);
}

// REPLACE on a one-component (VRML intensity) texture of a non-power-of-two size: the colour is
// the luminance, the alpha the fragment's.
TEST(Conformance, LuminanceReplaceNonPowerOfTwo) {
    TexturedBundle t = newTexturedBundle("tex_luminance_replace");
    const Mesh& sphere = t.bundle.keep(makeSphere(8000));
    const Texture& tex = t.keep(makeCheckerTexture(50, 37, 5, TextureFormat::Luminance));
    PipelineState state = makeStandardState(kWidth, kHeight);
    state.texture.enabled = true;
    state.texture.texture = &tex;
    state.texture.sampler = samplerOf(TextureFilter::Linear, TextureFilter::Linear);
    state.texture.envMode = TextureEnvMode::Replace;
    t.bundle.draw(sphere, state);
    expectMatchesMesa(t.bundle);
}

// DECAL (RGBA), BLEND with an environment colour (luminance-alpha), ADD (RGB) on three lit
// spheres.
TEST(Conformance, TextureEnvironmentModes) {
    TexturedBundle t = newTexturedBundle("tex_env_modes");
    const Mesh& sphere = t.bundle.keep(makeSphere(5000));
    const Texture& rgba = t.keep(makeCheckerTexture(32, 32, 4, TextureFormat::Rgba));
    const Texture& la = t.keep(makeCheckerTexture(32, 32, 4, TextureFormat::LuminanceAlpha));
    const Texture& rgb = t.keep(makeCheckerTexture(32, 32, 4, TextureFormat::Rgb));
    const PipelineState camera = cameraState({0, 0, 8}, {0, 0, 0}, 4.0f, 12.0f);
    const Texture* textures[3] = {&rgba, &la, &rgb};
    const TextureEnvMode modes[3] = {TextureEnvMode::Decal, TextureEnvMode::Blend,
                                     TextureEnvMode::Add};
    const char* materials[3] = {"ruby", "emerald", "bronze"};
    for (int i = 0; i < 3; ++i) {
        PipelineState state = camera;
        state.modelview =
            glm::scale(glm::translate(camera.modelview, glm::vec3(-2.1f + 2.1f * i, 0.0f, 0.0f)),
                       glm::vec3(0.95f));
        state.frontMaterial = materialPreset(materials[i]);
        state.texture.enabled = true;
        state.texture.texture = textures[i];
        state.texture.sampler = samplerOf(TextureFilter::Linear, TextureFilter::Linear);
        state.texture.envMode = modes[i];
        state.texture.envColor = {0.2f, 0.5f, 1.0f, 0.7f};
        t.bundle.draw(sphere, state);
    }
    expectMatchesMesa(t.bundle);
}

// The texture matrix (2.11.2): a rotation, scale and translation of (s, t) on the floor, and a
// projective one (q != 1) on a second floor.
TEST(Conformance, TextureMatrix) {
    TexturedBundle t = newTexturedBundle("tex_matrix");
    const Mesh& floor = t.bundle.keep(makeGrid(8, 1.5f));
    const Texture& tex = t.keep(makeCheckerTexture(32, 32, 4));
    const PipelineState camera = cameraState({0, 3.0f, 5.0f}, {0, 0, 0}, 1.0f, 14.0f);
    PipelineState state =
        texturedFloorState(camera, tex, samplerOf(TextureFilter::Linear, TextureFilter::Linear),
                           TextureEnvMode::Replace);
    state.lighting = false;
    state.modelview = glm::translate(floorModelview(camera), glm::vec3(-1.6f, 0, 0));
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, 0.1f, 0.0f));
    m = glm::rotate(m, glm::radians(30.0f), glm::vec3(0, 0, 1));
    state.textureMatrix = glm::scale(m, glm::vec3(3.0f, 2.0f, 1.0f));
    t.bundle.draw(floor, state);
    state.modelview = glm::translate(floorModelview(camera), glm::vec3(1.6f, 0, 0));
    glm::mat4 projective(1.0f);
    projective[0][3] = 0.8f; // q = 0.8 s + 1
    state.textureMatrix = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f)) * projective;
    t.bundle.draw(floor, state);
    expectMatchesMesa(t.bundle);
}

// Coordinates from -1 to 2 under REPEAT, CLAMP_TO_EDGE and CLAMP (with a border colour that
// linear filtering blends in at the edges), side by side.
TEST(Conformance, TextureWrapModes) {
    TexturedBundle t = newTexturedBundle("tex_wrap_modes");
    const Mesh& floor = t.bundle.keep(makeGrid(4, 1.0f));
    const Texture& tex = t.keep(makeCheckerTexture(8, 8, 2));
    PipelineState camera;
    camera.viewport = {0, 0, kWidth, kHeight, 0.0f, 1.0f};
    camera.projection = glm::ortho(-3.3f, 3.3f, -2.5f, 2.5f, -1.0f, 1.0f);
    const TextureWrap wraps[3] = {TextureWrap::Repeat, TextureWrap::ClampToEdge,
                                  TextureWrap::Clamp};
    for (int i = 0; i < 3; ++i) {
        PipelineState state = camera;
        state.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(-2.2f + 2.2f * i, 0, 0));
        state.texture.enabled = true;
        state.texture.texture = &tex;
        state.texture.sampler = samplerOf(TextureFilter::Linear, TextureFilter::Linear, wraps[i]);
        state.texture.sampler.borderColor = {1.0f, 0.0f, 1.0f, 1.0f};
        state.texture.envMode = TextureEnvMode::Replace;
        state.textureMatrix = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(-1, -1, 0)),
                                         glm::vec3(3.0f, 3.0f, 1.0f));
        t.bundle.draw(floor, state);
    }
    expectMatchesMesa(t.bundle);
}

// Texture coordinate generation (2.11.4): a sphere-mapped sphere (reflection of the eye vector),
// an object-linear one and an eye-linear one, no texture coordinate arrays.
TEST(Conformance, TexGenModes) {
    TexturedBundle t = newTexturedBundle("tex_gen_modes");
    Mesh mesh = makeSphere(6000);
    mesh.texCoords.clear();
    const Mesh& sphere = t.bundle.keep(std::move(mesh));
    const Texture& tex = t.keep(makeCheckerTexture(64, 64, 8));
    const PipelineState camera = cameraState({0, 0, 8}, {0, 0, 0}, 4.0f, 12.0f);
    const TexGenMode modes[3] = {TexGenMode::SphereMap, TexGenMode::ObjectLinear,
                                 TexGenMode::EyeLinear};
    for (int i = 0; i < 3; ++i) {
        PipelineState state = camera;
        state.modelview =
            glm::rotate(glm::translate(camera.modelview, glm::vec3(-2.1f + 2.1f * i, 0.0f, 0.0f)),
                        glm::radians(25.0f), glm::vec3(1, 1, 0));
        state.frontMaterial = materialPreset("silver");
        state.texture.enabled = true;
        state.texture.texture = &tex;
        // No mipmaps: the silhouettes' level of detail is tested elsewhere (and softpipe
        // approximates it differently, see TexturedSphereMipmaps).
        state.texture.sampler = samplerOf(TextureFilter::Linear, TextureFilter::Linear);
        state.texture.envMode = TextureEnvMode::Modulate;
        for (int k = 0; k < 2; ++k) {
            TexGen& gen = state.texture.texGen[static_cast<std::size_t>(k)];
            gen.enabled = true;
            gen.mode = modes[i];
            const glm::vec4 plane =
                k == 0 ? glm::vec4(0.6f, 0.2f, 0, 0.5f) : glm::vec4(0, 0.5f, 0.3f, 0.5f);
            gen.objectPlane = plane;
            gen.eyePlane = eyeClipPlane(camera.modelview, plane);
        }
        t.bundle.draw(sphere, state);
    }
    expectMatchesMesa(t.bundle);
}

// A lit floor and sphere in fog of each mode; the fog coordinate is |z_eye| (Mesa's default).
void expectFogMatches(const std::string& name, FogMode mode) {
    Bundle b = newBundle(name);
    const Mesh& floor = b.keep(makeGrid(40, 4.0f));
    const Mesh& sphere = b.keep(makeSphere(6000, 0.7f, {0.8f, 0.7f, -0.5f}));
    const PipelineState camera = cameraState({0, 2.5f, 6.0f}, {0, 0, -1.0f}, 1.0f, 16.0f);
    PipelineState state = camera;
    state.lights[1] = directionalLight({0.3f, 1.0f, 0.4f}, 0.6f, 0.5f);
    state.fog.enabled = true;
    state.fog.mode = mode;
    state.fog.color = {0.6f, 0.65f, 0.75f, 1.0f};
    state.fog.density = mode == FogMode::Exp ? 0.25f : 0.18f;
    state.fog.start = 4.0f;
    state.fog.end = 11.0f;
    PipelineState floorState = state;
    floorState.modelview = floorModelview(camera);
    floorState.frontMaterial = materialPreset("white-plastic");
    b.draw(floor, floorState);
    state.frontMaterial = materialPreset("ruby");
    b.draw(sphere, state);
    expectMatchesMesa(b);
}

TEST(Conformance, FogLinear) {
    expectFogMatches("fog_linear", FogMode::Linear);
}
TEST(Conformance, FogExp) {
    expectFogMatches("fog_exp", FogMode::Exp);
}
TEST(Conformance, FogExp2) {
    expectFogMatches("fog_exp2", FogMode::Exp2);
}

// A textured, fogged floor running under the camera and cut by the near plane: the clipper's new
// vertices carry interpolated texture and fog coordinates.
TEST(Conformance, TexturedFloorNearPlaneClipped) {
    TexturedBundle t = newTexturedBundle("tex_near_clip");
    const Mesh& floor = t.bundle.keep(makeGrid(6, 4.0f));
    Texture texture = makeCheckerTexture(64, 64, 8);
    buildMipmaps(texture);
    const Texture& tex = t.keep(std::move(texture));
    const PipelineState camera = cameraState({0, 0.6f, 2.5f}, {0, 0, -2.0f}, 1.2f, 14.0f);
    PipelineState state = texturedFloorState(
        camera, tex, samplerOf(TextureFilter::LinearMipmapLinear, TextureFilter::Linear),
        TextureEnvMode::Modulate);
    state.frontMaterial = materialPreset("white-plastic");
    state.textureMatrix = glm::scale(glm::mat4(1.0f), glm::vec3(4.0f, 4.0f, 1.0f));
    state.fog.enabled = true;
    state.fog.mode = FogMode::Exp;
    state.fog.density = 0.12f;
    state.fog.color = {0.5f, 0.55f, 0.7f, 1.0f};
    t.bundle.draw(floor, state);
    const RenderStats stats = expectMatchesMesa(t.bundle);
    EXPECT_GT(stats.trianglesClipped, 0u);
}

// Texturing then fog on the same fragments: a mipmapped textured floor in linear fog.
TEST(Conformance, TexturedFloorInFog) {
    TexturedBundle t = newTexturedBundle("tex_floor_fog");
    const Mesh& floor = t.bundle.keep(makeGrid(16, 4.0f));
    Texture texture = makeCheckerTexture(64, 64, 8);
    buildMipmaps(texture);
    const Texture& tex = t.keep(std::move(texture));
    const PipelineState camera = cameraState({0, 1.5f, 6.0f}, {0, 0, -1.0f}, 0.5f, 20.0f);
    PipelineState state = texturedFloorState(
        camera, tex, samplerOf(TextureFilter::LinearMipmapLinear, TextureFilter::Linear),
        TextureEnvMode::Modulate);
    state.frontMaterial = materialPreset("white-plastic");
    state.textureMatrix = glm::scale(glm::mat4(1.0f), glm::vec3(3.0f, 3.0f, 1.0f));
    state.fog.enabled = true;
    state.fog.mode = FogMode::Linear;
    state.fog.color = {0.5f, 0.55f, 0.7f, 1.0f};
    state.fog.start = 3.0f;
    state.fog.end = 12.0f;
    t.bundle.draw(floor, state);
    expectMatchesMesa(t.bundle);
}

// buildMipmaps() gives Mesa's glGenerateMipmap chain (llvmpipe): power-of-two sizes exactly, odd
// sizes and one-texel sides within 1, in every format; texel by texel, the figures printed.
TEST(Conformance, MipmapsMatchMesasGenerateMipmap) {
    const int sizes[][2] = {{16, 16}, {64, 32}, {5, 3}, {50, 37}, {1, 7}, {33, 1}, {255, 129}};
    const TextureFormat formats[] = {TextureFormat::Rgba, TextureFormat::Rgb,
                                     TextureFormat::Luminance, TextureFormat::LuminanceAlpha};
    for (const auto& size : sizes)
        for (TextureFormat format : formats) {
            Texture texture = makeCheckerTexture(size[0], size[1], 3, format);
            // Texel noise, so that rounding and the filter weights show in every texel.
            for (std::size_t i = 0; i < texture.levels[0].texels.size(); ++i) {
                glm::u8vec4& t = texture.levels[0].texels[i];
                const auto noise = static_cast<std::uint8_t>((i * 2654435761u) >> 27);
                t.r = static_cast<std::uint8_t>(t.r ^ noise);
                if (format == TextureFormat::Luminance || format == TextureFormat::LuminanceAlpha)
                    t.g = t.b = t.r;
                else
                    t.g = static_cast<std::uint8_t>(t.g ^ (noise >> 1));
            }
            const std::vector<TextureLevel> mesa = sharedMesaContext().generateMipmaps(texture);
            buildMipmaps(texture);
            ASSERT_EQ(mesa.size(), texture.levels.size());
            std::size_t texels = 0, differing = 0;
            int worst = 0;
            for (std::size_t l = 1; l < mesa.size(); ++l) {
                ASSERT_EQ(mesa[l].width, texture.levels[l].width);
                ASSERT_EQ(mesa[l].height, texture.levels[l].height);
                for (std::size_t i = 0; i < mesa[l].texels.size(); ++i) {
                    const glm::ivec4 d = glm::abs(glm::ivec4(mesa[l].texels[i]) -
                                                  glm::ivec4(texture.levels[l].texels[i]));
                    const int m = std::max(std::max(d.r, d.g), std::max(d.b, d.a));
                    worst = std::max(worst, m);
                    differing += m != 0;
                    ++texels;
                }
            }
            std::printf(
                "[conformance] mipmaps %3dx%-3d format %d: %zu of %zu texels differ, max %d\n",
                size[0], size[1], static_cast<int>(format), differing, texels, worst);
            const bool powerOfTwo = size[0] % 2 == 0 && size[1] % 2 == 0 &&
                                    (size[0] & (size[0] - 1)) == 0 &&
                                    (size[1] & (size[1] - 1)) == 0;
            const char* driver = std::getenv("GALLIUM_DRIVER");
            if (driver && std::string(driver) == "softpipe") {
                // softpipe blends in one float stage (round(mean)): within 3 after the chain's
                // levels compound.
                EXPECT_LE(worst, 3) << size[0] << "x" << size[1];
            } else if (powerOfTwo) {
                EXPECT_EQ(differing, 0u) << size[0] << "x" << size[1];
            } else {
                // llvmpipe quantises the blit's odd-size weights to 8 bits: within 1.
                EXPECT_LE(worst, 1) << size[0] << "x" << size[1];
                EXPECT_LE(differing * 100, texels * 15) << size[0] << "x" << size[1];
            }
        }
}

// The comparison sees texturing: facet with the texture unit off against Mesa with it on must
// fall below the threshold.
TEST(Conformance, ComparisonDetectsAMissingTexture) {
    TexturedBundle t = newTexturedBundle("missing_texture");
    const Mesh& sphere = t.bundle.keep(makeSphere(5000));
    const Texture& tex = t.keep(makeCheckerTexture(32, 32, 8));
    PipelineState state = makeStandardState(kWidth, kHeight);
    state.texture.enabled = true;
    state.texture.texture = &tex;
    state.texture.sampler = samplerOf(TextureFilter::Linear, TextureFilter::Linear);
    t.bundle.draw(sphere, state);
    const Framebuffer mesaFb = renderWithMesa(t.bundle.scene);
    t.bundle.scene.draws[0].state.texture.enabled = false;
    Renderer renderer(2);
    Framebuffer facetFb;
    renderWithFacet(renderer, facetFb, t.bundle.scene);
    const Agreement measured = agreement(facetFb, mesaFb);
    std::printf("[conformance] %-22s %7.3f %% within %d/255 (must be below %.1f)\n",
                "missing_texture", measured.withinPercent, kTolerance, kRequiredWithin);
    EXPECT_LT(measured.withinPercent, kRequiredWithin);
}

// ---- Fog and texturing of lines and points (3.8, 3.10: GL textures and fogs every fragment,
// whatever primitive made it). Judged like the other line scenes (expectLinesMatchMesa): over
// the drawn pixels against llvmpipe, over all pixels against softpipe, which places lines and
// points differently (the texture and fog of the pixels both draw agree). Measured, drawn
// pixels against llvmpipe / all pixels against softpipe: lines_fog 100 / 98.4 %, points_fog
// 100 / 98.8 %, lines_textured 99.2 / 96.5 %, points_textured 100 / 98.3 %, wireframe_fog
// 99.9 / 96.5 %. Unfogged and untextured lines and points (the defect these scenes guard
// against) give 0 % of the drawn pixels against either, and 84.7-95.8 % of all pixels against
// softpipe.

// The unlit floor of expectFogMatches's camera as lines or points, in fog of `mode`.
PipelineState fogFloorState(FogMode mode) {
    const PipelineState camera = cameraState({0, 2.5f, 6.0f}, {0, 0, -1.0f}, 1.0f, 16.0f);
    PipelineState state = camera;
    state.modelview = floorModelview(camera);
    state.lighting = false;
    state.fog.enabled = true;
    state.fog.mode = mode;
    state.fog.color = {0.6f, 0.65f, 0.75f, 1.0f};
    state.fog.density = mode == FogMode::Exp ? 0.25f : 0.18f;
    state.fog.start = 2.0f;
    state.fog.end = 11.0f;
    return state;
}

TEST(Conformance, FoggedLines) {
    Bundle b = newBundle("lines_fog");
    const Mesh& grid = b.keep(makeLineGrid(24, 4.0f));
    const PipelineState s = fogFloorState(FogMode::Linear);
    b.scene.draws.push_back({s, grid.arrays(), grid.indices, ReferencePrimitive::Lines});
    expectLinesMatchMesa(b, 99.5);
}

TEST(Conformance, FoggedPoints) {
    Bundle b = newBundle("points_fog");
    Mesh grid = makeLineGrid(24, 4.0f);
    grid.indices = vertexIndices(grid);
    const Mesh& points = b.keep(std::move(grid));
    PipelineState s = fogFloorState(FogMode::Exp);
    s.pointSize = 3;
    // Under softpipe 97.5 % of all pixels: unfogged points would still reach 95.8 %.
    b.scene.draws.push_back({s, points.arrays(), points.indices, ReferencePrimitive::Points});
    expectLinesMatchMesa(b, 99.5, 97.5);
}

// The floor of lines or points textured with a checkerboard (LINEAR both ways, so the level of
// detail, where GL's line formula and Mesa's per-quad one differ, does not show), MODULATE.
PipelineState texturedFloorLinesState(const Texture& texture) {
    PipelineState s = fogFloorState(FogMode::Linear);
    s.fog.enabled = false;
    s.texture.enabled = true;
    s.texture.texture = &texture;
    s.texture.sampler = samplerOf(TextureFilter::Linear, TextureFilter::Linear);
    s.texture.envMode = TextureEnvMode::Modulate;
    return s;
}

TEST(Conformance, TexturedLines) {
    TexturedBundle t = newTexturedBundle("lines_textured");
    const Mesh& grid = t.bundle.keep(makeLineGrid(16, 4.0f));
    const Texture& tex = t.keep(makeCheckerTexture(32, 32, 4));
    PipelineState s = texturedFloorLinesState(tex);
    s.lineWidth = 2;
    t.bundle.scene.draws.push_back({s, grid.arrays(), grid.indices, ReferencePrimitive::Lines});
    expectLinesMatchMesa(t.bundle, 98.5);
}

TEST(Conformance, TexturedPoints) {
    TexturedBundle t = newTexturedBundle("points_textured");
    Mesh grid = makeLineGrid(24, 4.0f);
    grid.indices = vertexIndices(grid);
    const Mesh& points = t.bundle.keep(std::move(grid));
    const Texture& tex = t.keep(makeCheckerTexture(32, 32, 4));
    PipelineState s = texturedFloorLinesState(tex);
    s.pointSize = 4;
    t.bundle.scene.draws.push_back(
        {s, points.arrays(), points.indices, ReferencePrimitive::Points});
    expectLinesMatchMesa(t.bundle, 99.5);
}

TEST(Conformance, FoggedWireframePolygonModeLine) {
    // The lit wireframe sphere of WireframePolygonModeLine in GL_EXP2 fog over its depth.
    Bundle b = newBundle("wireframe_fog");
    const Mesh& sphere = b.keep(makeSphere(800));
    PipelineState s = makeStandardState(kWidth, kHeight);
    s.frontMaterial = materialPreset("gold");
    s.polygonModeFront = s.polygonModeBack = PolygonMode::Line;
    s.cull = CullMode::Back;
    s.fog.enabled = true;
    s.fog.mode = FogMode::Exp2;
    s.fog.density = 0.3f;
    s.fog.color = {0.6f, 0.65f, 0.75f, 1.0f};
    b.draw(sphere, s);
    expectLinesMatchMesa(b, 99.0);
}

// The scissor test (4.1.2) on draws and on glClear (4.2.3): a lit sphere over the whole view;
// then, inside one box, colour and depth cleared and a second sphere drawn; then a third sphere
// drawn only inside another box that overlaps the first, against the depth left by both.
TEST(Conformance, ScissoredDrawsAndClears) {
    Bundle b = newBundle("scissor");
    const Mesh& big = b.keep(makeSphere(6000, 1.2f));
    const Mesh& left = b.keep(makeSphere(4000, 0.8f, {-0.6f, 0.2f, 0.5f}));
    const Mesh& right = b.keep(makeSphere(4000, 0.7f, {0.7f, -0.3f, 0.6f}));
    PipelineState state = cameraState({0.4f, 0.6f, 6.0f}, {0, 0, 0}, 3.0f, 10.0f);
    state.frontMaterial = materialPreset("pearl");
    b.draw(big, state);
    state.scissor = {true, 37, 21, 150, 170};
    state.frontMaterial = materialPreset("ruby");
    b.draw(left, state);
    b.scene.draws.back().clearBefore = kClearColor | kClearDepth;
    state.scissor = {true, 120, 60, 161, 250}; // beyond the top edge
    state.frontMaterial = materialPreset("emerald");
    b.draw(right, state);
    expectMatchesMesa(b);
}

// Unlit window-filling quads (identity matrices), for stencil-masked fills.
Mesh screenQuad(float z = 0.0f) {
    Mesh m;
    m.positions = {{-1.02f, -1.02f, z}, {1.02f, -1.02f, z}, {1.02f, 1.02f, z}, {-1.02f, 1.02f, z}};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

PipelineState screenQuadState(glm::vec4 color, CompareFunc func, int ref) {
    PipelineState s;
    s.viewport = {0, 0, kWidth, kHeight, 0.0f, 1.0f};
    s.currentColor = color;
    s.stencil.enabled = true;
    s.stencil.func = func;
    s.stencil.ref = ref;
    return s;
}

// The cut-section cap by stencil parity: a lit sphere cut open by a user clip plane; the stencil
// cleared, the cut sphere drawn again with colour and depth writes off, depth test and culling
// off, stencil INVERT (odd counts mark where the plane passes inside the solid); then a quad in
// the plane, clip plane off, unlit, depth test LESS, stencil NOTEQUAL 0: the cap.
TEST(Conformance, StencilParityCap) {
    Bundle b = newBundle("stencil_cap");
    const Mesh& sphere = b.keep(makeSphere(6000));
    Mesh cap;
    cap.positions = {
        {-1.5f, -1.5f, 0.3f}, {1.5f, -1.5f, 0.3f}, {1.5f, 1.5f, 0.3f}, {-1.5f, 1.5f, 0.3f}};
    cap.indices = {0, 1, 2, 0, 2, 3};
    const Mesh& quad = b.keep(std::move(cap));
    PipelineState state = cameraState({2.5f, 2.0f, 4.5f}, {0, 0, 0}, 2.0f, 9.0f);
    state.lightModel.twoSide = true;
    state.frontMaterial = materialPreset("gold");
    state.backMaterial = materialPreset("emerald");
    const glm::vec4 plane{0.0f, 0.0f, -1.0f, 0.3f}; // keeps z <= 0.3
    state.clipPlanes[0] = {true, eyeClipPlane(state.modelview, plane)};
    b.draw(sphere, state);
    PipelineState parity = state;
    parity.colorMask = {false, false, false, false};
    parity.depthMask = false;
    parity.depthTest = false;
    parity.stencil = {
        true, CompareFunc::Always, 0, 0xff, StencilOp::Keep, StencilOp::Keep, StencilOp::Invert};
    b.draw(sphere, parity);
    b.scene.draws.back().clearBefore = kClearStencil;
    PipelineState capState = state;
    capState.clipPlanes[0].enabled = false;
    capState.lighting = false;
    capState.currentColor = {0.55f, 0.45f, 0.2f, 1.0f};
    capState.stencil = {
        true, CompareFunc::NotEqual, 0, 0xff, StencilOp::Keep, StencilOp::Keep, StencilOp::Keep};
    b.draw(quad, capState);
    expectMatchesMesa(b);
}

// Stencil actions: spheres (back faces culled) counted with INCR, one painted with REPLACE 7,
// one with the depth test on against the lit picture: DECR where it is in front, INCR_WRAP
// where it is hidden (dpfail), KEEP where the count test fails; then window-filling quads
// coloured by the stencil value (EQUAL 1, 2, 7, 6 and 8; GREATER 3 with a value mask).
TEST(Conformance, StencilActions) {
    Bundle b = newBundle("stencil_ops");
    const Mesh& left = b.keep(makeSphere(4000, 0.9f, {-0.6f, 0.3f, 0}));
    const Mesh& right = b.keep(makeSphere(4000, 0.9f, {0.5f, 0.2f, -0.3f}));
    const Mesh& low = b.keep(makeSphere(3000, 0.6f, {0.0f, -0.7f, 0.4f}));
    const Mesh& probe = b.keep(makeSphere(3000, 0.7f, {-0.2f, 0.6f, -0.9f}));
    const Mesh& quad = b.keep(screenQuad());
    b.scene.clearStencil = 0;
    PipelineState lit = cameraState({0.3f, 0.4f, 6.0f}, {0, 0, 0}, 3.0f, 10.0f);
    lit.frontMaterial = materialPreset("silver");
    lit.cull = CullMode::Back;
    b.draw(left, lit);
    b.draw(right, lit);
    b.draw(low, lit);
    PipelineState count = lit;
    count.colorMask = {false, false, false, false};
    count.depthTest = false;
    count.stencil = {true,           CompareFunc::Always, 0, 0xff, StencilOp::Keep, StencilOp::Keep,
                     StencilOp::Incr};
    b.draw(left, count);
    b.draw(right, count);
    PipelineState replace = count;
    replace.stencil.depthPass = StencilOp::Replace;
    replace.stencil.ref = 7;
    b.draw(low, replace);
    PipelineState depthOps = count;
    depthOps.depthTest = true;
    depthOps.depthMask = false;
    depthOps.stencil = {true,           CompareFunc::Greater, 5,
                        0xff,           StencilOp::Keep,      StencilOp::IncrWrap,
                        StencilOp::Decr}; // 5 > stored: the counted spheres, not the REPLACE one
    b.draw(probe, depthOps);
    const std::pair<glm::vec4, int> fills[] = {{{0.9f, 0.2f, 0.1f, 1}, 1},
                                               {{0.1f, 0.8f, 0.2f, 1}, 2},
                                               {{0.2f, 0.3f, 0.9f, 1}, 7},
                                               {{0.9f, 0.9f, 0.1f, 1}, 3}};
    for (const auto& [color, value] : fills)
        b.draw(quad, screenQuadState(color, CompareFunc::Equal, value));
    PipelineState masked = screenQuadState({0.8f, 0.3f, 0.8f, 1}, CompareFunc::Less, 0);
    masked.stencil.valueMask = 0x04; // 0 < (stored & 4): stored 4..7 (the REPLACE sphere: 7)
    masked.colorMask = {true, false, false, false};
    b.draw(quad, masked);
    expectMatchesMesa(b);
}

// Transparency as VRML browsers draw it: an opaque box, then three lit spheres with diffuse
// alpha 0.35-0.6 sorted back to front, blended SRC_ALPHA / ONE_MINUS_SRC_ALPHA with the depth
// test on and depth writes off (4.1.8; the lit alpha is the diffuse alpha, 2.14.1), back faces
// culled.
TEST(Conformance, BlendedTransparentSpheres) {
    Bundle b = newBundle("blend_transparent");
    const Mesh& box = b.keep(makeBox({-1.6f, -1.0f, -1.4f}, {0.2f, 0.1f, -0.6f}));
    const Mesh& far = b.keep(makeSphere(5000, 0.8f, {0.6f, 0.3f, -0.8f}));
    const Mesh& middle = b.keep(makeSphere(5000, 0.7f, {-0.5f, 0.0f, 0.0f}));
    const Mesh& near = b.keep(makeSphere(5000, 0.55f, {0.3f, -0.35f, 0.8f}));
    PipelineState state = cameraState({0.5f, 0.8f, 6.5f}, {0, 0, 0}, 3.0f, 10.0f);
    state.frontMaterial = materialPreset("cyan-plastic");
    state.lights[1] = directionalLight({-0.5f, 0.7f, 0.4f}, 0.4f, 0.3f);
    b.draw(box, state);
    PipelineState glass = state;
    glass.cull = CullMode::Back;
    glass.depthMask = false;
    glass.blend = {true, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha};
    const std::pair<const Mesh*, std::pair<const char*, float>> spheres[] = {
        {&far, {"ruby", 0.6f}}, {&middle, {"emerald", 0.45f}}, {&near, {"gold", 0.35f}}};
    for (const auto& [mesh, look] : spheres) {
        glass.frontMaterial = materialPreset(look.first);
        glass.frontMaterial.diffuse.a = look.second;
        b.draw(*mesh, glass);
    }
    expectMatchesMesa(b);
}

// Additive blending (ONE / ONE, depth test off): three overlapping unlit-ish spheres sum and
// saturate; then a DST_COLOR / ZERO (modulate) sphere and a REVERSE_SUBTRACT one over them.
TEST(Conformance, AdditiveAndOtherBlendFactors) {
    Bundle b = newBundle("blend_additive");
    const Mesh& a = b.keep(makeSphere(4000, 0.8f, {-0.5f, 0.3f, 0}));
    const Mesh& c = b.keep(makeSphere(4000, 0.8f, {0.5f, 0.3f, 0}));
    const Mesh& d = b.keep(makeSphere(4000, 0.8f, {0.0f, -0.45f, 0}));
    const Mesh& e = b.keep(makeSphere(3000, 0.5f, {-0.9f, -0.6f, 0.5f}));
    const Mesh& f = b.keep(makeSphere(3000, 0.45f, {0.9f, -0.6f, 0.5f}));
    PipelineState state = cameraState({0, 0, 6.0f}, {0, 0, 0}, 3.0f, 10.0f);
    state.depthTest = false;
    state.cull = CullMode::Back;
    state.blend = {true, BlendFactor::One, BlendFactor::One};
    const char* looks[] = {"ruby", "emerald", "turquoise"};
    const Mesh* meshes[] = {&a, &c, &d};
    for (int i = 0; i < 3; ++i) {
        state.frontMaterial = materialPreset(looks[i]);
        b.draw(*meshes[i], state);
    }
    state.blend = {true, BlendFactor::DstColor, BlendFactor::Zero};
    state.frontMaterial = materialPreset("pearl");
    b.draw(e, state);
    state.blend = {true,
                   BlendFactor::ConstantColor,
                   BlendFactor::One,
                   BlendEquation::ReverseSubtract,
                   {0.9f, 0.5f, 0.2f, 0.0f}}; // alpha kept
    state.frontMaterial = materialPreset("silver");
    b.draw(f, state);
    expectMatchesMesa(b);
}

} // namespace
} // namespace facet::test
