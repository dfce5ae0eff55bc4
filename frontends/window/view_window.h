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
//   window gets the last frame again without drawing.
// - Input (frontends/viewer/view_controller.h for the maps and keys): drags by --mouse, the
//   wheel, double-click picking, the view / reset / quit keys, window resizes, files dropped on
//   the window (SDL_DROPFILE: the first of a drop replaces the models, the others are added;
//   with Shift held every one is added as a tile).
// - --screenshot: after the first frame is shown, the model picture (without the status line)
//   is written as PNG (formats/io/image_io.h writePng) and "wrote FILE (WxH)" printed on out;
//   the S key writes it again, after the next frame, to the same file (without --screenshot:
//   kDefaultScreenshot in the current directory).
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
