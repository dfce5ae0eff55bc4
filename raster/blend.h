// raster/blend.h: blending (OpenGL 2.1, 4.1.8, with GL 1.4's constant colour factors and
// blend equations) of RGBA8 colours, for one pixel or for SIMD lanes, shared by every
// rasteriser through raster/fragment_ops.h.
//
// Contract
// - Blending works on the RGBA8 bytes (packRgba8, raster/framebuffer.h) of the source fragment
//   and of the framebuffer, as llvmpipe blends unorm8 render targets (lp_bld_blend.c), so the
//   bytes agree with the reference:
//   - a factor is a byte: 1 - x is 255 - x, SRC_ALPHA_SATURATE is min(As, 255 - Ad) for RGB and
//     255 for alpha, the constant colour is glBlendColor quantised (BlendSetup::constant);
//   - each term is a product x * f = (t + (t >> 8) + 128) >> 8 with t = x * f (lp_build_mul_norm:
//     x * f / 255 rounded, except a few products just above a half; exact for f = 0 and 255),
//     source and destination terms separately, then Add, Subtract or ReverseSubtract saturate
//     to [0, 255] (SRC_ALPHA / ONE_MINUS_SRC_ALPHA too: measured against the reference, these
//     bytes agree where an interpolation would not);
//   - Min and Max ignore the factors (GL 1.4).
// - blendPixel() and blendLanes() give the same bytes; the lane form works on int32 lanes of
//   packed words (raster/simd.h).
// - Pure functions: usable from any thread.
#pragma once

#include "raster/framebuffer.h"
#include "raster/state.h"

#include <cstdint>

namespace facet {

// A draw's blending state as the rasterisers read it.
struct BlendSetup {
    bool enabled = false;
    BlendFactor src = BlendFactor::One;
    BlendFactor dst = BlendFactor::Zero;
    BlendEquation equation = BlendEquation::Add;
    std::uint32_t constant = 0; // packRgba8(Blend::color)
};

inline BlendSetup prepareBlend(const Blend& b) {
    BlendSetup s;
    s.enabled = b.enabled;
    s.src = b.src;
    s.dst = b.dst;
    s.equation = b.equation;
    s.constant = packRgba8(b.color);
    return s;
}

namespace blend_detail {

// T is int or an int32 lane vector; every operation below is element-wise for both.
template <typename T>
inline T channel(T word, int c) {
    return (word >> (8 * c)) & 0xff;
}
template <typename T>
inline T minOf(T a, T b) {
    return a < b ? a : b;
}
template <typename T>
inline T maxOf(T a, T b) {
    return a > b ? a : b;
}
// x * f / 255 as llvmpipe's lp_build_mul_norm.
template <typename T>
inline T mulNorm(T x, T f) {
    const T t = x * f;
    return (t + (t >> 8) + 128) >> 8;
}

// The factor of channel c (3 = alpha) given the four channels' source and destination bytes.
template <typename T>
inline T factor(BlendFactor f, int c, T s, T sa, T d, T da, std::uint32_t constant) {
    const std::int32_t kc = std::int32_t((constant >> (8 * c)) & 0xff);
    const std::int32_t ka = std::int32_t(constant >> 24);
    switch (f) {
    case BlendFactor::Zero:
        return T{} + 0;
    case BlendFactor::One:
        return T{} + 255;
    case BlendFactor::SrcColor:
        return s;
    case BlendFactor::OneMinusSrcColor:
        return 255 - s;
    case BlendFactor::DstColor:
        return d;
    case BlendFactor::OneMinusDstColor:
        return 255 - d;
    case BlendFactor::SrcAlpha:
        return sa;
    case BlendFactor::OneMinusSrcAlpha:
        return 255 - sa;
    case BlendFactor::DstAlpha:
        return da;
    case BlendFactor::OneMinusDstAlpha:
        return 255 - da;
    case BlendFactor::SrcAlphaSaturate:
        return c == 3 ? T{} + 255 : minOf(sa, 255 - da);
    case BlendFactor::ConstantColor:
        return T{} + kc;
    case BlendFactor::OneMinusConstantColor:
        return T{} + (255 - kc);
    case BlendFactor::ConstantAlpha:
        return T{} + ka;
    case BlendFactor::OneMinusConstantAlpha:
        return T{} + (255 - ka);
    }
    return T{} + 0;
}

template <typename T>
inline T blendWords(const BlendSetup& b, T src, T dst) {
    const T sa = channel(src, 3), da = channel(dst, 3);
    T out = T{} + 0;
    for (int c = 0; c < 4; ++c) {
        const T s = channel(src, c), d = channel(dst, c);
        T r;
        if (b.equation == BlendEquation::Min) {
            r = minOf(s, d);
        } else if (b.equation == BlendEquation::Max) {
            r = maxOf(s, d);
        } else {
            const T ts = mulNorm(s, factor(b.src, c, s, sa, d, da, b.constant));
            const T td = mulNorm(d, factor(b.dst, c, s, sa, d, da, b.constant));
            if (b.equation == BlendEquation::Add)
                r = minOf(ts + td, T{} + 255);
            else if (b.equation == BlendEquation::Subtract)
                r = maxOf(ts - td, T{} + 0);
            else
                r = maxOf(td - ts, T{} + 0);
        }
        out |= r << (8 * c);
    }
    return out;
}

} // namespace blend_detail

inline std::uint32_t blendPixel(const BlendSetup& b, std::uint32_t src, std::uint32_t dst) {
    return static_cast<std::uint32_t>(blend_detail::blendWords<std::int64_t>(
        b, static_cast<std::int64_t>(src), static_cast<std::int64_t>(dst)));
}

template <typename I>
inline I blendLanes(const BlendSetup& b, I src, I dst) {
    return blend_detail::blendWords<I>(b, src, dst);
}

} // namespace facet
