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
//   triangle count (the file's, also while a coarse mesh is drawn), its display mode as
//   --mode spells it; T the last frame's drawing time), or "NAME   error" for a file that
//   failed; "loading ..." while the first files are read; drawn by the rasterizer in
//   contrastingColor() on kStatusBackground.
// - composeWindow(): the window as shown, in `session.window` (GL rows: the picture at the
//   top, the status line below it); the window's menus are drawn over it afterwards.
// - Menus (frontends/viewer/view_menus.h): shownSettings() is the settings the menus show
//   (the first model's, else the start's); menuSession() applies one action to every model
//   (none that view_menus.h menuActionAllowed() refuses for them):
//   View / Reset as the view keys; a settings change to the current settings, to the start the
//   view keys and reset return to, and to the request's start (files opened later); the
//   orthographic toggle also switches a moved camera (h = |focal point - eye| tan(fov / 2), as
//   --camera-orthographic with an explicit camera); a texture image is read once first (one
//   that cannot be read: its error on err, the settings kept as they were; the frames prepare
//   the mapping, frontends/viewer/frame.h). Fit: each model's view_controller.h fitView();
//   MouseMap: the drag map from then on; Open: openModels() of the path (choice 1: added); Reload:
//   reloadModels() (the window loads both in the background instead,
//   frontends/window/model_loader.h). Window commands (screenshots, quit) are the event loop's.
//   menuContext(): the first model's box, its fog defaults and stereo F for the camera last drawn,
//   the mouse map, the first model's directory (else "."), the recent files.
// - openModels() and the menus' Open add every file read to `recent` (and write recentFile).
// - reloadModels(): as openModels() loads, each model's controller (camera, pivot, settings)
//   kept with the new box; a file that fails now shows its error in its place.
//   reloadChangedModels() compares FileStamps (modification time and size), never contents.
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
// - Not thread-safe: one session per thread; drawing uses the given Renderer's workers. A
//   frameSnapshot() is a separate session (it may be drawn on another thread while the
//   original is used) but shares each model's FrameResources: draw one frame of a model at a
//   time.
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

// What a file looked like on disk: its modification time and size (both 0: it could not be
// looked at).
struct FileStamp {
    std::int64_t modified = 0; // the filesystem clock's ticks
    std::uintmax_t size = 0;
    bool operator==(const FileStamp&) const = default;
};
FileStamp fileStamp(const std::string& path);

// Shared pointers so that a frame job (frontends/window/frame_worker.h) keeps what it draws
// alive: the Scene is read-only once loaded; the FrameResources are used by one frame at a
// time (the render thread's), the loop reads only their bounds, set before the first frame.
// Replacing a model's scene or resources means new pointers, never writing into them.
struct ViewModel {
    std::string path;
    FileStamp loaded;                   // the file as it was read
    FileStamp changed;                  // as the last look (--watch) saw it, when it differed
    std::shared_ptr<const Scene> scene; // null: it could not be read (error)
    std::size_t triangles = 0;          // the scene's (the status line's, coarse frames too)
    std::string error;
    std::shared_ptr<FrameResources> resources = std::make_shared<FrameResources>();
    // The simplified mesh drawn while moving (frontends/viewer/coarse_mesh.h); null until built
    // in the background, or when the model is small enough to draw exactly.
    std::shared_ptr<const Scene> coarseScene;
    std::shared_ptr<FrameResources> coarseResources;
    ViewController controller;
    std::optional<Camera> lastCamera; // the camera of the last frame drawn
    CellRect picture;                 // where that frame is in the picture framebuffer
    std::vector<glm::vec3> measured;  // measure mode: its points, model units (view_measure.h)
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
    // File > recent: newest first; kept in recentFile (frontends/viewer/recent_files.h) when
    // that is set (the window sets it; sessions in tests keep nothing).
    std::vector<std::string> recent;
    std::string recentFile;
    bool measuring = false; // measure mode (frontends/window/view_measure.h)
    bool loading = false;   // files are being read (the status line says so when none is open)
};

ViewSession makeViewSession(const ViewRequest& request);
void openModels(ViewSession& session, const std::vector<std::string>& paths, bool replace,
                std::ostream& err);
// openModels() in two steps, so that the first can run on another thread (model_loader.h):
// loadViewModel() reads and prepares one file (its messages on err; reads only `start`);
// addModels() puts them in the session (replace: instead of the others).
std::unique_ptr<ViewModel> loadViewModel(const std::string& path, const RenderRequest& start,
                                         std::ostream& err);
void addModels(ViewSession& session, std::vector<std::unique_ptr<ViewModel>> models, bool replace);
// `path` to the front of the recent files (written to recentFile when set; a failure is a
// warning on err). openModels() calls it for each file read; the window for its loads.
void rememberFile(ViewSession& session, const std::string& path, std::ostream& err);

// Draws the picture and the status line for a window of width x height.
void drawSession(ViewSession& session, Renderer& renderer, int width, int height);

// What a frame on another thread needs (frontends/window/frame_worker.h): frameSnapshot() is
// a session of its own whose models share the scenes and resources (no framebuffers copied);
// coarse: models with a coarse mesh draw it instead. adoptFrame() takes a drawn snapshot's
// picture, status line, layout, frame time and each model's lastCamera / picture into the
// session (framebuffers swapped: the snapshot gets the old ones back) when the session still
// holds the same models; false (nothing changed) when they were replaced meanwhile.
ViewSession frameSnapshot(const ViewSession& session, bool coarse);
bool adoptFrame(ViewSession& session, ViewSession& drawn);

// The window's pixels into session.window: the picture above the status line.
void composeWindow(ViewSession& session);

const ViewSettings& shownSettings(const ViewSession& session);
MenuContext menuContext(const ViewSession& session);
void menuSession(ViewSession& session, const MenuAction& action, std::ostream& err);

// Every model read again from its file, its camera and settings kept (File > reload).
void reloadModels(ViewSession& session, std::ostream& err);
// Models read again (loadViewModel(), e.g. on the loader thread) in place of the session's
// models of the same paths, each keeping the controller (camera, pivot, settings with the new
// box), last camera, cell and measured points of the one it replaces; a model whose path is no
// longer open is dropped.
void reloadedModels(ViewSession& session, std::vector<std::unique_ptr<ViewModel>> models);
// --watch, called a few times a second: the files of the models whose file differs from what
// was read and looked the same at the previous call (so a file still being written is left
// until it is complete), each once; reloadChangedModels() reads them again on this thread
// (true when any was), the window hands them to its loader.
std::vector<std::string> changedModelFiles(ViewSession& session);
bool reloadChangedModels(ViewSession& session, std::ostream& err);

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
// The same for a key already resolved (the menus' Walk: ViewKey::Walk).
void viewKeySession(ViewSession& session, ViewKey key);

RenderArguments sessionRenderArguments(const ViewSession& session);
void printRenderCommand(const ViewSession& session, std::ostream& out, std::ostream& err);

} // namespace facet
