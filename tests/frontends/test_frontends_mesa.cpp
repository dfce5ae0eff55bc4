// The viewer's pictures against Mesa (label: conformance): models drawn with the exact draw
// calls of `facet render` (viewerPipelineState + applySceneLights + shapePipelineState)
// through facet::Renderer and through OSMesa's fixed pipeline, compared pixel by pixel with the
// conformance tests' tolerance (2/255 per channel on 99.5 % of the pixels).
// - The sample STL: facet's side is renderScene() in-process, with several view / material /
//   shading / culling settings.
// - VRML scenes (tests/data/vrml/conformance/*.wrl: colours per vertex and per face, VRML 1.0
//   material bindings, nested transforms with DEF/USE, concave faces, the file's lights and
//   viewpoint): facet's side is the real `facet render FILE -o PNG` (runRender, the PNG read
//   back); Mesa gets the draw calls rebuilt from the same RenderRequest the command line gave,
//   the file's viewpoint, background and lights included. Both pictures of every VRML scene are
//   written to BUILD/test-output/vrml_mesa_NAME.{facet,mesa}.png.
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/render_command.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/materials.h"
#include "frontends/viewer/scene_draw.h"
#include "tests/reference/osmesa_renderer.h"
#include "tests/support/image_compare.h"
#include "tests/support/parse_args.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <gtest/gtest.h>
#include <memory>
#include <sstream>
#include <vector>

