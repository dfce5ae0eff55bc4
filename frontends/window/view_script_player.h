// frontends/window/view_script_player.h: `facet view --script FILE` replayed as real SDL events
// (the file: frontends/window/view_script.h), pushed onto SDL's queue (SDL_PushEvent) so that
// they take the window's own input path: the event loop's handleEvent, ImGui included.
//
// Contract
// - ScriptPlayer: the script, the line to play next, the cursor (it starts at 0 0) and the
//   buttons the script holds.
// - feedScript(), called when SDL's queue is empty: the next line's events pushed (Pushed), the
//   line stepped over; at a wait or screenshot line nothing is pushed and the line stays
//   (Barrier); after the last line Done. So one line's events are all handled before the
//   next line's are pushed, and nothing after a barrier before it is passed.
// - scriptBarrier() / passBarrier(): the barrier line to play next (null: none) and stepping
//   over it; the event loop calls them where it would sleep, once everything before has been
//   handled and its frame is shown (wait: nothing more; screenshots: written then).
// - Events, each with the window's ID and SDL_GetTicks() as timestamp:
//   move: SDL_MOUSEMOTION (x, y; xrel, yrel from the cursor before; state: the held buttons'
//   SDL_BUTTON_*MASK). press / release (a move first when X Y is not the cursor):
//   SDL_MOUSEBUTTONDOWN / UP (button, SDL_PRESSED / SDL_RELEASED, clicks 1, x, y); click: both;
//   double-click: two clicks, the second pair with clicks 2; drag: a move to X0 Y0, a press of
//   each button (left, middle, right), STEPS moves along the segment to X1 Y1 (step k at
//   X0 + round(k (X1 - X0) / STEPS)), the releases in the reverse order. wheel: a move when X Y
//   is given, then SDL_MOUSEWHEEL (y = N rounded toward 0, preciseY = N, SDL_MOUSEWHEEL_NORMAL,
//   mouseX / mouseY the cursor). key: SDL_KEYDOWN then SDL_KEYUP (sym SDL_GetKeyFromName(NAME),
//   its scancode, mod). drop: SDL_DROPBEGIN, SDL_DROPFILE (the path, SDL_strdup: the handler
//   SDL_frees it), SDL_DROPCOMPLETE. resize: SDL_SetWindowSize (SDL itself then sends the
//   SDL_WINDOWEVENT_SIZE_CHANGED). quit: SDL_QUIT.
// - shift: KMOD_LSHIFT in SDL_SetModState while that line's events are handled (what
//   SDL_GetModState() answers the handlers) and in the keys' keysym.mod; the state is set back
//   to KMOD_NONE for the next line without shift.
// - The thread of the window (SDL video and events).
#pragma once

#include "frontends/window/view_script.h"

#include <cstdint>
#include <glm/glm.hpp>

struct SDL_Window;

namespace facet {

struct ScriptPlayer {
    ViewScript script;
    std::size_t next = 0; // the line to play next, an index into script.events
    glm::ivec2 cursor{0, 0};
    std::uint32_t buttonMask = 0; // SDL_BUTTON_*MASK of the buttons held
    bool shiftSet = false;        // the player set KMOD_LSHIFT
};

enum class ScriptStep { Pushed, Barrier, Done };

ScriptStep feedScript(ScriptPlayer& player, SDL_Window* window);
const ScriptEvent* scriptBarrier(const ScriptPlayer& player);
void passBarrier(ScriptPlayer& player);

} // namespace facet
