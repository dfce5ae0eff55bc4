// frontends/cli/render_sheet.h: `facet render a.stl b.wrl c.stl -o sheet.png`, every model in its
// own cell of one picture (frontends/viewer/sheet.h draws the cells, tiling.h lays them out).
//
// Contract
// - runSheet() runs a request whose `tile` is set (frontends/cli/tiling_options.h): the grid
//   (--tile, or autoTileGrid()), the sheet cleared to the background, then the models one at
//   a time, in command-line order (each loaded, drawn into its cell, released, so the memory
//   needed is that of the largest model): its warnings and notes printed as for one model,
//   a progress line "loading NAME (i/N)" / "rendering NAME (i/N)" on a terminal.
// - A model that cannot be read, or whose drawing fails, gets a cell with its error message
//   (with the path shortened to the file name) and its name; the message is printed on err
//   as for one model. The other models still render and the sheet is written: the one case
//   where `facet render` writes its output and exits 1. Exit 0 when every model was drawn;
//   1 as well when the PNG cannot be written (nothing written then).
// - stdout: "wrote OUT (WxH, N models in CxR cells)" and ", K failed" when some failed.
// - Not thread-safe by itself; the Renderer uses its own worker threads.
#pragma once

#include <iosfwd>

namespace facet {

struct RenderRequest;

int runSheet(const RenderRequest& request, std::ostream& out, std::ostream& err);

} // namespace facet
