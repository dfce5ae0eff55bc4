// Tests of the display modes of `facet render` (frontends/cli/display_options.h,
// frontends/viewer/display_mode.h, display_draw.h): option values and their errors, the mode in
// ViewSettings, what each mode draws, goldens of the sample and of VRML polygons.
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/render_command.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/load_model.h"
#include "tests/support/golden_scenes.h"
#include "tests/support/image_compare.h"
#include "tests/support/parse_args.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

test::RunResult run(const std::vector<std::string>& args) {
    return test::runCapturing(runFacetCommandLine, args);
}

std::string scratch(const std::string& name) {
    return test::scratchPath("frontends_display", name);
}

// `render ARGS...` as the CLI parses it (tests/support/parse_args.h).
constexpr auto parse = test::parseRenderArgs;

TEST(DisplayOptions, DefaultsDrawAsBefore) {
    const DisplayMode mode = parse({"m.stl", "-o", "x.png"}).view.display;
    EXPECT_EQ(mode.style, DisplayStyle::Solid);
    EXPECT_EQ(mode.lineWidth, 1.0f);
    EXPECT_EQ(mode.pointSize, 1.0f);
    EXPECT_EQ(mode.edgeColor, glm::vec3(0, 0, 0));
}

TEST(DisplayOptions, ValuesReachViewSettings) {
    const std::pair<const char*, DisplayStyle> modes[] = {
        {"solid", DisplayStyle::Solid},
        {"wireframe", DisplayStyle::Wireframe},
        {"points", DisplayStyle::Points},
        {"solid+edges", DisplayStyle::SolidEdges},
        {"solid+wireframe", DisplayStyle::SolidWireframe}};
    for (const auto& [name, style] : modes)
        EXPECT_EQ(parse({"m.stl", "-o", "x.png", "--mode", name}).view.display.style, style);
    EXPECT_EQ(parse({"m.stl", "-o", "x.png", "-e"}).view.display.style, DisplayStyle::SolidEdges);
    EXPECT_EQ(
        parse({"m.stl", "-o", "x.png", "--edges", "--mode", "solid+edges"}).view.display.style,
        DisplayStyle::SolidEdges);
    const DisplayMode m = parse({"m.stl", "-o", "x.png", "--line-width", "2.5", "--point-size", "4",
                                 "--edge-color", "1,0.5,0"})
                              .view.display;
    EXPECT_EQ(m.lineWidth, 2.5f);
    EXPECT_EQ(m.pointSize, 4.0f);
    EXPECT_EQ(m.edgeColor, glm::vec3(1, 0.5f, 0));
}

TEST(DisplayOptions, BadValuesExitTwoNamingTheOption) {
    const std::string out = scratch("bad.png");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--mode", "hidden-line"}, "--mode"},
        {{"--mode", ""}, "--mode"},
        {{"--line-width", "0"}, "--line-width"},
        {{"--line-width", "-1"}, "--line-width"},
        {{"--line-width", "256"}, "--line-width"},
        {{"--line-width", "nan"}, "--line-width"},
        {{"--point-size", "0"}, "--point-size"},
        {{"--point-size", "big"}, "--point-size"},
        {{"--edge-color", "1,2,0"}, "--edge-color"},
        {{"--edge-color", "1,0"}, "--edge-color"},
        {{"--edge-color", "red"}, "--edge-color"},
        {{"-e", "--mode", "wireframe"}, "--edges"},
        {{"--mode"}, "--mode"},
    };
    for (const auto& [options, name] : cases) {
        std::vector<std::string> args{"render", kSample, "-o", out};
        args.insert(args.end(), options.begin(), options.end());
        const test::RunResult r = run(args);
        EXPECT_EQ(r.code, 2) << options[0];
        EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    }
}

TEST(DisplayOptions, HelpSaysTheOffsetAndTheCreaseRule) {
    const test::RunResult r = run({"render", "--help"});
    EXPECT_EQ(r.code, 0);
    for (const char* text : {"--mode", "solid+wireframe", "factor 1, units 1", "2^-24",
                             "30 degrees", "--edge-color", "--line-width", "--point-size", "-e"})
        EXPECT_NE(r.out.find(text), std::string::npos) << text;
}

