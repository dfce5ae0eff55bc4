// Tests of frontends/viewer/cut_sections.h and frontends/cli/cut_options.h: --cut planes from
// names and bounds, in world coordinates through VRML transforms, the cap geometry, the
// options' bad values, and goldens of the sample model and a VRML file cut (and capped).
#include "frontends/cli/cli.h"
#include "frontends/cli/render_command.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/cut_sections.h"
#include "frontends/viewer/load_model.h"
#include "tests/support/golden_scenes.h"
#include "tests/support/image_compare.h"
#include "tests/support/parse_args.h"
#include "tests/support/test_files.h"

#include <cmath>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";
const std::string kCutVrml = std::string(FACET_SOURCE_DIR) + "/tests/data/vrml/cut_sections_v2.wrl";

test::RunResult run(const std::vector<std::string>& args) {
    return test::runCapturing(runFacetCommandLine, args);
}

// `render ARGS...` as the CLI parses it (tests/support/parse_args.h).
constexpr auto parse = test::parseRenderArgs;

// The sample's bounds as `facet info` prints them: min -60 -25 0, max 60 25 40.
Bounds bracketBounds() {
    Bounds b;
    b.extend(glm::vec3(-60, -25, 0));
    b.extend(glm::vec3(60, 25, 40));
    return b;
}

glm::vec4 named(const char* text, float offset = 0) {
    std::optional<CutPlaneChoice> choice = parseCutPlane(text);
    EXPECT_TRUE(choice) << text;
    return choice ? worldCutPlane(*choice, bracketBounds(), offset) : glm::vec4(0);
}

TEST(CutPlanes, NamedPlanesPassThroughTheBoxCentreAndKeepTheirHalf) {
    // Centre (0, 0, 20). xy keeps z <= 20: -z + 20 >= 0; -xy keeps z >= 20.
    EXPECT_EQ(named("xy"), glm::vec4(0, 0, -1, 20));
    EXPECT_EQ(named("-xy"), glm::vec4(0, 0, 1, -20));
    EXPECT_EQ(named("xz"), glm::vec4(0, -1, 0, 0));
    EXPECT_EQ(named("-xz"), glm::vec4(0, 1, 0, 0));
    EXPECT_EQ(named("yz"), glm::vec4(-1, 0, 0, 0));
    EXPECT_EQ(named("-yz"), glm::vec4(1, 0, 0, 0));
    // An off-centre box: each plane goes through its own axis' centre.
    Bounds b;
    b.extend(glm::vec3(1, 2, 3));
    b.extend(glm::vec3(5, 10, 7));
    EXPECT_EQ(worldCutPlane(*parseCutPlane("yz"), b, 0), glm::vec4(-1, 0, 0, 3));
    EXPECT_EQ(worldCutPlane(*parseCutPlane("-xz"), b, 0), glm::vec4(0, 1, 0, -6));
    EXPECT_EQ(worldCutPlane(*parseCutPlane("xy"), b, 0), glm::vec4(0, 0, -1, 5));
}

TEST(CutPlanes, OffsetMovesNamedPlanesAlongThePositiveAxis) {
    EXPECT_EQ(named("xy", 5), glm::vec4(0, 0, -1, 25)); // z = 25, keeping z <= 25
    EXPECT_EQ(named("-xy", 5), glm::vec4(0, 0, 1, -25));
    EXPECT_EQ(named("xz", -10), glm::vec4(0, -1, 0, -10)); // y = -10
    EXPECT_EQ(named("-yz", 30), glm::vec4(1, 0, 0, -30));  // x = 30, keeping x >= 30
    // Explicit planes are never moved.
    EXPECT_EQ(named("1,2,3,4", 5), glm::vec4(1, 2, 3, 4));
}

TEST(CutPlanes, ExplicitCoefficientsAreKeptAsGiven) {
    std::optional<CutPlaneChoice> c = parseCutPlane("-1,0.5,0,30");
    ASSERT_TRUE(c);
    EXPECT_EQ(c->kind, CutPlaneKind::Explicit);
    EXPECT_EQ(c->coefficients, glm::vec4(-1, 0.5f, 0, 30));
    EXPECT_EQ(parseCutPlane("0, 0, 2, -1e1")->coefficients, glm::vec4(0, 0, 2, -10));
    for (const char* bad :
         {"", "x", "xyz", "-", "--xy", "XY", "1,2,3", "1,2,3,4,5", "1,2,,3", "1,2,3,", "a,0,0,0",
          "nan,0,0,1", "inf,0,0,1", "1,0,0,1e50", "0,0,0,1", "0,0,0,0", "1;0;0;0"})
        EXPECT_FALSE(parseCutPlane(bad)) << bad;
}

