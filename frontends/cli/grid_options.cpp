#include "frontends/cli/grid_options.h"

#include "frontends/cli/option_checks.h"

#include <CLI/CLI.hpp>

namespace facet {

void addGridOptions(CLI::App& render, GridCommandLine& line) {
    render.add_flag("--grid", line.grid,
                    "A floor grid under the model, on the bounding box's bottom across the up "
                    "axis: spacing the smallest 1, 2 or 5 x 10^k >= L/10, over a square of side "
                    "5 L (L: the larger footprint side), lines at multiples of the spacing, fogged "
                    "with the scene");
    line.colorOption =
        render.add_option("--grid-color", line.color, "Grid line colour R,G,B, each 0..1 (unlit)")
            ->delimiter(',')
            ->capture_default_str()
            ->check(finiteNumberIn(0, 1, false, false));
    render.add_flag("--walk", line.walk,
                    "First-person eye on the floor at the grid's front edge, at eye height (the "
                    "file's NavigationInfo avatarSize[1], else 1/3 of the model height), looking "
                    "level at the model; --camera-* options still apply");
}

void applyGridOptions(const GridCommandLine& line, ViewSettings& settings) {
    if (optionGiven(line.colorOption) && !line.grid)
        throw CLI::ValidationError("--grid-color", "needs --grid");
    settings.grid.enabled = line.grid;
    settings.grid.color = glm::vec3(line.color[0], line.color[1], line.color[2]);
    if (line.walk && (settings.standardView || settings.viewpoint))
        throw CLI::ValidationError("--walk", "cannot be combined with --view or --viewpoint: "
                                             "each chooses where the camera starts");
    settings.camera.walk = line.walk;
}

} // namespace facet