namespace facet {
namespace {

constexpr int kTolerance = 2;            // per channel, out of 255
constexpr double kRequiredWithin = 99.5; // percent of pixels
constexpr double kRequiredCovered = 5.0; // percent of the Mesa picture not the clear colour

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";
const std::string kVrmlDir = std::string(FACET_TEST_DATA_DIR) + "/vrml/conformance/";

// The draw calls renderScene() issues for `scene`, as a Mesa reference scene. The arrays point
// into scene.meshes, which must outlive the result.
test::ReferenceScene viewerDrawCalls(const std::string& name, const Scene& scene,
                                     const Camera& camera, const DrawSettings& settings, int width,
                                     int height) {
    test::ReferenceScene reference;
    reference.name = name;
    reference.width = width;
    reference.height = height;
    reference.clearColor = settings.background;
    PipelineState base = viewerPipelineState(camera, width, height, settings);
    applySceneLights(base, scene, base.modelview);
    applySceneFog(base, scene);
    if (settings.fog) base.fog = *settings.fog; // --fog, as renderScene()
    if (settings.grid.lines)                    // --grid, before the shapes as renderScene()
        reference.draws.push_back({floorGridState(base, settings.grid.color),
                                   {settings.grid.lines->positions, {}, {}},
                                   settings.grid.lines->indices,
                                   test::ReferencePrimitive::Lines});
    // Billboards and LODs resolved for the camera, as renderScene() does.
    const std::vector<ShapeView> views = resolveView(scene, sceneViewer(camera));
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        PipelineState state;
        VertexArrays arrays;
        std::span<const std::uint32_t> indices;
        if (shapeDraw(scene, i, base, settings, views, state, arrays, indices)) // as drawScene()
            reference.draws.push_back({state, arrays, indices});
    }
    return reference;
}

struct Agreement {
    double withinPercent = 0;
    double coveredPercent = 0; // of the Mesa picture: pixels not the clear colour
    test::ImageDiff diff;
};

Agreement agreement(const Image& ours, const Image& mesa, glm::vec4 clearColor) {
    Agreement result;
    result.diff = test::compareImages(ours, mesa, kTolerance);
    const double pixels = static_cast<double>(mesa.width) * mesa.height;
    result.withinPercent =
        100.0 * (pixels - static_cast<double>(result.diff.differingPixels)) / pixels;
    const std::uint32_t clear = packRgba8(clearColor);
    std::size_t covered = 0;
    for (std::size_t i = 0; i + 3 < mesa.rgba.size(); i += 4) {
        const std::uint32_t p = std::uint32_t(mesa.rgba[i]) | std::uint32_t(mesa.rgba[i + 1]) << 8 |
                                std::uint32_t(mesa.rgba[i + 2]) << 16 |
                                std::uint32_t(mesa.rgba[i + 3]) << 24;
        covered += p != clear;
    }
    result.coveredPercent = 100.0 * static_cast<double>(covered) / pixels;
    return result;
}

void printAgreement(const char* tag, const std::string& name, const Agreement& a) {
    std::printf("[%s] %-28s %7.3f %% within %d/255, max difference %3d, %5zu pixels differ, "
                "%5.1f %% covered\n",
                tag, name.c_str(), a.withinPercent, kTolerance, a.diff.maxChannelDifference,
                a.diff.differingPixels, a.coveredPercent);
    if (a.diff.differingPixels > 0) std::printf("%s", a.diff.firstDifferences.c_str());
}

// ---------------------------------------------------------------------------------------------
// The sample STL, renderScene() in-process.

struct Case {
    const char* name;
    ViewName view;
    const char* material;
    ShadeModel shading;
    CullMode cull;
    bool twoSided;
};

class ViewerVersusMesa : public ::testing::TestWithParam<Case> {};

TEST_P(ViewerVersusMesa, SampleMatches) {
    const Case& c = GetParam();
    const int width = 320, height = 240;
    static const Scene scene = loadModel(kSample, StlOptions{});

    DrawSettings settings;
    settings.material = *findMaterial(c.material);
    settings.overrideFileMaterials = true;
    settings.shading = c.shading;
    settings.cull = c.cull;
    settings.twoSidedLighting = c.twoSided;
    Camera camera = resolveCamera(sceneBounds(scene), c.view, UpAxis::PosZ, CameraOverrides{},
                                  static_cast<float>(width) / height);

    Renderer renderer(2);
    Framebuffer ours;
    ours.resize(width, height);
    DrawScratch scratch;
    renderScene(renderer, ours, scene, camera, settings, scratch);
    Framebuffer mesa =
        test::renderWithMesa(viewerDrawCalls(c.name, scene, camera, settings, width, height));

    const Agreement a = agreement(test::toImage(ours), test::toImage(mesa), settings.background);
    printAgreement("viewer vs mesa", c.name, a);
    if (a.withinPercent < kRequiredWithin) {
        writePng(test::testOutputPath(std::string("frontends_mesa_") + c.name + ".facet.png"),
                 test::toImage(ours));
        writePng(test::testOutputPath(std::string("frontends_mesa_") + c.name + ".mesa.png"),
                 test::toImage(mesa));
    }
    EXPECT_GE(a.withinPercent, kRequiredWithin) << "first differences (facet vs Mesa):\n"
                                                << a.diff.firstDifferences;
}

INSTANTIATE_TEST_SUITE_P(
    Bracket, ViewerVersusMesa,
    ::testing::Values(
        Case{"iso_default", ViewName::Iso, "default", ShadeModel::Smooth, CullMode::None, true},
        Case{"front_chrome_flat", ViewName::Front, "chrome", ShadeModel::Flat, CullMode::None,
             true},
        Case{"top_gold_culled", ViewName::Top, "gold", ShadeModel::Smooth, CullMode::Back, true},
        Case{"bottom_ruby_one_sided", ViewName::Bottom, "ruby", ShadeModel::Smooth, CullMode::None,
             false},
        Case{"right_brass", ViewName::Right, "brass", ShadeModel::Smooth, CullMode::Front, true}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

// ---------------------------------------------------------------------------------------------
// VRML scenes through `facet render`.

constexpr int kVrmlWidth = 256;
constexpr int kVrmlHeight = 192;

// The RenderRequest `facet ARGS...` makes (args without the program name, "render" first).
RenderRequest parseRenderRequest(const std::vector<std::string>& args) {
    EXPECT_EQ(args.at(0), "render");
    try {
        return test::parseRenderArgs({args.begin() + 1, args.end()});
    } catch (const std::exception& e) {
        ADD_FAILURE() << "bad command line: " << e.what();
        return RenderRequest{};
    }
}

// What runRender() draws for `request` (frontends/viewer/frame.h renderFrame), as the camera
// and settings its draw calls are rebuilt from for Mesa: the model loaded the same way, the
// same frameCamera() and drawSettings().
struct ViewerFrame {
    Scene scene;
    Camera camera;
    DrawSettings settings;
    std::unique_ptr<FrameResources> resources; // settings.textures points here, as in renderFrame
};

ViewerFrame viewerFrame(const RenderRequest& request) {
    ViewerFrame frame;
    ModelOptions options;
    options.stl = request.stl;
    options.vrml.allowInline = request.allowInline;
    frame.scene = loadModel(request.models.front(), options);
    frame.resources = std::make_unique<FrameResources>(prepareFrameResources(frame.scene));
    frame.settings = frameDrawSettings(frame.scene, request.view, *frame.resources);
    frame.camera =
        frameCamera(frame.scene, *frame.resources, request.view, request.width, request.height);
    // The camera-dependent parts renderFrame() adds: --fog and --grid.
    frame.settings.fog = resolveFog(request.view.fog, frame.camera, frame.resources->bounds,
                                    glm::vec3(frame.settings.background));
    frame.settings.grid = prepareFloorGrid(request.view.grid, frame.resources->bounds,
                                           request.view.up, frame.resources->grid);
    return frame;
}

// "vrml_mesa_", plus the driver when it is not the default llvmpipe, so that a softpipe run
// (GALLIUM_DRIVER=softpipe) does not overwrite the llvmpipe pictures.
std::string vrmlOutputPrefix() {
    const char* driver = std::getenv("GALLIUM_DRIVER");
    if (!driver || std::string(driver) == "llvmpipe") return "vrml_mesa_";
    return std::string("vrml_mesa_") + driver + "_";
}

struct VrmlRun {
    Image facet;
    Image mesa;
    Agreement measured;
    ViewerFrame frame;
};

// `facet render FILE -o BUILD/test-output/vrml_mesa_NAME.facet.png --resolution 256,192 EXTRA`,
// and the same draw calls through Mesa (written beside it as .mesa.png). `tamper` may change
// the Mesa draws (the negative control); it is called with the reference scene and the frame.
VrmlRun renderVrmlBothWays(
    const std::string& name, const std::string& file, const std::vector<std::string>& extra,
    const std::function<void(test::ReferenceScene&, ViewerFrame&)>& tamper = nullptr) {
    VrmlRun run;
    const std::string facetPng = test::testOutputPath(vrmlOutputPrefix() + name + ".facet.png");
    const std::string resolution = std::to_string(kVrmlWidth) + "," + std::to_string(kVrmlHeight);
    std::vector<std::string> args = {"render",       kVrmlDir + file, "-o",        facetPng,
                                     "--resolution", resolution,      "--threads", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RenderRequest request = parseRenderRequest(args);

    std::ostringstream out, err;
    EXPECT_EQ(runRender(request, out, err), 0) << err.str();
    EXPECT_EQ(err.str(), "") << "facet render warned about " << file;
    run.facet = readImage(facetPng);

    run.frame = viewerFrame(request);
    test::ReferenceScene reference = viewerDrawCalls(
        name, run.frame.scene, run.frame.camera, run.frame.settings, request.width, request.height);
    if (tamper) tamper(reference, run.frame);
    run.mesa = test::toImage(test::renderWithMesa(reference));
    if (!tamper) writePng(test::testOutputPath(vrmlOutputPrefix() + name + ".mesa.png"), run.mesa);
    run.measured = agreement(run.facet, run.mesa, run.frame.settings.background);
    return run;
}

struct VrmlCase {
    const char* name;
    const char* file;
    std::vector<std::string> extraArgs;
};

class VrmlVersusMesa : public ::testing::TestWithParam<VrmlCase> {};

TEST_P(VrmlVersusMesa, SceneMatches) {
    const VrmlCase& c = GetParam();
    const VrmlRun run = renderVrmlBothWays(c.name, c.file, c.extraArgs);
    printAgreement("vrml vs mesa", c.name, run.measured);
    ASSERT_EQ(run.facet.width, kVrmlWidth);
    ASSERT_EQ(run.facet.height, kVrmlHeight);
    EXPECT_GE(run.measured.coveredPercent, kRequiredCovered)
        << "the Mesa picture of " << c.name << " is nearly empty";
    EXPECT_GE(run.measured.withinPercent, kRequiredWithin)
        << c.name << ": first differences (facet vs Mesa):\n"
        << run.measured.diff.firstDifferences;
}

INSTANTIATE_TEST_SUITE_P(
    Vrml, VrmlVersusMesa,
    ::testing::Values(
        VrmlCase{"vertex_colors", "vertex_colors_v2.wrl", {"--view", "iso"}},
        VrmlCase{"face_colors", "face_colors_v2.wrl", {"--view", "iso"}},
        VrmlCase{"face_materials_v1", "face_materials_v1.wrl", {"--view", "iso"}},
        VrmlCase{"transforms_def_use", "transforms_v2.wrl", {}},
        VrmlCase{"concave", "concave_v2.wrl", {}},
        VrmlCase{"lights_viewpoint", "lights_v2.wrl", {}},
        // The same lit scene from its Viewpoint, flat shaded and back faces culled.
        VrmlCase{"lights_flat_culled", "lights_v2.wrl", {"--shading", "flat", "--cull", "back"}},
        // DirectionalLights scoped to their groups, Extrusions, a Billboard and an LOD.
        VrmlCase{"scoped_lights_view_nodes", "scoped_view_v2.wrl", {}},
        // PixelTextures by the VRML lighting rules (scene_textures.h), lit and unlit, RGB,
        // RGBA and intensity, a TextureTransform, a clamped texture.
        VrmlCase{"textures", "textures_v2.wrl", {}},
        // Extrusions with their VRML97 6.18.1 texture coordinates (the golden scene of
        // tests/frontends/test_info_convert.cpp): seams, caps, a clamped PixelTexture.
        VrmlCase{"textured_extrusion", "../extrusion_texture_v2.wrl", {}},
        // VRML97 Fog, LINEAR and EXPONENTIAL (scene_draw.h applySceneFog).
        VrmlCase{"fog_linear", "fog_linear_v2.wrl", {}},
        VrmlCase{"fog_exponential", "fog_exp_v2.wrl", {}},
        // --fog with its defaults (frontends/viewer/fog_settings.h), --camera-orthographic,
        // --camera-azimuth-angle / -elevation-angle, --grid (GL lines) fogged.
        VrmlCase{"cli_fog_linear", "transforms_v2.wrl", {"--view", "iso", "--fog", "linear"}},
        VrmlCase{"cli_fog_exp2", "transforms_v2.wrl", {"--view", "iso", "--fog", "exp2"}},
        VrmlCase{"cli_fog_exp_colored",
                 "lights_v2.wrl",
                 {"--fog", "exp", "--fog-density", "0.05", "--fog-color", "0.6,0.7,0.9"}},
        VrmlCase{
            "cli_orthographic", "transforms_v2.wrl", {"--view", "iso", "--camera-orthographic"}},
        VrmlCase{"cli_orthographic_viewpoint", "lights_v2.wrl", {"--camera-orthographic"}},
        VrmlCase{
            "cli_azimuth_elevation",
            "transforms_v2.wrl",
            {"--view", "iso", "--camera-azimuth-angle", "30", "--camera-elevation-angle", "20"}},
        VrmlCase{
            "cli_grid_fog", "transforms_v2.wrl", {"--view", "iso", "--grid", "--fog", "linear"}},
        VrmlCase{"cli_walk_grid", "transforms_v2.wrl", {"--walk", "--grid"}}),
    [](const ::testing::TestParamInfo<VrmlCase>& p) { return std::string(p.param.name); });

// `--texture` (frontends/viewer/texture_mapping.h): the sample bracket with the project's wood and
// marble images in each mapping (planar as OBJECT_LINEAR texgen, the others as generated
// coordinates per triangle corner), and VRML scenes: shapes placed by transforms (texgen planes
// taken to object coordinates) and textured shapes keeping their coordinates.
const std::string kImages = std::string(FACET_SOURCE_DIR) + "/tests/data/images/";
constexpr const char* kBracket = "../../../../samples/bracket.stl"; // from kVrmlDir
const std::vector<std::string> kIso{"--up", "+Z", "--view", "iso"};

std::vector<std::string> withTexture(std::vector<std::string> args, const std::string& image,
                                     std::vector<std::string> more = {}) {
    args.insert(args.end(), {"--texture", kImages + image});
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

INSTANTIATE_TEST_SUITE_P(
    ModelTexture, VrmlVersusMesa,
    ::testing::Values(
        VrmlCase{"bracket_wood_planar", kBracket, withTexture(kIso, "wood.png")},
        VrmlCase{"bracket_wood_planar_yz_k3", kBracket,
                 withTexture(kIso, "wood.png",
                             {"--texture-mapping", "planar-yz", "--texture-repeat", "3"})},
        VrmlCase{"bracket_marble_box", kBracket,
                 withTexture(kIso, "marble.png", {"--texture-mapping", "box"})},
        VrmlCase{"bracket_wood_cylinder", kBracket,
                 withTexture(kIso, "wood.png", {"--texture-mapping", "cylinder"})},
        VrmlCase{"bracket_marble_sphere", kBracket,
                 withTexture(kIso, "marble.png",
                             {"--texture-mapping", "sphere", "--texture-repeat", "2"})},
        VrmlCase{"transforms_wood_planar", "transforms_v2.wrl", withTexture({}, "wood.png")},
        VrmlCase{"textures_marble_own_coords", "textures_v2.wrl", withTexture({}, "marble.png")}),
    [](const ::testing::TestParamInfo<VrmlCase>& p) { return std::string(p.param.name); });

// The scenes exercise what they claim (else the comparison above proves less than it says).
double triangleArea(const Mesh& mesh) {
    double area = 0;
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const glm::dvec3 a = mesh.positions[mesh.indices[i]];
        const glm::dvec3 b = mesh.positions[mesh.indices[i + 1]];
        const glm::dvec3 c = mesh.positions[mesh.indices[i + 2]];
        area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    return area;
}

TEST(VrmlConformanceScenes, ScopedViewSceneExercisesWhatItClaims) {
    const Scene s = loadModel(kVrmlDir + "scoped_view_v2.wrl", ModelOptions{});
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_TRUE(s.lights[0].global); // the PointLight
    EXPECT_FALSE(s.lights[1].global);
    EXPECT_FALSE(s.lights[2].global);
    ASSERT_EQ(s.shapes.size(), 6u); // vase, panel, box, torus, LOD sphere, LOD cylinder
    EXPECT_EQ(s.shapes[0].scopedLights, (std::vector<std::uint32_t>{1}));
    EXPECT_EQ(s.shapes[1].scopedLights, (std::vector<std::uint32_t>{1}));
    EXPECT_EQ(s.shapes[2].scopedLights, (std::vector<std::uint32_t>{2}));
    EXPECT_EQ(s.shapes[3].scopedLights, (std::vector<std::uint32_t>{2}));
    EXPECT_TRUE(s.shapes[4].scopedLights.empty());
    ASSERT_EQ(s.viewNodes.size(), 2u);
    RenderRequest request = parseRenderRequest(
        {"render", kVrmlDir + "scoped_view_v2.wrl", "-o", "unused.png", "--resolution", "256,192"});
    const ViewerFrame frame = viewerFrame(request);
    const std::vector<ShapeView> views = resolveView(frame.scene, sceneViewer(frame.camera));
    EXPECT_FALSE(views[4].drawn); // 10 from the eye, range 8: the second level
    EXPECT_TRUE(views[5].drawn);
    EXPECT_NE(views[1].transform, frame.scene.shapes[1].transform); // the Billboard turned
}

TEST(VrmlConformanceScenes, ExerciseWhatTheyClaim) {
    ModelOptions options;
    // Concave faces: the triangles cover exactly the star and the L (a fan from the first
    // corner would overlap and stick out, so its area would differ).
    const Scene concave = loadModel(kVrmlDir + "concave_v2.wrl", options);
    ASSERT_EQ(concave.meshes.size(), 2u);
    EXPECT_EQ(concave.meshes[0].triangleCount(), 8u);
    EXPECT_EQ(concave.meshes[1].triangleCount(), 4u);
    EXPECT_NEAR(triangleArea(concave.meshes[0]), 1.76330, 1e-4);
    EXPECT_NEAR(triangleArea(concave.meshes[1]), 1.86, 1e-5);

    // Colours: per vertex and per face come as colour arrays (GL_COLOR_MATERIAL).
    for (const char* file :
         {"vertex_colors_v2.wrl", "face_colors_v2.wrl", "face_materials_v1.wrl"}) {
        const Scene scene = loadModel(kVrmlDir + file, options);
        ASSERT_FALSE(scene.meshes.empty()) << file;
        for (const Mesh& mesh : scene.meshes)
            EXPECT_EQ(mesh.colors.size(), mesh.positions.size()) << file;
    }

    // DEF/USE: the Post (box + cone) drawn three times, the Ball sphere twice, one slab.
    const Scene transforms = loadModel(kVrmlDir + "transforms_v2.wrl", options);
    EXPECT_EQ(transforms.shapes.size(), 1u + 3u * 2u + 2u);
    EXPECT_EQ(transforms.meshes.size(), 4u);
    EXPECT_EQ(transforms.viewpoints.size(), 1u);

    // Lights: no headlight, a PointLight and a SpotLight, one Viewpoint.
    const Scene lights = loadModel(kVrmlDir + "lights_v2.wrl", options);
    EXPECT_EQ(lights.headlight, std::optional<bool>(false));
    ASSERT_EQ(lights.lights.size(), 2u);
    EXPECT_EQ(lights.lights[0].kind, SceneLight::Kind::Point);
    EXPECT_EQ(lights.lights[1].kind, SceneLight::Kind::Spot);
    EXPECT_EQ(lights.viewpoints.size(), 1u);
}

// The comparison has teeth: Mesa given the per-face colour cube with its colours 10/255 redder
// (as if facet had read a wrong colour) must fall below the threshold.
TEST(VrmlConformanceScenes, ComparisonDetectsAWrongColor) {
    std::vector<glm::u8vec4> redder;
    const VrmlRun run =
        renderVrmlBothWays("face_colors_wrong", "face_colors_v2.wrl", {"--view", "iso"},
                           [&](test::ReferenceScene& reference, ViewerFrame&) {
                               ASSERT_FALSE(reference.draws.empty());
                               redder.assign(reference.draws[0].vertices.colors.begin(),
                                             reference.draws[0].vertices.colors.end());
                               ASSERT_FALSE(redder.empty());
                               for (glm::u8vec4& c : redder)
                                   c.r = static_cast<std::uint8_t>(std::min(255, c.r + 10));
                               reference.draws[0].vertices.colors = redder;
                           });
    std::printf("[vrml vs mesa] %-28s %7.3f %% within %d/255 (must be below %.1f)\n",
                "face_colors_wrong", run.measured.withinPercent, kTolerance, kRequiredWithin);
    EXPECT_LT(run.measured.withinPercent, kRequiredWithin);
}

} // namespace
} // namespace facet