TEST(CutPlanes, VrmlPlanesAreInWorldCoordinatesAfterTheTransforms) {
    Scene scene = loadModel(kCutVrml, ModelOptions{});
    const Bounds bounds =
        sceneBounds(scene); // what `facet info` prints: -3 -1.4 -1.75 .. 3 2.3 1.2
    EXPECT_NEAR(glm::length(bounds.min - glm::vec3(-3, -1.4f, -1.75f)), 0, 1e-5f);
    EXPECT_NEAR(glm::length(bounds.max - glm::vec3(3, 2.3f, 1.2f)), 0, 1e-5f);
    CutSettings settings;
    settings.planes = {*parseCutPlane("-xz"), *parseCutPlane("0.6,0,-0.8,0.25")};
    const CutSections cut = resolveCutSections(settings, scene, bounds, Material{}, false);
    ASSERT_EQ(cut.planeCount, 2);
    EXPECT_EQ(cut.worldPlanes[0], glm::vec4(0, 1, 0, -bounds.center().y));
    EXPECT_EQ(cut.worldPlanes[1], glm::vec4(0.6f, 0, -0.8f, 0.25f));

    // Through applyCutPlanes, every shape's vertices get the distance of their WORLD position,
    // whatever the shape's own transform: the eye planes do not depend on the modelview.
    const Camera camera = fitCamera(bounds, ViewName::Iso, UpAxis::PosY, 30, 4.0f / 3.0f);
    PipelineState base;
    base.modelview = viewMatrix(camera);
    applyCutPlanes(base, cut);
    for (int i = 0; i < kMaxClipPlanes; ++i)
        EXPECT_EQ(base.clipPlanes[std::size_t(i)].enabled, i < 2) << i;
    int checked = 0;
    for (const Shape& shape : scene.shapes) {
        const glm::mat4 modelview = base.modelview * shape.transform;
        for (const glm::vec3& p : scene.meshes[shape.mesh].positions) {
            const glm::vec4 world = shape.transform * glm::vec4(p, 1);
            const glm::vec4 eye = modelview * glm::vec4(p, 1);
            for (int k = 0; k < 2; ++k)
                EXPECT_NEAR(glm::dot(base.clipPlanes[std::size_t(k)].eyePlane, eye),
                            glm::dot(cut.worldPlanes[std::size_t(k)], world), 1e-4f);
            ++checked;
        }
    }
    EXPECT_GT(checked, 500);
}

TEST(CutPlanes, NoCutLeavesTheStateAlone) {
    const CutSections none =
        resolveCutSections(CutSettings{}, Scene{}, bracketBounds(), Material{}, false);
    EXPECT_EQ(none.planeCount, 0);
    EXPECT_FALSE(none.cap);
    PipelineState base;
    base.modelview = glm::mat4(2.0f);
    applyCutPlanes(base, none);
    for (const ClipPlane& p : base.clipPlanes) EXPECT_FALSE(p.enabled);
}

