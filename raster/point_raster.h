// raster/point_raster.h: scan conversion of one point into one tile (OpenGL 2.1, 3.3).
//
// Contract
// - Non-antialiased points: s = round(size) clamped to [1, kMaxPointSize]. The fragments are the
//   pixels whose centres lie in the s x s square centred at (floor(x_w) + 1/2, floor(y_w) + 1/2)
//   for odd s and at (floor(x_w + 1/2), floor(y_w + 1/2)) for even s (3.3), i.e. the pixels
//   [x0, x0 + s) x [y0, y0 + s) with x0 = floor(x_w - (s - 1) / 2), from the 24.8 position.
// - Every fragment gets the vertex's depth and colour. The caller has already dropped a point
//   whose vertex lies outside the clip volume (2.12: points are clipped by their vertex only).
// - Texturing and fog (rasterizePointVaryings; 3.8, 3.10: GL textures and fogs every fragment):
//   every fragment gets the vertex's (s/q, t/q) and fog coordinate (raster/varyings.h), shaded
//   by shadeFragment() (raster/fragment_texture.h) as a triangle's fragment is. The level of
//   detail is lambda = log2(1) = 0 (3.8.8: rho = 1 for a point), so points magnify.
// - Writes only pixels inside `clip`. Thread-safe as long as no two calls share a tile.
#pragma once

#include "raster/fragment_texture.h"
#include "raster/shaded_vertex.h"
#include "raster/tile_target.h"
#include "raster/varyings.h"

namespace facet {

// round(size) clamped to [1, kMaxPointSize] (3.3).
int pointSizePixels(float size);

// The pixels [x0, x1) x [y0, y1) of a point at `position` (24.8 window coordinates) of
// `size` pixels (from pointSizePixels).
PixelRect pointPixels(glm::ivec2 position, int size);

void rasterizePoint(const TileTarget& target, const PixelRect& clip, const FragmentState& fragment,
                    const ShadedVertex& v, const glm::vec4& color, int size);

// rasterizePoint() with texturing and fog: `pipeline` (active()) and the vertex's varyings.
void rasterizePointVaryings(const TileTarget& target, const PixelRect& clip,
                            const FragmentState& fragment, const FragmentPipeline& pipeline,
                            const ShadedVertex& v, const glm::vec4& color, int size,
                            const VertexVaryings& varyings);

} // namespace facet
