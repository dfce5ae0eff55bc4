// frontends/window/view_script.h: the file of `facet view --script FILE`: a list of input
// events, one per line, that the window replays as real SDL events
// (frontends/window/view_script_player.h), so every interaction can be reproduced by a test
// and by a user who files a bug.
//
// Contract
// - One event per line, words separated by spaces; blank lines and lines whose first
//   non-blank character is '#' are skipped. Window coordinates X Y are whole pixels, x right,
//   y down from the top left (SDL's), 0..100000. BUTTON is left, middle or right; BUTTONS one
//   or several of them joined by '+' (left+right). A final word `shift` holds Shift for that
//   line's events (SDL_GetModState and the events' keysym.mod).
//     move X Y [shift]                  the cursor to X Y (buttons held stay held)
//     press BUTTON [X Y] [shift]        moved to X Y first when given
//     release BUTTON [X Y] [shift]
//     click BUTTON [X Y] [shift]        press and release
//     double-click BUTTON [X Y] [shift] two clicks, the second with clicks = 2
//     drag BUTTONS X0 Y0 X1 Y1 [STEPS] [shift]  move to X0 Y0, press each button, STEPS motion
//                                       events to X1 Y1 (default 1, at most 10000), release
//     wheel N [X Y] [shift]             N notches (a number; > 0 away from the user), at X Y
//     key NAME [shift]                  press and release; NAME as SDL_GetKeyName spells it,
//                                       spaces included (key PageUp, key Keypad 1)
//     drop PATH [shift]                 a file dropped on the window (the rest of the line)
//     resize W H                        the window resized to W x H (1..16384)
//     wait                              until the frame of everything before is shown
//     screenshot FILE                   wait, then the model picture as PNG (the S key's)
//     window-screenshot FILE            wait, then the window as shown as PNG (F12's)
//     quit                              close the window (SDL_QUIT)
// - parseViewScript(): the events, or the first problem as "FILE:LINE: MESSAGE" in `error`
//   (nullopt): an unknown event, missing or extra words, a bad number, button or key name.
//   readViewScript() reads the file first (a regular file of at most kMaxScriptBytes;
//   formats/io/file_io.h's message when it cannot be read).
// - Pure functions but the key names (SDL_GetKeyFromName's table: no SDL_Init needed);
//   thread-safe.
#pragma once

#include "frontends/viewer/view_controller.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facet {

inline constexpr int kMaxScriptCoordinate = 100000;
inline constexpr int kMaxScriptSteps = 10000;
inline constexpr int kMaxScriptWindowSize = 16384;
inline constexpr std::uint64_t kMaxScriptBytes = 16u << 20;

struct ScriptEvent {
    enum class Kind {
        Move,
        Press,
        Release,
        Click,
        DoubleClick,
        Drag,
        Wheel,
        Key,
        Drop,
        Resize,
        Wait,
        Screenshot,
        WindowScreenshot,
        Quit
    };
    Kind kind = Kind::Wait;
    int line = 0;                 // in the file, from 1
    MouseButtons buttons;         // press, release, click, double-click (one), drag (several)
    std::optional<glm::ivec2> at; // the position given (drag: X0 Y0; resize: W H)
    glm::ivec2 to{0, 0};          // drag: X1 Y1
    int steps = 1;                // drag
    float notches = 0.0f;         // wheel
    std::string text;             // key: NAME; drop: PATH; screenshots: FILE
    bool shift = false;
};

struct ViewScript {
    std::string path;
    std::vector<ScriptEvent> events;
};

std::optional<ViewScript> parseViewScript(std::string_view text, const std::string& path,
                                          std::string& error);
std::optional<ViewScript> readViewScript(const std::string& path, std::string& error);

} // namespace facet
