#include "raster/triangle_raster.h"

#include "raster/compare_func.h"
#include "raster/edge_function.h"
#include "raster/fragment_ops.h"
#include "raster/framebuffer.h"
#include "raster/plane_equation.h"
#include "raster/simd.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

namespace facet {

namespace {

// The three edge functions of a small triangle (vertex box <= 64 pixels) with vertex 0 as the
// origin, in exact 32-bit integers: E_k(p) = a[k] * (p.x - x0) + b[k] * (p.y - y0) + c[k], the
// same integers as makeEdge()'s of raster/edge_function.h (an edge function does not depend on
// where the origin is). The edges v2->v0 and v0->v1 pass through the origin, so only edge 0 has a
// constant: twice the area. Bounds: |a|, |b| <= 2^14 and offsets within 8 pixels of the box stay
// below 2^14.2, so |E| < 2^30.
struct SmallEdges {
    std::int32_t a[3], b[3], c[3]; // c includes the fill-rule bias
    std::int32_t bias[3];          // 1 on edges that are neither top nor left, else 0
};

SmallEdges makeSmallEdges(std::int32_t rx1, std::int32_t ry1, std::int32_t rx2, std::int32_t ry2,
                          std::int32_t area2) {
    SmallEdges e;
    e.a[0] = ry1 - ry2, e.b[0] = rx2 - rx1; // v1 -> v2
    e.a[1] = ry2, e.b[1] = -rx2;            // v2 -> v0
    e.a[2] = -ry1, e.b[2] = rx1;            // v0 -> v1
    for (int k = 0; k < 3; ++k) {
        e.bias[k] = fillRuleBias(e.a[k], e.b[k]);
        e.c[k] = (k == 0 ? area2 : 0) - e.bias[k];
    }
    return e;
}

const FloatLanes kScale255 = {1,   255, 255, 255,
                              255, 0,   0,   0}; // the 1/w plane, then the c/w planes scaled

// A stamp's rows of 4 pixels as one vector (8 lanes: 2 rows, 16 lanes: 4 rows). The rows are
// combined in registers (shuffles), not through memory: a wide load of narrower stores stalls
// store forwarding.
template <typename V8, typename V4, typename T>
inline V8 loadRows2(const T* row, int stride) {
    V4 lo, hi;
    std::memcpy(&lo, row, 16);
    std::memcpy(&hi, row + stride, 16);
    return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
}
template <typename V8, typename V4, typename T>
inline void storeRows2(V8 v, T* row, int stride) {
    const V4 lo = __builtin_shufflevector(v, v, 0, 1, 2, 3);
    const V4 hi = __builtin_shufflevector(v, v, 4, 5, 6, 7);
    std::memcpy(row, &lo, 16);
    std::memcpy(row + stride, &hi, 16);
}
template <typename V16, typename V8, typename V4, typename T>
inline V16 loadRows4(const T* row, int stride) {
    const V8 lo = loadRows2<V8, V4>(row, stride), hi = loadRows2<V8, V4>(row + 2 * stride, stride);
    return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
}
template <typename V16, typename V8, typename V4, typename T>
inline void storeRows4(V16 v, T* row, int stride) {
    storeRows2<V8, V4>(__builtin_shufflevector(v, v, 0, 1, 2, 3, 4, 5, 6, 7), row, stride);
    storeRows2<V8, V4>(__builtin_shufflevector(v, v, 8, 9, 10, 11, 12, 13, 14, 15),
                       row + 2 * stride, stride);
}

// The two stamp shapes: 4x2 (8 lanes) for small triangles, 4x4 (16 lanes) for large ones, where
// whole stamps are the rule and a wider stamp halves the per-stamp work. Lane k is pixel
// (k % 4, k / 4) of the stamp.
struct Stamp4x2 {
    using F = FloatLanes;
    using I = IntLanes;
    using L = Int64Lanes;
    static constexpr int W = 4, H = 2, N = 8;
    static inline const I dx = {0, 1, 2, 3, 0, 1, 2, 3};
    static inline const I dy = {0, 0, 0, 0, 1, 1, 1, 1};
    template <typename T>
    static I loadI(const T* row, int stride) {
        return loadRows2<IntLanes, Int4>(row, stride);
    }
    static F loadF(const float* row, int stride) {
        return loadRows2<FloatLanes, Float4>(row, stride);
    }
    static void store(I v, std::uint32_t* row, int stride) {
        storeRows2<IntLanes, Int4>(v, row, stride);
    }
    static void store(F v, float* row, int stride) {
        storeRows2<FloatLanes, Float4>(v, row, stride);
    }
    static I loadStencil(const std::uint8_t* row, int stride) {
        return __builtin_shufflevector(loadStencilBytes4(row), loadStencilBytes4(row + stride), 0,
                                       1, 2, 3, 4, 5, 6, 7);
    }
    static void storeStencil(I v, std::uint8_t* row, int stride) {
        storeStencilBytes4(__builtin_shufflevector(v, v, 0, 1, 2, 3), row);
        storeStencilBytes4(__builtin_shufflevector(v, v, 4, 5, 6, 7), row + stride);
    }
};
#if defined(__AVX512F__)
// Twice kLanes, for the 4x4 stamps of large triangles (LargeStamp below: AVX-512 targets only).
constexpr int kWideLanes = 2 * kLanes;
typedef float WideFloatLanes __attribute__((vector_size(kWideLanes * sizeof(float))));
typedef std::int32_t WideIntLanes __attribute__((vector_size(kWideLanes * sizeof(std::int32_t))));
typedef std::int64_t WideInt64Lanes __attribute__((vector_size(kWideLanes * sizeof(std::int64_t))));

using ::facet::anyLane; // the 8-lane test of raster/simd.h, next to the 16-lane one
inline bool anyLane(WideIntLanes m) {
    return anyLane(IntLanes(__builtin_shufflevector(m, m, 0, 1, 2, 3, 4, 5, 6, 7) |
                            __builtin_shufflevector(m, m, 8, 9, 10, 11, 12, 13, 14, 15)));
}

struct Stamp4x4 {
    using F = WideFloatLanes;
    using I = WideIntLanes;
    using L = WideInt64Lanes;
    static constexpr int W = 4, H = 4, N = 16;
    static inline const I dx = {0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3};
    static inline const I dy = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3};
    template <typename T>
    static I loadI(const T* row, int stride) {
        return loadRows4<WideIntLanes, IntLanes, Int4>(row, stride);
    }
    static F loadF(const float* row, int stride) {
        return loadRows4<WideFloatLanes, FloatLanes, Float4>(row, stride);
    }
    static void store(I v, std::uint32_t* row, int stride) {
        storeRows4<WideIntLanes, IntLanes, Int4>(v, row, stride);
    }
    static void store(F v, float* row, int stride) {
        storeRows4<WideFloatLanes, FloatLanes, Float4>(v, row, stride);
    }
    static I loadStencil(const std::uint8_t* row, int stride) {
        const IntLanes lo = Stamp4x2::loadStencil(row, stride);
        const IntLanes hi = Stamp4x2::loadStencil(row + 2 * stride, stride);
        return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14,
                                       15);
    }
    static void storeStencil(I v, std::uint8_t* row, int stride) {
        Stamp4x2::storeStencil(__builtin_shufflevector(v, v, 0, 1, 2, 3, 4, 5, 6, 7), row, stride);
        Stamp4x2::storeStencil(__builtin_shufflevector(v, v, 8, 9, 10, 11, 12, 13, 14, 15),
                               row + 2 * stride, stride);
    }
};
#endif

