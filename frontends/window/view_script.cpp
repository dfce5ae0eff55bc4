#include "frontends/window/view_script.h"

#include "formats/io/file_io.h"

#include <SDL2/SDL.h>
#include <charconv>
#include <cmath>
#include <utility>

namespace facet {

namespace {

using Kind = ScriptEvent::Kind;

constexpr std::pair<std::string_view, Kind> kKinds[] = {
    {"move", Kind::Move},
    {"press", Kind::Press},
    {"release", Kind::Release},
    {"click", Kind::Click},
    {"double-click", Kind::DoubleClick},
    {"drag", Kind::Drag},
    {"wheel", Kind::Wheel},
    {"key", Kind::Key},
    {"drop", Kind::Drop},
    {"resize", Kind::Resize},
    {"wait", Kind::Wait},
    {"screenshot", Kind::Screenshot},
    {"window-screenshot", Kind::WindowScreenshot},
    {"quit", Kind::Quit},
};

constexpr std::string_view kKindList = "move, press, release, click, double-click, drag, wheel, "
                                       "key, drop, resize, wait, screenshot, window-screenshot, "
                                       "quit";

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> splitWords(std::string_view s) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && isBlank(s[i])) ++i;
        const std::size_t start = i;
        while (i < s.size() && !isBlank(s[i])) ++i;
        if (i > start) words.push_back(s.substr(start, i - start));
    }
    return words;
}

// A problem of one line: thrown inside parseLine, caught with the line's number.
struct LineError {
    std::string message;
};

int wholeNumber(std::string_view word, std::string_view what, int low, int high) {
    int value = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size() || value < low || value > high)
        throw LineError{std::string(what) + " must be a whole number " + std::to_string(low) +
                        ".." + std::to_string(high) + ", not '" + std::string(word) + "'"};
    return value;
}

glm::ivec2 position(std::string_view x, std::string_view y) {
    return {wholeNumber(x, "X", 0, kMaxScriptCoordinate),
            wholeNumber(y, "Y", 0, kMaxScriptCoordinate)};
}

MouseButtons buttonsOf(std::string_view word, bool several) {
    MouseButtons buttons;
    std::size_t start = 0;
    int count = 0;
    while (start <= word.size()) {
        std::size_t plus = word.find('+', start);
        if (plus == std::string_view::npos) plus = word.size();
        const std::string_view name = word.substr(start, plus - start);
        bool* button = name == "left"     ? &buttons.left
                       : name == "middle" ? &buttons.middle
                       : name == "right"  ? &buttons.right
                                          : nullptr;
        if (!button || *button)
            throw LineError{"'" + std::string(word) + "' is not " +
                            (several ? "buttons (left, middle, right, or several joined by +, "
                                       "each once)"
                                     : "a button (left, middle or right)")};
        *button = true;
        ++count;
        start = plus + 1;
    }
    if (count > 1 && !several)
        throw LineError{"'" + std::string(word) + "' is not a button (left, middle or right)"};
    return buttons;
}

void expectWords(const std::vector<std::string_view>& words, std::size_t low, std::size_t high,
                 std::string_view usage) {
    if (words.size() < low || words.size() > high)
        throw LineError{std::string(words.size() < low ? "too few" : "too many") +
                        " words: expected " + std::string(usage)};
}

