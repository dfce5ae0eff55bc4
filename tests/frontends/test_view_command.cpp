// Tests of frontends/cli/view_command.h: `facet view` takes every display option `render` has
// (one registration, so they cannot drift), validates as render does, and without a window
// (the in-process runFacetCommandLine) says so.
#include "frontends/cli/cli.h"
#include "frontends/cli/view_command.h"
#include "frontends/viewer/view_keys.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>
#include <set>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

// The long option names in a --help text: "--" after the start of a line, a space or a comma,
// then a lower-case letter and letters, digits or dashes. (No std::regex: GCC 12 warns falsely
// inside it at -O1 under the sanitizers, and warnings are errors.)
std::set<std::string> optionNames(const std::string& help) {
    std::set<std::string> names;
    auto nameChar = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
    };
    for (std::size_t i = help.find("--"); i != std::string::npos; i = help.find("--", i + 1)) {
        const bool starts =
            i == 0 || help[i - 1] == ' ' || help[i - 1] == ',' || help[i - 1] == '\n';
        if (!starts || i + 2 >= help.size() || help[i + 2] < 'a' || help[i + 2] > 'z') continue;
        std::size_t end = i + 2;
        while (end < help.size() && nameChar(help[end])) ++end;
        names.insert(help.substr(i, end - i));
    }
    return names;
}

TEST(ViewCommand, TakesEveryDisplayOptionOfRender) {
    test::RunResult render = test::runCapturing(runFacetCommandLine, {"render", "--help"});
    test::RunResult view = test::runCapturing(runFacetCommandLine, {"view", "--help"});
    ASSERT_EQ(render.code, 0);
    ASSERT_EQ(view.code, 0);
    // --show-problems: render only until the window draws the overlay (frontends/viewer/
    // problem_overlay.h) too.
    const std::set<std::string> renderOnly = {"--output", "--benchmark", "--turntable",
                                              "--turntable-delay", "--show-problems"};
    const std::set<std::string> viewNames = optionNames(view.out);
    int shared = 0;
    for (const std::string& name : optionNames(render.out)) {
        if (renderOnly.count(name)) {
            EXPECT_FALSE(viewNames.count(name)) << name << " is render-only";
        } else {
            EXPECT_TRUE(viewNames.count(name)) << "view lacks " << name;
            ++shared;
        }
    }
    EXPECT_GT(shared, 40); // the help was really read
    for (const char* own : {"--mouse", "--screenshot", "--exit-after-screenshot", "--no-status",
                            "--script", "--watch", "--frame-stats"})
        EXPECT_TRUE(viewNames.count(own)) << own;
}

TEST(ViewCommand, HelpListsEveryKey) {
    test::RunResult view = test::runCapturing(runFacetCommandLine, {"view", "--help"});
    ASSERT_EQ(view.code, 0);
    int keys = 0;
    for (const KeyHelp& key : kKeyHelp) {
        if (std::string(key.keys).rfind("mouse", 0) == 0) continue;
        EXPECT_NE(view.out.find(std::string(key.keys) + " " + key.action), std::string::npos)
            << key.keys;
        ++keys;
    }
    EXPECT_EQ(keys, 27);
}

TEST(ViewCommand, WithoutTheWindowItSaysSo) {
    test::RunResult r = test::runCapturing(runFacetCommandLine, {"view", kSample});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("built without SDL2"), std::string::npos) << r.err;
}

// The request a runner gets: render's settings for the same options, plus the window's own.
TEST(ViewCommand, RunnerGetsTheRequest) {
    static ViewRequest seen;
    auto runner = [](const ViewRequest& request, std::ostream&, std::ostream&) {
        seen = request;
        return 0;
    };
    std::ostringstream out, err;
    ASSERT_EQ(
        runFacetCommandLine({"view", kSample, kSample, "--resolution", "300,200", "--mouse",
                             "thesis", "--view", "top", "--screenshot", "s.png", "--no-status",
                             "--no-ui", "--watch", "--script", "events.txt", "--frame-stats"},
                            out, err, runner),
        0)
        << err.str();
    EXPECT_EQ(seen.start.models.size(), 2u);
    EXPECT_EQ(seen.start.width, 300);
    EXPECT_EQ(seen.start.height, 200);
    EXPECT_EQ(seen.start.view.standardView, ViewName::Top);
    EXPECT_TRUE(seen.start.tile); // two models: a sheet
    EXPECT_EQ(seen.mouse, MouseMap::Thesis);
    EXPECT_EQ(seen.screenshot, "s.png");
    EXPECT_FALSE(seen.exitAfterScreenshot);
    EXPECT_FALSE(seen.statusLine);
    EXPECT_FALSE(seen.ui);
    EXPECT_TRUE(seen.watch);
    EXPECT_EQ(seen.script, "events.txt");
    EXPECT_TRUE(seen.frameStats);
    ASSERT_EQ(runFacetCommandLine({"view", kSample}, out, err, runner), 0) << err.str();
    EXPECT_TRUE(seen.statusLine);
    EXPECT_TRUE(seen.ui) << "the menu bar is on by default";
    EXPECT_FALSE(seen.watch);
    EXPECT_EQ(seen.script, "");
    EXPECT_FALSE(seen.frameStats);
}

TEST(ViewCommand, BadOptionsExit2NamingThem) {
    auto runner = [](const ViewRequest&, std::ostream&, std::ostream&) { return 0; };
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"view", kSample, "--mouse", "sideways"}, "--mouse"},
        {{"view", kSample, "--resolution", "0,10"}, "--resolution"},
        {{"view", kSample, "--exit-after-screenshot"}, "--exit-after-screenshot"},
        {{"view", kSample, "-o", "x.png"}, "-o"},
        {{"view", kSample, "--turntable", "8"}, "--turntable"},
        {{"view", kSample, kSample, "--stereo", "anaglyph"}, "--stereo"},
        {{"view", kSample, "--camera-clipping-range", "5,1"}, "--camera-clipping-range"},
        {{"view", kSample, "--material", "plutonium"}, "plutonium"},
        {{"view", kSample, "--no-ui=maybe"}, "--no-ui"},
        {{"view", kSample, "--watch=often"}, "--watch"},
        {{"view", kSample, "--script", "s.txt", "--screenshot", "a.png", "--exit-after-screenshot"},
         "--script"},
    };
    for (const auto& [args, named] : cases) {
        std::ostringstream out, err;
        EXPECT_EQ(runFacetCommandLine(args, out, err, runner), 2) << args.back();
        EXPECT_NE(err.str().find(named), std::string::npos) << err.str();
    }
}

} // namespace
} // namespace facet