// The stamp of large triangles. 4x4 (16 lanes: one AVX-512 register) halves the per-stamp work
// where the target has 512-bit registers; on 256-bit targets GCC 12 lowers a 16-lane `m ? a : b`
// lane by lane through the stack (a 1080p fill frame 5x slower), so there the 4x2 stamp of small
// triangles serves. The pixels are the same either way: a lane's fx, fy and edge values are worked
// out from exact integers, whatever stamp it sits in (tests/golden, portable stage).
#if defined(__AVX512F__)
using LargeStamp = Stamp4x4;
#else
using LargeStamp = Stamp4x2;
#endif

template <typename F, typename I>
inline I depthPassMask(CompareFunc f, F z, F stored) {
    return compareFunc(f, z, stored, I{}, I{} - 1);
}

// The colour planes carry c * 255 (2.14.9's scale folded into the set-up), so quantisation is
// clamp to [0, 255], then trunc(v + 0.5): round(c * 255) as quantizeUnorm8, NaN to 0.
template <typename F, typename I>
inline I quantizeLanes(F v) {
    v = v > 0.0f ? v : 0.0f;
    v = v < 255.0f ? v : 255.0f;
    return __builtin_convertvector(v + 0.5f, I);
}
inline std::uint32_t quantize255(float v) {
    v = v > 0.0f ? v : 0.0f;
    v = v < 255.0f ? v : 255.0f;
    return static_cast<std::uint32_t>(v + 0.5f);
}

// The plane equations of one triangle, built only when a stamp or pixel first needs them: most
// micro triangles of a CAD mesh cover no pixel centre or fail the depth test everywhere, and then
// their colour planes are never computed. Planes are anchored at v0 and measured in pixels.
struct TriangleShading {
    const ShadedVertex& v0;
    const ShadedVertex& v1;
    const ShadedVertex& v2;
    const TriangleColors& colors;
    TriangleShading(const ShadedVertex& a, const ShadedVertex& b, const ShadedVertex& c,
                    const TriangleColors& col)
        : v0(a), v1(b), v2(c), colors(col), haveGeometry(false), haveDepth(false),
          haveColor(false) {}
    bool haveGeometry, haveDepth, haveColor;
    // Filled by the need*() functions below before any use (left uninitialised on purpose: this
    // struct is built for every triangle in every tile).
    PlaneGeometry geometry;
    Plane pz;
    Plane colorPlanes[5]; // 1/w, then r/w, g/w, b/w, a/w
    bool uniformColor, uniformAlpha;
    std::uint32_t alphaBits;
    std::uint32_t flatColor;

