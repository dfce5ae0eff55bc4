#include "frontends/cli/tiling_options.h"

#include "frontends/cli/option_checks.h"
#include "frontends/cli/render_command.h"
#include "frontends/viewer/tiling.h"

#include <CLI/CLI.hpp>

namespace facet {

void addTilingOptions(CLI::App& command, TilingCommandLine& line) {
    line.tileOption =
        command
            .add_option("--tile", line.tile,
                        "Several models: the grid of cells, auto or COLSxROWS (cells filled row "
                        "by row from the top left, each model fitted to its cell, its file name "
                        "below it). auto: of the grids C x ceil(N/C) with no empty column, the "
                        "one whose cells are closest to square (smallest max(a, 1/a), a = cell "
                        "width / height), then the fewest empty cells, then the most columns")
            ->capture_default_str()
            ->check(textCheck(
                [](const std::string& value) { return parseTileChoice(value).has_value(); },
                "auto or COLSxROWS (e.g. 3x2, each 1.." + std::to_string(kMaxTileCount) + ")"));
}

void applyTilingOptions(const TilingCommandLine& line, RenderRequest& request) {
    const bool given = optionGiven(line.tileOption);
    const int models = static_cast<int>(request.models.size());
    if (models < 2 && !given) return;
    if (request.view.viewpoint)
        throw CLI::ValidationError("--viewpoint", "a viewpoint belongs to one file; a sheet draws "
                                                  "every model from --view, fitted to its cell");
    if (request.benchmark > 0)
        throw CLI::ValidationError("--benchmark", "times the frame of one model; give one model "
                                                  "and no --tile");
    const TileChoice choice = *parseTileChoice(line.tile); // the validator has checked it
    if (choice.automatic) {
        if (!autoTileGrid(models, request.width, request.height))
            throw CLI::ValidationError("--tile", "no grid for " + std::to_string(models) +
                                                     " models fits in the --resolution");
    } else {
        const TileGrid g = choice.grid;
        if (std::int64_t(g.columns) * g.rows < models)
            throw CLI::ValidationError("--tile",
                                       line.tile + " has " + std::to_string(g.columns * g.rows) +
                                           " cells for " + std::to_string(models) + " models");
        if (g.columns > request.width || g.rows > request.height)
            throw CLI::ValidationError("--tile", line.tile + " needs at least " +
                                                     std::to_string(g.columns) + "x" +
                                                     std::to_string(g.rows) + " pixels");
    }
    request.tile = choice;
}

} // namespace facet
