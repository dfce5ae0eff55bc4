// frontends/viewer/fog_settings.h: the user's fog (--fog*), turned into GL fog (raster/fog.h) for
// a camera and a model.
//
// Contract
// - FogSettings is what the user chose; mode unset (the default) draws as today: no fog, or the
//   file's VRML Fog (frontends/viewer/scene_draw.h applySceneFog). A mode set REPLACES the
//   file's Fog entirely (mode, distances, colour): the command line wins. `none` (--fog none)
//   draws without any fog, the file's included; resolveFog() gives GL fog disabled for it.
// - resolveFog(): GL fog (3.10) with the given parts, the rest from defaultFogDistances() and
//   the colour from `background` (the picture's resolved background) when color is unset.
// - Defaults, from the bounding sphere (frontends/viewer/camera.h boundingSphere: centre c,
//   radius r) and the camera: the fog coordinate is the eye-space depth |z_eye| (raster/fog.h),
//   so with the unit view direction v and the centre's depth dc = (c - eye) . v:
//       start   = max(0, dc - r)  the depth of the sphere's nearest point: the near side clear
//       end     = dc + r          its farthest point: fully in fog there (linear)
//       density = 1 / end         exp and exp2: f = 1/e at the farthest point of the sphere
//   (GL's exp has no start: it fades from the eye on; exp2 stays nearly clear over the near
//   half). When the sphere is behind the eye (end <= 0) end = r.
// - Plain data and pure functions: thread-safe.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"
#include "raster/fog.h"

#include <glm/glm.hpp>
#include <optional>

namespace facet {

struct FogSettings {
    std::optional<FogMode> mode;    // --fog; unset: the file's Fog, if any
    std::optional<float> start;     // --fog-start (linear), eye-space depth
    std::optional<float> end;       // --fog-end (linear)
    std::optional<float> density;   // --fog-density (exp, exp2)
    std::optional<glm::vec3> color; // --fog-color; unset: the background colour
    bool none = false;              // --fog none: no fog at all, not even the file's
};

struct FogDistances {
    float start = 0.0f;
    float end = 1.0f;
    float density = 1.0f;
};
FogDistances defaultFogDistances(const Camera& camera, const Bounds& bounds);

// nullopt when settings.mode is unset (the file's Fog applies); else the enabled GL fog.
std::optional<Fog> resolveFog(const FogSettings& settings, const Camera& camera,
                              const Bounds& bounds, glm::vec3 background);

} // namespace facet
