// raster/triangle_raster.h: scan conversion of one triangle into one tile (OpenGL 2.1, 3.5.1).
//
// Contract
// - The three vertices are counter-clockwise in window coordinates (positive area, y up); the
//   caller orients them. Coverage: a pixel (x, y) is inside when its centre (x + 1/2, y + 1/2)
//   gives edge functions E >= 0 after the top-left bias, exactly on the 24.8 grid
//   (raster/edge_function.h, whose rules every triangle path and the binner share).
// - Micro triangles (at most 4 candidate pixel centres in the whole triangle's box, so the choice
//   does not depend on the tile) test their pixels one by one and interpolate with barycentrics
//   from the exact edge values (b_i = E_i / 2A). Small ones (vertex box <= 64 pixels) are walked
//   with exact 32-bit edge values in 8-pixel row spans, or in 4x2 stamps where the clip rectangle
//   is narrower than 8 pixels (the two give the same pixels: tested). Large ones classify 8x8
//   blocks by their corners and shade 4x4 stamps, with 64-bit edge values.
// - Attributes are pure functions of (pixel, triangle): on the stamp paths plane equations
//   anchored at vertex 0, evaluated as (a0 + ay * fy) + ax * fx from the exact pixel offset, never
//   by increments. Depth is linear in window space; colours are perspective-correct (plane of c/w
//   divided by the plane of 1/w; 3.5.1, eq. 3.9); flat and uniform colours are exact.
// - Writes only pixels inside `clip` (the tile intersected with the scissor). Thread-safe as long
//   as no two calls share a tile.
#pragma once

#include "raster/shaded_vertex.h"
#include "raster/tile_target.h"

#include <cstdint>

namespace facet {

struct TriangleColors {
    const glm::vec4* c[3]; // per-vertex colours (already the facing side's)
    bool flat;             // true: every fragment gets *c[provoking]
    int provoking;
};

void rasterizeTriangle(const TileTarget& target, const PixelRect& clip,
                       const FragmentState& fragment, const ShadedVertex& v0,
                       const ShadedVertex& v1, const ShadedVertex& v2,
                       const TriangleColors& colors);

} // namespace facet
