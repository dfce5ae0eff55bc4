#include "frontends/cli/camera_options.h"

#include "frontends/cli/option_checks.h"

#include <CLI/CLI.hpp>

namespace facet {

void addCameraOptions(CLI::App& render, CameraCommandLine& line) {
    line.azimuthOption =
        render
            .add_option("--camera-azimuth-angle", line.azimuthDegrees,
                        "Turn the camera DEG degrees about its view-up through the focal point, "
                        "after the other camera options (f3d; positive: the eye moves right, "
                        "counter-clockwise seen from above)")
            ->check(finiteNumber());
    line.elevationOption =
        render
            .add_option("--camera-elevation-angle", line.elevationDegrees,
                        "Then turn it DEG degrees about its right axis through the focal point "
                        "(f3d; positive: the eye rises)")
            ->check(finiteNumber());
    render.add_flag("--camera-orthographic", line.orthographic,
                    "Orthographic projection: glOrtho(-h aspect, h aspect, -h, h, near, far); h "
                    "fitted to the bounding box, or with --camera-position, --camera-focal-point, "
                    "--camera-view-angle or a file viewpoint h = |focal point - position| "
                    "tan(view angle / 2)");
}

void applyCameraOptions(const CameraCommandLine& line, ViewSettings& settings) {
    if (optionGiven(line.azimuthOption)) settings.camera.azimuthDegrees = line.azimuthDegrees;
    if (optionGiven(line.elevationOption)) settings.camera.elevationDegrees = line.elevationDegrees;
    settings.camera.orthographic = line.orthographic;
}

} // namespace facet
