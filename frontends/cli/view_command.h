// frontends/cli/view_command.h: `facet view MODEL...`, the interactive window's command line.
//
// Contract
// - addViewCommand() registers the `view` subcommand: the models (several are tiled as in
//   `facet render`), every display option `render` has as the start state (registered by the
//   same frontends/cli/render_command.h addSharedViewOptions(), so the two cannot drift; -o,
//   --benchmark and --turntable stay render-only), and the window's own options: --mouse
//   modern|thesis (frontends/viewer/view_controller.h), --screenshot FILE (the model picture of
//   the first frame shown, without the status line, written as PNG: the bytes `facet render`
//   writes for the same settings at the picture's size), --exit-after-screenshot, --no-status,
//   --no-ui (no menu bar: the window shows the picture and the status line only), --watch
//   (frontends/window/view_session.h reloadChangedModels(), polled by the window), --script
//   FILE (input events replayed, frontends/window/view_script.h: the window reads and checks
//   the file before it opens, exit 2 with "--script: FILE:LINE: problem"), --frame-stats (how
//   smoothly frames came, frontends/window/frame_stats.h, on stderr when the window closes).
// - makeViewRequest() validates (CLI::ValidationError naming the option: render's own checks
//   via applySharedViewOptions(), --exit-after-screenshot needs --screenshot and is not for
//   --script, whose `quit` ends it).
// - ViewRunner is what runs the request: the window (frontends/window/view_window.h runView),
//   handed to runFacetCommandLine() by the `facet` executable built with SDL2
//   (frontends/window/main.cpp); frontends/cli does not include the window.
// - Not thread-safe (CLI11 state).
#pragma once

#include "frontends/cli/cli11_fwd.h"
#include "frontends/cli/render_command.h"
#include "frontends/viewer/view_controller.h"

#include <iosfwd>
#include <string>

namespace facet {

struct ViewCommandLine {
    RenderCommandLine shared; // the models and the display options `render` has
    std::string mouse = "modern";
    std::string screenshot;
    bool exitAfterScreenshot = false;
    bool noStatus = false;
    bool noUi = false;
    bool watch = false;
    std::string script;
    bool frameStats = false;
};

struct ViewRequest {
    RenderRequest start; // models, size, ViewSettings, loading; output, benchmark, turntable unused
    MouseMap mouse = MouseMap::Modern;
    std::string screenshot; // empty: none
    bool exitAfterScreenshot = false;
    bool statusLine = true;
    bool ui = true;          // the menu bar (Dear ImGui, drawn by Facet); --no-ui: none
    bool watch = false;      // --watch: files read again when they change on disk
    std::string script;      // --script FILE (frontends/window/view_script.h); empty: none
    bool frameStats = false; // --frame-stats: frontends/window/frame_stats.h on err at exit
};

using ViewRunner = int (*)(const ViewRequest& request, std::ostream& out, std::ostream& err);

CLI::App* addViewCommand(CLI::App& app, ViewCommandLine& line);

ViewRequest makeViewRequest(const ViewCommandLine& line);

} // namespace facet