TEST(CutCaps, CapColourIsSixTenthsOfTheFirstShapesDiffuse) {
    Material viewer;
    viewer.diffuse = {0.5f, 0.25f, 1.0f, 1};
    Scene stl = loadModel(kSample, ModelOptions{}); // no file material: the viewer's
    EXPECT_EQ(capColorFor(stl, viewer, false), glm::vec3(0.3f, 0.15f, 0.6f));
    Scene vrml = loadModel(kCutVrml, ModelOptions{});
    EXPECT_EQ(capColorFor(vrml, viewer, false), 0.6f * glm::vec3(0.9f, 0.35f, 0.2f)); // the box
    EXPECT_EQ(capColorFor(vrml, viewer, true), glm::vec3(0.3f, 0.15f, 0.6f)); // --color, --material
    CutSettings settings;
    settings.planes = {*parseCutPlane("xy")};
    settings.hatch = true; // implies the cap
    CutSections cut = resolveCutSections(settings, vrml, sceneBounds(vrml), viewer, false);
    EXPECT_TRUE(cut.cap);
    EXPECT_TRUE(cut.hatch);
    EXPECT_EQ(cut.capColor, 0.6f * glm::vec3(0.9f, 0.35f, 0.2f));
    EXPECT_EQ(cut.hatchColor, 0.5f * cut.capColor);
    settings.capColor = glm::vec3(0.1f, 0.2f, 0.3f);
    cut = resolveCutSections(settings, vrml, sceneBounds(vrml), viewer, false);
    EXPECT_EQ(cut.capColor, glm::vec3(0.1f, 0.2f, 0.3f));
}

TEST(CutCaps, HatchSpacingIsARoundFractionOfTheDiagonal) {
    EXPECT_EQ(hatchSpacing(bracketBounds()), 5.0f); // diagonal 136.0 / 20 = 6.8
    auto cube = [](float side) {
        Bounds b;
        b.extend(glm::vec3(0));
        b.extend(glm::vec3(side));
        return b;
    };
    // diagonal / 20 = side * 0.0866: 1 -> 0.05, 100 -> 5 (8.66), 300 -> 20 (25.98), 60 -> 5.
    EXPECT_FLOAT_EQ(hatchSpacing(cube(1)), 0.05f);
    EXPECT_FLOAT_EQ(hatchSpacing(cube(100)), 5.0f);
    EXPECT_FLOAT_EQ(hatchSpacing(cube(300)), 20.0f);
    EXPECT_FLOAT_EQ(hatchSpacing(cube(60)), 5.0f);
    Bounds exactlyTwenty; // diagonal 20: 1 exactly
    exactlyTwenty.extend(glm::vec3(0));
    exactlyTwenty.extend(glm::vec3(20, 0, 0));
    EXPECT_EQ(hatchSpacing(exactlyTwenty), 1.0f);
    EXPECT_EQ(hatchSpacing(Bounds{}), 0.0f);
    EXPECT_EQ(hatchSpacing(cube(0)), 0.0f);
}

TEST(CutCaps, PlaneFrameOfNamedAndObliquePlanes) {
    const Bounds b = bracketBounds();
    const float radius = boundingSphere(b).radius;
    CutPlaneFrame xy = cutPlaneFrame(named("xy"), b);
    EXPECT_EQ(xy.origin, glm::vec3(0, 0, 20));
    EXPECT_EQ(xy.normal, glm::vec3(0, 0, -1));
    EXPECT_EQ(xy.u, glm::vec3(1, 0, 0));
    EXPECT_EQ(xy.v, glm::vec3(0, -1, 0));
    EXPECT_EQ(xy.halfSize, radius);
    CutPlaneFrame xz = cutPlaneFrame(named("-xz", 10), b);
    EXPECT_EQ(xz.origin, glm::vec3(0, 10, 20));
    EXPECT_EQ(xz.normal, glm::vec3(0, 1, 0));
    EXPECT_EQ(xz.u, glm::vec3(1, 0, 0));
    EXPECT_EQ(xz.v, glm::vec3(0, 0, -1));
    CutPlaneFrame yz = cutPlaneFrame(named("yz"), b);
    EXPECT_EQ(yz.u, glm::vec3(0, 1, 0));
    EXPECT_EQ(yz.v, glm::vec3(0, 0, -1));
    // Oblique, not normalised: origin on the plane, axes orthonormal, u x v = normal.
    const glm::vec4 plane(2, -1, 3, 7);
    CutPlaneFrame f = cutPlaneFrame(plane, b);
    EXPECT_NEAR(glm::dot(glm::vec3(plane), f.origin) + plane.w, 0, 1e-4f);
    EXPECT_NEAR(glm::length(f.normal - glm::normalize(glm::vec3(plane))), 0, 1e-6f);
    EXPECT_NEAR(glm::dot(f.u, f.normal), 0, 1e-6f);
    EXPECT_NEAR(glm::length(glm::cross(f.u, f.v) - f.normal), 0, 1e-6f);
    EXPECT_NEAR(glm::length(f.u), 1, 1e-6f);
}

