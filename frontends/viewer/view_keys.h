// frontends/viewer/view_keys.h: the keys of `facet view` that change what is shown (display
// mode, material, texture, cut, fog, grid, walkthrough, stereo) and what each does to a model's
// ViewController. The camera and window keys (views, reset, screenshots, help, quit, print)
// are frontends/viewer/view_controller.h keyAction(); a window asks viewKey() first.
//
// Contract
// - viewKey(): the key by the name SDL_GetKeyName gives it ("Tab", "Space", "PageUp", ".",
//   "Keypad +"), `shift` for Shift held, in the state `shown` (the settings on screen):
//     Tab / Shift+Tab   display mode next / previous (--mode's order: solid, wireframe, points,
//                       solid+edges, solid+wireframe, round)
//     N / Shift+N       material next / previous ("default", then the presets of
//                       frontends/viewer/materials.h in order, round)
//     T                 texture off / on again (the --texture image; nothing without one)
//     C                 cut on (the xy plane through the box centre) / off
//     X                 the next plane: xy, xz, yz, xy (through the centre; on without a cut)
//     . / ,             move the cut planes along their normals, into / out of the part kept,
//                       by kCutStepFraction of the box's extent along the normal
//     ] / [             tilt each plane by +- kCutTiltDegrees (see applyViewKey)
//     V                 cap on / off
//     F                 fog on (linear) / off
//     = or + / -        fog denser / thinner (also "Keypad +", "Keypad -")
//     G                 floor grid on / off
//     Space             walkthrough on / off
//     E                 anaglyph on / off;   I / O   pop in / pop out
//   In walkthrough (shown.camera.walk) Up or W, Down or S walk forward / back, Left or A, Right
//   or D turn left / right, PageUp / PageDown look up / down (frontends/viewer/walk_motion.h):
//   these win over every other meaning of the key (S: the screenshot stays on F2). Outside it,
//   with stereo on, Left / Right narrow / widen the eye separation (the thesis' keys). nullopt
//   for any other key (then keyAction() may know it).
// - viewKeyRepeats(): true for the keys that act again while held (SDL's key repeat): walk,
//   turn and look, cut move and tilt, fog density, eye separation; the on / off and next keys
//   act once per press.
// - viewKeyAllowed(): false exactly where frontends/viewer/view_menus.h menuActionAllowed()
//   refuses the same change (E turning stereo on with the orthographic projection or on a
//   sheet); true for everything else.
// - applyViewKey(): the key's change to one model. Settings keys change controller.settings
//   and controller.start alike (so view keys and reset keep them, as the menus do), through
//   applyMenuAction() where a menu item makes the same change (mode, material, cut on / off and
//   plane, cap, fog on / off, grid, stereo, pop):
//     cut move: named planes by --cut-offset (its sign from the first named plane's kept side),
//       explicit planes (A, B, C, D) by D -= step |(A, B, C)|; step = kCutStepFraction x the
//       box's extent along the unit normal n (sum of |n_i| x size_i; the diagonal when 0);
//     cut tilt: every plane becomes explicit (frontends/viewer/cut_sections.h worldCutPlane()),
//       its normal turned by +-kCutTiltDegrees (rotateAboutAxis) about the world axis with the
//       smallest |n_i| (ties: x, y, z; so xy and xz tilt about x, yz about y, and a tilted plane
//       keeps its axis) through the plane's point on the line through the box centre along
//       the axis of the normal's largest |n_i| (so the opposite tilt undoes it);
//     fog density: exp and exp2 --fog-density (unset: the default of fog_settings.h for the
//       last frame's camera) times or divided by kFogDensityStep; linear: the fog's end moved
//       so that end - start is divided or multiplied by it (start and end then both set); no
//       fog or no frame yet: nothing; a result that is not finite, > 0 (end > start) is refused;
//     eye separation: --eye-separation (unset: F / 20 of frontends/viewer/stereo.h for the
//       last frame's camera) times or divided by kEyeSeparationStep;
//     texture: on again is `context.commandLineTexture`;
//     walkthrough on / off: camera.walk set (as --walk) or cleared, with the view, viewpoint,
//       position, focal point, view-up, azimuth and elevation choices dropped (--walk refuses
//       them), the moved camera dropped and the pivot back at the box centre, in both;
//   Walk moves change only controller.camera: walkMotion() of the moved camera, else of
//   context.camera (the last frame's), with U the --up axis and walkStepLength() of the box.
// - applyViewKeyToStart(): the change a key made to `changed` (a model's settings after
//   applyViewKey) applied to the settings files opened later start from: every settings key's
//   group but the texture (files opened later start with --texture), walkthrough as above.
// - kKeyHelp: every key of `facet view` (these, keyAction()'s and the mouse) as the Help > Keys
//   window, `facet view --help` and the README list them.
// - Pure functions on plain data: thread-safe.
#pragma once

