#include "frontends/cli/view_command.h"

#include "frontends/viewer/view_keys.h"

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>

namespace facet {

namespace {

// frontends/viewer/view_keys.h kKeyHelp as one sentence: "1-7 front, ... view; R, Home ...".
std::string keyList() {
    std::string text;
    for (const KeyHelp& key : kKeyHelp) {
        if (std::string_view(key.keys).rfind("mouse", 0) == 0) continue; // said above
        if (!text.empty()) text += "; ";
        text += key.keys;
        text += ' ';
        text += key.action;
    }
    return text;
}

} // namespace

CLI::App* addViewCommand(CLI::App& app, ViewCommandLine& line) {
    CLI::App* cmd = app.add_subcommand(
        "view", "Open models in an interactive window; every pixel from Facet's rasterizer");
    cmd->add_option("model", line.shared.models,
                    "The model files: STL, VRML 1.0 or VRML97 (.wrl), gzip-compressed or not; "
                    "several are tiled as in 'facet render'. Files dropped on the window open "
                    "(Shift: add as a tile)")
        ->required();
    addSharedViewOptions(*cmd, line.shared);
    cmd->add_option(
           "--mouse", line.mouse,
           std::string(
               "Mouse map: modern (left drag rotates, middle drag or Shift+left pans, right "
               "drag zooms: what users of every other viewer and of trackpads expect, so "
               "it is the default) or thesis (left drag translates, right drag zooms, "
               "left+right rotates, middle pans); the wheel zooms toward the cursor and a "
               "double-click centres the rotation on the surface point in both. Keys: ") +
               keyList())
        ->capture_default_str()
        ->check(CLI::IsMember({"modern", "thesis"}));
    cmd->add_option("--screenshot", line.screenshot,
                    "Write the first frame shown (the model picture, without the status line: "
                    "the bytes 'facet render' writes at that size) as this PNG file; the S key "
                    "(F2 in walkthrough) writes it again (default file: facet-view.png)");
    cmd->add_flag("--exit-after-screenshot", line.exitAfterScreenshot,
                  "Close the window once --screenshot is written");
    cmd->add_flag("--no-status", line.noStatus,
                  "No status line (file name, size x, y, z in model units, frame time): the "
                  "model picture fills the window");
    cmd->add_flag("--no-ui", line.noUi,
                  "No menu bar (File, View, Display, Section, Environment, Stereo, Help: Dear "
                  "ImGui, drawn by Facet's rasterizer): the window shows the picture and the "
                  "status line only");
    cmd->add_flag("--frame-stats", line.frameStats,
                  "When the window closes, print on stderr how many frames were shown and, while "
                  "the view moved, their mean and worst interval (for a bug report, or to "
                  "measure the window under Xvfb)");
    cmd->add_flag("--watch", line.watch,
                  "Read a file again when it changes on disk (checked four times a second; "
                  "once it has stopped changing), keeping the camera: edit, export, look");
    cmd->add_option("--script", line.script,
                    "Replay the input events of this file, one per line (move, press, release, "
                    "click, double-click, drag, wheel, key, drop, resize, wait, screenshot, "
                    "window-screenshot, quit; see the README), as real window events; the M key "
                    "measures, in a script too");
    return cmd;
}

ViewRequest makeViewRequest(const ViewCommandLine& line) {
    ViewRequest r;
    applySharedViewOptions(line.shared, r.start);
    r.mouse = *parseMouseMap(line.mouse);
    r.screenshot = line.screenshot;
    r.exitAfterScreenshot = line.exitAfterScreenshot;
    if (r.exitAfterScreenshot && r.screenshot.empty())
        throw CLI::ValidationError("--exit-after-screenshot", "needs --screenshot FILE");
    r.script = line.script;
    if (!r.script.empty() && r.exitAfterScreenshot)
        throw CLI::ValidationError("--script",
                                   "cannot be used with --exit-after-screenshot: end the script "
                                   "with quit");
    r.statusLine = !line.noStatus;
    r.ui = !line.noUi;
    r.watch = line.watch;
    r.frameStats = line.frameStats;
    return r;
}

} // namespace facet