    // The small path has the integer differences and the area already.
    void setGeometry(std::int32_t rx1, std::int32_t ry1, std::int32_t rx2, std::int32_t ry2,
                     std::int32_t area2) {
        haveGeometry = true;
        geometry = planeGeometry(rx1, ry1, rx2, ry2, area2);
    }
    void needGeometry() {
        if (haveGeometry) return;
        haveGeometry = true;
        geometry = planeGeometry(
            v1.x - v0.x, v1.y - v0.y, v2.x - v0.x, v2.y - v0.y,
            twiceSignedArea(windowPosition(v0), windowPosition(v1), windowPosition(v2)));
    }
    void needDepth() {
        if (haveDepth) return;
        needGeometry();
        haveDepth = true;
        pz = geometry.plane(v0.z, v1.z, v2.z); // window z is linear in window space (3.5.1)
    }
    void needColor() {
        if (haveColor) return;
        needGeometry();
        haveColor = true;
        const glm::vec4 &c0 = *colors.c[0], &c1 = *colors.c[1], &c2 = *colors.c[2];
        // Flat shading, or one colour at all three vertices (a CAD face lit by a directional light,
        // a colour without lighting): every fragment gets that colour, round(c * 255) exactly.
        uniformColor = colors.flat || (c0 == c1 && c1 == c2);
        if (uniformColor) {
            flatColor = packRgba8(colors.flat ? *colors.c[colors.provoking] : c0);
            return;
        }
        // Perspective-correct (3.5.1, eq. 3.9): 1/w and c/w are linear in window space. The five
        // planes (1/w, r/w, g/w, b/w, a/w) are set up together, one per lane; each lane does
        // exactly PlaneGeometry::plane()'s arithmetic.
        const FloatLanes one = FloatLanes{1, c0.r, c0.g, c0.b, c0.a, 0, 0, 0} * kScale255;
        const FloatLanes two = FloatLanes{1, c1.r, c1.g, c1.b, c1.a, 0, 0, 0} * kScale255;
        const FloatLanes three = FloatLanes{1, c2.r, c2.g, c2.b, c2.a, 0, 0, 0} * kScale255;
        const FloatLanes a0 = one * v0.invW, a1 = two * v1.invW, a2 = three * v2.invW;
        const FloatLanes d1 = a1 - a0, d2 = a2 - a0;
        const PlaneGeometry& g = geometry;
        const FloatLanes ax = (d1 * g.dy2 - d2 * g.dy1) * g.invDet;
        const FloatLanes ay = (d2 * g.dx1 - d1 * g.dx2) * g.invDet;
        for (int k = 0; k < 5; ++k) colorPlanes[k] = Plane{a0[k], ax[k], ay[k]};
        // Alpha is usually the same at all three vertices (opaque CAD parts): then it is constant.
        uniformAlpha = c0.a == c1.a && c1.a == c2.a;
        alphaBits = std::uint32_t(quantizeUnorm8(c0.a)) << 24;
    }
};

struct StampWalk {
    const TileTarget& target;
    const FragmentState& fragment;
    TriangleShading& shading;
    int px0, px1, py0, py1;
};

// One pixel, for stamps hanging over the framebuffer's edge: the same arithmetic as a lane.
// Ops: the stencil and blending path (raster/fragment_ops.h).
template <bool Ops>
void shadePixel(const StampWalk& t, int px, std::uint32_t* colorRow, float* depthRow,
                std::uint8_t* stencilRow, float fy) {
    TriangleShading& sh = t.shading;
    const float fx =
        float(std::int64_t(px) * kSubpixelOne + kPixelCentre - sh.v0.x) * (1.0f / kSubpixelOne);
    if constexpr (Ops) {
        float z = 0.0f;
        if (t.fragment.depthTest) {
            sh.needDepth();
            z = sh.pz.at(fx, fy);
        }
        if (!fragmentTestPixel(t.fragment, z, depthRow[px], stencilRow + px)) return;
        if (t.fragment.colorBits == 0) return;
    } else if (t.fragment.depthTest) {
        sh.needDepth();
        const float z = sh.pz.at(fx, fy);
        float& stored = depthRow[px];
        if (!depthPasses(t.fragment.depthFunc, z, stored)) return;
        if (t.fragment.depthMask) stored = z;
    }
    sh.needColor();
    std::uint32_t out = sh.flatColor;
    if (!sh.uniformColor) {
        const float w = 1.0f / sh.colorPlanes[0].at(fx, fy);
        out =
            quantize255(sh.colorPlanes[1].at(fx, fy) * w) |
            quantize255(sh.colorPlanes[2].at(fx, fy) * w) << 8 |
            quantize255(sh.colorPlanes[3].at(fx, fy) * w) << 16 |
            (sh.uniformAlpha ? sh.alphaBits : quantize255(sh.colorPlanes[4].at(fx, fy) * w) << 24);
    }
    if constexpr (Ops)
        colorRow[px] = fragmentColorPixel(t.fragment, out, colorRow[px]);
    else
        colorRow[px] = t.fragment.colorBits == kAllChannels
                           ? out
                           : maskedColor(out, colorRow[px], t.fragment.colorBits);
}

// Pixels are shaded in 4x2 stamps (8 lanes: lane k is pixel (k % 4, k / 4) of the stamp) aligned
// to multiples of 4 in x and 2 in y, so a stamp never crosses a tile boundary (tiles are 64x64):
// its lanes are loaded, blended under the coverage & depth mask and stored back without touching
// another thread's pixels.
static_assert(kSubpixelOne == 256);

// A stamp hanging over the framebuffer's edge: lane by lane, touching nothing outside.
template <typename S, bool Ops>
__attribute__((noinline)) void shadeStampByPixel(const StampWalk& t, int sx, int sy,
                                                 typename S::I mask) {
    const int stride = t.target.stride;
    for (int k = 0; k < S::N; ++k)
        if (mask[k]) {
            const int py = sy + k / S::W;
            const float fy =
                float(std::int64_t(py) * kSubpixelOne + kPixelCentre - t.shading.v0.y) *
                (1.0f / kSubpixelOne);
            shadePixel<Ops>(t, sx + k % S::W, t.target.color + std::size_t(py) * stride,
                            t.target.depth + std::size_t(py) * stride,
                            t.target.stencil + std::size_t(py) * stride, fy);
        }
}

