// Tests of frontends/cli/render_command.h: `facet render` in-process (parsing, exit codes,
// messages, atomic output, goldens of the sample model).
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/render_command.h"
#include "frontends/viewer/load_model.h"
#include "tests/support/golden_scenes.h"
#include "tests/support/image_compare.h"
#include "tests/support/parse_args.h"
#include "tests/support/test_files.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

using test::readText;
using test::RunResult;
using test::writeText;

RunResult run(const std::vector<std::string>& args) {
    return test::runCapturing(runFacetCommandLine, args);
}

std::string scratch(const std::string& name) {
    return test::scratchPath("frontends_scratch", name);
}

// `render ARGS...` as the CLI parses it (tests/support/parse_args.h).
constexpr auto parse = test::parseRenderArgs;

TEST(RenderCommand, DefaultsFollowGlAndF3d) {
    RenderRequest r = parse({"m.stl", "-o", "x.png"});
    EXPECT_EQ(r.models, std::vector<std::string>{"m.stl"});
    EXPECT_FALSE(r.tile); // one model: no sheet
    EXPECT_EQ(r.output, "x.png");
    EXPECT_EQ(r.width, 1000);
    EXPECT_EQ(r.height, 600);
    EXPECT_EQ(r.view.up, UpAxis::PosY);
    EXPECT_FALSE(r.view.standardView); // the file's viewpoint, else front
    EXPECT_FALSE(r.view.viewpoint);
    EXPECT_FALSE(r.view.camera.position || r.view.camera.focalPoint || r.view.camera.viewUp ||
                 r.view.camera.clippingRange);
    EXPECT_FALSE(r.view.camera.viewAngle); // the viewpoint's, else 30
    EXPECT_FALSE(r.view.background);       // the file's, else 0.2 grey
    EXPECT_FALSE(r.verbose);
    EXPECT_EQ(r.view.material.diffuse, glm::vec4(0.8f, 0.8f, 0.8f, 1));
    EXPECT_FALSE(r.view.overrideFileMaterials);
    EXPECT_EQ(r.view.shading, ShadeModel::Smooth);
    EXPECT_TRUE(r.view.twoSidedLighting);
    EXPECT_EQ(r.view.cull, CullMode::None);
    EXPECT_EQ(r.stl.creaseAngleDegrees, 60.0f);
    EXPECT_EQ(r.stl.colorMode, StlColorMode::Auto);
    EXPECT_EQ(r.threads, 0);
    EXPECT_EQ(r.benchmark, 0);
}

TEST(RenderCommand, EveryOptionReachesTheRequest) {
    RenderRequest r = parse({"m.stl",       "--output",
                             "x.png",       "--resolution",
                             "320,200",     "--background-color",
                             "1,0.5,0",     "--camera-position",
                             "1,2,3",       "--camera-focal-point",
                             "0,0,0.5",     "--camera-view-up",
                             "0,0,1",       "--camera-view-angle",
                             "45",          "--camera-clipping-range",
                             "0.5,50",      "--up",
                             "-Z",          "--view",
                             "iso",         "--material",
                             "chrome",      "--color",
                             "0.1,0.2,0.3", "--shading",
                             "flat",        "--lighting",
                             "one-sided",   "--cull",
                             "back",        "--crease-angle",
                             "30",          "--stl-color",
                             "magics",      "--threads",
                             "3",           "--benchmark",
                             "2",           "--viewpoint",
                             "Entry",       "--verbose"});
    EXPECT_EQ(r.width, 320);
    EXPECT_EQ(r.height, 200);
    EXPECT_EQ(r.view.background, glm::vec3(1, 0.5f, 0));
    EXPECT_EQ(r.view.camera.position, glm::vec3(1, 2, 3));
    EXPECT_EQ(r.view.camera.focalPoint, glm::vec3(0, 0, 0.5f));
    EXPECT_EQ(r.view.camera.viewUp, glm::vec3(0, 0, 1));
    EXPECT_EQ(r.view.camera.viewAngle, 45.0f);
    EXPECT_EQ(r.view.camera.clippingRange, glm::vec2(0.5f, 50));
    EXPECT_EQ(r.view.up, UpAxis::NegZ);
    EXPECT_EQ(r.view.standardView, ViewName::Iso);
    // chrome with --color: the colour replaces ambient and diffuse, the rest stays chrome.
    EXPECT_EQ(r.view.material.ambient, glm::vec4(0.1f, 0.2f, 0.3f, 1));
    EXPECT_EQ(r.view.material.diffuse, glm::vec4(0.1f, 0.2f, 0.3f, 1));
    EXPECT_EQ(r.view.material.specular, glm::vec4(0.774597f, 0.774597f, 0.774597f, 1));
    EXPECT_EQ(r.view.material.shininess, 0.6f * 128);
    EXPECT_TRUE(r.view.overrideFileMaterials);
    EXPECT_EQ(r.view.shading, ShadeModel::Flat);
    EXPECT_FALSE(r.view.twoSidedLighting);
    EXPECT_EQ(r.view.cull, CullMode::Back);
    EXPECT_EQ(r.stl.creaseAngleDegrees, 30.0f);
    EXPECT_EQ(r.stl.colorMode, StlColorMode::Magics);
    EXPECT_EQ(r.threads, 3);
    EXPECT_EQ(r.benchmark, 2);
    EXPECT_EQ(r.view.viewpoint, "Entry");
    EXPECT_TRUE(r.verbose);
    EXPECT_EQ(parse({"m.stl", "-o", "x.png", "--cull", "front"}).view.cull, CullMode::Front);
    EXPECT_EQ(parse({"m.stl", "-o", "x.png", "--stl-color", "viscam"}).stl.colorMode,
              StlColorMode::VisCam);
    EXPECT_EQ(parse({"m.stl", "-o", "x.png", "--stl-color", "off"}).stl.colorMode,
              StlColorMode::Off);
    EXPECT_EQ(parse({"m.stl", "-o", "x.png", "--up", "+Z"}).view.up, UpAxis::PosZ);
    EXPECT_EQ(parse({"m.stl", "-o", "x.png", "--up=-X"}).view.up, UpAxis::NegX);
    EXPECT_TRUE(
        parse({"m.stl", "-o", "x.png", "--material", "default"}).view.overrideFileMaterials);
    // --benchmark alone needs no output file.
    EXPECT_EQ(parse({"m.stl", "--benchmark", "1"}).output, "");
}

