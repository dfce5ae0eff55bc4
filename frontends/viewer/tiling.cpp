#include "frontends/viewer/tiling.h"

#include <algorithm>
#include <charconv>
#include <cstdint>

namespace facet {

namespace {

std::optional<int> parseCount(std::string_view text) {
    int value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || value < 1 || value > kMaxTileCount)
        return std::nullopt;
    return value;
}

// How far a C x R grid's cells are from square: max(a, 1/a) for a = (W R) / (H C), as the
// fraction numerator / denominator (both >= 1), so that comparisons are exact.
struct Squareness {
    std::int64_t numerator, denominator;
};

Squareness squareness(int columns, int rows, int width, int height) {
    const std::int64_t wide = std::int64_t(width) * rows, tall = std::int64_t(height) * columns;
    return {std::max(wide, tall), std::min(wide, tall)};
}

} // namespace

std::optional<TileChoice> parseTileChoice(std::string_view text) {
    if (text == "auto") return TileChoice{};
    const std::size_t x = text.find('x');
    if (x == std::string_view::npos) return std::nullopt;
    std::optional<int> columns = parseCount(text.substr(0, x));
    std::optional<int> rows = parseCount(text.substr(x + 1));
    if (!columns || !rows) return std::nullopt;
    return TileChoice{false, TileGrid{*columns, *rows}};
}

std::optional<TileGrid> autoTileGrid(int models, int width, int height) {
    std::optional<TileGrid> best;
    Squareness bestSquareness{0, 1};
    int bestEmpty = 0;
    for (int columns = 1; columns <= models; ++columns) {
        const int rows = (models + columns - 1) / columns;
        if ((models + rows - 1) / rows != columns) continue; // an empty column
        if (columns > width || rows > height) continue;
        const Squareness s = squareness(columns, rows, width, height);
        const int empty = columns * rows - models;
        bool better = !best;
        if (best) {
            const std::int64_t lhs = s.numerator * bestSquareness.denominator;
            const std::int64_t rhs = bestSquareness.numerator * s.denominator;
            // Equal squareness and equal empty cells: the later candidate has more columns.
            better = lhs < rhs || (lhs == rhs && empty <= bestEmpty);
        }
        if (better) {
            best = TileGrid{columns, rows};
            bestSquareness = s;
            bestEmpty = empty;
        }
    }
    return best;
}

std::vector<CellRect> tileCells(TileGrid grid, int width, int height) {
    std::vector<CellRect> cells;
    cells.reserve(std::size_t(grid.columns) * std::size_t(grid.rows));
    auto edge = [](int i, int size, int count) { return int(std::int64_t(i) * size / count); };
    for (int r = 0; r < grid.rows; ++r) {
        const int top = edge(r, height, grid.rows), bottom = edge(r + 1, height, grid.rows);
        for (int c = 0; c < grid.columns; ++c) {
            const int left = edge(c, width, grid.columns), right = edge(c + 1, width, grid.columns);
            cells.push_back({left, height - bottom, right - left, bottom - top});
        }
    }
    return cells;
}

} // namespace facet
