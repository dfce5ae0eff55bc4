// frontends/window/view_script.h: the --script file's events, and every problem it refuses
// with its file and line.
#include "frontends/window/view_script.h"

#include <fstream>
#include <gtest/gtest.h>

namespace facet {
namespace {

using Kind = ScriptEvent::Kind;

ViewScript parsed(std::string_view text) {
    std::string error;
    std::optional<ViewScript> script = parseViewScript(text, "s.txt", error);
    EXPECT_TRUE(script) << error;
    return script ? *script : ViewScript{};
}

std::string problem(std::string_view text) {
    std::string error;
    EXPECT_FALSE(parseViewScript(text, "s.txt", error)) << text;
    return error;
}

TEST(ViewScript, EveryEventWithItsWords) {
    const ViewScript s = parsed("# a comment\n"
                                "\n"
                                "move 10 20\n"
                                "  press left 1 2 shift\n"
                                "release right\n"
                                "click middle 3 4\n"
                                "double-click left 5 6\n"
                                "drag left+right 100 100 220 100 4\n"
                                "drag middle 1 2 3 4 shift\n"
                                "wheel -1.5 7 8\n"
                                "wheel 2\n"
                                "key Keypad 1 shift\n"
                                "key M\r\n"
                                "drop /tmp/a model.stl shift\n"
                                "resize 400 313\n"
                                "wait\n"
                                "screenshot out dir/a.png\n"
                                "window-screenshot b.png\n"
                                "quit\n");
    ASSERT_EQ(s.path, "s.txt");
    ASSERT_EQ(s.events.size(), 17u);
    const std::vector<ScriptEvent>& e = s.events;
    EXPECT_EQ(e[0].kind, Kind::Move);
    EXPECT_EQ(e[0].line, 3);
    EXPECT_EQ(e[0].at, glm::ivec2(10, 20));
    EXPECT_FALSE(e[0].shift);
    EXPECT_EQ(e[1].kind, Kind::Press);
    EXPECT_TRUE(e[1].buttons.left && !e[1].buttons.middle && !e[1].buttons.right);
    EXPECT_EQ(e[1].at, glm::ivec2(1, 2));
    EXPECT_TRUE(e[1].shift);
    EXPECT_EQ(e[2].kind, Kind::Release);
    EXPECT_TRUE(e[2].buttons.right && !e[2].buttons.left);
    EXPECT_FALSE(e[2].at);
    EXPECT_EQ(e[3].kind, Kind::Click);
    EXPECT_TRUE(e[3].buttons.middle);
    EXPECT_EQ(e[4].kind, Kind::DoubleClick);
    EXPECT_EQ(e[4].at, glm::ivec2(5, 6));
    EXPECT_EQ(e[5].kind, Kind::Drag);
    EXPECT_TRUE(e[5].buttons.left && e[5].buttons.right && !e[5].buttons.middle);
    EXPECT_EQ(e[5].at, glm::ivec2(100, 100));
    EXPECT_EQ(e[5].to, glm::ivec2(220, 100));
    EXPECT_EQ(e[5].steps, 4);
    EXPECT_EQ(e[6].steps, 1);
    EXPECT_TRUE(e[6].shift);
    EXPECT_EQ(e[7].kind, Kind::Wheel);
    EXPECT_EQ(e[7].notches, -1.5f);
    EXPECT_EQ(e[7].at, glm::ivec2(7, 8));
    EXPECT_EQ(e[8].notches, 2.0f);
    EXPECT_FALSE(e[8].at);
    EXPECT_EQ(e[9].kind, Kind::Key);
    EXPECT_EQ(e[9].text, "Keypad 1");
    EXPECT_TRUE(e[9].shift);
    EXPECT_EQ(e[10].text, "M");
    EXPECT_EQ(e[10].line, 13);
    EXPECT_EQ(e[11].kind, Kind::Drop);
    EXPECT_EQ(e[11].text, "/tmp/a model.stl");
    EXPECT_TRUE(e[11].shift);
    EXPECT_EQ(e[12].kind, Kind::Resize);
    EXPECT_EQ(e[12].at, glm::ivec2(400, 313));
    EXPECT_EQ(e[13].kind, Kind::Wait);
    EXPECT_EQ(e[14].kind, Kind::Screenshot);
    EXPECT_EQ(e[14].text, "out dir/a.png");
    EXPECT_EQ(e[15].kind, Kind::WindowScreenshot);
    EXPECT_EQ(e[15].text, "b.png");
    EXPECT_EQ(e[16].kind, Kind::Quit);
    EXPECT_EQ(e[16].line, 19);
}

TEST(ViewScript, AnEmptyScriptHasNoEvents) {
    EXPECT_TRUE(parsed("").events.empty());
    EXPECT_TRUE(parsed("# only\n\n   # comments\n").events.empty());
}

TEST(ViewScript, EveryProblemNamesTheFileAndTheLine) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"jump 1 2", "s.txt:1: unknown event 'jump' (expected move, press"},
        {"wait\n\nMove 1 2", "s.txt:3: unknown event 'Move'"},
        {"move 1", "s.txt:1: too few words: expected move X Y [shift]"},
        {"move 1 2 3", "s.txt:1: too many words: expected move X Y [shift]"},
        {"move x 2", "s.txt:1: X must be a whole number 0..100000, not 'x'"},
        {"move 1 -2", "s.txt:1: Y must be a whole number 0..100000, not '-2'"},
        {"move 1 2.5", "s.txt:1: Y must be a whole number 0..100000, not '2.5'"},
        {"move 100001 2", "s.txt:1: X must be a whole number 0..100000, not '100001'"},
        {"move 1 2 ctrl", "s.txt:1: too many words"},
        {"press", "s.txt:1: too few words: expected press BUTTON [X Y] [shift]"},
        {"press left 1", "s.txt:1: wrong number of words: expected press BUTTON [X Y] [shift]"},
        {"release left 1 2 3", "s.txt:1: wrong number of words: expected release BUTTON"},
        {"click up", "s.txt:1: 'up' is not a button (left, middle or right)"},
        {"press left+right", "s.txt:1: 'left+right' is not a button (left, middle or right)"},
        {"double-click Left", "s.txt:1: 'Left' is not a button"},
        {"drag left 1 2 3", "s.txt:1: too few words: expected drag BUTTONS X0 Y0 X1 Y1"},
        {"drag left 1 2 3 4 5 6", "s.txt:1: too many words"},
        {"drag left+left 1 2 3 4", "s.txt:1: 'left+left' is not buttons (left, middle, right"},
        {"drag left+ 1 2 3 4", "s.txt:1: 'left+' is not buttons"},
        {"drag 1 2 3 4 5", "s.txt:1: '1' is not buttons"},
        {"drag left 1 2 3 4 0", "s.txt:1: STEPS must be a whole number 1..10000, not '0'"},
        {"drag left 1 2 3 4 10001", "s.txt:1: STEPS must be a whole number 1..10000"},
        {"drag left 1 2 3 y", "s.txt:1: Y must be a whole number 0..100000, not 'y'"},
        {"wheel", "s.txt:1: too few words: expected wheel N [X Y] [shift]"},
        {"wheel 1 2", "s.txt:1: wrong number of words: expected wheel N [X Y] [shift]"},
        {"wheel up", "s.txt:1: N must be a number of notches other than 0, not 'up'"},
        {"wheel 0", "s.txt:1: N must be a number of notches other than 0, not '0'"},
        {"wheel nan", "s.txt:1: N must be a number of notches other than 0, not 'nan'"},
        {"wheel inf", "s.txt:1: N must be a number of notches other than 0, not 'inf'"},
        {"wheel 1e39", "s.txt:1: N must be a number of notches other than 0, not '1e39'"},
        {"wheel 1x", "s.txt:1: N must be a number of notches other than 0, not '1x'"},
        {"key", "s.txt:1: too few words: expected key NAME [shift]"},
        {"key shift", "s.txt:1: too few words: expected key NAME [shift]"},
        {"key Flux Capacitor", "s.txt:1: unknown key 'Flux Capacitor' (names as SDL_GetKeyName"},
        {"drop", "s.txt:1: too few words: expected drop PATH [shift]"},
        {"resize 400", "s.txt:1: too few words: expected resize W H"},
        {"resize 400 300 shift", "s.txt:1: too many words: expected resize W H"},
        {"resize 0 300", "s.txt:1: W must be a whole number 1..16384, not '0'"},
        {"resize 400 16385", "s.txt:1: H must be a whole number 1..16384, not '16385'"},
        {"wait 2", "s.txt:1: too many words: expected wait"},
        {"quit now", "s.txt:1: too many words: expected quit"},
        {"screenshot", "s.txt:1: too few words: expected screenshot FILE"},
        {"window-screenshot", "s.txt:1: too few words: expected window-screenshot FILE"},
    };
    for (const auto& [text, expected] : cases) {
        const std::string error = problem(text);
        EXPECT_EQ(error.rfind(expected, 0), 0u) << text << "\n  gave: " << error;
    }
}

TEST(ViewScript, AFileThatCannotBeReadIsNamed) {
    std::string error;
    EXPECT_FALSE(readViewScript("/nonexistent/facet-script.txt", error));
    EXPECT_NE(error.find("/nonexistent/facet-script.txt"), std::string::npos) << error;
    EXPECT_FALSE(readViewScript("/", error)); // a directory
    EXPECT_NE(error.find("/"), std::string::npos) << error;
    const std::string path = testing::TempDir() + "facet_view_script.txt";
    std::ofstream(path) << "move 1 2\nmove 3\n";
    EXPECT_FALSE(readViewScript(path, error));
    EXPECT_EQ(error, path + ":2: too few words: expected move X Y [shift]");
    std::ofstream(path) << "move 1 2\nquit\n";
    const std::optional<ViewScript> script = readViewScript(path, error);
    ASSERT_TRUE(script) << error;
    EXPECT_EQ(script->events.size(), 2u);
    EXPECT_EQ(script->path, path);
}

} // namespace
} // namespace facet
