// frontends/window/view_window.h: `facet view`'s event loop: the window opened, the models
// loaded (frontends/window/view_session.h), SDL's events turned into camera motions, and a frame
// drawn by Facet's rasterizer and shown only when something changed.
//
// Contract
// - runView() is the ViewRunner of frontends/cli/view_command.h: it opens a resizable window of
//   the request's --resolution, loads the models in the background (frontends/window/
//   model_loader.h: a progress bar in the window meanwhile, frontends/viewer/load_progress.h;
//   their warnings and errors on err; a file that fails shows its message in the window and the
//   others keep working), and runs until the window is closed, Esc (outside the measure mode)
//   or Q, or --exit-after-screenshot.
// - Event-driven: it sleeps in SDL_WaitEvent; after each wake-up every queued event is applied
//   (motion folded) and a frame job of the new state handed to the render thread
//   (frontends/window/frame_worker.h; a job not started yet is replaced: input arriving during a
//   frame is folded into the next one); the loop never waits for a frame: it keeps taking events
//   and building the menus, and shows the latest finished frame when the render thread wakes it
//   (an SDL user event). An idle window uses no CPU; an exposed window gets the last frame again
//   without drawing. The model is redrawn only when it changed; a frame in which only the menus
//   changed composes the last model picture again. With --watch it wakes every
//   kWatchMilliseconds (250) as well, to look at the files (view_session.h
//   reloadChangedModels(): a file changed on disk is read again once it has stopped changing,
//   the camera kept, and drawn).
// - While the camera moves (a drag or the wheel) and the last exact frame took more than 16 ms,
//   models with a coarse mesh (frontends/viewer/coarse_mesh.h, built by the loader after
//   loading) draw it (frontends/viewer/frame_detail.h chooseDetail()); kMotionQuietMilliseconds
//   after the last motion the exact frame is drawn and shown.
// - Menus (frontends/window/window_ui.h, unless --no-ui): every event goes to ImGui first; the
//   mouse and keys it wants (WantCaptureMouse / WantCaptureKeyboard) do not reach the camera.
//   After an event kUiSettleFrames UI frames are built (then the loop sleeps again), each one
//   ImGui frame drawn over the picture and the status line before the window is shown; the
//   items clicked are applied (frontends/window/view_session.h menuSession(); File's
//   screenshots and quit here).
// - Input (frontends/viewer/view_controller.h for the maps and keys): drags by --mouse, the
//   wheel (toward the cursor the event carries, mouseX / mouseY), double-click picking, the
//   view / reset / quit keys, the settings and walkthrough keys of frontends/viewer/view_keys.h
//   (SDL's key name and Shift handed to frontends/window/view_session.h viewKeySession(), asked
//   first), P printing the view as a `facet render` command line on out
//   (printRenderCommand()), window resizes, files dropped on the window (SDL_DROPFILE: the
//   first of a drop replaces the models, the others are added; with Shift held every one is
//   added as a tile).
// - --screenshot: after the first exact frame of the loaded models is shown, the model
//   picture (without the status line) is written as PNG (formats/io/image_io.h writePng) and
//   "wrote FILE (WxH)" printed on out; the S key (F2; in walkthrough only F2) or File >
//   screenshot writes it again, after the next exact frame of the current state (never a
//   coarse one), to the same file (without --screenshot: kDefaultScreenshot in the current
//   directory). F12 (or File > window
//   screenshot) writes the window as shown, menus and status line included, once the menus
//   have settled, to that file's name with "-window" before ".png".
// - F1 or H opens / closes the menus' Keys window.
// - Measure mode (frontends/window/view_measure.h), before the keys and buttons above: M turns
//   it on and off; while it is on, Escape turns it off (and does not quit: a second Escape
//   does), a left click (press and release without a drag) picks a point (Shift held: not
//   snapped) and the second prints the distance on out, and a left press does not re-centre;
//   the points, line and label are drawn over the window after composeWindow(), never into
//   the model picture (S, --screenshot).
// - --script FILE (frontends/window/view_script.h): read and checked before the window opens
//   (a bad one: "--script: FILE:LINE: problem" on err, return 2). Its lines are pushed as SDL
//   events (frontends/window/view_script_player.h) one line at a time where the loop would
//   sleep, once the files are loaded and the exact frame of the current state (menus settled)
//   is shown, so they reach handleEvent like the user's; wait is that pause alone: screenshot
//   writes the model picture (as S), window-screenshot the window (as F12), each with "wrote FILE
//   (WxH)" on out. After the last line the window stays open.
// - --frame-stats: each frame adopted from the render thread counted (frame_stats.h), the
//   summary on err as "facet view: SUMMARY" when the loop ends.
// - Returns 0; 2 for a bad --script; 1 when the window cannot be opened (no display: SDL's message
// on err), the
//   screenshot cannot be written, or a file given on the command line could not be read.
// - Must run on the process's main thread (SDL video).
#pragma once

#include "frontends/cli/view_command.h"

#include <iosfwd>

namespace facet {

inline constexpr const char* kDefaultScreenshot = "facet-view.png";

int runView(const ViewRequest& request, std::ostream& out, std::ostream& err);

} // namespace facet
