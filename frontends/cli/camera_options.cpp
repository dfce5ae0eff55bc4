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
    line.parallelScaleOption =
        render
            .add_option("--camera-parallel-scale", line.parallelScale,
                        "With --camera-orthographic: h, the half height of the picture in model "
                        "units (VTK's parallel scale), instead of the h above")
            ->check(finiteNumberIn(0, 3.0e38, true, false));
}

void applyCameraOptions(const CameraCommandLine& line, ViewSettings& settings) {
    if (optionGiven(line.azimuthOption)) settings.camera.azimuthDegrees = line.azimuthDegrees;
    if (optionGiven(line.elevationOption)) settings.camera.elevationDegrees = line.elevationDegrees;
    settings.camera.orthographic = line.orthographic;
    if (optionGiven(line.parallelScaleOption)) {
        if (!line.orthographic)
            throw CLI::ValidationError("--camera-parallel-scale", "needs --camera-orthographic");
        // The check reads a double; a positive value below the floats' range would be 0 here.
        if (!(line.parallelScale > 0))
            throw CLI::ValidationError("--camera-parallel-scale",
                                       "must be a number > 0, got " +
                                           std::to_string(line.parallelScale));
        settings.camera.orthographicHalfHeight = line.parallelScale;
    }
}

} // namespace facet