// Pixels of colour `c` in the picture of `mode` (the sample, iso, 200 x 150).
std::size_t pixelsOf(const Framebuffer& fb, std::uint32_t c) {
    std::size_t n = 0;
    for (std::uint32_t p : fb.color) n += p == c;
    return n;
}

Framebuffer renderSample(const DisplayMode& mode, int threads = 2) {
    static const Scene scene = loadModel(kSample, ModelOptions{});
    ViewSettings settings;
    settings.up = UpAxis::PosZ;
    settings.standardView = ViewName::Iso;
    settings.display = mode;
    Renderer renderer(threads);
    FrameResources resources = prepareFrameResources(scene);
    Framebuffer fb;
    renderFrame(renderer, scene, settings, 200, 150, resources, fb);
    return fb;
}

TEST(DisplayModes, EdgesAreDrawnInTheEdgeColourOverTheSolid) {
    const Framebuffer solid = renderSample({});
    const std::uint32_t red = packRgba8({1, 0, 0, 1});
    EXPECT_EQ(pixelsOf(solid, red), 0u);
    for (DisplayStyle style : {DisplayStyle::SolidEdges, DisplayStyle::SolidWireframe}) {
        DisplayMode mode;
        mode.style = style;
        mode.edgeColor = {1, 0, 0};
        const Framebuffer fb = renderSample(mode);
        const std::size_t edges = pixelsOf(fb, red);
        // Feature edges are a few outlines; the wireframe covers most of the dense mesh.
        if (style == DisplayStyle::SolidEdges) {
            EXPECT_GT(edges, 300u);
            EXPECT_LT(edges, 3000u);
        } else {
            EXPECT_GT(edges, 8000u);
        }
        // Every other pixel is the solid's, or the solid moved by the offset (none visible).
        std::size_t other = 0;
        for (std::size_t i = 0; i < fb.color.size(); ++i)
            other += fb.color[i] != red && fb.color[i] != solid.color[i];
        EXPECT_EQ(other, 0u) << int(style);
        mode.lineWidth = 3;
        EXPECT_GT(pixelsOf(renderSample(mode), red), edges);
    }
}

TEST(DisplayModes, SameBytesForOneAndEightThreads) {
    for (DisplayStyle style : {DisplayStyle::Wireframe, DisplayStyle::Points,
                               DisplayStyle::SolidEdges, DisplayStyle::SolidWireframe}) {
        DisplayMode mode;
        mode.style = style;
        EXPECT_TRUE(renderSample(mode, 1).color == renderSample(mode, 8).color) << int(style);
    }
}

// Goldens: each one's command line is in tests/support/golden_scenes.cpp.
void expectGolden(const std::string& name) {
    const std::string out = scratch(name + ".png");
    const test::RunResult r = run(test::renderArguments(test::goldenScene(name), out));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(test::matchesGolden(readImage(out), name));
}

TEST(DisplayGolden, BracketWireframe) {
    expectGolden("frontends_bracket_iso_wireframe");
}
TEST(DisplayGolden, BracketPoints) {
    expectGolden("frontends_bracket_iso_points");
}
TEST(DisplayGolden, BracketSolidEdges) {
    expectGolden("frontends_bracket_iso_solid_edges");
}
TEST(DisplayGolden, BracketSolidWireframe) {
    expectGolden("frontends_bracket_iso_solid_wireframe");
}
TEST(DisplayGolden, VrmlPolygonsWireframeHasNoDiagonals) {
    expectGolden("frontends_vrml_polygons_wireframe");
}
TEST(DisplayGolden, SolidModeIsTheSolidGolden) {
    const std::string out = scratch("solid.png");
    ASSERT_EQ(run(test::renderArguments(test::goldenScene("frontends_bracket_iso"), out,
                                        {"--mode", "solid"}))
                  .code,
              0);
    EXPECT_TRUE(test::matchesGolden(readImage(out), "frontends_bracket_iso"));
}

} // namespace
} // namespace facet