TEST(RenderCommand, BadCommandLinesExitWith2AndSayWhy) {
    struct Case {
        std::vector<std::string> args;
        std::string mentions;
    };
    const Case cases[] = {
        {{"render"}, "model"},
        {{}, "subcommand"},
        {{"render", "m.stl"}, "--output"},
        {{"render", "m.stl", "-o", "x.png", "--resolution", "0,100"}, "--resolution"},
        {{"render", "m.stl", "-o", "x.png", "--resolution", "100"}, "--resolution"},
        {{"render", "m.stl", "-o", "x.png", "--resolution", "1,2,3"}, "--resolution"},
        {{"render", "m.stl", "-o", "x.png", "--resolution", "wide,100"}, "--resolution"},
        {{"render", "m.stl", "-o", "x.png", "--threads", "-1"}, "--threads"},
        {{"render", "m.stl", "-o", "x.png", "--material", "unobtainium"}, "unobtainium"},
        {{"render", "m.stl", "-o", "x.png", "--up", "sideways"}, "--up"},
        {{"render", "m.stl", "-o", "x.png", "--view", "diagonal"}, "--view"},
        {{"render", "m.stl", "-o", "x.png", "--background-color", "2,0,0"}, "--background-color"},
        {{"render", "m.stl", "-o", "x.png", "--color", "0.5,0.5"}, "--color"},
        {{"render", "m.stl", "-o", "x.png", "--camera-view-angle", "0"}, "--camera-view-angle"},
        {{"render", "m.stl", "-o", "x.png", "--camera-view-angle", "180"}, "--camera-view-angle"},
        {{"render", "m.stl", "-o", "x.png", "--camera-clipping-range", "5,1"},
         "--camera-clipping-range"},
        {{"render", "m.stl", "-o", "x.png", "--camera-clipping-range", "0,1"},
         "--camera-clipping-range"},
        {{"render", "m.stl", "-o", "x.png", "--camera-position", "1,2,3", "--camera-focal-point",
          "1,2,3"},
         "focal point"},
        {{"render", "m.stl", "-o", "x.png", "--camera-view-up", "0,0,0"}, "--camera-view-up"},
        {{"render", "m.stl", "-o", "x.png", "--camera-position", "1,nan,3"}, "--camera-position"},
        {{"render", "m.stl", "-o", "x.png", "--shading", "phong"}, "--shading"},
        {{"render", "m.stl", "-o", "x.png", "--lighting", "three-sided"}, "--lighting"},
        {{"render", "m.stl", "-o", "x.png", "--cull", "sideways"}, "--cull"},
        {{"render", "m.stl", "-o", "x.png", "--crease-angle", "-5"}, "--crease-angle"},
        {{"render", "m.stl", "-o", "x.png", "--stl-color", "rainbow"}, "--stl-color"},
        {{"render", "m.stl", "-o", "x.png", "--benchmark", "-3"}, "--benchmark"},
        {{"render", "m.stl", "-o", "x.png", "--no-such-option"}, "--no-such-option"},
    };
    for (const Case& c : cases) {
        RunResult r = run(c.args);
        std::string shown;
        for (const auto& a : c.args) shown += a + " ";
        EXPECT_EQ(r.code, 2) << shown << "\n" << r.err;
        EXPECT_NE(r.err.find(c.mentions), std::string::npos) << shown << "\nstderr: " << r.err;
        EXPECT_EQ(r.out, "") << shown;
    }
}