TEST(CutCaps, CapQuadLiesInThePlaneAndCoversTheBox) {
    const Bounds b = bracketBounds();
    for (const glm::vec4 plane : {named("xy"), named("-xz"), named("yz", 40),
                                  glm::vec4(1, 1, 1, -30), glm::vec4(-0.3f, 0.9f, 0.1f, 2)}) {
        const CutPlaneFrame f = cutPlaneFrame(plane, b);
        const std::array<glm::vec3, 4> quad = capQuad(f);
        const float scale = glm::length(glm::vec3(plane));
        for (const glm::vec3& corner : quad)
            EXPECT_NEAR((glm::dot(glm::vec3(plane), corner) + plane.w) / scale, 0, 1e-4f);
        // Counter-clockwise seen from the kept side.
        EXPECT_GT(glm::dot(glm::cross(quad[1] - quad[0], quad[2] - quad[0]), f.normal), 0);
        // Every box corner projects inside the square.
        for (int i = 0; i < 8; ++i) {
            const glm::vec3 p(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y,
                              i & 4 ? b.max.z : b.min.z);
            EXPECT_LE(std::fabs(glm::dot(p - f.origin, f.u)), f.halfSize * 1.0001f);
            EXPECT_LE(std::fabs(glm::dot(p - f.origin, f.v)), f.halfSize * 1.0001f);
        }
    }
}

TEST(CutCaps, HatchLinesRunAt45DegreesInThePlaneAndCrossTheQuad) {
    const Bounds b = bracketBounds();
    const CutPlaneFrame f = cutPlaneFrame(named("-xz"), b); // u = +x, v = -z
    std::array<glm::vec3, 2 * kMaxHatchLines> endpoints{};
    const int n = hatchLines(f, 5.0f, endpoints);
    // reach = sqrt 2 * 68.0 = 96.2: lines -19..19.
    EXPECT_EQ(n, 2 * 39);
    for (int i = 0; i < n; i += 2) {
        const glm::vec3 d = endpoints[std::size_t(i + 1)] - endpoints[std::size_t(i)];
        EXPECT_NEAR(endpoints[std::size_t(i)].y, 0, 1e-5f); // in the plane y = 0
        EXPECT_NEAR(d.y, 0, 1e-5f);
        EXPECT_NEAR(d.x, -d.z, 1e-3f); // along u + v = (1, 0, -1)
        EXPECT_NEAR(glm::length(d), 2 * std::sqrt(2.0f) * f.halfSize, 1e-3f);
    }
    // The middle line goes through the origin; neighbours are 5 apart.
    const glm::vec3 middle = 0.5f * (endpoints[38] + endpoints[39]);
    EXPECT_NEAR(glm::length(middle - f.origin), 0, 1e-4f);
    const glm::vec3 next = 0.5f * (endpoints[40] + endpoints[41]);
    EXPECT_NEAR(glm::length(next - middle), 5.0f, 1e-4f);
    // A spacing too fine for kMaxHatchLines is widened by factors of 2, never overflowing.
    EXPECT_LE(hatchLines(f, 0.01f, endpoints), 2 * kMaxHatchLines);
    EXPECT_GT(hatchLines(f, 0.01f, endpoints), kMaxHatchLines);
    EXPECT_EQ(hatchLines(f, 0.0f, endpoints), 0);
}

CutSections threePlanes(bool hatch) {
    CutSettings settings;
    settings.planes = {*parseCutPlane("xy"), *parseCutPlane("-xz"), *parseCutPlane("1,1,0,3")};
    settings.cap = true;
    settings.hatch = hatch;
    return resolveCutSections(settings, Scene{}, bracketBounds(), Material{}, false);
}