// The parts of the plane equations that depend only on the stamp row: fy and a0 + ay * fy for
// depth (base[0]) and the five colour planes (base[1..5]).
template <typename S>
struct StampRow {
    typename S::F fy;
    typename S::F base[6];
};

template <typename S>
inline typename S::F stampRowFy(const TriangleShading& sh, int sy) {
    // fy = (py * 256 + 128 - y0) / 256 from the exact integers, as in the scalar path.
    const typename S::F fyLane = __builtin_convertvector(S::dy * kSubpixelOne, typename S::F);
    return (fyLane + float(sy * kSubpixelOne + kPixelCentre - sh.v0.y)) * (1.0f / kSubpixelOne);
}
template <typename F>
inline F rowBase(const Plane& p, F fy) {
    return p.a0 + p.ay * fy;
}

template <typename S>
inline void fillStampRow(const TriangleShading& sh, int sy, StampRow<S>& row) {
    row.fy = stampRowFy<S>(sh, sy);
    row.base[0] = rowBase(sh.pz, row.fy);
    if (sh.uniformColor) return; // the colour bases are not read then
    for (int k = 0; k < 5; ++k) row.base[1 + k] = rowBase(sh.colorPlanes[k], row.fy);
}

// Depth test, colour and write of the covered lanes `mask` of the stamp at (sx, sy).
// Eager: the caller built every plane and `row` already. Otherwise planes are built on first need
// and the row part is computed here.
// Masked: the draw's colour mask has a channel off (4.2.2); decided once per draw, so the all-on
// mask costs nothing here. Ops: the stencil and blending path (raster/fragment_ops.h; Masked is
// then unused).
template <typename S, bool Eager, bool Masked, bool Ops>
__attribute__((always_inline)) inline void shadeStamp(const StampWalk& t, int sx, int sy,
                                                      typename S::I mask, const StampRow<S>* row) {
    using F = typename S::F;
    using I = typename S::I;
    TriangleShading& sh = t.shading;
    const float inv256 = 1.0f / kSubpixelOne;
    const int stride = t.target.stride;
    if (sy + S::H > t.target.height || sx + S::W > stride) {
        shadeStampByPixel<S, Ops>(t, sx, sy, mask);
        return;
    }
    if (!Eager) sh.needGeometry();
    // sx * 256 and x0 are within the guard band (< 2^23 in magnitude): the int32 difference is
    // exact.
    const F fxLane = __builtin_convertvector(S::dx * kSubpixelOne, F);
    const F fx = (fxLane + float(sx * kSubpixelOne + kPixelCentre - sh.v0.x)) * inv256;
    F fy{};
    if (!Eager) fy = stampRowFy<S>(sh, sy);
    const std::size_t offset = std::size_t(sy) * stride + sx;
    float* depthRow = t.target.depth + offset;
    if constexpr (Ops) {
        const FragmentState& f = t.fragment;
        F z{}, stored{};
        I stencil{};
        if (f.depthTest) {
            if (!Eager) sh.needDepth();
            z = (Eager ? row->base[0] : rowBase(sh.pz, fy)) + sh.pz.ax * fx;
            stored = S::loadF(depthRow, stride);
        }
        std::uint8_t* stencilRow = t.target.stencil + offset;
        if (f.stencil.enabled) stencil = S::loadStencil(stencilRow, stride);
        mask = fragmentTestLanes(f, mask, z, stored, stencil);
        if (f.stencil.enabled) S::storeStencil(stencil, stencilRow, stride);
        if (f.depthTest && f.depthMask) S::store(stored, depthRow, stride);
        if (!anyLane(mask) || f.colorBits == 0) return;
    } else if (t.fragment.depthTest) {
        if (!Eager) sh.needDepth();
        const F z = (Eager ? row->base[0] : rowBase(sh.pz, fy)) + sh.pz.ax * fx;
        const F stored = S::loadF(depthRow, stride);
        mask &= depthPassMask<F, I>(t.fragment.depthFunc, z, stored);
        if (!anyLane(mask)) return;
        if (t.fragment.depthMask) S::store(F(mask ? z : stored), depthRow, stride);
    }
    if (!Eager) sh.needColor();
    I out;
    if (sh.uniformColor) {
        out = I{} + static_cast<std::int32_t>(sh.flatColor);
    } else {
        const Plane* cp = sh.colorPlanes;
        auto at = [&](int k) {
            return (Eager ? row->base[1 + k] : rowBase(cp[k], fy)) + cp[k].ax * fx;
        };
        const F w = 1.0f / at(0);
        out = quantizeLanes<F, I>(at(1) * w) | quantizeLanes<F, I>(at(2) * w) << 8 |
              quantizeLanes<F, I>(at(3) * w) << 16;
        if (sh.uniformAlpha)
            out |= static_cast<std::int32_t>(sh.alphaBits);
        else
            out |= quantizeLanes<F, I>(at(4) * w) << 24;
    }
    std::uint32_t* colorRow = t.target.color + offset;
    const I old = S::loadI(colorRow, stride);
    if (Ops)
        out = fragmentColorLanes(t.fragment, out, old);
    else if (Masked)
        out = maskedColorLanes(out, old, t.fragment.colorBits);
    S::store(I(mask ? out : old), colorRow, stride);
}

