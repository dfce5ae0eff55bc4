// raster/edge_function.h: the fixed-point grid and the coverage rules of triangles (OpenGL 2.1,
// 3.5.1), one definition each: the binner, rasterizeTriangle() and rasterizeTriangleVaryings()
// all decide coverage with these functions, so a triangle covers the same pixels on every path.
//
// Contract
// - Window coordinates are 24.8 fixed point (kSubpixelBits): snapToSubpixel() rounds to nearest,
//   once per vertex. The centre of pixel p is p * kSubpixelOne + kPixelCentre on that grid.
// - firstPixelCentre(min) / lastPixelCentre(max): the inclusive range of pixels whose centres lie
//   in [min, max] of a vertex box (one axis). Work on int32 and on IntLanes alike.
// - triangleCandidates(): the pixels a triangle may cover inside a clip rectangle, and whether it
//   is a micro triangle (at most 4 candidate centres in its whole box, decided before clipping so
//   that the path a triangle takes does not depend on the tile) or a small one (32-bit walkers).
// - Edge function of the directed edge a -> b (3.5.1, eq. 3.6 in integer form):
//   E(p) = (b - a) x (p - a) = A p.x + B p.y + C, positive to the left, i.e. inside a
//   counter-clockwise triangle. twiceSignedArea() is E_ab(c): positive for counter-clockwise.
// - Top-left fill rule in GL window coordinates (y up): for a counter-clockwise triangle a "left"
//   edge runs downwards (A > 0) and a "top" edge is horizontal running in -x (A == 0, B < 0). A
//   pixel centre exactly on any other edge is not the triangle's: such edges are biased by -1
//   (fillRuleBias() = 1), so the test is E - bias >= 0 everywhere. Exact integers throughout:
//   shared edges give neither cracks nor double hits, whatever the order.
// - Pure functions: usable from any thread.
#pragma once

#include "raster/tile_target.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>
#include <type_traits>

