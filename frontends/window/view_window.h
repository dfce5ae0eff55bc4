// frontends/window/view_window.h: `facet view`'s event loop: the window opened, the models
// loaded (frontends/window/view_session.h), SDL's events turned into camera motions, and a frame
// drawn by Facet's rasterizer and shown only when something changed.
//
// Contract
// - runView() is the ViewRunner of frontends/cli/view_command.h: it opens a resizable window of
//   the request's --resolution, loads the models (their warnings and errors on err; a file that
//   fails shows its message in the window and the others keep working), and runs until the
//   window is closed, Esc or Q, or --exit-after-screenshot.
// - Event-driven: it sleeps in SDL_WaitEvent; after each wake-up every queued event is applied
//   (motion folded) and then one frame is drawn, so an idle window uses no CPU; an exposed
//   window gets the last frame again without drawing. The model is redrawn only when it
//   changed; a frame in which only the menus changed composes the last model picture again.
// - Menus (frontends/window/window_ui.h, unless --no-ui): every event goes to ImGui first; the
//   mouse and keys it wants (WantCaptureMouse / WantCaptureKeyboard) do not reach the camera.
//   After an event kUiSettleFrames UI frames are built (then the loop sleeps again), each one
//   ImGui frame drawn over the picture and the status line before the window is shown; the
//   items clicked are applied (frontends/window/view_session.h menuSession(); File's
//   screenshots and quit here).
// - Input (frontends/viewer/view_controller.h for the maps and keys): drags by --mouse, the
//   wheel, double-click picking, the view / reset / quit keys, the settings and walkthrough
//   keys of frontends/viewer/view_keys.h (SDL's key name and Shift handed to
//   frontends/window/view_session.h viewKeySession(), asked first), P printing the view as a
//   `facet render` command line on out (printRenderCommand()), window resizes, files dropped on
//   the window (SDL_DROPFILE: the first of a drop replaces the models, the others are added;
//   with Shift held every one is added as a tile).
// - --screenshot: after the first frame is shown, the model picture (without the status line)
//   is written as PNG (formats/io/image_io.h writePng) and "wrote FILE (WxH)" printed on out;
//   the S key (F2; in walkthrough only F2) or File > screenshot writes it again, after the next
//   frame, to the same file
//   (without --screenshot: kDefaultScreenshot in the current directory). F12 (or File > window
//   screenshot) writes the window as shown, menus and status line included, once the menus
//   have settled, to that file's name with "-window" before ".png".
// - F1 or H opens / closes the menus' Keys window.
// - Returns 0; 1 when the window cannot be opened (no display: SDL's message on err), the
//   screenshot cannot be written, or a file given on the command line could not be read.
// - Must run on the process's main thread (SDL video).
#pragma once

#include "frontends/cli/view_command.h"

#include <iosfwd>

namespace facet {

inline constexpr const char* kDefaultScreenshot = "facet-view.png";

int runView(const ViewRequest& request, std::ostream& out, std::ostream& err);

} // namespace facet
