#include "raster/triangle_raster.h"

#include "raster/framebuffer.h"

#include <algorithm>
#include <cstring>
#if defined(__AVX__)
#include <immintrin.h>
#endif
#include <type_traits>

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

// Eight pixels at a time with GCC vector extensions: the compiler maps them onto whatever SIMD the
// target has (AVX-512, AVX2 or SSE pairs). Lane arithmetic is the scalar arithmetic, operation for
// operation, so the result does not depend on the vector width.
constexpr int kLanes = 8;
constexpr int kStampW = 4, kStampH = 2;
typedef float VF __attribute__((vector_size(32)));
typedef std::int32_t VI __attribute__((vector_size(32)));
typedef std::int64_t VL __attribute__((vector_size(64)));

inline bool anyLane(VI m) {
#if defined(__AVX__)
    return !_mm256_testz_si256(reinterpret_cast<__m256i>(m), reinterpret_cast<__m256i>(m));
#else
    std::int32_t any = 0;
    for (int k = 0; k < kLanes; ++k) any |= m[k];
    return any != 0;
#endif
}

inline VI depthPassMask(CompareFunc f, VF z, VF stored) {
    switch (f) {
    case CompareFunc::Never: return VI{};
    case CompareFunc::Less: return z < stored;
    case CompareFunc::Equal: return z == stored;
    case CompareFunc::LessEqual: return z <= stored;
    case CompareFunc::Greater: return z > stored;
    case CompareFunc::NotEqual: return z != stored;
    case CompareFunc::GreaterEqual: return z >= stored;
    case CompareFunc::Always: return VI{} - 1;
    }
    return VI{};
}

// quantizeUnorm8 on 8 lanes: NaN and negatives to 0, >= 1 to 255, else trunc(c * 255 + 0.5).
inline VI quantizeLanes(VF c) {
    c = c > 0.0f ? c : 0.0f;
    c = c < 1.0f ? c : 1.0f;
    return __builtin_convertvector(c * 255.0f + 0.5f, VI);
}

// The plane equations of one triangle, built only when a chunk first needs them: most micro
// triangles of a CAD mesh cover no pixel centre or fail the depth test everywhere, and then their
// colour planes are never computed. Planes are anchored at v0 and measured in pixels.
struct TriangleShading {
    const ShadedVertex& v0;
    const ShadedVertex& v1;
    const ShadedVertex& v2;
    const TriangleColors& colors;
    TriangleShading(const ShadedVertex& a, const ShadedVertex& b, const ShadedVertex& c, const TriangleColors& col)
        : v0(a), v1(b), v2(c), colors(col), haveGeometry(false), haveDepth(false), haveColor(false) {}
    bool haveGeometry, haveDepth, haveColor;
    // Filled by the need*() functions below before any use (left uninitialised on purpose: this
    // struct is built for every triangle in every tile).
    float dx1, dy1, dx2, dy2, invDet;
    Plane pz, pw, pc[4];
    std::uint32_t flatColor;

    Plane plane(float a0, float a1, float a2) const {
        const float d1 = a1 - a0, d2 = a2 - a0;
        return Plane{a0, (d1 * dy2 - d2 * dy1) * invDet, (d2 * dx1 - d1 * dx2) * invDet};
    }
    void needGeometry() {
        if (haveGeometry) return;
        haveGeometry = true;
        const float inv256 = 1.0f / kSubpixelOne;
        // det = twice the area in pixels, from the exact integer area.
        const std::int64_t area2 = (std::int64_t(v1.x) - v0.x) * (std::int64_t(v2.y) - v0.y) -
                                   (std::int64_t(v2.x) - v0.x) * (std::int64_t(v1.y) - v0.y);
        dx1 = float(v1.x - v0.x) * inv256;
        dy1 = float(v1.y - v0.y) * inv256;
        dx2 = float(v2.x - v0.x) * inv256;
        dy2 = float(v2.y - v0.y) * inv256;
        invDet = 1.0f / (float(area2) * (inv256 * inv256));
    }
    void needDepth() {
        if (haveDepth) return;
        needGeometry();
        haveDepth = true;
        pz = plane(v0.z, v1.z, v2.z); // window z is linear in window space (3.5.1)
    }
    void needColor() {
        if (haveColor) return;
        needGeometry();
        haveColor = true;
        if (colors.flat) {
            flatColor = packRgba8(*colors.c[colors.provoking]);
            return;
        }
        // Perspective-correct (3.5.1, eq. 3.9): c/w and 1/w are linear in window space.
        pw = plane(v0.invW, v1.invW, v2.invW);
        const glm::vec4 &c0 = *colors.c[0], &c1 = *colors.c[1], &c2 = *colors.c[2];
        for (int k = 0; k < 4; ++k) pc[k] = plane(c0[k] * v0.invW, c1[k] * v1.invW, c2[k] * v2.invW);
    }
};

