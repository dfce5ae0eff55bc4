// raster/plane_equation.h: attribute planes of a triangle in window space (OpenGL 2.1, 3.5.1),
// shared by rasterizeTriangle() and rasterizeTriangleVaryings() so that depth (and every other
// attribute) is the same bits on both paths.
//
// Contract
// - A plane is anchored at vertex 0 and measured in pixels: value(fx, fy) = (a0 + ay fy) + ax fx,
//   fx, fy the pixel centre's offset from vertex 0. That evaluation order is the rule everywhere
//   (scalar and lanes, every walker): the per-row part can be computed once per row without
//   changing a bit. Never evaluate a plane by increments.
// - PlaneGeometry holds what every plane of one triangle shares: the edge vectors v1 - v0,
//   v2 - v0 in pixels and 1 / det, det twice the area in square pixels from the exact integer
//   area (raster/edge_function.h). plane(a0, a1, a2) fits the plane through the vertex values.
// - An attribute that is linear in window space (depth) is planed directly; a perspective-correct
//   one as a/w beside the plane of 1/w (3.5.1, eq. 3.9).
// - Pure functions: usable from any thread.
#pragma once

#include "raster/edge_function.h"

#include <cstdint>

namespace facet {

struct Plane {
    float a0, ax, ay; // value at vertex 0, gradient per pixel
    float at(float fx, float fy) const { return (a0 + ay * fy) + ax * fx; }
};

struct PlaneGeometry {
    float dx1, dy1, dx2, dy2, invDet;
    Plane plane(float a0, float a1, float a2) const {
        const float d1 = a1 - a0, d2 = a2 - a0;
        return Plane{a0, (d1 * dy2 - d2 * dy1) * invDet, (d2 * dx1 - d1 * dx2) * invDet};
    }
};

// From v1 - v0 = (rx1, ry1), v2 - v0 = (rx2, ry2) in 24.8 units and twice the signed area
// (twiceSignedArea()).
inline PlaneGeometry planeGeometry(std::int32_t rx1, std::int32_t ry1, std::int32_t rx2,
                                   std::int32_t ry2, std::int64_t area2) {
    const float inv256 = 1.0f / kSubpixelOne;
    PlaneGeometry g;
    g.dx1 = float(rx1) * inv256;
    g.dy1 = float(ry1) * inv256;
    g.dx2 = float(rx2) * inv256;
    g.dy2 = float(ry2) * inv256;
    g.invDet = 1.0f / (float(area2) * (inv256 * inv256));
    return g;
}

} // namespace facet