// The exact GL state of each pass (cut_sections.h; the interface).
TEST(CutCaps, ParityPassStateIsStencilInvertWithNoColourNoDepthNoCulling) {
    const CutSections cut = threePlanes(false);
    PipelineState shape;
    shape.modelview = glm::mat4(3.0f);
    shape.lighting = true;
    shape.depthTest = true;
    shape.cull = CullMode::Back;
    shape.polygonModeFront = PolygonMode::Line;
    shape.texture.enabled = true;
    shape.fog.enabled = true;
    applyCutPlanes(shape, cut);
    const PipelineState s = parityPassState(shape, cut, 1);
    EXPECT_EQ(s.modelview, shape.modelview);
    for (int j = 0; j < kMaxClipPlanes; ++j) {
        EXPECT_EQ(s.clipPlanes[std::size_t(j)].enabled, j == 1) << j;
        EXPECT_EQ(s.clipPlanes[std::size_t(j)].eyePlane, shape.clipPlanes[std::size_t(j)].eyePlane);
    }
    EXPECT_EQ(s.colorMask, (ColorMask{false, false, false, false}));
    EXPECT_FALSE(s.depthMask);
    EXPECT_FALSE(s.depthTest);
    EXPECT_EQ(s.cull, CullMode::None);
    EXPECT_EQ(s.polygonModeFront, PolygonMode::Fill);
    EXPECT_EQ(s.polygonModeBack, PolygonMode::Fill);
    EXPECT_FALSE(s.lighting);
    EXPECT_FALSE(s.texture.enabled);
    EXPECT_TRUE(s.stencil.enabled);
    EXPECT_EQ(s.stencil.func, CompareFunc::Always);
    EXPECT_EQ(s.stencil.depthPass, StencilOp::Invert);
    EXPECT_EQ(s.stencil.fail, StencilOp::Keep);
    EXPECT_EQ(s.stencil.writeMask, 0xff);
}

TEST(CutCaps, CapPassStateIsFlatDepthLessStencilNotEqualZeroWithTheOtherPlanes) {
    const CutSections cut = threePlanes(false);
    PipelineState base;
    base.modelview = glm::mat4(2.0f);
    base.lighting = true;
    base.depthMask = false;
    base.colorMask = ColorMask{true, false, false, true}; // an anaglyph eye's mask stays
    base.fog.enabled = true;                              // fog as the scene
    applyCutPlanes(base, cut);
    const PipelineState s = capPassState(base, cut, 0);
    EXPECT_EQ(s.modelview, base.modelview);
    for (int j = 0; j < kMaxClipPlanes; ++j)
        EXPECT_EQ(s.clipPlanes[std::size_t(j)].enabled, j == 1 || j == 2) << j;
    EXPECT_EQ(s.colorMask, base.colorMask);
    EXPECT_TRUE(s.depthMask);
    EXPECT_TRUE(s.depthTest);
    EXPECT_EQ(s.depthFunc, CompareFunc::Less);
    EXPECT_FALSE(s.lighting);
    EXPECT_FALSE(s.colorMaterial);
    EXPECT_FALSE(s.texture.enabled);
    EXPECT_TRUE(s.fog.enabled);
    EXPECT_EQ(s.cull, CullMode::None);
    EXPECT_EQ(s.currentColor, glm::vec4(cut.capColor, 1));
    EXPECT_TRUE(s.stencil.enabled);
    EXPECT_EQ(s.stencil.func, CompareFunc::NotEqual);
    EXPECT_EQ(s.stencil.ref, 0);
    EXPECT_EQ(s.stencil.depthPass, StencilOp::Keep);
    // With the hatch the cap marks where it was drawn; the hatch draws only there, no depth.
    const CutSections hatched = threePlanes(true);
    EXPECT_EQ(capPassState(base, hatched, 2).stencil.depthPass, StencilOp::Decr);
    const PipelineState h = hatchPassState(base, hatched, 2);
    for (int j = 0; j < kMaxClipPlanes; ++j)
        EXPECT_EQ(h.clipPlanes[std::size_t(j)].enabled, j == 0 || j == 1) << j;
    EXPECT_FALSE(h.depthTest);
    EXPECT_FALSE(h.depthMask);
    EXPECT_EQ(h.stencil.func, CompareFunc::Equal);
    EXPECT_EQ(h.stencil.ref, kStencilCapDrawn);
    EXPECT_EQ(h.stencil.depthPass, StencilOp::Keep);
    EXPECT_EQ(h.currentColor, glm::vec4(hatched.hatchColor, 1));
    EXPECT_EQ(h.lineWidth, 1.0f);
}