ScriptEvent parseLine(std::string_view line) {
    std::vector<std::string_view> words = splitWords(line);
    ScriptEvent event;
    const std::string_view name = words.front();
    bool known = false;
    for (const auto& [word, kind] : kKinds)
        if (word == name) {
            event.kind = kind;
            known = true;
        }
    if (!known)
        throw LineError{"unknown event '" + std::string(name) + "' (expected " +
                        std::string(kKindList) + ")"};
    // The rest of the line, for the events whose last argument may hold spaces.
    std::string_view rest = trim(line.substr(std::size_t(name.data() - line.data()) + name.size()));
    const bool shiftAllowed = event.kind != Kind::Resize && event.kind != Kind::Wait &&
                              event.kind != Kind::Screenshot &&
                              event.kind != Kind::WindowScreenshot && event.kind != Kind::Quit;
    if (shiftAllowed && words.size() > 1 && words.back() == "shift") {
        event.shift = true;
        words.pop_back();
        rest = trim(rest.substr(0, rest.size() - 5));
    }
    switch (event.kind) {
    case Kind::Move:
        expectWords(words, 3, 3, "move X Y [shift]");
        event.at = position(words[1], words[2]);
        break;
    case Kind::Press:
    case Kind::Release:
    case Kind::Click:
    case Kind::DoubleClick:
        if (words.size() != 2 && words.size() != 4)
            throw LineError{std::string(words.size() < 2 ? "too few" : "wrong number of") +
                            " words: expected " + std::string(name) + " BUTTON [X Y] [shift]"};
        event.buttons = buttonsOf(words[1], false);
        if (words.size() == 4) event.at = position(words[2], words[3]);
        break;
    case Kind::Drag:
        expectWords(words, 6, 7, "drag BUTTONS X0 Y0 X1 Y1 [STEPS] [shift]");
        event.buttons = buttonsOf(words[1], true);
        event.at = position(words[2], words[3]);
        event.to = position(words[4], words[5]);
        if (words.size() == 7) event.steps = wholeNumber(words[6], "STEPS", 1, kMaxScriptSteps);
        break;
    case Kind::Wheel: {
        if (words.size() != 2 && words.size() != 4)
            throw LineError{std::string(words.size() < 2 ? "too few" : "wrong number of") +
                            " words: expected wheel N [X Y] [shift]"};
        float notches = 0.0f;
        const std::string_view n = words[1];
        const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), notches);
        if (ec != std::errc() || end != n.data() + n.size() || !std::isfinite(notches) ||
            notches == 0.0f)
            throw LineError{"N must be a number of notches other than 0, not '" + std::string(n) +
                            "'"};
        event.notches = notches;
        if (words.size() == 4) event.at = position(words[2], words[3]);
        break;
    }
    case Kind::Key:
        if (rest.empty()) throw LineError{"too few words: expected key NAME [shift]"};
        if (SDL_GetKeyFromName(std::string(rest).c_str()) == SDLK_UNKNOWN)
            throw LineError{
                "unknown key '" + std::string(rest) +
                "' (names as SDL_GetKeyName spells them: A, Escape, F12, PageUp, Keypad 1)"};
        event.text = rest;
        break;
    case Kind::Drop:
        if (rest.empty()) throw LineError{"too few words: expected drop PATH [shift]"};
        event.text = rest;
        break;
    case Kind::Resize:
        expectWords(words, 3, 3, "resize W H");
        event.at = glm::ivec2(wholeNumber(words[1], "W", 1, kMaxScriptWindowSize),
                              wholeNumber(words[2], "H", 1, kMaxScriptWindowSize));
        break;
    case Kind::Screenshot:
    case Kind::WindowScreenshot:
        if (rest.empty()) throw LineError{"too few words: expected " + std::string(name) + " FILE"};
        event.text = rest;
        break;
    case Kind::Wait:
    case Kind::Quit:
        expectWords(words, 1, 1, name);
        break;
    }
    return event;
}

} // namespace

std::optional<ViewScript> parseViewScript(std::string_view text, const std::string& path,
                                          std::string& error) {
    ViewScript script;
    script.path = path;
    int number = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = trim(text.substr(start, end - start));
        start = end + 1;
        ++number;
        if (line.empty() || line.front() == '#') continue;
        try {
            ScriptEvent event = parseLine(line);
            event.line = number;
            script.events.push_back(std::move(event));
        } catch (const LineError& e) {
            error = path + ":" + std::to_string(number) + ": " + e.message;
            return std::nullopt;
        }
    }
    return script;
}

std::optional<ViewScript> readViewScript(const std::string& path, std::string& error) {
    try {
        const FileBytes file = readWholeFile(path, FileLimits{true, kMaxScriptBytes});
        const std::span<const std::byte> bytes = file.bytes();
        return parseViewScript(
            std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path,
            error);
    } catch (const std::exception& e) {
        error = e.what();
        return std::nullopt;
    }
}

} // namespace facet
