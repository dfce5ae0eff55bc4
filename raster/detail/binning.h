// raster/detail/binning.h: primitive assembly, clipping, culling and binning into screen tiles
// (OpenGL 2.1, 2.12, 3.3-3.6). Private to the renderer (raster/renderer.h is the public side).
//
// Contract
// - One BinningContext is one draw's binning in one range of its primitives: the draw's shaded
//   vertices (raster/detail/vertex_stage.h), and the range's own outputs: its bins (one vector of
//   BinEntry per tile), the vertices clipping makes (extraVertices, referenced with
//   kExtraVertexBit) and their varyings, and its counters. Ranges of one draw run on different
//   threads at once and share nothing they write; each bin is in submission order, and the tiles
//   merge the ranges' bins by (draw, range) (docs/ARCHITECTURE.md, "Tiles and threads").
// - binTriangles(): the triangles [begin, end) of ctx.indices, kLanes at a time where none needs
//   clipping (the same exact tests lane by lane), else one by one: clipped against near/far, the
//   guard band and the user planes (2.12), culled (3.5.1, 3.6.1; zero area, and boxes covering no
//   pixel centre by the fill rule of raster/edge_function.h), oriented counter-clockwise and
//   binned to every tile their pixel box touches. Polygon modes Line and Point (3.6.4) go through
//   binUnfilledTriangle(), which bins the triangle's edges or vertices instead.
// - binLines() / binPoints(): segments [begin, end) (clipped, 2.12) into the tiles along them;
//   points whose vertex is inside the clip volume into the tiles of their square.
// - Polygon offset (3.6.5, raster/polygon_offset.h): a primitive that gets one is binned with
//   copies of its vertices in the range's clipped vertices (offsetVertexCopy()), their depth
//   moved and clamped, so that the rasterisers and the draws without offset run unchanged.
// - No allocation beyond the bins' and extra vectors' growth (kept between frames).
#pragma once

#include "raster/detail/vertex_stage.h"
#include "raster/polygon_offset.h"
#include "raster/renderer.h"
#include "raster/shaded_vertex.h"
#include "raster/tile_target.h"
#include "raster/varyings.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace facet {

constexpr int kTileShift = 6; // 64x64 tiles, as llvmpipe
constexpr int kTileSize = 1 << kTileShift;

// A bin entry names its vertices: an index into the draw's shaded vertices, or with
// kExtraVertexBit an index into its range's clipped vertices.
constexpr std::uint32_t kExtraVertexBit = 0x80000000u;
// flags = draw index | provoking slot << kProvokingShift | kBackFacingBit.
constexpr std::uint32_t kBackFacingBit = 0x80000000u;
constexpr int kProvokingShift = 29;
constexpr std::uint32_t kDrawIndexMask = (1u << kProvokingShift) - 1;
// Lines and points share the bins with triangles: their entries have provoking slot 3, which no
// triangle uses; v[0], v[1] are the segment's ends (v[1] = kPointEntry for a point) and v[2] the
// vertex whose colour is used for the whole primitive (kNoColorVertex: interpolate the ends').
constexpr std::uint32_t kLineSlot = 3;
constexpr std::uint32_t kPointEntry = 0xffffffffu;
constexpr std::uint32_t kNoColorVertex = 0xffffffffu;

struct BinEntry {
    std::uint32_t v[3];
    std::uint32_t flags; // draw index | provoking slot << 29 | back-facing bit
};

struct BinningContext {
    // The draw, the same for all its ranges.
    const VertexSetup& vs;
    const VertexArrays& va;
    const PipelineState& state;
    std::span<const std::uint32_t> indices;
    const ShadedVertex* shaded;     // [vertex]
    const std::uint16_t* outcodes;  // [vertex]
    const glm::ivec2* windowXY;     // [vertex]
    const VertexVaryings* varyings; // [vertex], or null: the draw has no varyings
    std::uint32_t drawIndex;
    PixelRect scissor;
    int lineWidth; // pixels (lineWidthPixels)
    int pointSize; // pixels (pointSizePixels)
    int tilesX;
    // The range.
    std::vector<BinEntry>* bins; // [tile]
    std::vector<ShadedVertex>& extraVertices;
    std::vector<VertexVaryings>& extraVaryings;
    // Counted here and added to the frame's once: the ranges' counters would share cache lines.
    RenderStats stats{};
};

void binTriangles(BinningContext& ctx, std::size_t begin, std::size_t end);
void binLines(BinningContext& ctx, std::size_t begin, std::size_t end);
void binPoints(BinningContext& ctx, std::size_t begin, std::size_t end);

// 3.6.4: bins the edges (PolygonMode::Line) or vertices (::Point) of triangle i0, i1, i2 when its
// facing selects them, or counts it culled; false when the triangle is to be filled.
bool binUnfilledTriangle(BinningContext& ctx, std::uint32_t i0, std::uint32_t i1, std::uint32_t i2);

// The vertex `ref` (a draw vertex, or with kExtraVertexBit a clipped one) appended to the range's
// clipped vertices with its depth moved by o (offsetDepth()), with its varyings when the draw
// has them; returns the copy's reference.
inline std::uint32_t offsetVertexCopy(BinningContext& ctx, std::uint32_t ref, float o) {
    std::vector<ShadedVertex>& extra = ctx.extraVertices;
    const auto base = static_cast<std::uint32_t>(extra.size());
    const bool isExtra = (ref & kExtraVertexBit) != 0;
    ShadedVertex v = isExtra ? extra[ref & ~kExtraVertexBit] : ctx.shaded[ref];
    v.z = offsetDepth(v.z, o);
    extra.push_back(v);
    if (ctx.varyings) {
        // At the index of their vertex, as the clipped vertices' varyings (triangle_binning.cpp).
        const VertexVaryings varyings =
            isExtra ? ctx.extraVaryings[ref & ~kExtraVertexBit] : ctx.varyings[ref];
        ctx.extraVaryings.resize(base);
        ctx.extraVaryings.push_back(varyings);
    }
    return base | kExtraVertexBit;
}

inline ClipVertex makeClipVertex(const BinningContext& ctx, std::uint32_t index) {
    return makeClipVertex(ctx.vs, ctx.va, ctx.shaded[index], index);
}

} // namespace facet