struct ChunkWalk {
    const TileTarget& target;
    const FragmentState& fragment;
    TriangleShading& shading;
    int px0, px1, py0, py1;
};

// One pixel, for the framebuffer's last partial chunk: the same arithmetic as a lane.
void shadePixel(const ChunkWalk& t, int px, std::uint32_t* colorRow, float* depthRow, float fy) {
    TriangleShading& sh = t.shading;
    const float fx = float(std::int64_t(px) * kSubpixelOne + kSubpixelOne / 2 - sh.v0.x) * (1.0f / kSubpixelOne);
    if (t.fragment.depthTest) {
        sh.needDepth();
        const float z = sh.pz.at(fx, fy);
        float& stored = depthRow[px];
        if (!depthPasses(t.fragment.depthFunc, z, stored)) return;
        if (t.fragment.depthMask) stored = z;
    }
    sh.needColor();
    std::uint32_t out = sh.flatColor;
    if (!sh.colors.flat) {
        const float w = 1.0f / sh.pw.at(fx, fy);
        out = std::uint32_t(quantizeUnorm8(sh.pc[0].at(fx, fy) * w)) |
              std::uint32_t(quantizeUnorm8(sh.pc[1].at(fx, fy) * w)) << 8 |
              std::uint32_t(quantizeUnorm8(sh.pc[2].at(fx, fy) * w)) << 16 |
              std::uint32_t(quantizeUnorm8(sh.pc[3].at(fx, fy) * w)) << 24;
    }
    colorRow[px] = out;
}

