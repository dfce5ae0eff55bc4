// frontends/cli/camera_options.h: `facet render --camera-azimuth-angle DEG
// --camera-elevation-angle DEG --camera-orthographic --camera-parallel-scale H`, into
// ViewSettings::camera (frontends/viewer/camera.h CameraOverrides; f3d's names and meaning, and
// VTK's parallel scale: the orthographic picture's half height).
//
// Contract
// - addCameraOptions() registers the four options on the render subcommand;
//   applyCameraOptions() sets CameraOverrides::azimuthDegrees / elevationDegrees /
//   orthographicHalfHeight when given and orthographic for the flag.
// - Bad values exit 2 naming the option: an angle that is not a finite number (CLI11), a value
//   given to the flag, a parallel scale that is not a finite number > 0 or comes without
//   --camera-orthographic.
// - Not thread-safe (CLI11 parsing state).
#pragma once

#include "frontends/cli/cli11_fwd.h"
#include "frontends/viewer/view_settings.h"

namespace facet {

struct CameraCommandLine {
    float azimuthDegrees = 0.0f;
    float elevationDegrees = 0.0f;
    bool orthographic = false;
    float parallelScale = 1.0f;

    CLI::Option* azimuthOption = nullptr;
    CLI::Option* elevationOption = nullptr;
    CLI::Option* parallelScaleOption = nullptr;
};

void addCameraOptions(CLI::App& render, CameraCommandLine& line);
void applyCameraOptions(const CameraCommandLine& line, ViewSettings& settings);

} // namespace facet
