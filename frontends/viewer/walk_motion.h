// frontends/viewer/walk_motion.h: the walkthrough mode of `facet view`: one key press moves the
// eye over the floor of frontends/viewer/floor_grid.h or turns it; the viewer walks through
// walls (no collision), as the thesis wants to see inside the model.
//
// Contract
// - walkMotion() returns the camera after one step of `move`; U is the unit up axis of the
//   model frame (frontends/viewer/camera.h modelFrame(up).up), forward f = normalize(focal
//   point - position):
//     Forward / Back: position and focal point moved together by +-stepLength along f with its
//       U part removed, normalized (the floor's direction the eye looks along; looking straight
//       up or down, the view-up's floor direction), so the eye stays at its height;
//     TurnLeft / TurnRight: focal point and view-up turned about the vertical line through the
//       eye (axis U) by +-kWalkTurnDegrees (left: counter-clockwise seen from above);
//     LookUp / LookDown: focal point and view-up turned about the eye's right axis
//       normalize(f x U) by +-kWalkLookDegrees (up: the focal point rises), refused (the camera
//       returned unchanged) when the view would then be more than kWalkMaxLookDegrees from
//       level (with half a step of slack for rounding: 16 steps from level reach 80 degrees,
//       the 17th is refused), and when f is parallel to U.
//   Turns are frontends/viewer/camera.h rotateAboutAxis() (Rodrigues in double), so the focal
//   distance, the eye's height and the near/far planes are kept.
// - walkStepLength(): kWalkStepFraction of the floor grid's model size L (floor_grid.h: the
//   larger footprint side of the box), so a model is crossed in about 20 steps at any scale.
// - Pure functions: thread-safe.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"

#include <glm/glm.hpp>

namespace facet {

enum class WalkMove { Forward, Back, TurnLeft, TurnRight, LookUp, LookDown };

inline constexpr float kWalkStepFraction = 1.0f / 20.0f; // of the floor grid's model size L
inline constexpr float kWalkTurnDegrees = 5.0f;
inline constexpr float kWalkLookDegrees = 5.0f;
inline constexpr float kWalkMaxLookDegrees = 80.0f; // from level, up or down

float walkStepLength(const Bounds& bounds, UpAxis up);

Camera walkMotion(const Camera& camera, glm::vec3 up, WalkMove move, float stepLength);

} // namespace facet
