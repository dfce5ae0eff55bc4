// raster/line_raster.h: scan conversion of one line segment into one tile (OpenGL 2.1, 3.4).
//
// Contract
// - Endpoints are ShadedVertex window positions on the 24.8 grid (shaded_vertex.h), inside the
//   guard band; pixel (x, y) has its centre at (x + 1/2, y + 1/2).
// - Width 1 is the diamond-exit rule of 3.4.1, decided exactly in 64-bit integers: pixel f is
//   produced when the segment from a' to b' meets the open diamond |x - x_f| + |y - y_f| < 1/2
//   and b' is not inside it, where a' and b' are the endpoints moved by (-e, -e^2) for an
//   infinitesimal e (the spec's tie breaker). So a closed polyline touches each pixel once and a
//   segment gives at most one pixel per column (x-major, |dx| >= |dy|) or per row (y-major).
// - Width w > 1 (3.4.2, non-antialiased): w = round(width) clamped to [1, kMaxLineWidth]; the
//   segment moved by -(w - 1)/2 in its minor direction is rasterised at width 1 and each of its
//   fragments becomes a column (x-major) or row (y-major) of w fragments, the width-1 fragment
//   lowest / leftmost, all with its attributes.
// - Attributes (3.4.1, eq. 3.5): t = ((p_f - a) . (b - a)) / |b - a|^2 at the width-1 fragment's
//   centre, clamped to [0, 1]; depth (1 - t) z_a + t z_b (linear in window space); colour
//   perspective-correct, ((1 - t) c_a / w_a + t c_b / w_b) / ((1 - t) / w_a + t / w_b).
//   Flat shading: the caller passes the provoking colour as both colours.
// - Texturing and fog (rasterizeLineVaryings; 3.8, 3.10: GL textures and fogs every fragment,
//   whatever primitive made it): the ends' VertexVaryings (raster/varyings.h) are interpolated
//   with the same t and 1/w weights as the colour, so (s, t, q) and the fog coordinate are
//   perspective-correct along the segment; the fragment gets (s/q, t/q) and shadeFragment()
//   (raster/fragment_texture.h) applies the texture environment, then fog, as for triangles.
//   The level of detail is the line formula of 3.8.8: rho = |d(u, v)/d l|, the derivative of the
//   texel coordinates along the segment per window pixel of its length, taken analytically at
//   the fragment's t (textureLambda() with that derivative as d/dx and zero as d/dy). The replicas
//   of a wide line share their width-1 fragment's shaded colour.
// - Every decision is a pure function of (segment, pixel), never of the tile: writes only pixels
//   inside `clip`, the same ones whichever tiles a picture is cut into. Thread-safe as long as no
//   two calls share a tile.
#pragma once

#include "raster/fragment_texture.h"
#include "raster/shaded_vertex.h"
#include "raster/tile_target.h"
#include "raster/varyings.h"

namespace facet {

// round(width) clamped to [1, kMaxLineWidth] (3.4.2).
int lineWidthPixels(float width);

// Conservative pixel box [x0, x1] x [y0, y1] (inclusive) of the pixels rasterizeLine may write
// for the segment a -> b at `width` pixels; x0 > x1 when it writes none (zero length).
PixelRect lineBounds(glm::ivec2 a, glm::ivec2 b, int width);

// Conservative inclusive range [minorLo, minorHi] of minor-axis pixels (y for an x-major
// segment, x for a y-major one) that the segment writes within major-axis pixels
// [majorLo, majorHi]; for binning long segments into only the tiles along them.
void lineMinorRange(glm::ivec2 a, glm::ivec2 b, int width, int majorLo, int majorHi, int& minorLo,
                    int& minorHi);

// True when |dx| >= |dy| (3.4.1: x-major; a zero-length segment counts as x-major).
inline bool lineIsXMajor(glm::ivec2 a, glm::ivec2 b) {
    const std::int64_t dx = std::int64_t(b.x) - a.x, dy = std::int64_t(b.y) - a.y;
    return (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
}

// Rasterises the segment a -> b (a is its first vertex, b its last) with colours colorA/colorB
// (already the chosen side, clamped to [0, 1]) and width `width` (pixels, from lineWidthPixels).
void rasterizeLine(const TileTarget& target, const PixelRect& clip, const FragmentState& fragment,
                   const ShadedVertex& a, const ShadedVertex& b, const glm::vec4& colorA,
                   const glm::vec4& colorB, int width);

// rasterizeLine() with texturing and fog: `pipeline` (active()) and the varyings of a and b.
// Covers exactly the pixels rasterizeLine() covers, with the same depth.
void rasterizeLineVaryings(const TileTarget& target, const PixelRect& clip,
                           const FragmentState& fragment, const FragmentPipeline& pipeline,
                           const ShadedVertex& a, const ShadedVertex& b, const glm::vec4& colorA,
                           const glm::vec4& colorB, int width, const VertexVaryings& varyingsA,
                           const VertexVaryings& varyingsB);

} // namespace facet
