// Tests of `facet render --show-problems` (frontends/viewer/problem_overlay.h): the overlay's
// geometry per rule for the hand-made broken cube (tests/data/stl/make_test_files.py), nothing
// for a model that keeps every rule (the picture byte-identical), the option's bad
// combinations, and the golden picture.
#include "formats/check/stored_facets.h"
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/render_command.h"
#include "frontends/viewer/problem_overlay.h"
#include "tests/support/golden_scenes.h"
#include "tests/support/image_compare.h"
#include "tests/support/parse_args.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

namespace facet {
namespace {

const std::string kData = std::string(FACET_SOURCE_DIR) + "/tests/data/stl/";
const std::string kBroken = kData + "broken_check_ascii.stl";
const std::string kCube = kData + "cube_ascii.stl";

test::RunResult run(const std::vector<std::string>& args) {
    return test::runCapturing(runFacetCommandLine, args);
}

std::string scratch(const std::string& name) {
    return test::scratchPath("frontends_problems", name);
}

const ProblemLayer& layer(const ProblemOverlay& overlay, Rule rule) {
    for (const ProblemLayer& l : overlay.layers)
        if (l.rule == rule) return l;
    throw std::out_of_range("no layer");
}

struct Expected {
    Rule rule;
    std::uint64_t count;
    std::size_t triangles, lines, points; // vertices
};

TEST(ProblemOverlay, BrokenCubeHasEachProblemOnce) {
    const ProblemOverlay overlay = buildProblemOverlay(readStoredFacetsFile(kBroken));
    const Expected expected[] = {
        {Rule::NormalDirection, 1, 3, 0, 0},  // facet 4: one filled triangle
        {Rule::Orientation, 3, 0, 6, 0},      // facet 4's edges
        {Rule::OpenEdges, 9, 0, 18, 0},       // the hole's 3, the fin's 6
        {Rule::NonManifoldEdges, 3, 0, 6, 0}, // facet 8's edges, three facets on each
        {Rule::DegenerateFacets, 1, 0, 2, 3}, // its longest edge, its corners
        {Rule::DuplicateFacets, 1, 3, 0, 0},  {Rule::VertexToVertex, 1, 0, 0, 1},
    };
    for (const Expected& e : expected) {
        const ProblemLayer& l = layer(overlay, e.rule);
        EXPECT_EQ(l.count, e.count) << ruleName(e.rule);
        EXPECT_EQ(l.triangles.size(), e.triangles) << ruleName(e.rule);
        EXPECT_EQ(l.lines.size(), e.lines) << ruleName(e.rule);
        EXPECT_EQ(l.points.size(), e.points) << ruleName(e.rule);
    }
    EXPECT_EQ(layer(overlay, Rule::VertexToVertex).points[0], glm::vec3(-0.6f, 0, 0.4f));
    // The degenerate facet (1.4,-0.2,0) (1.4,-0.2,0) (1.4,-0.2,1): its longest edge.
    const ProblemLayer& degenerate = layer(overlay, Rule::DegenerateFacets);
    EXPECT_EQ(degenerate.lines[0].z + degenerate.lines[1].z, 1.0f);
    // The flipped facet as stored: (0,0,0) (1,0,1) (1,0,0).
    const ProblemLayer& flipped = layer(overlay, Rule::NormalDirection);
    EXPECT_EQ(flipped.triangles[1], glm::vec3(1, 0, 1));
    EXPECT_FALSE(overlay.empty());
    EXPECT_EQ(problemSummary(overlay),
              "flipped normals: 1, inconsistent edges: 3, open edges: 9, non-manifold "
              "edges: 3, degenerate facets: 1, duplicate facets: 1, T-junctions: 1");
}

TEST(ProblemOverlay, EveryPlaceKeptNotOnlyTheFirstFive) {
    // Twelve facets, each alone: 36 open edges, more than facet check's 5 places.
    StoredFacets stored;
    FacetPart part;
    for (std::uint32_t f = 0; f < 12; ++f) {
        const float x = float(f) * 3;
        part.positions.insert(part.positions.end(), {{x, 0, 0}, {x + 1, 0, 0}, {x, 1, 0}});
        part.indices.insert(part.indices.end(), {3 * f, 3 * f + 1, 3 * f + 2});
    }
    stored.parts = {part, part};
    const ProblemOverlay overlay = buildProblemOverlay(stored);
    EXPECT_EQ(layer(overlay, Rule::OpenEdges).count, 72u);
    EXPECT_EQ(layer(overlay, Rule::OpenEdges).lines.size(), 144u);
}

TEST(ProblemOverlay, CleanCubeIsEmpty) {
    const ProblemOverlay overlay = buildProblemOverlay(readStoredFacetsFile(kCube));
    EXPECT_TRUE(overlay.empty());
    EXPECT_EQ(problemSummary(overlay), "no problems found");
    for (const ProblemLayer& l : overlay.layers)
        EXPECT_TRUE(l.triangles.empty() && l.lines.empty() && l.points.empty());
}

TEST(ProblemOverlay, ColoursAndNamesAreDistinct) {
    for (std::size_t i = 0; i < kProblemRules.size(); ++i)
        for (std::size_t j = i + 1; j < kProblemRules.size(); ++j) {
            EXPECT_NE(problemColor(kProblemRules[i]), problemColor(kProblemRules[j]));
            EXPECT_NE(problemName(kProblemRules[i]), problemName(kProblemRules[j]));
        }
}

TEST(ShowProblems, OptionReachesTheRequest) {
    EXPECT_FALSE(test::parseRenderArgs({"m.stl", "-o", "x.png"}).showProblems);
    EXPECT_TRUE(test::parseRenderArgs({"m.stl", "-o", "x.png", "--show-problems"}).showProblems);
}

TEST(ShowProblems, CleanModelDrawsTheSamePicture) {
    const std::string plain = scratch("cube_plain.png"), shown = scratch("cube_shown.png");
    const std::vector<std::string> options{"--resolution", "160,120", "--view", "iso"};
    std::vector<std::string> a{"render", kCube, "-o", plain}, b{"render", kCube, "-o", shown};
    a.insert(a.end(), options.begin(), options.end());
    b.insert(b.end(), options.begin(), options.end());
    b.push_back("--show-problems");
    const test::RunResult ra = run(a), rb = run(b);
    ASSERT_EQ(ra.code, 0) << ra.err;
    ASSERT_EQ(rb.code, 0) << rb.err;
    EXPECT_NE(rb.out.find("problems: no problems found\n"), std::string::npos) << rb.out;
    EXPECT_EQ(ra.out.find("problems: "), std::string::npos) << ra.out;
    const std::string plainBytes = test::readText(plain);
    ASSERT_FALSE(plainBytes.empty());
    EXPECT_EQ(plainBytes, test::readText(shown));
}

TEST(ShowProblems, BrokenModelChangesThePictureAndSaysWhat) {
    const std::string plain = scratch("broken_plain.png"), shown = scratch("broken_shown.png");
    ASSERT_EQ(run({"render", kBroken, "-o", plain, "--resolution", "160,120"}).code, 0);
    const test::RunResult r =
        run({"render", kBroken, "-o", shown, "--resolution", "160,120", "--show-problems"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("problems: flipped normals: 1, inconsistent edges: 3"), std::string::npos)
        << r.out;
    EXPECT_NE(test::readText(plain), test::readText(shown));
}

TEST(ShowProblems, OneFrameOfOneModelOnly) {
    const std::string out = scratch("bad.gif"); // --turntable's output: a GIF
    const std::vector<std::vector<std::string>> bad{
        {"--stereo", "anaglyph"},
        {"--anti-aliasing", "4"},
        {"--turntable", "4"},
        {"--cut", "xy"},
        {kCube},
    };
    for (const std::vector<std::string>& extra : bad) {
        std::vector<std::string> args{"render", kBroken, "-o", out, "--show-problems"};
        args.insert(args.end(), extra.begin(), extra.end());
        const test::RunResult r = run(args);
        EXPECT_EQ(r.code, 2) << extra[0];
        EXPECT_NE(r.err.find("--show-problems"), std::string::npos) << r.err;
    }
}

TEST(ShowProblems, FlagTakesNoValue) {
    const test::RunResult r =
        run({"render", kBroken, "-o", scratch("bad_value.png"), "--show-problems=maybe"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--show-problems"), std::string::npos) << r.err;
}

TEST(ShowProblems, Golden) {
    const std::string name = "frontends_broken_check_show_problems";
    const std::string out = scratch(name + ".png");
    const test::RunResult r = run(test::renderArguments(test::goldenScene(name), out));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(test::matchesGolden(readImage(out), name));
}

} // namespace
} // namespace facet
