// frontends/cli/tiling_options.h: `facet render a.stl b.wrl c.stl` draws every model in its own
// cell of one picture; --tile chooses the grid.
//
// Contract
// - addTilingOptions() adds `--tile auto|COLSxROWS` (frontends/viewer/tiling.h: auto is the
//   grid whose cells are closest to square, exactly as autoTileGrid() says).
// - applyTilingOptions() runs after the rest of makeRenderRequest(): with more than one model,
//   or with --tile, the request draws a sheet (RenderRequest::tile set; auto without --tile).
//   It throws CLI::ValidationError naming the option (exit 2) for: a COLSxROWS grid with
//   fewer cells than models (--tile), a grid with more columns than the image has pixels
//   across or more rows than it has rows (--tile; auto: no grid fits), --viewpoint with a
//   sheet (a viewpoint belongs to one file; a sheet draws every model from --view, fitted to
//   its cell), --benchmark with a sheet (it times one model's frame).
// - Not thread-safe (CLI11 parsing state).
#pragma once

#include "frontends/cli/cli11_fwd.h"

#include <string>

namespace facet {

struct RenderRequest;

struct TilingCommandLine {
    std::string tile = "auto";
    CLI::Option* tileOption = nullptr;
};

void addTilingOptions(CLI::App& command, TilingCommandLine& line);

void applyTilingOptions(const TilingCommandLine& line, RenderRequest& request);

} // namespace facet