// Edge values of a stamp's lanes at the pixel centres of the stamp whose first centre is (cx, cy).
template <typename S, typename VE>
inline void stampEdges(const Edge& e, std::int64_t cx, std::int64_t cy, VE& out) {
    using Lane = std::remove_reference_t<decltype(VE{}[0])>;
    const VE dxE = __builtin_convertvector(S::dx, VE), dyE = __builtin_convertvector(S::dy, VE);
    out =
        Lane(e.a * cx + e.b * cy + e.c) + (dxE * Lane(e.a) + dyE * Lane(e.b)) * Lane(kSubpixelOne);
}

// Small triangles (vertex box <= 64 pixels each way): exact 32-bit edge values, since every value
// the stamps can meet fits: |E| < 2 * 2^14 * (2^14 + 2^11) < 2^31. Stamps are walked row by row.
template <bool Masked, bool Ops>
void walkSmall(const StampWalk& t, const Edge& e0, const Edge& e1, const Edge& e2) {
    using S = Stamp4x2;
    TriangleShading& sh = t.shading;
    // Past the micro path a triangle nearly always writes pixels: build its planes up front, so the
    // stamps use per-row bases (as walkLarge does) instead of lazy checks.
    sh.needDepth();
    sh.needColor();
    const int sx0 = t.px0 & ~(S::W - 1), sxLast = t.px1 & ~(S::W - 1);
    const int sy0 = t.py0 & ~(S::H - 1), syLast = t.py1 & ~(S::H - 1);
    const std::int64_t cx = std::int64_t(sx0) * kSubpixelOne + kPixelCentre;
    const std::int64_t cy = std::int64_t(sy0) * kSubpixelOne + kPixelCentre;
    IntLanes row0, row1, row2;
    stampEdges<S>(e0, cx, cy, row0);
    stampEdges<S>(e1, cx, cy, row1);
    stampEdges<S>(e2, cx, cy, row2);
    const std::int32_t stepX0 = std::int32_t(e0.a * kSubpixelOne * S::W);
    const std::int32_t stepX1 = std::int32_t(e1.a * kSubpixelOne * S::W);
    const std::int32_t stepX2 = std::int32_t(e2.a * kSubpixelOne * S::W);
    const std::int32_t stepY0 = std::int32_t(e0.b * kSubpixelOne * S::H);
    const std::int32_t stepY1 = std::int32_t(e1.b * kSubpixelOne * S::H);
    const std::int32_t stepY2 = std::int32_t(e2.b * kSubpixelOne * S::H);
    // Only the outer stamps can hold lanes outside [px0, px1] x [py0, py1].
    const IntLanes firstX = S::dx >= t.px0 - sx0, lastX = S::dx <= t.px1 - sxLast;
    const IntLanes firstY = S::dy >= t.py0 - sy0, lastY = S::dy <= t.py1 - syLast;

    for (int sy = sy0; sy <= t.py1; sy += S::H) {
        IntLanes w0 = row0, w1 = row1, w2 = row2;
        row0 += stepY0;
        row1 += stepY1;
        row2 += stepY2;
        IntLanes rowMask = IntLanes{} - 1;
        if (sy == sy0) rowMask &= firstY;
        if (sy == syLast) rowMask &= lastY;
        StampRow<S> row; // filled at the first covered stamp of the row
        bool haveRow = false;
        for (int sx = sx0; sx <= t.px1; sx += S::W) {
            IntLanes mask = ((w0 | w1 | w2) >= 0) & rowMask;
            w0 += stepX0;
            w1 += stepX1;
            w2 += stepX2;
            if (sx == sx0) mask &= firstX;
            if (sx == sxLast) mask &= lastX;
            // No early exit after the covered run: a thin sliver can cover centres at both ends of
            // a 2-row strip and none in between.
            if (!anyLane(mask)) continue;
            if (!haveRow) {
                haveRow = true;
                fillStampRow(sh, sy, row);
            }
            shadeStamp<S, true, Masked, Ops>(t, sx, sy, mask, &row);
        }
    }
}

