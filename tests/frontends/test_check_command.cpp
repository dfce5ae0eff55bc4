// frontends/cli/check_command.h: `facet check` in-process: the options into a request, the
// text and JSON reports, exit codes 0 / 1 / 2 / 3, --strict, --fix.
#include "frontends/cli/check_command.h"
#include "frontends/cli/cli.h"
#include "tests/formats/check_meshes.h"
#include "tests/support/parse_args.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

namespace facet::test {
namespace {

RunResult facet(const std::vector<std::string>& args) {
    return runCapturing(runFacetCommandLine, args);
}

std::string scratch(const std::string& name) {
    return scratchPath("frontends_check", name);
}

// The cube (every rule holds) and the cube without its first facet (3 open edges, 1 hole).
std::string goodCube() {
    static const std::string path = [] {
        std::string p = scratch("cube.stl");
        writeText(p, asciiStl(cube()));
        return p;
    }();
    return path;
}

std::string openCube() {
    static const std::string path = [] {
        std::vector<TestFacet> facets = cube();
        facets.erase(facets.begin());
        std::string p = scratch("open_cube.stl");
        writeText(p, asciiStl(facets));
        return p;
    }();
    return path;
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(CheckCommand, OptionsIntoTheRequest) {
    const CheckRequest defaults = parseCheckArgs({"a.stl"});
    EXPECT_EQ(defaults.models, std::vector<std::string>{"a.stl"});
    EXPECT_DOUBLE_EQ(defaults.check.normalAngleDegrees, 45.0);
    EXPECT_NEAR(defaults.check.toleranceFraction, 1e-6, 1e-12);
    EXPECT_FALSE(defaults.check.selfIntersections);
    EXPECT_FALSE(defaults.strict);
    EXPECT_FALSE(defaults.json);
    EXPECT_TRUE(defaults.fixOutput.empty());
    EXPECT_TRUE(defaults.allowInline);

    const CheckRequest r =
        parseCheckArgs({"a.stl", "--normal-angle", "10", "--tolerance", "0.01", "--strict",
                        "--self-intersections", "--json", "--fix", "out.stl", "--no-inline"});
    EXPECT_DOUBLE_EQ(r.check.normalAngleDegrees, 10.0);
    EXPECT_NEAR(r.check.toleranceFraction, 0.01, 1e-9);
    EXPECT_TRUE(r.check.selfIntersections);
    EXPECT_TRUE(r.strict);
    EXPECT_TRUE(r.json);
    EXPECT_EQ(r.fixOutput, "out.stl");
    EXPECT_FALSE(r.allowInline);
}

TEST(CheckCommand, BadOptionValuesExit2NamingTheOption) {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--normal-angle", "-1"}, "--normal-angle"},
        {{"--normal-angle", "181"}, "--normal-angle"},
        {{"--normal-angle", "abc"}, "--normal-angle"},
        {{"--normal-angle", "nan"}, "--normal-angle"},
        {{"--tolerance", "-0.1"}, "--tolerance"},
        {{"--tolerance", "1"}, "--tolerance"},
        {{"--tolerance", "inf"}, "--tolerance"},
        {{"--fix"}, "--fix"},
        {{"--strict=often"}, "strict"},
        {{"--frobnicate"}, "--frobnicate"},
    };
    for (const auto& [options, name] : cases) {
        std::vector<std::string> args = {"check", goodCube()};
        args.insert(args.end(), options.begin(), options.end());
        const RunResult r = facet(args);
        EXPECT_EQ(r.code, 2) << options[0];
        EXPECT_TRUE(contains(r.err, name)) << r.err;
    }
    const RunResult noModel = facet({"check"});
    EXPECT_EQ(noModel.code, 2);
    EXPECT_TRUE(contains(noModel.err, "models")) << noModel.err;
    const RunResult twoFixed = facet({"check", goodCube(), openCube(), "--fix", scratch("x.stl")});
    EXPECT_EQ(twoFixed.code, 2);
    EXPECT_TRUE(contains(twoFixed.err, "--fix: repairs one model; 2 given")) << twoFixed.err;
}

TEST(CheckCommand, EveryRuleHoldsExit0) {
    const RunResult r = facet({"check", goodCube()});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(contains(r.out, goodCube() + ": stl-ascii, 1 part\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "  12 facets, 8 vertices, 18 edges, 1 part, closed\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "  volume 8, area 24\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "  bounds (1 1 1) to (3 3 3)\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "  open-edges          ok\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "  self-intersections  not checked (--self-intersections)\n"));
    EXPECT_TRUE(contains(r.out, "  result: every rule holds\n")) << r.out;
    EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(CheckCommand, BrokenRuleExit3) {
    const RunResult r = facet({"check", openCube()});
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_TRUE(contains(r.out, "  11 facets, 8 vertices, 18 edges, 1 part, not closed\n"));
    EXPECT_TRUE(contains(r.out, "  open-edges          BROKEN  3 edges, 1 hole\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "      facet 1: edge (1 1 1) to (3 3 1)\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "  result: 1 broken (open-edges)\n")) << r.out;
}

TEST(CheckCommand, StrictMakesTheOctantARule) {
    const std::string path = scratch("origin_cube.stl");
    writeText(path, asciiStl(cube(glm::vec3(0), 1)));
    const RunResult loose = facet({"check", path});
    EXPECT_EQ(loose.code, 0) << loose.out;
    EXPECT_TRUE(contains(loose.out, "  positive-octant     note    12 facets (a broken rule "
                                    "with --strict)\n"))
        << loose.out;
    EXPECT_TRUE(contains(loose.out, "      facet 1: vertex (0 0 0)\n")) << loose.out;
    EXPECT_TRUE(contains(loose.out, "      ... 7 more\n")) << loose.out;
    const RunResult strict = facet({"check", path, "--strict"});
    EXPECT_EQ(strict.code, 3);
    EXPECT_TRUE(contains(strict.out, "  positive-octant     BROKEN  12 facets\n")) << strict.out;
}

TEST(CheckCommand, UnreadableFileExit1AndTheOthersStillChecked) {
    const std::string missing = scratch("missing.stl");
    const RunResult r = facet({"check", missing, openCube()});
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, missing + ": error: cannot open")) << r.err;
    EXPECT_TRUE(contains(r.out, openCube() + ": stl-ascii")) << r.out;
    const std::string garbage = scratch("garbage.stl");
    writeText(garbage, "solid x\nfacet normal 0 0 1\nouter loop\nvertex 1 2\n");
    const RunResult bad = facet({"check", garbage});
    EXPECT_EQ(bad.code, 1);
    EXPECT_TRUE(contains(bad.err, garbage + ":5:1: error: expected a number")) << bad.err;
}

TEST(CheckCommand, JsonOneObjectPerFile) {
    const RunResult one = facet({"check", "--json", openCube()});
    EXPECT_EQ(one.code, 3);
    EXPECT_EQ(one.out.substr(0, 1), "{");
    EXPECT_TRUE(
        contains(one.out, "\"file\": \"" + openCube() +
                              "\", \"format\": \"stl-ascii\", "
                              "\"strict\": false, \"rulesHold\": false, \"parts\": [{\"label\": "
                              "\"\", \"facets\": 11, \"vertices\": 8, \"edges\": 18, "
                              "\"components\": 1, \"closed\": false, \"holes\": 1, \"volume\": "
                              "null, \"area\": 22, "))
        << one.out;
    EXPECT_TRUE(contains(one.out, "\"open-edges\": {\"checked\": true, \"broken\": true, "
                                  "\"count\": 3, \"places\": [{\"facet\": 1, \"point\": [1, 1, 1], "
                                  "\"to\": [3, 3, 1]}, "))
        << one.out;
    EXPECT_TRUE(contains(one.out, "\"self-intersections\": {\"checked\": false, \"broken\": false, "
                                  "\"count\": 0, \"places\": []}}}], \"warnings\": []}\n"))
        << one.out;

    const std::string missing = scratch("missing.stl");
    const RunResult two = facet({"check", "--json", goodCube(), missing});
    EXPECT_EQ(two.code, 1);
    EXPECT_EQ(two.out.substr(0, 4), "[\n  ");
    EXPECT_TRUE(contains(two.out, "\"rulesHold\": true")) << two.out;
    EXPECT_TRUE(contains(two.out, "\"volume\": 8, \"area\": 24, \"bounds\": {\"min\": [1, 1, 1], "
                                  "\"max\": [3, 3, 3]}"))
        << two.out;
    EXPECT_TRUE(contains(two.out, ",\n  {\"file\": \"" + missing + "\", \"error\": \"" + missing +
                                      ": error: cannot open"))
        << two.out;
    EXPECT_EQ(two.out.substr(two.out.size() - 5), "\"}\n]\n");
}

TEST(CheckCommand, JsonEscapesTheFileName) {
    const std::string path = scratch("quote\"d.stl");
    writeText(path, asciiStl(cube()));
    const RunResult r = facet({"check", "--json", path});
    EXPECT_EQ(r.code, 0);
    EXPECT_TRUE(contains(r.out, "quote\\\"d.stl")) << r.out;
}

TEST(CheckCommand, SelfIntersectionsFlag) {
    std::vector<TestFacet> facets = cube(glm::vec3(1), 2);
    for (const TestFacet& f : cube(glm::vec3(2.5f, 2.5f, 0.5f), 1)) facets.push_back(f);
    const std::string path = scratch("two_cubes.stl");
    writeText(path, asciiStl(facets));
    const RunResult without = facet({"check", path});
    EXPECT_EQ(without.code, 0) << without.out;
    const RunResult with = facet({"check", path, "--self-intersections"});
    EXPECT_EQ(with.code, 3);
    EXPECT_TRUE(contains(with.out, "  self-intersections  BROKEN  4 facet pairs\n")) << with.out;
    EXPECT_TRUE(contains(with.out, "      facets 8 and 16 cross, at ")) << with.out;
}

TEST(CheckCommand, FixWritesARepairedCopy) {
    std::vector<TestFacet> facets = cube();
    for (TestFacet& f : facets) f = reversed(f); // inside out
    facets[3].normal = glm::vec3(0, 0, 0);
    facets.push_back(facets[0]);
    const std::string path = scratch("inside_out.stl");
    writeText(path, asciiStl(facets));
    const std::string fixedPath = scratch("fixed.stl");
    const RunResult r = facet({"check", path, "--fix", fixedPath});
    EXPECT_EQ(r.code, 3) << r.err; // the input's rules
    EXPECT_TRUE(contains(r.out, "fixed: 0 degenerate facet(s) removed, 1 duplicate facet(s) "
                                "removed, 12 facet(s) turned (1 closed part(s) turned outward), "
                                "every normal recomputed from the vertex order (12 had been over "
                                "45 degrees off); no vertex moved\n"))
        << r.out;
    EXPECT_TRUE(contains(r.out, "wrote " + fixedPath + " (12 facets)\n")) << r.out;
    const RunResult again = facet({"check", fixedPath, "--strict"});
    EXPECT_EQ(again.code, 0) << again.out;
    EXPECT_TRUE(contains(again.out, fixedPath + ": stl-ascii")) << again.out; // as the input
    EXPECT_TRUE(contains(again.out, "volume 8, area 24")) << again.out;

    const std::string unwritable = scratch("no_such_dir/fixed.stl");
    std::filesystem::remove_all(std::filesystem::path(unwritable).parent_path());
    const RunResult failed = facet({"check", goodCube(), "--fix", unwritable});
    EXPECT_EQ(failed.code, 1);
    EXPECT_TRUE(contains(failed.err, unwritable)) << failed.err;
}

TEST(CheckCommand, VrmlPerShape) {
    const RunResult r =
        facet({"check", std::string(FACET_TEST_DATA_DIR) + "/vrml/info_tiny_v2.wrl"});
    EXPECT_TRUE(r.code == 0 || r.code == 3) << r.err;
    EXPECT_TRUE(contains(r.out, "  shape 1:\n")) << r.out;
    EXPECT_TRUE(contains(r.out, "    normal-direction    not checked (the format stores no "
                                "normals)\n"))
        << r.out;
}

TEST(CheckCommand, ReaderWarningsGroupedOrEvery) {
    const std::string path = std::string(FACET_TEST_DATA_DIR) + "/vrml/warnings_repeated_v1.wrl";
    const RunResult grouped = facet({"check", path});
    EXPECT_TRUE(contains(grouped.err, path + ": warning: unknown field 'reflSpecular' of Material "
                                             "ignored (3 times, first at line 5)\n"))
        << grouped.err;
    const RunResult every = facet({"check", "--verbose", path});
    EXPECT_TRUE(contains(every.err, path + ":8:33: warning: unknown field 'reflSpecular'"))
        << every.err;
    const RunResult json = facet({"check", "--json", path});
    EXPECT_TRUE(contains(json.out, "\"warnings\": [\"" + path +
                                       ":5:33: warning: unknown field "
                                       "'reflSpecular' of Material "
                                       "ignored\", "))
        << json.out;
}

} // namespace
} // namespace facet::test
