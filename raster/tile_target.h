// raster/tile_target.h: what every rasteriser (triangles, lines, points) writes into and under
// which per-fragment state (OpenGL 2.1, 4.1).
//
// Contract
// - TileTarget is the framebuffer seen by one tile's rasterisation: colour words (packRgba8,
//   raster/framebuffer.h) and depth values, row 0 at the bottom (GL window coordinates, y up),
//   `stride` pixels per row, `height` rows. It does not own the memory.
// - PixelRect is a half-open rectangle of pixels [x0, x1) x [y0, y1); the renderer passes a
//   tile's rectangle intersected with the scissor as a rasteriser's `clip`, and a rasteriser
//   writes only pixels inside it.
// - FragmentState is the per-fragment state of one draw that the rasterisers apply themselves
//   (the depth test of 4.1.5, the colour mask of 4.2.2 as colorWriteBits(), raster/color_mask.h;
//   the stencil test of 4.1.5 and blending of 4.1.8 through raster/fragment_ops.h); texturing
//   and fog are raster/fragment_texture.h.
// - fragmentOps is chosen once per draw: false (no stencil test, no blending) keeps every
//   rasteriser on its plain depth-and-colour code; true takes their fragment_ops instances.
//   `stencil` is the stencil plane (null until a frame uses one: Framebuffer::stencil).
// - Plain data: a TileTarget may be shared by threads as long as no two write the same tile.
#pragma once

#include "raster/blend.h"
#include "raster/state.h"

#include <cstdint>

namespace facet {

struct PixelRect {
    int x0, y0, x1, y1; // half-open [x0, x1) x [y0, y1)
};

// Per-fragment state of one draw (4.1).
struct FragmentState {
    bool depthTest = false;
    CompareFunc depthFunc = CompareFunc::Less;
    bool depthMask = true;
    std::uint32_t colorBits = kAllChannels; // colorWriteBits(PipelineState::colorMask)
    StencilState stencil;                   // clampedStencil(PipelineState::stencil)
    BlendSetup blend;                       // prepareBlend(PipelineState::blend)
    bool fragmentOps = false;               // stencil.enabled || blend.enabled: fragment_ops.h
};

struct TileTarget {
    std::uint32_t* color; // framebuffer base (row 0 at the bottom)
    float* depth;
    int stride;                      // pixels per row (= framebuffer width)
    int height;                      // rows
    std::uint8_t* stencil = nullptr; // the stencil plane, same layout; null when not allocated
};

} // namespace facet