// Small triangles in a clip rectangle at least 8 pixels wide: every pixel row of the box is
// covered by spans of 8 pixels (one vector: a CAD mesh's triangle of a few pixels across costs one
// span per row instead of two or three 4x2 stamps that are mostly empty). A span starts at the
// box's left edge, or further left where it would leave the clip rectangle, so all 8 lanes are
// pixels of this tile and may be loaded and stored whole (no other thread owns them); lanes
// outside the box are outside the triangle, and the exact edge test drops them. Bit-identical to
// the stamp walkers: same coverage test, same (a0 + ay*fy) + ax*fx per pixel.
// LessWrite: the common depth state (test on, GL_LESS, mask on) compiled without its branches.
template <bool LessWrite, bool Masked, bool Ops>
void walkRows(const StampWalk& t, const PixelRect& clip, const SmallEdges& e) {
    constexpr int kSpan = 8;
    const float inv256 = 1.0f / kSubpixelOne;
    TriangleShading& sh = t.shading;
    sh.needDepth();
    sh.needColor();
    const IntLanes lane = {0, 1, 2, 3, 4, 5, 6, 7};
    const FloatLanes laneFx = __builtin_convertvector(lane * kSubpixelOne, FloatLanes);
    const int stride = t.target.stride;
    const bool depthTest = LessWrite || t.fragment.depthTest;
    const bool depthMask = LessWrite || t.fragment.depthMask;
    const CompareFunc depthFunc = LessWrite ? CompareFunc::Less : t.fragment.depthFunc;
    const int spanCount = (t.px1 - t.px0) / kSpan + 1;
    const std::int32_t stepY0 = e.b[0] * kSubpixelOne;
    const std::int32_t stepY1 = e.b[1] * kSubpixelOne;
    const std::int32_t stepY2 = e.b[2] * kSubpixelOne;
    const std::int32_t oy = t.py0 * kSubpixelOne + kPixelCentre - sh.v0.y;

    for (int k = 0; k < spanCount; ++k) {
        int sx = t.px0 + k * kSpan;
        IntLanes spanMask = IntLanes{} - 1;
        if (sx + kSpan > clip.x1) {
            // The last span moves left to stay in the clip rectangle; lanes the previous span
            // shaded are masked off.
            const int moved = clip.x1 - kSpan;
            spanMask = lane >= sx - moved;
            if (k == 0)
                spanMask = IntLanes{} - 1; // nothing shaded yet: lanes left of px0 are outside
            sx = moved;
        }
        // Exact 32-bit edge values along the row (lanes lie at most 8 pixels outside the box).
        const std::int32_t ox = sx * kSubpixelOne + kPixelCentre - sh.v0.x;
        IntLanes w0 = (e.a[0] * ox + e.b[0] * oy + e.c[0]) + lane * (e.a[0] * kSubpixelOne);
        IntLanes w1 = (e.a[1] * ox + e.b[1] * oy + e.c[1]) + lane * (e.a[1] * kSubpixelOne);
        IntLanes w2 = (e.a[2] * ox + e.b[2] * oy + e.c[2]) + lane * (e.a[2] * kSubpixelOne);
        // fx of each lane from the exact integer offset, as in shadeStamp.
        const FloatLanes fx = (laneFx + float(ox)) * inv256;
        const FloatLanes zx = sh.pz.ax * fx;
        std::size_t offset = std::size_t(t.py0) * stride + sx;
        for (int py = t.py0; py <= t.py1;
             ++py, offset += stride, w0 += stepY0, w1 += stepY1, w2 += stepY2) {
            IntLanes mask = ((w0 | w1 | w2) >= 0) & spanMask;
            if (!anyLane(mask)) continue;
            const float fy = float(py * kSubpixelOne + kPixelCentre - sh.v0.y) * inv256;
            float* depthRow = t.target.depth + offset;
            if constexpr (Ops) {
                const FragmentState& f = t.fragment;
                FloatLanes z{}, stored{};
                IntLanes stencil{};
                if (f.depthTest) {
                    z = (sh.pz.a0 + sh.pz.ay * fy) + zx;
                    std::memcpy(&stored, depthRow, sizeof stored);
                }
                std::uint8_t* stencilRow = t.target.stencil + offset;
                if (f.stencil.enabled) stencil = loadStencilBytes8(stencilRow);
                mask = fragmentTestLanes(f, mask, z, stored, stencil);
                if (f.stencil.enabled) storeStencilBytes8(stencil, stencilRow);
                if (f.depthTest && f.depthMask) std::memcpy(depthRow, &stored, sizeof stored);
                if (!anyLane(mask) || f.colorBits == 0) continue;
            } else if (depthTest) {
                const FloatLanes z = (sh.pz.a0 + sh.pz.ay * fy) + zx;
                FloatLanes stored;
                std::memcpy(&stored, depthRow, sizeof stored);
                if (LessWrite)
                    mask &= z < stored;
                else
                    mask &= depthPassMask<FloatLanes, IntLanes>(depthFunc, z, stored);
                if (!anyLane(mask)) continue;
                if (depthMask) {
                    const FloatLanes merged = mask ? z : stored;
                    std::memcpy(depthRow, &merged, sizeof merged);
                }
            }
            IntLanes out;
            if (sh.uniformColor) {
                out = IntLanes{} + static_cast<std::int32_t>(sh.flatColor);
            } else {
                const Plane* cp = sh.colorPlanes;
                auto at = [&](int c) { return (cp[c].a0 + cp[c].ay * fy) + cp[c].ax * fx; };
                const FloatLanes w = 1.0f / at(0);
                out = quantizeLanes<FloatLanes, IntLanes>(at(1) * w) |
                      quantizeLanes<FloatLanes, IntLanes>(at(2) * w) << 8 |
                      quantizeLanes<FloatLanes, IntLanes>(at(3) * w) << 16;
                if (sh.uniformAlpha)
                    out |= static_cast<std::int32_t>(sh.alphaBits);
                else
                    out |= quantizeLanes<FloatLanes, IntLanes>(at(4) * w) << 24;
            }
            std::uint32_t* colorRow = t.target.color + offset;
            IntLanes old;
            std::memcpy(&old, colorRow, sizeof old);
            if (Ops)
                out = fragmentColorLanes(t.fragment, out, old);
            else if (Masked)
                out = maskedColorLanes(out, old, t.fragment.colorBits);
            const IntLanes merged = mask ? out : old;
            std::memcpy(colorRow, &merged, sizeof merged);
        }
    }
}

