// frontends/viewer/caption.h: text drawn by the rasterizer: a sheet cell's caption (the model's
// file name) and the message of a model that could not be read.
//
// Contract
// - The font is stb_easy_font (libstb-dev): ASCII 32..126, each glyph a few axis-aligned
//   rectangles on an integer grid of font units; a line is kFontLineUnits units high, capitals
//   7 units, descenders reach 9. Every other byte (UTF-8 included) is drawn as '?'
//   (printableText). One font unit is `scale` pixels, a whole number, so every rectangle
//   edge lies on a pixel edge and a glyph covers whole pixels (the pixel-centre rule, 3.6.1).
// - cellLayout(): scale = max(1, min(width, height) / 120); the caption strip is the bottom
//   kCaptionUnits * scale rows of the cell, the picture (where the model is drawn, fitted) the
//   rest. A cell not higher than twice the strip has no caption: the picture is the whole cell.
// - captionText(): the line fitted to the strip's width less 2 units on each side (fitText:
//   cut, with "..." at the end, when longer), centred (left edge rounded down), its top
//   2 units below the strip's top. messageText(): the text wrapped to the picture's width less
//   2 units on each side (wrapText: at spaces, a word longer than a line cut at the line end;
//   '\n' starts a new line), lines from 2 units below the picture's top, as many as fit; when
//   lines are left over the last one shown ends in "...".
// - TextMesh is in window pixels of the whole framebuffer (GL's y up); drawText() draws it with
//   drawTriangles as GL would draw text quads: glOrtho(0, W, 0, H, -1, 1) over the whole
//   framebuffer, lighting, depth test, texture and fog off, in one colour, nothing else
//   changed from GL's default state. contrastingColor(): white on a background whose Rec. 601
//   luma (0.299 R + 0.587 G + 0.114 B) is below 0.5, black otherwise.
// - Free functions; TextMesh is plain data. Thread-safe except drawText (one Renderer per
//   thread).
#pragma once

#include "frontends/viewer/tiling.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace facet {

inline constexpr int kFontLineUnits = 12; // stb_easy_font's line advance
inline constexpr int kCaptionUnits = 13;  // the caption strip: a line and a margin
inline constexpr int kTextMarginUnits = 2;

struct TextMesh {
    std::vector<glm::vec3> positions; // window pixels, z = 0
    std::vector<std::uint32_t> indices;
};

struct CellLayout {
    CellRect picture;
    CellRect caption; // height 0: no caption
    int scale = 1;    // pixels per font unit
};

std::string printableText(std::string_view text);

// The width of one line in font units.
int textWidth(std::string_view line);

// `line` itself when it is at most maxUnits wide, else its longest prefix that fits with
// "..." appended (just "..." or less when even that is too wide).
std::string fitText(std::string_view line, int maxUnits);
// The longest prefix of `line` (the whole line included) that fits with "..." appended, with it.
std::string withEllipsis(std::string_view line, int maxUnits);

// Lines of at most maxUnits (see above).
std::vector<std::string> wrapText(std::string_view text, int maxUnits);

CellLayout cellLayout(const CellRect& cell);

// Appends `line` (printable) with the top of its line box at window row `top` (the rows below
// it are covered) and its left edge at column `left`, each font unit `scale` pixels.
void appendText(TextMesh& mesh, std::string_view line, int left, int top, int scale);

TextMesh captionText(const CellLayout& layout, std::string_view caption);
TextMesh messageText(const CellLayout& layout, std::string_view message);

glm::vec3 contrastingColor(glm::vec3 background);

// Draws `mesh` into fb; the caller clears and finishes.
void drawText(Renderer& renderer, Framebuffer& fb, const TextMesh& mesh, glm::vec3 color);

} // namespace facet
