// frontends/cli/camera_options.h: `facet render --camera-azimuth-angle DEG
// --camera-elevation-angle DEG --camera-orthographic`, into ViewSettings::camera
// (frontends/viewer/camera.h CameraOverrides; f3d's names and meaning).
//
// Contract
// - addCameraOptions() registers the three options on the render subcommand;
//   applyCameraOptions() sets CameraOverrides::azimuthDegrees / elevationDegrees when given and
//   orthographic for the flag.
// - Bad values exit 2 naming the option: an angle that is not a finite number (CLI11), a value
//   given to the flag.
// - Not thread-safe (CLI11 parsing state).
#pragma once

#include "frontends/cli/cli11_fwd.h"
#include "frontends/viewer/view_settings.h"

namespace facet {

struct CameraCommandLine {
    float azimuthDegrees = 0.0f;
    float elevationDegrees = 0.0f;
    bool orthographic = false;

    CLI::Option* azimuthOption = nullptr;
    CLI::Option* elevationOption = nullptr;
};

void addCameraOptions(CLI::App& render, CameraCommandLine& line);
void applyCameraOptions(const CameraCommandLine& line, ViewSettings& settings);

} // namespace facet