// Large triangles: 8x8 blocks classified by the exact 64-bit edge values at their corner pixel
// centres (an edge function is linear, so its extremes over a block are at corners). Blocks
// outside an edge are skipped; blocks inside all three edges are shaded with no edge test; the
// rest are tested stamp by stamp with 64-bit lanes.
template <bool Masked, bool Ops>
void walkLarge(const StampWalk& t, const Edge& e0, const Edge& e1, const Edge& e2) {
    using S = LargeStamp;
    using I = S::I;
    constexpr int kBlock = 8;
    constexpr int kMaxBlocks = 64 / kBlock; // per tile row
    const Edge* edges[3] = {&e0, &e1, &e2};
    // Per edge: the offset from a block's (x0, y0) corner value to its minimum and maximum.
    std::int64_t toMin[3], toMax[3];
    for (int k = 0; k < 3; ++k) {
        const std::int64_t ax = edges[k]->a * (kBlock - 1) * kSubpixelOne;
        const std::int64_t by = edges[k]->b * (kBlock - 1) * kSubpixelOne;
        toMin[k] = std::min<std::int64_t>(ax, 0) + std::min<std::int64_t>(by, 0);
        toMax[k] = std::max<std::int64_t>(ax, 0) + std::max<std::int64_t>(by, 0);
    }
    TriangleShading& sh = t.shading;
    // A large triangle nearly always writes pixels: build its planes once, up front.
    sh.needDepth();
    sh.needColor();
    const int bx0 = t.px0 & ~(kBlock - 1), by0 = t.py0 & ~(kBlock - 1);
    const int blockCount = ((t.px1 & ~(kBlock - 1)) - bx0) / kBlock + 1;

    for (int by = by0; by <= t.py1; by += kBlock) {
        // Classify the blocks of this block row: 0 outside, 1 partial, 2 inside all edges.
        std::uint8_t kind[kMaxBlocks];
        bool any = false;
        const std::int64_t cy = std::int64_t(by) * kSubpixelOne + kPixelCentre;
        for (int i = 0; i < blockCount; ++i) {
            const std::int64_t cx = std::int64_t(bx0 + i * kBlock) * kSubpixelOne + kPixelCentre;
            bool outside = false, inside = true;
            for (int k = 0; k < 3; ++k) {
                const std::int64_t corner = edges[k]->a * cx + edges[k]->b * cy + edges[k]->c;
                outside |= corner + toMax[k] < 0;
                inside &= corner + toMin[k] >= 0;
            }
            kind[i] = outside ? 0 : (inside ? 2 : 1);
            any |= !outside;
        }
        if (!any) continue;
        for (int sy = std::max(by, t.py0 & ~(S::H - 1)); sy < by + kBlock && sy <= t.py1;
             sy += S::H) {
            StampRow<S> row{};
            fillStampRow(sh, sy, row);
            const I y = S::dy + sy;
            const I yMask = (y >= t.py0) & (y <= t.py1);
            for (int i = 0; i < blockCount; ++i) {
                if (kind[i] == 0) continue;
                const int bx = bx0 + i * kBlock;
                for (int sx = std::max(bx, t.px0 & ~(S::W - 1)); sx < bx + kBlock && sx <= t.px1;
                     sx += S::W) {
                    I mask = yMask;
                    if (sx < t.px0 || sx + S::W - 1 > t.px1) {
                        const I x = S::dx + sx;
                        mask &= (x >= t.px0) & (x <= t.px1);
                    }
                    if (kind[i] == 1) {
                        const std::int64_t scx = std::int64_t(sx) * kSubpixelOne + kPixelCentre;
                        const std::int64_t scy = std::int64_t(sy) * kSubpixelOne + kPixelCentre;
                        S::L w0, w1, w2;
                        stampEdges<S>(e0, scx, scy, w0);
                        stampEdges<S>(e1, scx, scy, w1);
                        stampEdges<S>(e2, scx, scy, w2);
                        mask &= __builtin_convertvector((w0 | w1 | w2) >= 0, I);
                    }
                    if (anyLane(mask)) shadeStamp<S, true, Masked, Ops>(t, sx, sy, mask, &row);
                }
            }
        }
    }
}

