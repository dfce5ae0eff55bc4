// frontends/cli/grid_options.h: `facet render --grid --grid-color R,G,B --walk`, into
// ViewSettings::grid (frontends/viewer/floor_grid.h) and CameraOverrides::walk
// (frontends/viewer/walk.h).
//
// Contract
// - addGridOptions() registers the options; applyGridOptions() fills the settings after the
//   parse and after the --view / --viewpoint options were applied.
// - Bad values exit 2 naming the option: --grid-color not three numbers in [0, 1] (CLI11);
//   applyGridOptions() throws CLI::ValidationError for --grid-color without --grid and for
//   --walk with --view or --viewpoint (both choose where the camera starts).
// - Not thread-safe (CLI11 parsing state).
#pragma once

#include "frontends/cli/cli11_fwd.h"
#include "frontends/viewer/view_settings.h"

#include <array>

namespace facet {

struct GridCommandLine {
    bool grid = false;
    std::array<float, 3> color{0.5f, 0.5f, 0.5f};
    bool walk = false;

    CLI::Option* colorOption = nullptr;
};

void addGridOptions(CLI::App& render, GridCommandLine& line);
void applyGridOptions(const GridCommandLine& line, ViewSettings& settings);

} // namespace facet
