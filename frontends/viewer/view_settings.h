// frontends/viewer/view_settings.h: what the user chose to see, one plain struct for every front
// end (the CLI fills it from options, a window from input), and what it means for a scene.
//
// Contract
// - ViewSettings groups the choices by subject: camera (standard view or the file's viewpoint,
//   up axis, --camera-* overrides), material, shading and lighting, background, an image on
//   the model (ModelTexture, frontends/viewer/model_texture.h). Every field has
//   the default `facet render` has without options. New choices (display mode, cut, fog,
//   stereo, ...) are new fields here with the default that draws as today, read by
//   drawSettings() / renderCamera(), so every front end gets them at once.
// - Viewpoint choice (startViewpoint()): `viewpoint` found by findViewpoint(); else, without
//   a standardView, the file's first viewpoint; else none and the camera is fitted
//   (frontends/viewer/camera.h resolveCamera). A `viewpoint` the scene does not have falls back
//   to the fitted camera: a front end that must report it calls findViewpoint() first.
// - renderCamera(): that viewpoint as the start (viewpointCamera; VRML 1.0 heightAngle is
//   vertical), then the overrides (overrideCamera); without one, the standard view (front when
//   unset) fitted to the viewer-independent bounds (formats/scene.h sceneBounds), then the
//   overrides. camera.viewAngle unset: the viewpoint's field of view, else 30 degrees.
// - A file viewpoint the camera would start from without --viewpoint (the first one) is checked
//   (chooseViewpoint()): when the model's box covers less than 1 % of the picture from it
//   (frontends/viewer/camera.h boxCoverage: outside the view, or far too small, as FreeCAD's
//   viewpoints in millimetres around a model in metres), the fitted camera is used instead and
//   a warning says so; one asked for by --viewpoint is used as asked, with a warning. --walk
//   replaces the viewpoint as --view does (frontends/viewer/walk.h, then the overrides).
// - With --grid, near/far (unless --camera-clipping-range) enclose the grid's square too
//   (frontends/viewer/floor_grid.h), so the floor in front of the model is not clipped.
// - drawSettings(): the DrawSettings frontends/viewer/scene_draw.h draws with; the background
//   is `background` when set, else the file's Background skyColor, else 0.2 grey.
// - Plain data and pure functions: thread-safe.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/cut_settings.h"
#include "frontends/viewer/display_mode.h"
#include "frontends/viewer/floor_grid.h"
#include "frontends/viewer/fog_settings.h"
#include "frontends/viewer/model_texture.h"
#include "frontends/viewer/scene_draw.h"
#include "frontends/viewer/scene_textures.h"
#include "frontends/viewer/stereo_settings.h"
#include "raster/state.h"

#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace facet {

struct ViewSettings {
    // Camera.
    std::optional<ViewName> standardView; // --view: replaces the file's viewpoint
    std::optional<std::string> viewpoint; // --viewpoint N|NAME: which file viewpoint
    UpAxis up = UpAxis::PosY;
    CameraOverrides camera; // --camera-*: parts of the camera, unset ones fitted

    // Material.
    Material material;                  // the viewer's material (GL default unless chosen)
    bool overrideFileMaterials = false; // it replaces the file's (--material, --color)

    // Shading and lighting.
    ShadeModel shading = ShadeModel::Smooth;
    bool twoSidedLighting = true;
    CullMode cull = CullMode::None;

    // Background.
    std::optional<glm::vec3> background; // wins over the file's Background when set

    DisplayMode display; // --mode and its line width, point size, edge colour
    // An image on any model (--texture*): frontends/viewer/texture_mapping.h.
    ModelTexture texture;
    // Stereo and anti-aliasing: the passes of one picture (frontends/viewer/stereo.h).
    StereoSettings stereo;
    FogSettings fog;        // --fog*: frontends/viewer/fog_settings.h
    FloorGridSettings grid; // --grid, --grid-color: frontends/viewer/floor_grid.h
    // Cut sections (--cut*, frontends/viewer/cut_settings.h): none by default.
    CutSettings cut;
};

inline constexpr glm::vec3 kDefaultBackground{0.2f, 0.2f, 0.2f};

// The viewpoint `which` names: a 1-based number in file order, else a description (or VRML
// 1.0 DEF name) equal to it; nullopt when there is none.
std::optional<std::size_t> findViewpoint(const Scene& scene, const std::string& which);

// The file viewpoint the camera starts from (see above); nullopt: a fitted camera.
std::optional<std::size_t> startViewpoint(const Scene& scene, const ViewSettings& settings);

// The viewpoint to start from and, when the check above fails, the warning ("viewpoint N
// \"DESCRIPTION\" ..."; the caller prefixes the file name).
struct ViewpointChoice {
    std::optional<std::size_t> viewpoint;
    std::optional<std::string> warning;
};
inline constexpr float kMinViewpointCoverage = 0.01f;
ViewpointChoice chooseViewpoint(const Scene& scene, const Bounds& bounds,
                                const ViewSettings& settings, float aspect);

// The camera for `settings` starting from `viewpoint` (an index into scene.viewpoints, normally
// startViewpoint()'s; nullopt or out of range: fitted). aspect = width / height. `bounds` is
// sceneBounds(scene), for callers that keep it between frames.
Camera renderCamera(const Scene& scene, const ViewSettings& settings,
                    std::optional<std::size_t> viewpoint, float aspect);
Camera renderCamera(const Scene& scene, const Bounds& bounds, const ViewSettings& settings,
                    std::optional<std::size_t> viewpoint, float aspect);

// `textures` (may be null: untextured) must outlive the frames drawn with the result.
DrawSettings drawSettings(const Scene& scene, const ViewSettings& settings,
                          const SceneTextures* textures);

} // namespace facet