TEST(RenderCommand, HelpListsEveryOptionWithItsDefault) {
    RunResult r = run({"render", "--help"});
    EXPECT_EQ(r.code, 0);
    for (const char* text : {"--output",
                             "--resolution",
                             "[1000,600]",
                             "--background-color",
                             "[0.2,0.2,0.2]",
                             "--camera-position",
                             "--camera-focal-point",
                             "--camera-view-up",
                             "--camera-view-angle",
                             "=30",
                             "--camera-clipping-range",
                             "--up",
                             "=+Y",
                             "--view",
                             "=front",
                             "--material",
                             "=default",
                             "chrome",
                             "yellow-rubber",
                             "--color",
                             "--shading",
                             "=smooth",
                             "--lighting",
                             "=two-sided",
                             "--cull",
                             "=none",
                             "--crease-angle",
                             "=60",
                             "--stl-color",
                             "=auto",
                             "--threads",
                             "--benchmark"})
        EXPECT_NE(r.out.find(text), std::string::npos) << "missing " << text << " in\n" << r.out;
}

TEST(RenderCommand, MissingFileExitsWith1NamingIt) {
    std::string missing = scratch("does_not_exist.stl");
    std::filesystem::remove(missing);
    RunResult r = run({"render", missing, "-o", scratch("missing.png")});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
}

TEST(RenderCommand, MalformedStlExitsWith1WithTheReadersMessage) {
    std::string bad = scratch("malformed.stl");
    writeText(bad, "solid broken\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 zero\n");
    RunResult r = run({"render", bad, "-o", scratch("malformed.png")});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
}

TEST(RenderCommand, UnknownModelFormatExitsWith1) {
    std::string obj = scratch("model.obj");
    writeText(obj, "v 0 0 0\n");
    RunResult r = run({"render", obj, "-o", scratch("obj.png")});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(obj), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unknown model format '.obj'"), std::string::npos) << r.err;
}

TEST(RenderCommand, FailedRunLeavesAnExistingPictureUntouched) {
    std::string out = scratch("keep.png");
    writeText(out, "the previous picture");
    std::string bad = scratch("truncated.stl");
    writeText(bad,
              std::string(80, 'x') + std::string("\x10\x00\x00\x00", 4) + std::string(60, '\0'));
    EXPECT_EQ(run({"render", bad, "-o", out}).code, 1);
    EXPECT_EQ(readText(out), "the previous picture");
    EXPECT_EQ(run({"render", bad, "-o", out, "--resolution", "0,1"}).code, 2);
    EXPECT_EQ(readText(out), "the previous picture");
    // Nothing half-written beside it either.
    for (const auto& entry :
         std::filesystem::directory_iterator(std::filesystem::path(out).parent_path()))
        EXPECT_EQ(entry.path().string().find("keep.png.tmp"), std::string::npos) << entry.path();
}

