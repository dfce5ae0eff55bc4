// frontends/viewer/view_controller.h: the interactive camera of `facet view`: mouse maps, orbit
// about a pivot, pan, zoom (toward the cursor for the wheel), picking from the depth buffer,
// the view keys. No SDL: a window turns its events into these calls (frontends/window/).
//
// Contract
// - Cursor positions and drag deltas are in pixels of the model's cell (the picture one camera
//   draws), as windows report them: x to the right, y DOWN from the cell's top edge. Depth
//   read-back positions are GL window coordinates of that cell (y up, row 0 at the bottom).
// - Mouse maps (dragMotion): modern (default): left drag rotates, middle drag or Shift+left
//   pans, right drag zooms; thesis: left drag pans ("translates"), right drag zooms, left+right
//   rotates, middle pans. Both: the wheel zooms toward the cursor.
// - orbitCamera(): the eye, focal point and view-up turned about the pivot: first about the
//   axis through the pivot along the camera's view-up by -dx * kOrbitDegreesPerHeight / height
//   degrees (a drag to the right turns the model to the right), then about the camera's right
//   axis, normalize((focal - eye) x view-up), by -dy * kOrbitDegreesPerHeight / height (a drag
//   up tilts the model's front up: the eye goes down). The view-up turns with the second
//   rotation, so the orbit has no pole to stick at. Rotations are rotateAboutAxis(), so
//   multiples of 90 degrees are exact.
// - panCamera(): eye and focal point moved across the view so that a point at the focal
//   distance follows the cursor exactly (perspective: the focal plane's 2 d tan(fov / 2) / height
//   model units per pixel; orthographic: 2 h / height).
// - dollyCamera(): scales (eye - focal point) by `factor` (< 1: closer); the orthographic half
//   height scales with it. zoomTowardCursor(): the whole camera scaled by `factor` about the
//   point of the focal plane under the cursor, which therefore stays under the cursor (in both
//   projections). dragZoomFactor(dy) = 2^(4 dy / height): a drag down by a quarter of the height
//   doubles the distance; wheelZoomFactor(notches) = kWheelZoomStep^notches (up: closer).
// - unprojectDepth(): the model point drawn at (windowX + 1/2, windowY + 1/2) with window depth
//   `depth`, through inverse(projection * view) (2.11.1 / 2.12 backwards); nullopt for a
//   background pixel (depth 1, the cleared far plane) or a point at infinity.
// - ViewController: the state of one model's camera. `camera` unset means the start state: the
//   frame is drawn from `settings` alone (frontends/viewer/frame.h renderFrame), so the first
//   frame is the pixels `facet render` writes; the first motion copies the camera the frame used
//   and from then on frames use controller.camera (drawCamera: near/far refitted to the box,
//   and the grid, as renderCamera does, unless --camera-clipping-range fixed them).
//   chooseView(): the start settings with that standard view fitted (file viewpoint, walk,
//   explicit position / focal point / view-up, azimuth and elevation dropped; field of view,
//   clipping range and orthographic kept); resetView(): the start settings. Both put the pivot
//   back at the bounding-box centre. recentre(): the pivot moved to a picked point and the
//   camera moved across the view (not closer) so that the point is at the picture's centre.
// - keyAction(): what a key does, by the key's name as SDL_GetKeyName spells it: "1".."7" the
//   views front, back, left, right, top, bottom, iso; "R" or "Home" reset; "S" or "F2"
//   screenshot (the model picture as `facet render` writes it); "F12" window screenshot (the
//   window as shown, menus included); "P" print the view as a `facet render` command line
//   (frontends/cli/render_arguments.h); "F5" reload the files; "F1" or "H" help (the list of
//   keys); "Escape" or "Q" quit; "Keypad 1".."Keypad 7" as "1".."7"; nullopt for any other key. The
//   keys that change the settings or walk are frontends/viewer/view_keys.h viewKey(), asked first
//   (in walkthrough S walks back).
// - Pure functions on plain data: thread-safe.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/view_settings.h"

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace facet {

enum class MouseMap { Modern, Thesis };
std::optional<MouseMap> parseMouseMap(std::string_view text); // "modern", "thesis"

struct MouseButtons {
    bool left = false;
    bool middle = false;
    bool right = false;
};

enum class CameraMotion { None, Rotate, Pan, Zoom };

CameraMotion dragMotion(MouseMap map, MouseButtons buttons, bool shift);

inline constexpr float kOrbitDegreesPerHeight = 180.0f; // a drag over the height: half a turn
inline constexpr float kWheelZoomStep = 0.8f;           // distance factor per wheel notch up

Camera orbitCamera(const Camera& camera, glm::vec3 pivot, glm::vec2 deltaPixels, int height);
Camera panCamera(const Camera& camera, glm::vec2 deltaPixels, int height);
Camera dollyCamera(const Camera& camera, float factor);
Camera zoomTowardCursor(const Camera& camera, float factor, glm::vec2 cursorPixels, int width,
                        int height);
float dragZoomFactor(float deltaYPixels, int height);
float wheelZoomFactor(float notches);

// The point of the focal plane (through the focal point, facing the eye) under the cursor.
glm::vec3 focalPlanePoint(const Camera& camera, glm::vec2 cursorPixels, int width, int height);

std::optional<glm::vec3> unprojectDepth(const Camera& camera, int windowX, int windowY, float depth,
                                        int width, int height);

struct ViewController {
    ViewSettings start;           // the command line's settings: what reset returns to
    ViewSettings settings;        // the current view's settings (start, or a view key's)
    std::optional<Camera> camera; // set once the user moved the camera
    glm::vec3 pivot{0.0f};        // rotation centre
    Bounds bounds;                // the model's (sceneBounds)
};

ViewController makeViewController(const ViewSettings& start, const Bounds& bounds);

// The camera a frame of `controller.camera` is drawn with: near/far refitted (see above).
Camera drawCamera(const ViewController& controller, const Camera& camera);

// One drag step of `motion`; `current` is the camera the last frame used (controller.camera, or
// frameCamera() of the settings in the start state); cursor and size are the cell's.
void applyDrag(ViewController& controller, const Camera& current, CameraMotion motion,
               glm::vec2 deltaPixels, int width, int height);
void applyWheel(ViewController& controller, const Camera& current, float notches,
                glm::vec2 cursorPixels, int width, int height);
void recentre(ViewController& controller, const Camera& current, glm::vec3 point);
// The model fitted again as seen now: the view direction and view-up kept, the camera moved
// as frontends/viewer/camera.h fitCamera() (orthographic: fitOrthographic()) frames the box from
// that direction; the pivot back at the box centre. aspect = the cell's width / height.
void fitView(ViewController& controller, const Camera& current, float aspect);
void chooseView(ViewController& controller, ViewName view);
void resetView(ViewController& controller);

struct KeyAction {
    enum class Kind {
        View,
        Reset,
        Screenshot,
        WindowScreenshot,
        Help,
        Quit,
        PrintCommand,
        Reload
    } kind = Kind::Reset;
    ViewName view = ViewName::Front; // for Kind::View
};
std::optional<KeyAction> keyAction(std::string_view keyName);

} // namespace facet