TEST(CutOptions, EveryOptionReachesTheViewSettings) {
    RenderRequest none = parse({"m.stl", "-o", "x.png"});
    EXPECT_TRUE(none.view.cut.planes.empty());
    EXPECT_FALSE(none.view.cut.cap);
    RenderRequest r =
        parse({"m.stl", "-o", "x.png", "--cut", "xz", "--cut=-yz", "--cut", "1,2,3,4",
               "--cut-offset", "2.5", "--cut-cap-color", "0.1,0.2,0.3", "--cut-hatch"});
    const CutSettings& c = r.view.cut;
    ASSERT_EQ(c.planes.size(), 3u);
    EXPECT_EQ(c.planes[0].kind, CutPlaneKind::XZ);
    EXPECT_FALSE(c.planes[0].keepLarger);
    EXPECT_EQ(c.planes[1].kind, CutPlaneKind::YZ);
    EXPECT_TRUE(c.planes[1].keepLarger);
    EXPECT_EQ(c.planes[2].kind, CutPlaneKind::Explicit);
    EXPECT_EQ(c.planes[2].coefficients, glm::vec4(1, 2, 3, 4));
    EXPECT_EQ(c.namedOffset, 2.5f);
    EXPECT_TRUE(c.cap); // implied by --cut-cap-color and --cut-hatch
    EXPECT_TRUE(c.hatch);
    EXPECT_EQ(c.capColor, glm::vec3(0.1f, 0.2f, 0.3f));
    // A value starting with '-' after a space, and the model after the --cut value.
    RenderRequest dash = parse({"--cut", "-xy", "--cut", "-1,0,0,30", "m.stl", "-o", "x.png"});
    ASSERT_EQ(dash.view.cut.planes.size(), 2u);
    EXPECT_EQ(dash.models, std::vector<std::string>{"m.stl"});
    EXPECT_TRUE(dash.view.cut.planes[0].keepLarger);
    EXPECT_EQ(dash.view.cut.planes[1].coefficients, glm::vec4(-1, 0, 0, 30));
    RenderRequest cap = parse({"m.stl", "-o", "x.png", "--cut", "xy", "--cut-cap"});
    EXPECT_TRUE(cap.view.cut.cap);
    EXPECT_FALSE(cap.view.cut.hatch);
    EXPECT_FALSE(cap.view.cut.capColor);
}

