// frontends/viewer/turntable.h: the camera of each frame of a turntable (--turntable N).
//
// Contract
// - Frame k of N (k = 0 .. N-1) is the picture with --camera-azimuth-angle A + 360 k / N, A the
//   azimuth the user gave (0 otherwise): the camera turns about its view-up through the focal
//   point (frontends/viewer/camera.h turnCamera), before any elevation, so an elevated camera
//   still circles the model's vertical. Positive steps move the eye counter-clockwise seen from
//   above (from +U looking down): the model seems to turn clockwise, its right side coming into
//   view first. The angle is float(A + 360.0 k / N), so a turntable frame and a render with
//   that --camera-azimuth-angle are the same pixels.
// - Pure functions: thread-safe.
#pragma once

#include "frontends/viewer/view_settings.h"

namespace facet {

float turntableAzimuth(const ViewSettings& settings, int frame, int frames);

// `settings` with camera.azimuthDegrees = turntableAzimuth(settings, frame, frames).
ViewSettings turntableFrame(const ViewSettings& settings, int frame, int frames);

} // namespace facet