#include "frontends/viewer/view_controller.h"
#include "frontends/viewer/view_settings.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace facet {

enum class ViewKey : std::uint8_t {
    DisplayModeNext,
    DisplayModePrevious,
    MaterialNext,
    MaterialPrevious,
    Texture,
    Cut,
    CutPlaneNext,
    CutDeeper,
    CutBack,
    CutTiltUp,
    CutTiltDown,
    CutCap,
    Fog,
    FogDenser,
    FogThinner,
    Grid,
    Walk,
    WalkForward,
    WalkBack,
    WalkTurnLeft,
    WalkTurnRight,
    WalkLookUp,
    WalkLookDown,
    Anaglyph,
    PopIn,
    PopOut,
    EyesWider,
    EyesNarrower,
};

struct KeyHelp {
    const char* keys;
    const char* action;
};
inline constexpr std::array<KeyHelp, 29> kKeyHelp{{
    {"1-7", "front, back, left, right, top, bottom, iso view"},
    {"R, Home", "reset the camera"},
    {"Tab, Shift+Tab", "display mode next / previous"},
    {"N, Shift+N", "material next / previous (default, presets)"},
    {"T", "texture off / on again (--texture)"},
    {"C", "cut on / off"},
    {"X", "cut plane xy, xz, yz"},
    {". ,", "move the cut plane 1/20 of the box in / out"},
    {"] [", "tilt the cut plane +5 / -5 degrees"},
    {"V", "cap on / off"},
    {"F", "fog on / off"},
    {"= -", "fog denser / thinner (x 1.25)"},
    {"G", "floor grid on / off"},
    {"Space", "walkthrough on / off"},
    {"Up Down, W S", "walkthrough: walk 1/20 of the floor"},
    {"Left Right, A D", "walkthrough: turn 5 degrees"},
    {"PageUp PageDown", "walkthrough: look up / down 5 degrees"},
    {"E", "anaglyph on / off"},
    {"I, O", "pop in, pop out"},
    {"Left Right", "stereo (not walking): eyes narrower / wider"},
    {"S, F2", "screenshot: the picture (walking: F2 only)"},
    {"F12", "screenshot of the window as shown"},
    {"P", "print the view as a facet render command"},
    {"M", "measure mode on / off: click two points"},
    {"F5", "read the files again (reload)"},
    {"F1, H", "this list"},
    {"Esc, Q", "quit (Esc measuring: leave the mode)"},
    {"mouse (modern)", "left rotate, right zoom, middle/Shift+left pan"},
    {"mouse (thesis)", "left pan, right zoom, left+right rotate"},
}};

inline constexpr float kCutStepFraction = 1.0f / 20.0f;
inline constexpr float kCutTiltDegrees = 5.0f;
inline constexpr float kFogDensityStep = 1.25f;
inline constexpr float kEyeSeparationStep = 1.25f;

std::optional<ViewKey> viewKey(std::string_view keyName, bool shift, const ViewSettings& shown);

bool viewKeyRepeats(ViewKey key);

bool viewKeyAllowed(const ViewSettings& shown, ViewKey key, bool sheet);

struct ViewKeyContext {
    const Camera* camera = nullptr;                   // the last frame's; null: none drawn yet
    const ModelTexture* commandLineTexture = nullptr; // what T shows again; null: none
};

void applyViewKey(ViewController& controller, ViewKey key, const ViewKeyContext& context);

void applyViewKeyToStart(ViewSettings& start, ViewKey key, const ViewSettings& changed);

} // namespace facet