// Pixels are walked in 4x2 stamps (8 lanes: lane k is pixel (k % 4, k / 4) of the stamp) aligned
// to multiples of 4 in x and 2 in y, so a stamp never crosses a tile boundary (tiles are 64x64):
// its lanes are loaded, blended under the coverage & depth mask and stored back without touching
// another thread's pixels. Edge values are exact integers in lanes of type VE (32- or 64-bit).
template <typename VE>
void walkStamps(const ChunkWalk& t, const Edge& e0, const Edge& e1, const Edge& e2) {
    using Lane = std::remove_reference_t<decltype(VE{}[0])>;
    TriangleShading& sh = t.shading;
    const int half = kSubpixelOne / 2;
    const float inv256 = 1.0f / kSubpixelOne;
    const int sx0 = t.px0 & ~(kStampW - 1), sxLast = t.px1 & ~(kStampW - 1);
    const int sy0 = t.py0 & ~(kStampH - 1), syLast = t.py1 & ~(kStampH - 1);
    const std::int64_t cx = std::int64_t(sx0) * kSubpixelOne + half;
    const std::int64_t cy = std::int64_t(sy0) * kSubpixelOne + half;
    const VE dxE = {0, 1, 2, 3, 0, 1, 2, 3};
    const VE dyE = {0, 0, 0, 0, 1, 1, 1, 1};
    // (Written out, not a helper returning VE: a 64-byte vector return changes the ABI without AVX-512.)
    VE row0 = Lane(e0.a * cx + e0.b * cy + e0.c) + (dxE * Lane(e0.a) + dyE * Lane(e0.b)) * Lane(kSubpixelOne);
    VE row1 = Lane(e1.a * cx + e1.b * cy + e1.c) + (dxE * Lane(e1.a) + dyE * Lane(e1.b)) * Lane(kSubpixelOne);
    VE row2 = Lane(e2.a * cx + e2.b * cy + e2.c) + (dxE * Lane(e2.a) + dyE * Lane(e2.b)) * Lane(kSubpixelOne);
    const Lane stepX0 = Lane(e0.a * kSubpixelOne * kStampW), stepX1 = Lane(e1.a * kSubpixelOne * kStampW),
               stepX2 = Lane(e2.a * kSubpixelOne * kStampW);
    const Lane stepY0 = Lane(e0.b * kSubpixelOne * kStampH), stepY1 = Lane(e1.b * kSubpixelOne * kStampH),
               stepY2 = Lane(e2.b * kSubpixelOne * kStampH);
    const VI dx = {0, 1, 2, 3, 0, 1, 2, 3};
    const VI dy = {0, 0, 0, 0, 1, 1, 1, 1};
    const VF fxLane = __builtin_convertvector(dx * kSubpixelOne, VF);
    const VF fyLane = __builtin_convertvector(dy * kSubpixelOne, VF);
    // Only the outer stamps can hold lanes outside [px0, px1] x [py0, py1].
    const VI firstX = dx >= t.px0 - sx0, lastX = dx <= t.px1 - sxLast;
    const VI firstY = dy >= t.py0 - sy0, lastY = dy <= t.py1 - syLast;

    for (int sy = sy0; sy <= t.py1; sy += kStampH) {
        VE w0 = row0, w1 = row1, w2 = row2;
        row0 += stepY0;
        row1 += stepY1;
        row2 += stepY2;
        VI rowMask = VI{} - 1;
        if (sy == sy0) rowMask &= firstY;
        if (sy == syLast) rowMask &= lastY;
        // fy = (py * 256 + 128 - y0) / 256 from the exact integer, as in the scalar path.
        const VF fy = (fyLane + float(std::int64_t(sy) * kSubpixelOne + half - sh.v0.y)) * inv256;
        std::uint32_t* color0 = t.target.color + std::size_t(sy) * t.target.stride;
        float* depth0 = t.target.depth + std::size_t(sy) * t.target.stride;
        const bool lastRowOfBuffer = sy + 1 >= t.target.height;
        bool started = false;
        for (int sx = sx0; sx <= t.px1; sx += kStampW) {
            VI mask;
            if constexpr (sizeof(Lane) == 4) mask = (w0 | w1 | w2) >= 0;
            else mask = __builtin_convertvector((w0 | w1 | w2) >= 0, VI);
            w0 += stepX0;
            w1 += stepX1;
            w2 += stepX2;
            mask &= rowMask;
            if (sx == sx0) mask &= firstX;
            if (sx == sxLast) mask &= lastX;
            if (!anyLane(mask)) {
                if (started) break; // a convex triangle meets a run of stamps in each stamp row
                continue;
            }
            started = true;
            if (lastRowOfBuffer || sx + kStampW > t.target.stride) {
                // A stamp hanging over the framebuffer's edge: lane by lane, touching nothing outside.
                for (int k = 0; k < kLanes; ++k)
                    if (mask[k]) {
                        const int py = sy + k / kStampW;
                        const float fyk = float(std::int64_t(py) * kSubpixelOne + half - sh.v0.y) * inv256;
                        shadePixel(t, sx + k % kStampW, t.target.color + std::size_t(py) * t.target.stride,
                                   t.target.depth + std::size_t(py) * t.target.stride, fyk);
                    }
                continue;
            }
            sh.needGeometry();
            const VF fx = (fxLane + float(std::int64_t(sx) * kSubpixelOne + half - sh.v0.x)) * inv256;
            float* d0 = depth0 + sx;
            float* d1 = d0 + t.target.stride;
            if (t.fragment.depthTest) {
                sh.needDepth();
                const VF z = sh.pz.a0 + sh.pz.ax * fx + sh.pz.ay * fy;
                VF stored;
                std::memcpy(&stored, d0, 16);
                std::memcpy(reinterpret_cast<char*>(&stored) + 16, d1, 16);
                mask &= depthPassMask(t.fragment.depthFunc, z, stored);
                if (!anyLane(mask)) continue;
                if (t.fragment.depthMask) {
                    VF newDepth = mask ? z : stored;
                    std::memcpy(d0, &newDepth, 16);
                    std::memcpy(d1, reinterpret_cast<const char*>(&newDepth) + 16, 16);
                }
            }
            sh.needColor();
            VI out;
            if (sh.colors.flat) {
                out = VI{} + static_cast<std::int32_t>(sh.flatColor);
            } else {
                const VF w = 1.0f / (sh.pw.a0 + sh.pw.ax * fx + sh.pw.ay * fy);
                out = quantizeLanes((sh.pc[0].a0 + sh.pc[0].ax * fx + sh.pc[0].ay * fy) * w) |
                      quantizeLanes((sh.pc[1].a0 + sh.pc[1].ax * fx + sh.pc[1].ay * fy) * w) << 8 |
                      quantizeLanes((sh.pc[2].a0 + sh.pc[2].ax * fx + sh.pc[2].ay * fy) * w) << 16 |
                      quantizeLanes((sh.pc[3].a0 + sh.pc[3].ax * fx + sh.pc[3].ay * fy) * w) << 24;
            }
            std::uint32_t* c0 = color0 + sx;
            std::uint32_t* c1 = c0 + t.target.stride;
            VI old;
            std::memcpy(&old, c0, 16);
            std::memcpy(reinterpret_cast<char*>(&old) + 16, c1, 16);
            VI result = mask ? out : old;
            std::memcpy(c0, &result, 16);
            std::memcpy(c1, reinterpret_cast<const char*>(&result) + 16, 16);
        }
    }
}

} // namespace

