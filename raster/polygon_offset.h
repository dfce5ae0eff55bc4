// raster/polygon_offset.h: glPolygonOffset (OpenGL 2.1, 3.6.5).
//
// Contract
// - PolygonOffset (raster/state.h) is GL's state: glPolygonOffset(factor, units) and the three
// enables
//   GL_POLYGON_OFFSET_FILL / _LINE / _POINT (defaults: off, 0, 0). An enable applies to the
//   polygons that are rasterised in that polygon mode (3.6.4): `fill` to filled polygons, `line`
//   to the edges of a polygon in PolygonMode::Line, `point` to the vertices of a polygon in
//   PolygonMode::Point; never to drawLines() / drawPoints() primitives.
// - polygonDepthOffset(): o = m * factor + r * units (3.6.5, eq. 3.11), m = max(|dz/dx|,
//   |dz/dy|) of the polygon's depth plane in window coordinates (the bound the spec allows in
//   place of the exact maximum slope), r = kMinResolvableDepth = 2^-24, the smallest resolvable
//   difference of the reference's 24-bit depth buffer (what llvmpipe uses). The plane is the one
//   through three of the polygon's snapped window vertices (a clipped polygon: its first three),
//   as the rasterisers plane depth (raster/plane_equation.h); zero area gives m = 0.
// - offsetDepth(): the offset is added to the polygon's vertex depths, clamped to [0, 1], and
//   interpolated from there: depth being linear in window space, every fragment's depth is moved
//   by o. Clamping at the vertices is what Mesa does (llvmpipe's triangle setup and the draw
//   module's offset stage for unfilled polygons); it differs from clamping each fragment only
//   for a polygon whose moved depth plane crosses 0 or 1 inside it.
// - Pure functions: usable from any thread.
#pragma once

#include "raster/plane_equation.h"
#include "raster/shaded_vertex.h"
#include "raster/state.h"

#include <algorithm>
#include <cmath>

namespace facet {

// r of 3.6.5: one unit of a 24-bit depth buffer over the depth range [0, 1].
constexpr float kMinResolvableDepth = 1.0f / 16777216.0f;

// m of 3.6.5 for the polygon through window vertices a, b, c.
inline float maxDepthSlope(const ShadedVertex& a, const ShadedVertex& b, const ShadedVertex& c) {
    const std::int64_t area2 =
        twiceSignedArea(windowPosition(a), windowPosition(b), windowPosition(c));
    if (area2 == 0) return 0.0f;
    const Plane depth =
        planeGeometry(b.x - a.x, b.y - a.y, c.x - a.x, c.y - a.y, area2).plane(a.z, b.z, c.z);
    return std::max(std::fabs(depth.ax), std::fabs(depth.ay));
}

// o of 3.6.5 (eq. 3.11) for the polygon through a, b, c.
inline float polygonDepthOffset(const PolygonOffset& offset, const ShadedVertex& a,
                                const ShadedVertex& b, const ShadedVertex& c) {
    return maxDepthSlope(a, b, c) * offset.factor + kMinResolvableDepth * offset.units;
}

// A vertex depth moved by o and clamped to the depth buffer's range [0, 1] (3.6.5).
inline float offsetDepth(float z, float o) {
    return std::clamp(z + o, 0.0f, 1.0f);
}

} // namespace facet
