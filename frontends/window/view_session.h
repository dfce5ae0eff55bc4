// frontends/window/view_session.h: what `facet view` shows, without SDL: the open models with
// their cameras (frontends/viewer/view_controller.h), the window's layout (the model picture
// and the status line below it), the frame drawn by Facet's rasterizer, and input applied to
// the cameras. frontends/window/view_window.cpp feeds it SDL's events and shows its pixels.
//
// Contract
// - Window coordinates here are the window's pixels, x right, y DOWN from the top (SDL's).
// - windowLayout(): the status line is the bottom statusHeight = kCaptionUnits * scale rows
//   (frontends/viewer/caption.h; scale = max(1, height / 300)) when asked for and the window is
//   higher than twice that; the model picture is the rest, width x pictureHeight, at the top.
// - The picture: one model (and no --tile) is frontends/viewer/frame.h renderFrame() of its
//   settings at the picture's size (side by side: half the width per eye), so until the camera
//   moves it is byte for byte what `facet render --resolution W,PICTURE_HEIGHT` writes; several
//   models are a sheet as `facet render` draws it (frontends/viewer/sheet.h: a cell and caption
//   each, a failed file's message in its cell); a single file that failed shows its message
//   over the whole picture. After a camera motion a model's frame is drawn from its controller
//   camera (drawCamera) instead.
// - The status line: "NAME   size X x Y x Z   N triangles   MODE   T ms" (the model under the
//   cursor, else the first: its bounding box in model units with 6 significant digits, its
//   triangle count, its display mode as --mode spells it; T the last frame's drawing time), or
//   "NAME   error" for a file that failed; drawn by the rasterizer in contrastingColor() on
//   kStatusBackground.
// - composeWindow(): the window as shown, in `session.window` (GL rows: the picture at the
//   top, the status line below it); the window's menus are drawn over it afterwards.
// - Menus (frontends/viewer/view_menus.h): shownSettings() is the settings the menus show
//   (the first model's, else the start's); menuSession() applies one action to every model
//   (none that view_menus.h menuActionAllowed() refuses for them):
//   View / Reset as the view keys; a settings change to the current settings, to the start the
//   view keys and reset return to, and to the request's start (files opened later); the
//   orthographic toggle also switches a moved camera (h = |focal point - eye| tan(fov / 2), as
//   --camera-orthographic with an explicit camera). Window commands (screenshots, quit) are the
//   event loop's.
// - Input: drags and the wheel move every model's camera the same way (the cursor taken
//   relative to the cell under it, so the cells of a sheet stay comparable); a double-click
//   re-centres only the model under the cursor, on the surface point read back from the depth
//   buffer of the last frame (a background pixel does nothing); keys act on every model.
// - Keys: viewKeySession() applies a frontends/viewer/view_keys.h key (by SDL's name, Shift
//   held) to every model, as menuSession() does (none that viewKeyAllowed() refuses; the walk
//   moves to the moved or last frame's camera; T shows the request's --texture again) and to the
//   request's start (files opened later: applyViewKeyToStart()); true when the key is one of
//   them (refused, or a repeat of a key that does not repeat: viewKeyRepeats(), or not), false
//   for the others (keyAction()'s: keySession()).
// - sessionRenderArguments(): the `facet render` command line of the picture shown
//   (frontends/cli/render_arguments.h): the models, -o the screenshot file (--screenshot, else
//   kDefaultScreenshot), --resolution the picture's size (side by side: one eye's), the first
//   model's settings and, for one model, its moved camera as drawn; a sheet's moved cameras
//   are not expressible (named in the notes). printRenderCommand(): it on out as one shell
//   line, the notes on err as "facet view: note: ...".
// - openModels(): each file loaded (frontends/cli/render_command.h loadRenderModel, its warnings
//   and errors printed on err as `facet render` prints them); replace: the session's models are
//   replaced, else added (then always tiled).
// - Not thread-safe: one session per thread; drawing uses the given Renderer's workers.
#pragma once

#include "formats/scene.h"
#include "frontends/cli/render_arguments.h"
#include "frontends/cli/view_command.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/view_controller.h"
#include "frontends/viewer/view_keys.h"
#include "frontends/viewer/view_menus.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facet {

inline constexpr glm::vec3 kStatusBackground{0.1f, 0.1f, 0.1f};

struct WindowLayout {
    int width = 1;
    int height = 1;
    int pictureHeight = 1;
    int statusHeight = 0; // 0: no status line
    int statusScale = 1;
};
WindowLayout windowLayout(int width, int height, bool statusLine);

struct ViewModel {
    std::string path;
    std::optional<Scene> scene; // unset: it could not be read (error)
    std::string error;
    FrameResources resources;
    ViewController controller;
    std::optional<Camera> lastCamera; // the camera of the last frame drawn
    CellRect picture;                 // where that frame is in the picture framebuffer
};

struct ViewSession {
    ViewRequest request;
    std::vector<std::unique_ptr<ViewModel>> models;
    bool tiled = false; // a sheet (several models, or --tile)
    WindowLayout layout;
    Framebuffer picture; // the models: what --screenshot writes
    Framebuffer status;
    Framebuffer window; // picture + status line (+ menus): what the window shows
    double frameMilliseconds = 0.0;
    glm::ivec2 cursor{0, 0}; // window pixels, for the status line's model
};

ViewSession makeViewSession(const ViewRequest& request);
void openModels(ViewSession& session, const std::vector<std::string>& paths, bool replace,
                std::ostream& err);

// Draws the picture and the status line for a window of width x height.
void drawSession(ViewSession& session, Renderer& renderer, int width, int height);

// The window's pixels into session.window: the picture above the status line.
void composeWindow(ViewSession& session);

const ViewSettings& shownSettings(const ViewSession& session);
void menuSession(ViewSession& session, const MenuAction& action);

std::string statusText(const ViewSession& session);

// The model whose cell holds the window pixel (x, y), and the cursor relative to that cell's
// picture (y down); null when none (the status line, a sheet's empty cells, a caption strip).
ViewModel* modelAt(ViewSession& session, glm::ivec2 window, glm::vec2& cellCursor);

void dragSession(ViewSession& session, CameraMotion motion, glm::vec2 deltaPixels);
void wheelSession(ViewSession& session, float notches, glm::ivec2 window);
bool pickSession(ViewSession& session, glm::ivec2 window); // true: a pivot was set
void keySession(ViewSession& session, const KeyAction& action);
bool viewKeySession(ViewSession& session, std::string_view keyName, bool shift,
                    bool repeat = false);

RenderArguments sessionRenderArguments(const ViewSession& session);
void printRenderCommand(const ViewSession& session, std::ostream& out, std::ostream& err);

} // namespace facet
