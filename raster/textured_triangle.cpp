#include "raster/textured_triangle.h"

#include "raster/compare_func.h"
#include "raster/edge_function.h"
#include "raster/fragment_ops.h"
#include "raster/framebuffer.h"
#include "raster/plane_equation.h"
#include "raster/simd.h"
#include "raster/texture_lanes.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

namespace facet {

namespace {

// Attribute planes of a/w: [0] 1/w, [1..4] colour, [5..7] s, t, q, [8] fog coordinate.
constexpr int kPlaneCount = 9;

// Two quads side by side, 4x2 pixels aligned to (x % 4 == 0, y even): lane k is pixel
// (k % 4, k / 4) of the stamp; quad A is lanes {0, 1, 4, 5}, quad B lanes {2, 3, 6, 7}, and quad
// pixel j (x + (j & 1), y + (j >> 1)) of A is lane (j & 1) + 4 (j >> 1).
const IntLanes kLaneDx = {0, 1, 2, 3, 0, 1, 2, 3};
const IntLanes kLaneDy = {0, 0, 0, 0, 1, 1, 1, 1};
const IntLanes kLaneIndex = {0, 1, 2, 3, 4, 5, 6, 7};

// Both rows of a stamp inside the clip rectangle as one vector (no other thread's pixel read).
// Element types may differ in sign only (colour words are read as int32 lanes): memcpy.
template <typename V, typename T>
inline V loadStamp(const T* row, int stride) {
    typedef std::remove_reference_t<decltype(V{}[0])> E;
    typedef E V4 __attribute__((vector_size(16)));
    static_assert(sizeof(E) == sizeof(T));
    V4 lo, hi;
    std::memcpy(&lo, row, 16);
    std::memcpy(&hi, row + stride, 16);
    return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
}
template <typename V, typename T>
inline void storeStamp(V v, T* row, int stride) {
    static_assert(sizeof(v[0]) == sizeof(T));
    const auto lo = __builtin_shufflevector(v, v, 0, 1, 2, 3);
    const auto hi = __builtin_shufflevector(v, v, 4, 5, 6, 7);
    std::memcpy(row, &lo, 16);
    std::memcpy(row + stride, &hi, 16);
}

// Ops: the stencil and blending path (raster/fragment_ops.h), chosen per draw.
template <bool Ops>
void rasterizeVaryings(const TileTarget& target, const PixelRect& clip,
                       const FragmentState& fragment, const FragmentPipeline& pipeline,
                       const ShadedVertex& v0, const ShadedVertex& v1, const ShadedVertex& v2,
                       const TriangleColors& colors, const VertexVaryings& a0,
                       const VertexVaryings& a1, const VertexVaryings& a2) {
    // The candidate pixels and the micro-triangle rule of rasterizeTriangle().
    const TriangleCandidates box =
        triangleCandidates({v0.x, v0.y}, {v1.x, v1.y}, {v2.x, v2.y}, clip);
    if (box.empty()) return;
    const int px0 = box.x0, px1 = box.x1, py0 = box.y0, py1 = box.y1;
    const bool micro = box.micro();

    // The edges, fill rule and planes of rasterizeTriangle() (raster/edge_function.h,
    // raster/plane_equation.h), so a triangle covers the same pixels with the same depth textured
    // or not; test_texture's coverage test pins the two paths together.
    const glm::ivec2 p0 = windowPosition(v0), p1 = windowPosition(v1), p2 = windowPosition(v2);
    const Edge e0 = makeEdge(p1, p2), e1 = makeEdge(p2, p0), e2 = makeEdge(p0, p1);
    const std::int64_t area2 = twiceSignedArea(p0, p1, p2);
    const PlaneGeometry setup =
        planeGeometry(v1.x - v0.x, v1.y - v0.y, v2.x - v0.x, v2.y - v0.y, area2);
    const Plane pz = setup.plane(v0.z, v1.z, v2.z);
    const float invArea = 1.0f / float(area2);
    const std::int64_t bias1 = fillRuleBias(e1.a, e1.b), bias2 = fillRuleBias(e2.a, e2.b);

    const glm::vec4 &c0 = *colors.c[0], &c1 = *colors.c[1], &c2 = *colors.c[2];
    const bool uniformColor = colors.flat || (c0 == c1 && c1 == c2);
    const glm::vec4 flatColor = colors.flat ? *colors.c[colors.provoking] : c0;
    const bool texturing = pipeline.texturing;
    const TextureLevel* base = texturing ? &pipeline.texture->levels[0] : nullptr;

    // The attribute planes, built at the first stamp with a visible pixel (hidden triangles, such
    // as a sphere's back half drawn after its front, never build them). One lane per plane: each
    // lane does exactly PlaneGeometry::plane()'s arithmetic.
    bool havePlanes = false;
    Plane planes[kPlaneCount] = {}; // zero only to keep the compiler sure of it
    auto buildPlanes = [&] {
        havePlanes = true;
        const VertexVaryings* va[3] = {&a0, &a1, &a2};
        const ShadedVertex* v[3] = {&v0, &v1, &v2};
        FloatLanes value[3];
        for (int k = 0; k < 3; ++k) {
            const glm::vec4& c = *colors.c[k];
            value[k] =
                FloatLanes{1.0f, c.r, c.g, c.b, c.a, va[k]->s, va[k]->t, va[k]->q} * v[k]->invW;
        }
        const FloatLanes d1 = value[1] - value[0], d2 = value[2] - value[0];
        const FloatLanes ax = (d1 * setup.dy2 - d2 * setup.dy1) * setup.invDet;
        const FloatLanes ay = (d2 * setup.dx1 - d1 * setup.dx2) * setup.invDet;
        for (int k = 0; k < 8; ++k) planes[k] = Plane{value[0][k], ax[k], ay[k]};
        planes[8] = setup.plane(a0.fog * v0.invW, a1.fog * v1.invW, a2.fog * v2.invW);
    };
    // Plane values at the stamp's pixel centres, in the scalar order (a0 + ay fy) + ax fx.
    auto at = [](const Plane& p, FloatLanes fx, FloatLanes fy) __attribute__((always_inline)) {
        return (p.a0 + p.ay * fy) + p.ax * fx;
    };

    // Exact 64-bit edge values: E at the stamp's first pixel centre plus the lane offsets
    // (a dx + b dy) * 256, which are exact integers too.
    const Edge* edges[3] = {&e0, &e1, &e2};
    const FloatLanes laneFx =
        __builtin_convertvector(kLaneDx & 1, FloatLanes) * float(kSubpixelOne);
    const FloatLanes laneFy = __builtin_convertvector(kLaneDy, FloatLanes) * float(kSubpixelOne);
    const int stride = target.stride;
    const CompareFunc depthFunc = fragment.depthFunc;
    const std::uint32_t colorBits = fragment.colorBits; // 4.2.2
    const TextureFormat format = texturing ? pipeline.texture->format : TextureFormat::Rgba;

    // Texturing (3.8), then fog (3.10), then quantisation of the fragments of `mask`.
    auto finishLanes = [&](ColorLanes color, FloatLanes s, FloatLanes t, FloatLanes lambda,
                           FloatLanes fogCoordinate, IntLanes mask) __attribute__((always_inline)) {
        if (texturing) {
            const TexelLanes texel =
                sampleTextureLanes(pipeline.levels, format, pipeline.sampler, s, t, lambda, mask);
            color =
                textureEnvironmentLanes(pipeline.envMode, format, color, texel, pipeline.envColor);
        }
        if (pipeline.fog) {
            // The factor per fragment (fogFactor() is scalar).
            FloatLanes factor = {};
            for (int k = 0; k < kLanes; ++k)
                if (mask[k]) factor[k] = fogFactor(pipeline.fogState, fogCoordinate[k]);
            const glm::vec4& fc = pipeline.fogState.color;
            const FloatLanes keep = 1.0f - factor;
            color = {factor * color.r + keep * fc.r, factor * color.g + keep * fc.g,
                     factor * color.b + keep * fc.b, color.a};
        }
        return packRgba8Lanes(color);
    };
    // Visible textured fragments waiting for a full vector: their inputs of finishLanes() and
    // where their colour goes. A pixel is in the queue at most once per triangle, so writing it
    // later in the same call gives the same framebuffer.
    struct FragmentQueue {
        float s[2 * kLanes], t[2 * kLanes], lambda[2 * kLanes], fog[2 * kLanes];
        float r[2 * kLanes], g[2 * kLanes], b[2 * kLanes], a[2 * kLanes];
        std::uint32_t* out[2 * kLanes];
        int count;
    };
    FragmentQueue queue;
    queue.count = 0;
    bool queueCleared = false;
    auto lanesOf = [](const float* v) {
        FloatLanes r;
        std::memcpy(&r, v, sizeof r);
        return r;
    };
    // Finishes the first min(count, 8) queued fragments.
    auto flushQueue = [&]() {
        if (!queueCleared) { // lanes past count are read, never used: give them a value
            queueCleared = true;
            const FragmentQueue empty = {};
            std::memcpy(queue.s + queue.count, empty.s, sizeof(float) * (2 * kLanes - queue.count));
            std::memcpy(queue.t + queue.count, empty.t, sizeof(float) * (2 * kLanes - queue.count));
            std::memcpy(queue.lambda + queue.count, empty.lambda,
                        sizeof(float) * (2 * kLanes - queue.count));
            std::memcpy(queue.fog + queue.count, empty.fog,
                        sizeof(float) * (2 * kLanes - queue.count));
            std::memcpy(queue.r + queue.count, empty.r, sizeof(float) * (2 * kLanes - queue.count));
            std::memcpy(queue.g + queue.count, empty.g, sizeof(float) * (2 * kLanes - queue.count));
            std::memcpy(queue.b + queue.count, empty.b, sizeof(float) * (2 * kLanes - queue.count));
            std::memcpy(queue.a + queue.count, empty.a, sizeof(float) * (2 * kLanes - queue.count));
        }
        const int n = std::min(queue.count, kLanes);
        const IntLanes mask = kLaneIndex < n;
        const IntLanes out = finishLanes(
            {lanesOf(queue.r), lanesOf(queue.g), lanesOf(queue.b), lanesOf(queue.a)},
            lanesOf(queue.s), lanesOf(queue.t), lanesOf(queue.lambda), lanesOf(queue.fog), mask);
        if (Ops)
            for (int k = 0; k < n; ++k)
                *queue.out[k] = fragmentColorPixel(fragment, std::uint32_t(out[k]), *queue.out[k]);
        else if (colorBits == kAllChannels)
            for (int k = 0; k < n; ++k) *queue.out[k] = std::uint32_t(out[k]);
        else // the colour mask (4.2.2), read at the write: the queue holds fragments only
            for (int k = 0; k < n; ++k)
                *queue.out[k] = maskedColor(std::uint32_t(out[k]), *queue.out[k], colorBits);
        // Move the rest (at most 7) to the front.
        const int rest = queue.count - n;
        for (int k = 0; k < rest; ++k) {
            queue.s[k] = queue.s[n + k];
            queue.t[k] = queue.t[n + k];
            queue.lambda[k] = queue.lambda[n + k];
            queue.fog[k] = queue.fog[n + k];
            queue.r[k] = queue.r[n + k];
            queue.g[k] = queue.g[n + k];
            queue.b[k] = queue.b[n + k];
            queue.a[k] = queue.a[n + k];
            queue.out[k] = queue.out[n + k];
        }
        queue.count = rest;
    };

    // One stamp with coverage `mask` (rows sy, sy + 1; fy their offsets); b1, b2 are the micro
    // triangles' barycentrics of v1 and v2 (E / 2A from the unbiased exact edge values).
    auto shadeStamp = [&](int sx, int sy, FloatLanes fy, bool rowsInClip, IntLanes mask,
                          FloatLanes b1, FloatLanes b2) __attribute__((always_inline)) {
        const bool inClip = rowsInClip && sx >= clip.x0 && sx + 3 < clip.x1;
        const std::size_t offset = std::size_t(sy) * stride + sx;
        // fx per quad from its own exact integer offset, as the quads compute it.
        const std::int64_t cx = std::int64_t(sx) * kSubpixelOne + kPixelCentre;
        const float fxA = float(cx - v0.x), fxB = float(cx + 2 * kSubpixelOne - v0.x);
        const FloatLanes fx =
            (laneFx + FloatLanes{fxA, fxA, fxB, fxB, fxA, fxA, fxB, fxB}) * (1.0f / kSubpixelOne);
        // Depth first (no alpha test: GL's result, and hidden stamps skip texturing); with Ops the
        // stencil test before it (4.1.5).
        if constexpr (Ops) {
            FloatLanes z = {}, stored = {};
            IntLanes stencil = {};
            float* depthRow = target.depth + offset;
            std::uint8_t* stencilRow = target.stencil + offset;
            const bool depthTest = fragment.depthTest, stencilTest = fragment.stencil.enabled;
            if (depthTest)
                z = micro ? v0.z + b1 * (v1.z - v0.z) + b2 * (v2.z - v0.z) : at(pz, fx, fy);
            if (inClip) {
                if (depthTest) stored = loadStamp<FloatLanes>(depthRow, stride);
                if (stencilTest)
                    stencil = __builtin_shufflevector(loadStencilBytes4(stencilRow),
                                                      loadStencilBytes4(stencilRow + stride), 0, 1,
                                                      2, 3, 4, 5, 6, 7);
            } else {
                for (int k = 0; k < kLanes; ++k)
                    if (mask[k]) {
                        const int i = (k >> 2) * stride + (k & 3);
                        if (depthTest) stored[k] = depthRow[i];
                        if (stencilTest) stencil[k] = stencilRow[i];
                    }
            }
            const IntLanes covered = mask;
            mask = fragmentTestLanes(fragment, mask, z, stored, stencil);
            const bool depthWrite = depthTest && fragment.depthMask;
            if (inClip) {
                if (depthWrite) storeStamp(stored, depthRow, stride);
                if (stencilTest) {
                    storeStencilBytes4(__builtin_shufflevector(stencil, stencil, 0, 1, 2, 3),
                                       stencilRow);
                    storeStencilBytes4(__builtin_shufflevector(stencil, stencil, 4, 5, 6, 7),
                                       stencilRow + stride);
                }
            } else {
                for (int k = 0; k < kLanes; ++k)
                    if (covered[k]) {
                        const int i = (k >> 2) * stride + (k & 3);
                        if (depthWrite) depthRow[i] = stored[k];
                        if (stencilTest) stencilRow[i] = std::uint8_t(stencil[k]);
                    }
            }
            if (!anyLane(mask) || colorBits == 0) return;
        } else if (fragment.depthTest) {
            const FloatLanes z =
                micro ? v0.z + b1 * (v1.z - v0.z) + b2 * (v2.z - v0.z) : at(pz, fx, fy);
            float* depthRow = target.depth + offset;
            FloatLanes stored = {};
            if (inClip) {
                stored = loadStamp<FloatLanes>(depthRow, stride);
            } else {
                for (int k = 0; k < kLanes; ++k)
                    if (mask[k]) stored[k] = depthRow[(k >> 2) * stride + (k & 3)];
            }
            mask &= compareFunc(depthFunc, z, stored, IntLanes{}, IntLanes{} - 1);
            if (!anyLane(mask)) return;
            if (fragment.depthMask) {
                if (inClip) {
                    storeStamp(mask ? z : stored, depthRow, stride);
                } else {
                    for (int k = 0; k < kLanes; ++k)
                        if (mask[k]) depthRow[(k >> 2) * stride + (k & 3)] = z[k];
                }
            }
        }
        if (!havePlanes) buildPlanes();
        // Perspective-correct attributes at the eight centres (helpers included for the
        // texture coordinates' differences).
        const FloatLanes w = 1.0f / at(planes[0], fx, fy);
        ColorLanes color;
        if (uniformColor) {
            color = {FloatLanes{} + flatColor.r, FloatLanes{} + flatColor.g,
                     FloatLanes{} + flatColor.b, FloatLanes{} + flatColor.a};
        } else {
            auto clamp01 = [](FloatLanes v) {
                v = v > 0.0f ? v : 0.0f;
                return v < 1.0f ? v : 1.0f;
            };
            color = {clamp01(at(planes[1], fx, fy) * w), clamp01(at(planes[2], fx, fy) * w),
                     clamp01(at(planes[3], fx, fy) * w), clamp01(at(planes[4], fx, fy) * w)};
        }
        const FloatLanes fogCoordinate = pipeline.fog ? at(planes[8], fx, fy) * w : FloatLanes{};
        std::uint32_t* colorRow = target.color + offset;
        if (!texturing) {
            IntLanes out =
                finishLanes(color, FloatLanes{}, FloatLanes{}, FloatLanes{}, fogCoordinate, mask);
            if (inClip) {
                const IntLanes old = loadStamp<IntLanes>(colorRow, stride);
                if (Ops)
                    out = fragmentColorLanes(fragment, out, old);
                else if (colorBits != kAllChannels)
                    out = maskedColorLanes(out, old, colorBits);
                storeStamp(mask ? out : old, colorRow, stride);
            } else {
                for (int k = 0; k < kLanes; ++k)
                    if (mask[k]) {
                        std::uint32_t& c = colorRow[(k >> 2) * stride + (k & 3)];
                        c = Ops ? fragmentColorPixel(fragment, std::uint32_t(out[k]), c)
                                : maskedColor(std::uint32_t(out[k]), c, colorBits);
                    }
            }
            return;
        }
        // (s/w) / (q/w) = s/q: w cancels, one division for the projective divide.
        const FloatLanes invQ = 1.0f / at(planes[7], fx, fy);
        const FloatLanes s = at(planes[5], fx, fy) * invQ;
        const FloatLanes t = at(planes[6], fx, fy) * invQ;
        // Per quad, from its upper-left pixel (quad pixel 2: x even, y odd):
        // ds/dx = s(3) - s(2), ds/dy = s(2) - s(0), broadcast to the quad's lanes.
        const FloatLanes s3 = __builtin_shufflevector(s, s, 5, 5, 7, 7, 5, 5, 7, 7);
        const FloatLanes s2 = __builtin_shufflevector(s, s, 4, 4, 6, 6, 4, 4, 6, 6);
        const FloatLanes s0 = __builtin_shufflevector(s, s, 0, 0, 2, 2, 0, 0, 2, 2);
        const FloatLanes t3 = __builtin_shufflevector(t, t, 5, 5, 7, 7, 5, 5, 7, 7);
        const FloatLanes t2 = __builtin_shufflevector(t, t, 4, 4, 6, 6, 4, 4, 6, 6);
        const FloatLanes t0 = __builtin_shufflevector(t, t, 0, 0, 2, 2, 0, 0, 2, 2);
        const FloatLanes lambda = textureLambdaLanes(*base, s3 - s2, t3 - t2, s2 - s0, t2 - t0);
        // Sampling is per fragment once lambda is known: queue the stamp's visible fragments
        // and sample full vectors of them (a small triangle's stamps have 3 of 8 on average).
        for (int k = 0; k < kLanes; ++k) {
            if (!mask[k]) continue;
            const int i = queue.count++;
            queue.s[i] = s[k];
            queue.t[i] = t[k];
            queue.lambda[i] = lambda[k];
            queue.r[i] = color.r[k];
            queue.g[i] = color.g[k];
            queue.b[i] = color.b[k];
            queue.a[i] = color.a[k];
            queue.fog[i] = fogCoordinate[k];
            queue.out[i] = colorRow + (k >> 2) * stride + (k & 3);
        }
        if (queue.count >= kLanes) flushQueue();
    };

    // The rows of stamps; x and y masks only where a stamp sticks out of [px0, px1] x [py0, py1]
    // (lanes outside the vertex box are outside every triangle anyway, but not outside the clip).
    const bool small = box.small();
    const int sx0 = px0 & ~3;
    if (small) {
        // Exact 32-bit edge values relative to v0, as triangle_raster.cpp's small walkers: the
        // same integers as the 64-bit ones (an edge function does not depend on the origin).
        // |a|, |b| <= 2^14 and lanes lie at most 4 pixels outside a box of 64: |E| < 2^31.
        std::int32_t ea[3], eb[3], ec[3];
        IntLanes laneStep[3];
        for (int k = 0; k < 3; ++k) {
            ea[k] = std::int32_t(edges[k]->a);
            eb[k] = std::int32_t(edges[k]->b);
            ec[k] = std::int32_t(edges[k]->a * v0.x + edges[k]->b * v0.y + edges[k]->c);
            laneStep[k] = kLaneDx * (ea[k] * kSubpixelOne) + kLaneDy * (eb[k] * kSubpixelOne);
        }
        const std::int32_t ox0 = sx0 * kSubpixelOne + kPixelCentre - v0.x;
        for (int sy = py0 & ~1; sy <= py1; sy += 2) {
            const std::int32_t oy = sy * kSubpixelOne + kPixelCentre - v0.y;
            IntLanes rowMask = IntLanes{} - 1;
            if (sy < py0 || sy + 1 > py1) {
                const IntLanes y = kLaneDy + sy;
                rowMask = (y >= py0) & (y <= py1);
            }
            const bool rowsInClip = sy >= clip.y0 && sy + 1 < clip.y1;
            const FloatLanes fy = (laneFy + float(oy)) * (1.0f / kSubpixelOne);
            IntLanes w0 = (ea[0] * ox0 + eb[0] * oy + ec[0]) + laneStep[0];
            IntLanes w1 = (ea[1] * ox0 + eb[1] * oy + ec[1]) + laneStep[1];
            IntLanes w2 = (ea[2] * ox0 + eb[2] * oy + ec[2]) + laneStep[2];
            for (int sx = sx0; sx <= px1; sx += 4) {
                IntLanes mask = ((w0 | w1 | w2) >= 0) & rowMask;
                const IntLanes edge1 = w1, edge2 = w2;
                w0 += ea[0] * 4 * kSubpixelOne;
                w1 += ea[1] * 4 * kSubpixelOne;
                w2 += ea[2] * 4 * kSubpixelOne;
                if (sx < px0 || sx + 3 > px1) {
                    const IntLanes x = kLaneDx + sx;
                    mask &= (x >= px0) & (x <= px1);
                }
                if (!anyLane(mask)) continue;
                FloatLanes b1 = {}, b2 = {};
                if (micro) {
                    b1 = __builtin_convertvector(edge1 + std::int32_t(bias1), FloatLanes) * invArea;
                    b2 = __builtin_convertvector(edge2 + std::int32_t(bias2), FloatLanes) * invArea;
                }
                shadeStamp(sx, sy, fy, rowsInClip, mask, b1, b2);
            }
        }
        if (queue.count > 0) flushQueue();
        return;
    }
    Int64Lanes laneEdge[3];
    for (int k = 0; k < 3; ++k)
        laneEdge[k] = __builtin_convertvector(kLaneDx, Int64Lanes) * (edges[k]->a * kSubpixelOne) +
                      __builtin_convertvector(kLaneDy, Int64Lanes) * (edges[k]->b * kSubpixelOne);
    // Large triangles: exact 64-bit edge values, E at the stamp's first pixel centre plus the
    // lane offsets.
    for (int sy = py0 & ~1; sy <= py1; sy += 2) {
        const std::int64_t cy = std::int64_t(sy) * kSubpixelOne + kPixelCentre;
        const IntLanes y = kLaneDy + sy;
        const IntLanes yMask = (y >= py0) & (y <= py1);
        const bool rowsInClip = sy >= clip.y0 && sy + 1 < clip.y1;
        // fy = (y * 256 + 128 - y0) / 256 from the exact integers, as the per-quad walk computes
        // it: the lane offset adds an exact small integer.
        const FloatLanes fy = (laneFy + float(cy - v0.y)) * (1.0f / kSubpixelOne);
        for (int sx = sx0; sx <= px1; sx += 4) {
            const std::int64_t cx = std::int64_t(sx) * kSubpixelOne + kPixelCentre;
            const Int64Lanes w0 = (e0.a * cx + e0.b * cy + e0.c) + laneEdge[0];
            const Int64Lanes w1 = (e1.a * cx + e1.b * cy + e1.c) + laneEdge[1];
            const Int64Lanes w2 = (e2.a * cx + e2.b * cy + e2.c) + laneEdge[2];
            const IntLanes x = kLaneDx + sx;
            const IntLanes mask = __builtin_convertvector((w0 | w1 | w2) >= 0, IntLanes) & yMask &
                                  (x >= px0) & (x <= px1);
            if (!anyLane(mask)) continue;
            // A large triangle is never micro.
            shadeStamp(sx, sy, fy, rowsInClip, mask, FloatLanes{}, FloatLanes{});
        }
    }
    if (queue.count > 0) flushQueue();
}

} // namespace

void rasterizeTriangleVaryings(const TileTarget& target, const PixelRect& clip,
                               const FragmentState& fragment, const FragmentPipeline& pipeline,
                               const ShadedVertex& v0, const ShadedVertex& v1,
                               const ShadedVertex& v2, const TriangleColors& colors,
                               const VertexVaryings& a0, const VertexVaryings& a1,
                               const VertexVaryings& a2) {
    if (fragment.fragmentOps)
        rasterizeVaryings<true>(target, clip, fragment, pipeline, v0, v1, v2, colors, a0, a1, a2);
    else
        rasterizeVaryings<false>(target, clip, fragment, pipeline, v0, v1, v2, colors, a0, a1, a2);
}

} // namespace facet
