#include "raster/triangle_raster.h"

#include "raster/framebuffer.h"

#include <algorithm>

namespace facet {

namespace {

// Edge function of the directed edge a -> b (3.5.1, equation 3.6 in integer form):
// E(p) = (b - a) x (p - a) = A * p.x + B * p.y + C, positive to the left, i.e. inside a
// counter-clockwise triangle.
struct Edge {
    std::int64_t a, b, c;
};

Edge makeEdge(const ShadedVertex& va, const ShadedVertex& vb) {
    Edge e;
    e.a = std::int64_t(va.y) - vb.y;
    e.b = std::int64_t(vb.x) - va.x;
    e.c = -(e.a * va.x + e.b * va.y);
    // Top-left rule in GL window coordinates (y up): for a counter-clockwise triangle a "left"
    // edge runs downwards (a > 0) and a "top" edge is horizontal running in -x (a == 0, b < 0).
    // Pixel centres exactly on other edges are not ours: E - 1 >= 0 makes the test strict.
    bool topLeft = e.a > 0 || (e.a == 0 && e.b < 0);
    if (!topLeft) e.c -= 1;
    return e;
}

struct Plane {
    float a0, ax, ay; // value at vertex 0, gradient per pixel
    float at(float fx, float fy) const { return a0 + ax * fx + ay * fy; }
};

inline bool depthPasses(CompareFunc f, float z, float stored) {
    switch (f) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return z < stored;
    case CompareFunc::Equal: return z == stored;
    case CompareFunc::LessEqual: return z <= stored;
    case CompareFunc::Greater: return z > stored;
    case CompareFunc::NotEqual: return z != stored;
    case CompareFunc::GreaterEqual: return z >= stored;
    case CompareFunc::Always: return true;
    }
    return false;
}

inline float clamp01(float v) { return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v); }

} // namespace

void rasterizeTriangle(const TileTarget& target, const PixelRect& clip, const FragmentState& fragment,
                       const ShadedVertex& v0, const ShadedVertex& v1, const ShadedVertex& v2,
                       const TriangleColors& colors) {
    // Bounding box of pixel centres: centre of pixel p is p * 256 + 128 on the fixed grid.
    const std::int32_t minX = std::min({v0.x, v1.x, v2.x}), maxX = std::max({v0.x, v1.x, v2.x});
    const std::int32_t minY = std::min({v0.y, v1.y, v2.y}), maxY = std::max({v0.y, v1.y, v2.y});
    const int half = kSubpixelOne / 2;
    int px0 = std::max(clip.x0, (minX - half + kSubpixelOne - 1) >> kSubpixelBits);
    int px1 = std::min(clip.x1 - 1, (maxX - half) >> kSubpixelBits);
    int py0 = std::max(clip.y0, (minY - half + kSubpixelOne - 1) >> kSubpixelBits);
    int py1 = std::min(clip.y1 - 1, (maxY - half) >> kSubpixelBits);
    if (px0 > px1 || py0 > py1) return;

    const Edge e0 = makeEdge(v1, v2); // weight of v0
    const Edge e1 = makeEdge(v2, v0); // weight of v1
    const Edge e2 = makeEdge(v0, v1); // weight of v2

    // Plane equations (anchored at v0, in pixels). det = twice the area in pixel units.
    const std::int64_t area2 = (std::int64_t(v1.x) - v0.x) * (std::int64_t(v2.y) - v0.y) -
                               (std::int64_t(v2.x) - v0.x) * (std::int64_t(v1.y) - v0.y);
    const float inv256 = 1.0f / kSubpixelOne;
    const float dx1 = float(v1.x - v0.x) * inv256, dy1 = float(v1.y - v0.y) * inv256;
    const float dx2 = float(v2.x - v0.x) * inv256, dy2 = float(v2.y - v0.y) * inv256;
    const float invDet = 1.0f / (float(area2) * (inv256 * inv256));
    auto plane = [&](float a0, float a1, float a2) {
        float d1 = a1 - a0, d2 = a2 - a0;
        return Plane{a0, (d1 * dy2 - d2 * dy1) * invDet, (d2 * dx1 - d1 * dx2) * invDet};
    };
    const Plane pz = plane(v0.z, v1.z, v2.z);
    const Plane pw = plane(v0.invW, v1.invW, v2.invW);
    Plane pc[4];
    const glm::vec4 &c0 = *colors.c[0], &c1 = *colors.c[1], &c2 = *colors.c[2];
    for (int k = 0; k < 4; ++k) pc[k] = plane(c0[k] * v0.invW, c1[k] * v1.invW, c2[k] * v2.invW);
    const std::uint32_t flatColor = colors.flat ? packRgba8(*colors.c[colors.provoking]) : 0;

    const std::int64_t sx = std::int64_t(px0) * kSubpixelOne + half;
    const std::int64_t sy = std::int64_t(py0) * kSubpixelOne + half;
    std::int64_t row0 = e0.a * sx + e0.b * sy + e0.c;
    std::int64_t row1 = e1.a * sx + e1.b * sy + e1.c;
    std::int64_t row2 = e2.a * sx + e2.b * sy + e2.c;
    const std::int64_t stepX0 = e0.a * kSubpixelOne, stepX1 = e1.a * kSubpixelOne, stepX2 = e2.a * kSubpixelOne;
    const std::int64_t stepY0 = e0.b * kSubpixelOne, stepY1 = e1.b * kSubpixelOne, stepY2 = e2.b * kSubpixelOne;

    for (int py = py0; py <= py1; ++py) {
        std::int64_t w0 = row0, w1 = row1, w2 = row2;
        const float fy = float(std::int64_t(py) * kSubpixelOne + half - v0.y) * inv256;
        std::uint32_t* colorRow = target.color + std::size_t(py) * target.stride;
        float* depthRow = target.depth + std::size_t(py) * target.stride;
        for (int px = px0; px <= px1; ++px) {
            if ((w0 | w1 | w2) >= 0) {
                const float fx = float(std::int64_t(px) * kSubpixelOne + half - v0.x) * inv256;
                const float z = pz.at(fx, fy);
                float& stored = depthRow[px];
                if (!fragment.depthTest || depthPasses(fragment.depthFunc, z, stored)) {
                    if (fragment.depthTest && fragment.depthMask) stored = z;
                    std::uint32_t out;
                    if (colors.flat) {
                        out = flatColor;
                    } else {
                        const float w = 1.0f / pw.at(fx, fy);
                        out = std::uint32_t(quantizeUnorm8(clamp01(pc[0].at(fx, fy) * w))) |
                              std::uint32_t(quantizeUnorm8(clamp01(pc[1].at(fx, fy) * w))) << 8 |
                              std::uint32_t(quantizeUnorm8(clamp01(pc[2].at(fx, fy) * w))) << 16 |
                              std::uint32_t(quantizeUnorm8(clamp01(pc[3].at(fx, fy) * w))) << 24;
                    }
                    colorRow[px] = out;
                }
            }
            w0 += stepX0;
            w1 += stepX1;
            w2 += stepX2;
        }
        row0 += stepY0;
        row1 += stepY1;
        row2 += stepY2;
    }
}

} // namespace facet