void rasterizeTriangle(const TileTarget& target, const PixelRect& clip, const FragmentState& fragment,
                       const ShadedVertex& v0, const ShadedVertex& v1, const ShadedVertex& v2,
                       const TriangleColors& colors) {
    // Bounding box of pixel centres: centre of pixel p is p * 256 + 128 on the fixed grid.
    const std::int32_t minX = std::min({v0.x, v1.x, v2.x}), maxX = std::max({v0.x, v1.x, v2.x});
    const std::int32_t minY = std::min({v0.y, v1.y, v2.y}), maxY = std::max({v0.y, v1.y, v2.y});
    const int half = kSubpixelOne / 2;
    const int px0 = std::max(clip.x0, (minX - half + kSubpixelOne - 1) >> kSubpixelBits);
    const int px1 = std::min(clip.x1 - 1, (maxX - half) >> kSubpixelBits);
    const int py0 = std::max(clip.y0, (minY - half + kSubpixelOne - 1) >> kSubpixelBits);
    const int py1 = std::min(clip.y1 - 1, (maxY - half) >> kSubpixelBits);
    if (px0 > px1 || py0 > py1) return;

    const Edge e0 = makeEdge(v1, v2); // weight of v0
    const Edge e1 = makeEdge(v2, v0); // weight of v1
    const Edge e2 = makeEdge(v0, v1); // weight of v2
    TriangleShading shading(v0, v1, v2, colors);
    const ChunkWalk walk{target, fragment, shading, px0, px1, py0, py1};
    // 32-bit edge lanes when every value the chunks can meet fits (vertex box <= 64 pixels each
    // way: |E| < 2 * 2^14 * (2^14 + 2^11) < 2^31), 64-bit lanes otherwise.
    const bool small = (maxX - minX) <= 64 * kSubpixelOne && (maxY - minY) <= 64 * kSubpixelOne;
    if (small) walkStamps<VI>(walk, e0, e1, e2);
    else walkStamps<VL>(walk, e0, e1, e2);
}

} // namespace facet
