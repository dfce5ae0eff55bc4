// frontends/viewer/tiling.h: the layout of a sheet, several models in one picture: which grid
// of cells (`--tile auto|COLSxROWS`) and which pixels each cell covers.
//
// Contract
// - Cells are numbered row by row from the top left (model i of the command line goes into
//   cell i); a CellRect is in GL window coordinates of the whole image: (x, y) is its
//   lower-left pixel, row 0 at the bottom as in raster/framebuffer.h.
// - tileCells(): column c spans the pixels [floor(c W / C), floor((c + 1) W / C)), row r (from the
//   top) the rows [floor(r H / R), floor((r + 1) H / R)) counted from the top edge, so the cells
//   tile the W x H image exactly, without gaps or overlap, and differ in size by one pixel at
//   most. Needs 1 <= C <= W and 1 <= R <= H.
// - autoTileGrid(): among the grids C x R with C in 1..N, R = ceil(N / C) and no empty column
//   (ceil(N / R) == C), the one whose cells are closest to square: the smallest
//   max(a, 1 / a) for the cell aspect a = (W / C) / (H / R), compared exactly in integers;
//   ties go to fewer empty cells (C R - N), then to more columns. Grids with C > W or R > H
//   are left out; nullopt when none is left (or N < 1).
// - parseTileChoice(): "auto" or "COLSxROWS" (decimal, each 1..4096); nullopt otherwise.
// - Pure functions of their arguments: thread-safe.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace facet {

struct TileGrid {
    int columns = 1;
    int rows = 1;
    bool operator==(const TileGrid&) const = default;
};

// --tile: automatic, or the grid the user gave.
struct TileChoice {
    bool automatic = true;
    TileGrid grid;
    bool operator==(const TileChoice&) const = default;
};

struct CellRect {
    int x = 0, y = 0, width = 0, height = 0;
    bool operator==(const CellRect&) const = default;
};

inline constexpr int kMaxTileCount = 4096;

std::optional<TileChoice> parseTileChoice(std::string_view text);

std::optional<TileGrid> autoTileGrid(int models, int width, int height);

std::vector<CellRect> tileCells(TileGrid grid, int width, int height);

} // namespace facet