TEST(RenderCommand, UnwritableOutputExitsWith1NamingIt) {
    std::string out = scratch("no_such_dir");
    std::filesystem::remove_all(out);
    out += "/x.png";
    RunResult r = run({"render", kSample, "-o", out, "--resolution", "20,10"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
}

TEST(RenderCommand, WritesThePngAndSaysSo) {
    std::string out = scratch("written.png");
    std::filesystem::remove(out);
    RunResult r = run({"render", kSample, "--output", out, "--resolution", "64,48", "--up", "+Z"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "wrote " + out + " (64x48)\n");
    Image image = readImage(out);
    EXPECT_EQ(image.width, 64);
    EXPECT_EQ(image.height, 48);
}

// A VRML97 IndexedLineSet and PointSet in Fog: GL fogs every fragment (3.10), so the white lines
// turn towards the red fog colour with distance (they stayed white before lines were fogged), and
// a file of lines only is not reported as empty.
TEST(RenderCommand, LinesAndPointsInFogAreFogged) {
    std::string out = scratch("fog_lines.png");
    RunResult r = run({"render", std::string(FACET_TEST_DATA_DIR) + "/vrml/fog_lines_v2.wrl", "-o",
                       out, "--resolution", "160,120"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err.find("picture is empty"), std::string::npos) << r.err;
    const Image image = readImage(out);
    // Line pixels are f * white + (1 - f) * red: red 255, green and blue 255 f.
    int linePixels = 0, minGreen = 255, maxGreen = 0;
    for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
        if (image.rgba[i] != 255) continue;
        ++linePixels;
        minGreen = std::min<int>(minGreen, image.rgba[i + 1]);
        maxGreen = std::max<int>(maxGreen, image.rgba[i + 1]);
    }
    EXPECT_GT(linePixels, 100);
    EXPECT_LT(minGreen, 64) << "the far ends are not fogged";
    EXPECT_GT(maxGreen - minGreen, 100) << "no fog gradient along the receding lines";
}

TEST(RenderCommand, BenchmarkPrintsOneTimingLine) {
    RunResult r = run({"render", kSample, "--resolution", "64,48", "--benchmark", "3"});
    ASSERT_EQ(r.code, 0) << r.err;
    // (std::regex trips a GCC 12 -Wmaybe-uninitialized false positive under ASan builds.)
    double lo = -1, mid = -1, hi = -1;
    int consumed = 0;
    ASSERT_EQ(std::sscanf(r.err.c_str(), "frame ms: min %lf median %lf max %lf%n", &lo, &mid, &hi,
                          &consumed),
              3)
        << r.err;
    EXPECT_EQ(r.err.substr(static_cast<std::size_t>(consumed)), "\n") << r.err;
    EXPECT_GT(lo, 0.0);
    EXPECT_LE(lo, mid);
    EXPECT_LE(mid, hi);
    EXPECT_EQ(r.out, ""); // no output file asked for
}

// The sample model is closed: after welding, every directed edge has exactly one opposite.
TEST(Sample, BracketIsAClosedMeshOfTheExpectedSize) {
    Scene scene = loadModel(kSample, StlOptions{});
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.triangleCount(), 25024u);
    EXPECT_LT(std::filesystem::file_size(kSample), 3u * 1024 * 1024);
    Bounds b = sceneBounds(scene);
    EXPECT_EQ(b.min, glm::vec3(-60, -25, 0));
    EXPECT_EQ(b.max, glm::vec3(60, 25, 40));
    // Positions may be split by normal (creases), so compare edges by position.
    auto key = [&](std::uint32_t i) {
        glm::vec3 p = mesh.positions[i];
        return std::make_tuple(p.x, p.y, p.z);
    };
    std::map<std::pair<std::tuple<float, float, float>, std::tuple<float, float, float>>, int>
        edges;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
        for (int e = 0; e < 3; ++e)
            ++edges[{key(mesh.indices[t + e]), key(mesh.indices[t + (e + 1) % 3])}];
    std::size_t open = 0;
    for (const auto& [edge, count] : edges) {
        auto opposite = edges.find({edge.second, edge.first});
        if (count != 1 || opposite == edges.end() || opposite->second != 1) ++open;
    }
    EXPECT_EQ(open, 0u);
}

// Goldens of the sample, small. Regenerate with FACET_UPDATE_GOLDEN=1 (and look at them).
// The list that the golden tests and tests/portable/render_scenes.cpp share names every
// picture in tests/golden/ once, and nothing else.
TEST(GoldenScenes, ListAndGoldenFolderHoldTheSameNames) {
    std::set<std::string> listed, folder;
    for (const test::GoldenScene& scene : test::goldenScenes())
        EXPECT_TRUE(listed.insert(scene.name).second) << "listed twice: " << scene.name;
    const auto goldens = std::filesystem::path(test::goldenPath("x")).parent_path();
    for (const auto& entry : std::filesystem::directory_iterator(goldens))
        if (entry.path().extension() == ".png") folder.insert(entry.path().stem().string());
    EXPECT_EQ(listed, folder);
    EXPECT_GE(listed.size(), 20u);
    EXPECT_THROW(test::goldenScene("no_such_golden"), std::out_of_range);
}

// Each one's command line is in tests/support/golden_scenes.cpp.
void expectGolden(const std::string& name) {
    std::string out = scratch(name + ".png");
    RunResult r = run(test::renderArguments(test::goldenScene(name), out));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(test::matchesGolden(readImage(out), name));
}

TEST(RenderGolden, BracketIso) {
    expectGolden("frontends_bracket_iso");
}

TEST(RenderGolden, BracketFlatChromeFront) {
    expectGolden("frontends_bracket_front_flat_chrome");
}

TEST(RenderGolden, BracketTopCulledTwoThreadsEqualsOneThread) {
    std::string one = scratch("top_1.png"), two = scratch("top_2.png");
    const test::GoldenScene& scene = test::goldenScene("frontends_bracket_top_gold_culled");
    ASSERT_EQ(run(test::renderArguments(scene, one, {"--threads", "1"})).code, 0);
    ASSERT_EQ(run(test::renderArguments(scene, two, {"--threads", "2"})).code, 0);
    EXPECT_TRUE(test::matchesGolden(readImage(one), "frontends_bracket_top_gold_culled"));
    test::ImageDiff d = test::compareImages(readImage(two), readImage(one), 0);
    EXPECT_EQ(d.differingPixels, 0u) << d.firstDifferences;
}

} // namespace
} // namespace facet
