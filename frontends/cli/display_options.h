// frontends/cli/display_options.h: the display-mode options of `facet render`: --mode,
// -e/--edges, --line-width, --point-size, --edge-color (frontends/viewer/display_mode.h).
//
// Contract
// - addDisplayOptions() registers the options on the render command, writing into `line`;
//   applyDisplayOptions() turns the parsed values into ViewSettings::display. Without these
//   options the display mode is Solid and the picture is as before.
// - Values: --mode solid|wireframe|points|solid+edges|solid+wireframe; -e/--edges is
//   solid+edges (with a --mode of another value: an error); --line-width W and --point-size S
//   pixels in (0, 255] (rounded as GL rounds widths, at least 1); --edge-color R,G,B each in
//   [0, 1] (default black). CLI11 rejects malformed values; applyDisplayOptions() throws
//   CLI::ValidationError naming the option for what CLI11 does not check. Exit code 2 either way.
#pragma once

#include "frontends/cli/cli11_fwd.h"
#include "frontends/viewer/view_settings.h"

#include <array>
#include <string>

namespace facet {

struct DisplayCommandLine {
    std::string mode = "solid";
    bool edges = false;
    float lineWidth = 1;
    float pointSize = 1;
    std::array<float, 3> edgeColor{0, 0, 0};
    CLI::Option* modeOption = nullptr;
};

void addDisplayOptions(CLI::App& command, DisplayCommandLine& line);

void applyDisplayOptions(const DisplayCommandLine& line, ViewSettings& settings);

} // namespace facet
