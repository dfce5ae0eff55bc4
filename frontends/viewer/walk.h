// frontends/viewer/walk.h: --walk, a first-person eye standing on the floor of
// frontends/viewer/floor_grid.h, looking level at the model.
//
// Contract
// - Eye height: the file's NavigationInfo avatarSize[1] (VRML97 6.29: "the height above the
//   terrain at which the viewpoint should be") when it has one > 0 (Scene::avatarHeight), else
//   1/3 of the box's extent along the up axis U (when that is 0: 1/3 of the grid's model size
//   L).
// - walkCamera(): the eye at the grid's front edge (its last line along F, the side the front
//   view looks from), across at the box centre, eye height above the floor; the focal point at
//   the same height above the box centre's footprint, so the view is level (perpendicular to
//   U); view-up U; the given vertical view angle; near/far fitted to the box
//   (fitClippingRange). --camera-* options then apply to it as to a file viewpoint
//   (frontends/viewer/camera.h overrideCamera).
// - Pure functions: thread-safe.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"

#include <optional>

namespace facet {

float walkEyeHeight(const Bounds& bounds, UpAxis up, std::optional<float> avatarHeight);

Camera walkCamera(const Bounds& bounds, UpAxis up, std::optional<float> avatarHeight,
                  float viewAngleDegrees);

} // namespace facet