TEST(CutOptions, BadValuesExitWith2NamingTheOption) {
    struct Case {
        std::vector<std::string> extra;
        std::string mentions;
    };
    const std::vector<std::string> seven{"--cut", "xy", "--cut", "xy", "--cut", "xy", "--cut", "xy",
                                         "--cut", "xy", "--cut", "xy", "--cut", "xy"};
    const Case cases[] = {
        {seven, "--cut: at most 6 planes"},
        {{"--cut", "0,0,0,5"}, "--cut: '0,0,0,5'"},
        {{"--cut", "zz"}, "--cut: 'zz'"},
        {{"--cut", "1,0,0"}, "--cut: '1,0,0'"},
        {{"--cut", "1,0,0,nan"}, "--cut: '1,0,0,nan'"},
        {{"--cut"}, "--cut"},
        {{"--cut-cap"}, "--cut-cap: needs a --cut"},
        {{"--cut-hatch"}, "--cut-hatch: needs a --cut"},
        {{"--cut-cap-color", "1,0,0"}, "--cut-cap-color: needs a --cut"},
        {{"--cut-offset", "3"}, "--cut-offset: needs a --cut"},
        {{"--cut", "1,0,0,0", "--cut-offset", "3"}, "--cut-offset: moves only named planes"},
        {{"--cut", "xy", "--cut-offset", "inf"}, "--cut-offset"},
        {{"--cut", "xy", "--cut-offset", "two"}, "--cut-offset"},
        {{"--cut", "xy", "--cut-cap-color", "1,0,2"}, "--cut-cap-color"},
        {{"--cut", "xy", "--cut-cap-color", "1,0"}, "--cut-cap-color"},
        {{"--cut", "xy", "--cut-cap=maybe"}, "--cut-cap"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args{"render", kSample, "-o",
                                      test::scratchPath("frontends_cuts", "bad.png")};
        args.insert(args.end(), c.extra.begin(), c.extra.end());
        test::RunResult r = run(args);
        std::string shown;
        for (const auto& a : c.extra) shown += a + " ";
        EXPECT_EQ(r.code, 2) << shown << "\n" << r.err;
        EXPECT_NE(r.err.find(c.mentions), std::string::npos) << shown << "\nstderr: " << r.err;
        EXPECT_EQ(r.out, "") << shown;
    }
}

TEST(CutOptions, HelpSaysTheFormulasAndDefaults) {
    test::RunResult r = run({"render", "--help"});
    EXPECT_EQ(r.code, 0);
    for (const char* text : {"--cut ", "A x + B y + C z + D >= 0", "-xy", "up to 6", "--cut-offset",
                             "--cut-cap", "partial", "--cut-cap-color", "0.6 x the diffuse",
                             "--cut-hatch", "45-degree", "diagonal / 20", "grid is not"})
        EXPECT_NE(r.out.find(text), std::string::npos) << text;
}

// Goldens (tests/support/golden_scenes.cpp has their command lines).
void expectGolden(const std::string& name) {
    const std::string out = test::scratchPath("frontends_cuts", name + ".png");
    test::RunResult r = run(test::renderArguments(test::goldenScene(name), out));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(test::matchesGolden(readImage(out), name));
}

TEST(CutGolden, BracketCutXz) {
    expectGolden("frontends_bracket_cut_xz");
}

// xz keeps the half towards the iso viewer (-y), whose cut face looks away; -xz shows it.
TEST(CutGolden, BracketBackHalfCapped) {
    expectGolden("frontends_bracket_cut_back_half_cap");
}

TEST(CutGolden, BracketBackHalfCappedAndHatched) {
    expectGolden("frontends_bracket_cut_back_half_hatch");
}

TEST(CutGolden, BracketTwoPlanesCapped) {
    expectGolden("frontends_bracket_cut_two_planes_cap");
}

// Transformed VRML solids, the first shape's colour on every cap, a cut line set.
TEST(CutGolden, VrmlCutCapped) {
    expectGolden("frontends_vrml_cut_sections_cap");
}

// The caps are a pure function of the calls: 1 and 8 threads give the same bytes.
TEST(CutGolden, CapsAreThreadCountInvariant) {
    const test::GoldenScene& scene = test::goldenScene("frontends_bracket_cut_two_planes_cap");
    const std::string one = test::scratchPath("frontends_cuts", "threads1.png");
    const std::string eight = test::scratchPath("frontends_cuts", "threads8.png");
    ASSERT_EQ(run(test::renderArguments(scene, one, {"--threads", "1", "--cut-hatch"})).code, 0);
    ASSERT_EQ(run(test::renderArguments(scene, eight, {"--threads", "8", "--cut-hatch"})).code, 0);
    EXPECT_EQ(test::readText(one), test::readText(eight));
}

// Without --cut-cap the cut model is all there is: the cap options change nothing else, and a
// cap never draws where the model was not cut open (an uncut scene with --cut far outside).
TEST(CutGolden, CapOutsideTheModelDrawsNothing) {
    const test::GoldenScene& scene = test::goldenScene("frontends_bracket_iso");
    const std::string plain = test::scratchPath("frontends_cuts", "plain.png");
    const std::string far = test::scratchPath("frontends_cuts", "far.png");
    ASSERT_EQ(run(test::renderArguments(scene, plain)).code, 0);
    ASSERT_EQ(run(test::renderArguments(scene, far, {"--cut", "0,0,1,0.5", "--cut-hatch"})).code,
              0);
    EXPECT_EQ(test::readText(plain), test::readText(far));
}

// An open mesh (primitives_v2.wrl's Cylinder has no top) with caps: no crash, a picture.
TEST(CutGolden, OpenMeshCapsDoNotFail) {
    const std::string out = test::scratchPath("frontends_cuts", "open.png");
    test::RunResult r =
        run({"render", std::string(FACET_TEST_DATA_DIR) + "/vrml/primitives_v2.wrl", "-o", out,
             "--resolution", "64,48", "--cut", "-yz", "--cut", "0,1,0,0.2", "--cut-hatch"});
    EXPECT_EQ(r.code, 0) << r.err;
}

} // namespace
} // namespace facet