namespace facet {

constexpr int kSubpixelBits = 8;
constexpr int kSubpixelOne = 1 << kSubpixelBits;
constexpr int kPixelCentre = kSubpixelOne / 2; // offset of a pixel's centre from its corner

// One rounding function for every vertex made outside the vertex stage's lanes (which round the
// same way, roundToInt() of raster/simd.h): round to nearest on the 1/256 grid.
inline std::int32_t snapToSubpixel(float windowCoordinate) {
    return static_cast<std::int32_t>(std::lrint(windowCoordinate * float(kSubpixelOne)));
}

// The first pixel whose centre is at or after `minCoordinate`, and the last one whose centre is at
// or before `maxCoordinate` (24.8 coordinates; int32 or IntLanes).
template <typename T>
inline T firstPixelCentre(T minCoordinate) {
    return (minCoordinate - kPixelCentre + kSubpixelOne - 1) >> kSubpixelBits;
}
template <typename T>
inline T lastPixelCentre(T maxCoordinate) {
    return (maxCoordinate - kPixelCentre) >> kSubpixelBits;
}

// The inclusive pixel range [x0, x1] x [y0, y1] whose centres lie in the vertex box of a, b, c and
// in `clip` (empty when x0 > x1 or y0 > y1); micro(): the whole box holds at most 4 centres;
// small(): the vertex box is at most 64 pixels each way, so edge values relative to a vertex fit
// in 32 bits exactly on the small-triangle walkers. (Functions, not fields: most calls end at
// empty(), and computing both rules first costs the 100k-sphere frame 1 % of its instructions.)
struct TriangleCandidates {
    int x0, x1, y0, y1;
    int fullX0, fullX1, fullY0, fullY1;     // the centres in the whole vertex box
    std::int32_t vertexWidth, vertexHeight; // of the vertex box, 24.8
    bool empty() const { return x0 > x1 || y0 > y1; }
    bool micro() const { return (fullX1 - fullX0 + 1) * (fullY1 - fullY0 + 1) <= 4; }
    bool small() const {
        return vertexWidth <= 64 * kSubpixelOne && vertexHeight <= 64 * kSubpixelOne;
    }
};

[[gnu::always_inline]] inline TriangleCandidates
triangleCandidates(glm::ivec2 a, glm::ivec2 b, glm::ivec2 c, const PixelRect& clip) {
    const std::int32_t minX = std::min({a.x, b.x, c.x}), maxX = std::max({a.x, b.x, c.x});
    const std::int32_t minY = std::min({a.y, b.y, c.y}), maxY = std::max({a.y, b.y, c.y});
    const int fullX0 = firstPixelCentre(minX), fullX1 = lastPixelCentre(maxX);
    const int fullY0 = firstPixelCentre(minY), fullY1 = lastPixelCentre(maxY);
    return {std::max(clip.x0, fullX0),
            std::min(clip.x1 - 1, fullX1),
            std::max(clip.y0, fullY0),
            std::min(clip.y1 - 1, fullY1),
            fullX0,
            fullX1,
            fullY0,
            fullY1,
            maxX - minX,
            maxY - minY};
}

// The top-left rule for the edge coefficients (A, B) of a counter-clockwise triangle; for int32,
// int64 or lanes (then a lane mask, -1 where true).
template <typename T>
inline auto isTopLeft(T a, T b) {
    if constexpr (std::is_arithmetic_v<T>)
        return a > 0 || (a == 0 && b < 0);
    else
        return (a > 0) | ((a == 0) & (b < 0));
}
// What the edge function is lowered by: 0 on top and left edges, 1 on the others.
template <typename T>
inline T fillRuleBias(T a, T b) {
    if constexpr (std::is_arithmetic_v<T>)
        return T(!isTopLeft(a, b)); // not a ?: select, which costs GCC more instructions here
    else
        return isTopLeft(a, b) + 1; // a lane mask is -1 where true
}

// Twice the signed window area of a, b, c: positive when counter-clockwise. Exact in 64 bits for
// coordinates within the guard band.
inline std::int64_t twiceSignedArea(glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
    return (std::int64_t(b.x) - a.x) * (std::int64_t(c.y) - a.y) -
           (std::int64_t(c.x) - a.x) * (std::int64_t(b.y) - a.y);
}

// The edge function of a -> b in 64-bit integers, C including the fill-rule bias.
struct Edge {
    std::int64_t a, b, c;
};

inline Edge makeEdge(glm::ivec2 from, glm::ivec2 to) {
    Edge e;
    e.a = std::int64_t(from.y) - to.y;
    e.b = std::int64_t(to.x) - from.x;
    e.c = -(e.a * from.x + e.b * from.y);
    e.c -= fillRuleBias(e.a, e.b);
    return e;
}

// True when the counter-clockwise triangle a, b, c covers a pixel centre of
// [px0, px1] x [py0, py1], by the same exact test as the rasterisers. For the binner's micro
// triangles (a box of at most 4 pixels), most of which cover none.
inline bool coversPixelCentre(glm::ivec2 a, glm::ivec2 b, glm::ivec2 c, int px0, int px1, int py0,
                              int py1) {
    // A box of at most 4 candidate pixels bounds the vertices to a few pixels: edge values
    // relative to vertex a stay far below 2^31, so 32-bit arithmetic is exact here.
    const std::int32_t ox = px0 * kSubpixelOne + kPixelCentre - a.x;
    const std::int32_t oy = py0 * kSubpixelOne + kPixelCentre - a.y;
    const glm::ivec2 rb = b - a, rc = c - a; // vertices relative to a; a is the origin
    // Edges b->c, c->a, a->b as A x + B y + C with the fill-rule bias.
    const std::int32_t A[3] = {rb.y - rc.y, rc.y, -rb.y};
    const std::int32_t B[3] = {rc.x - rb.x, -rc.x, rb.x};
    std::int32_t C[3] = {-(A[0] * rb.x + B[0] * rb.y), 0, 0};
    for (int k = 0; k < 3; ++k) C[k] -= fillRuleBias(A[k], B[k]);
    for (int j = 0; j <= py1 - py0; ++j) {
        const std::int32_t y = oy + j * kSubpixelOne;
        for (int i = 0; i <= px1 - px0; ++i) {
            const std::int32_t x = ox + i * kSubpixelOne;
            if (((A[0] * x + B[0] * y + C[0]) | (A[1] * x + B[1] * y + C[1]) |
                 (A[2] * x + B[2] * y + C[2])) >= 0)
                return true;
        }
    }
    return false;
}

} // namespace facet