// A micro triangle's pixels, interpolated from the exact integer edge values (docs/ARCHITECTURE.md,
// "Fixed point and the fill rule"): barycentrics b_i = E_i / (2 * area), perspective-corrected with
// 1/w (3.5.1, eq. 3.9), so no plane equations are set up for a triangle that writes one or two
// pixels.
template <bool Masked, bool Ops>
void rasterizeMicro(const TileTarget& target, const FragmentState& fragment, const ShadedVertex& v0,
                    const ShadedVertex& v1, const ShadedVertex& v2, const TriangleColors& colors,
                    const SmallEdges& e, std::int32_t area2, int px0, int px1, int py0, int py1) {
    // The biased edge decides coverage; the unbiased value (E + bias) gives the weight.
    const float invArea = 1.0f / float(area2);
    bool haveColor = false, uniform = false;
    std::uint32_t flat = 0;
    for (int py = py0; py <= py1; ++py) {
        const std::int32_t oy = py * kSubpixelOne + kPixelCentre - v0.y;
        const std::size_t row = std::size_t(py) * target.stride;
        for (int px = px0; px <= px1; ++px) {
            const std::int32_t ox = px * kSubpixelOne + kPixelCentre - v0.x;
            const std::int32_t w0 = e.a[0] * ox + e.b[0] * oy + e.c[0];
            const std::int32_t w1 = e.a[1] * ox + e.b[1] * oy + e.c[1];
            const std::int32_t w2 = e.a[2] * ox + e.b[2] * oy + e.c[2];
            if ((w0 | w1 | w2) < 0) continue;
            const float b1 = float(w1 + e.bias[1]) * invArea, b2 = float(w2 + e.bias[2]) * invArea;
            if constexpr (Ops) {
                const float z =
                    fragment.depthTest ? v0.z + b1 * (v1.z - v0.z) + b2 * (v2.z - v0.z) : 0.0f;
                if (!fragmentTestPixel(fragment, z, target.depth[row + px],
                                       target.stencil + row + px))
                    continue;
                if (fragment.colorBits == 0) continue;
            } else if (fragment.depthTest) {
                const float z = v0.z + b1 * (v1.z - v0.z) + b2 * (v2.z - v0.z);
                float& stored = target.depth[row + px];
                if (!depthPasses(fragment.depthFunc, z, stored)) continue;
                if (fragment.depthMask) stored = z;
            }
            const glm::vec4 &c0 = *colors.c[0], &c1 = *colors.c[1], &c2 = *colors.c[2];
            if (!haveColor) {
                haveColor = true;
                uniform = colors.flat || (c0 == c1 && c1 == c2);
                if (uniform) flat = packRgba8(colors.flat ? *colors.c[colors.provoking] : c0);
            }
            std::uint32_t out = flat;
            if (!uniform) {
                const float iw = v0.invW + b1 * (v1.invW - v0.invW) + b2 * (v2.invW - v0.invW);
                const float w = 1.0f / iw;
                const float p1 = b1 * v1.invW * w, p2 = b2 * v2.invW * w;
                out = packRgba8(c0 + p1 * (c1 - c0) + p2 * (c2 - c0));
            }
            std::uint32_t& color = target.color[row + px];
            if constexpr (Ops)
                color = fragmentColorPixel(fragment, out, color);
            else
                color = Masked ? maskedColor(out, color, fragment.colorBits) : out;
        }
    }
}

template <bool Masked, bool Ops>
void rasterizeTriangleMasked(const TileTarget& target, const PixelRect& clip,
                             const FragmentState& fragment, const ShadedVertex& v0,
                             const ShadedVertex& v1, const ShadedVertex& v2,
                             const TriangleColors& colors) {
    const TriangleCandidates box =
        triangleCandidates({v0.x, v0.y}, {v1.x, v1.y}, {v2.x, v2.y}, clip);
    if (box.empty()) return;
    const int px0 = box.x0, px1 = box.x1, py0 = box.y0, py1 = box.y1;

    TriangleShading shading(v0, v1, v2, colors);
    const StampWalk walk{target, fragment, shading, px0, px1, py0, py1};
    const bool small = box.small();
    if (small) {
        const std::int32_t rx1 = v1.x - v0.x, ry1 = v1.y - v0.y;
        const std::int32_t rx2 = v2.x - v0.x, ry2 = v2.y - v0.y;
        const std::int32_t area2 = rx1 * ry2 - rx2 * ry1; // |area2| < 2^29: exact
        const SmallEdges edges = makeSmallEdges(rx1, ry1, rx2, ry2, area2);
        // Micro triangles (CAD meshes at screen size): at most 4 candidate pixels in the whole
        // triangle's box (so the choice does not depend on the tile), tested one by one.
        if (box.micro()) {
            rasterizeMicro<Masked, Ops>(target, fragment, v0, v1, v2, colors, edges, area2, px0,
                                        px1, py0, py1);
            return;
        }
        shading.setGeometry(rx1, ry1, rx2, ry2, area2);
        if (clip.x1 - clip.x0 >= 8) {
            if (fragment.depthTest && fragment.depthMask && fragment.depthFunc == CompareFunc::Less)
                walkRows<!Ops, Masked, Ops>(walk, clip, edges);
            else
                walkRows<false, Masked, Ops>(walk, clip, edges);
            return;
        }
    }
    const glm::ivec2 p0 = windowPosition(v0), p1 = windowPosition(v1), p2 = windowPosition(v2);
    const Edge e0 = makeEdge(p1, p2); // weight of v0
    const Edge e1 = makeEdge(p2, p0); // weight of v1
    const Edge e2 = makeEdge(p0, p1); // weight of v2
    if (small)
        walkSmall<Masked, Ops>(walk, e0, e1, e2);
    else
        walkLarge<Masked, Ops>(walk, e0, e1, e2);
}

} // namespace

void rasterizeTriangle(const TileTarget& target, const PixelRect& clip,
                       const FragmentState& fragment, const ShadedVertex& v0,
                       const ShadedVertex& v1, const ShadedVertex& v2,
                       const TriangleColors& colors) {
    // The colour mask (4.2.2) picks the code once per triangle: all channels on reads no old
    // colour. Stencil and blending (raster/fragment_ops.h) have their own instance.
    if (fragment.fragmentOps)
        rasterizeTriangleMasked<false, true>(target, clip, fragment, v0, v1, v2, colors);
    else if (fragment.colorBits == kAllChannels)
        rasterizeTriangleMasked<false, false>(target, clip, fragment, v0, v1, v2, colors);
    else
        rasterizeTriangleMasked<true, false>(target, clip, fragment, v0, v1, v2, colors);
}

} // namespace facet
