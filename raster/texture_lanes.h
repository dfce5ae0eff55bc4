// raster/texture_lanes.h: texture sampling, the texture environment and colour quantisation for 8
// fragments at once (OpenGL 2.1, 3.8.8-3.8.13, 2.14.9), for the textured triangle path.
//
// Contract
// - Every lane computes exactly, bit for bit, what the scalar functions of raster/texture.h
//   compute for that fragment: textureLambdaLanes() = textureLambda(), sampleTextureLanes() =
//   sampleTexture(), textureEnvironmentLanes() = textureEnvironment(), packRgba8Lanes() =
//   packRgba8() (same IEEE operations in the same order, the same selections; no FMA, no
//   approximate reciprocals). tests/raster/test_texture_lanes.cpp pins that.
// - A LevelTable is the mip chain of one complete Texture as plain arrays (built once per draw by
//   makeLevelTable(); it points into the Texture, which must outlive it and stay unchanged).
// - `active` masks (all bits set = fragment to sample): inactive lanes read texel 0 of level 0 and
//   their results are meaningless; active lanes with non-finite coordinates read a texel inside
//   the level instead of out of bounds.
// - Inline functions only (vector returns through calls would depend on the target's ABI).
#pragma once

#include "raster/simd.h"
#include "raster/texture.h"

#include <bit>
#include <cstdint>
#include <cstring>

namespace facet {

static_assert(std::endian::native == std::endian::little, "texels are read as little-endian words");

constexpr int kMaxTextureLevels = 32; // a chain of int-sized levels has at most 32

struct LevelTable {
    const glm::u8vec4* texels[kMaxTextureLevels] = {};
    std::int32_t width[kMaxTextureLevels] = {};
    std::int32_t height[kMaxTextureLevels] = {};
    // Address of level l's texels minus level 0's, in bytes (integers, not pointer arithmetic):
    // lanes of different levels gather from level 0's address plus this.
    std::int64_t byteOffset[kMaxTextureLevels] = {};
    int last = 0; // index of the last level
};

inline LevelTable makeLevelTable(const Texture& texture) {
    LevelTable table;
    const int count = std::min<int>(kMaxTextureLevels, static_cast<int>(texture.levels.size()));
    for (int l = 0; l < count; ++l) {
        const TextureLevel& level = texture.levels[static_cast<std::size_t>(l)];
        table.texels[l] = level.texels.data();
        table.width[l] = level.width;
        table.height[l] = level.height;
        table.byteOffset[l] = std::int64_t(reinterpret_cast<std::intptr_t>(table.texels[l]) -
                                           reinterpret_cast<std::intptr_t>(table.texels[0]));
    }
    table.last = count - 1;
    return table;
}

// textureLambda() per lane (3.8.8), from the derivatives of s and t.
[[gnu::always_inline]] inline FloatLanes textureLambdaLanes(const TextureLevel& base,
                                                            FloatLanes dsdx, FloatLanes dtdx,
                                                            FloatLanes dsdy, FloatLanes dtdy) {
    const float w = float(base.width), h = float(base.height);
    const FloatLanes dudx = dsdx * w, dvdx = dtdx * h;
    const FloatLanes dudy = dsdy * w, dvdy = dtdy * h;
    const FloatLanes lengthX = dudx * dudx + dvdx * dvdx, lengthY = dudy * dudy + dvdy * dvdy;
    const FloatLanes rho2 = lengthX < lengthY ? lengthY : lengthX; // std::max's selection
    FloatLanes lambda = 0.5f * log2Lanes(rho2);
    lambda = rho2 < 3.0e38f ? lambda : 1000.0f;
    return rho2 > 0.0f ? lambda : -1000.0f;
}

// One texel channel per vector: what glm::vec4(texel) * (1 / 255) gives per component.
struct TexelLanes {
    FloatLanes r, g, b, a;
};

namespace texture_lanes_detail {

// Index arithmetic that wraps: lanes with non-finite coordinates (or not selected by a
// following select) may hold INT_MIN, and signed overflow there would be undefined.
typedef std::uint32_t UintLanes __attribute__((vector_size(32)));
inline IntLanes addLanes(IntLanes a, IntLanes b) {
    return reinterpret_cast<IntLanes>(reinterpret_cast<UintLanes>(a) +
                                      reinterpret_cast<UintLanes>(b));
}
inline IntLanes subLanes(IntLanes a, IntLanes b) {
    return reinterpret_cast<IntLanes>(reinterpret_cast<UintLanes>(a) -
                                      reinterpret_cast<UintLanes>(b));
}
inline IntLanes mulLanes(IntLanes a, IntLanes b) {
    return reinterpret_cast<IntLanes>(reinterpret_cast<UintLanes>(a) *
                                      reinterpret_cast<UintLanes>(b));
}

inline FloatLanes clampLanes(FloatLanes v, FloatLanes lo,
                             FloatLanes hi) { // std::clamp's selections
    v = v < lo ? lo : v;
    return hi < v ? hi : v;
}
inline IntLanes clampLanes(IntLanes v, IntLanes lo, IntLanes hi) {
    v = v < lo ? lo : v;
    return hi < v ? hi : v;
}
inline IntLanes floorToIntLanes(FloatLanes x) {
    x = clampLanes(x, FloatLanes{} - 1.0e9f, FloatLanes{} + 1.0e9f);
    return __builtin_convertvector(floorLanes(x), IntLanes);
}
// wrapCoordinate() of raster/texture.cpp.
[[gnu::always_inline]] inline FloatLanes wrapLanes(TextureWrap wrap, FloatLanes s,
                                                   FloatLanes size) {
    switch (wrap) {
    case TextureWrap::Repeat:
        return (s - floorLanes(s)) * size;
    case TextureWrap::ClampToEdge: {
        const FloatLanes half = 0.5f / size;
        return clampLanes(s, half, 1.0f - half) * size;
    }
    case TextureWrap::Clamp:
        return clampLanes(s, FloatLanes{}, FloatLanes{} + 1.0f) * size;
    }
    return s * size;
}
[[gnu::always_inline]] inline IntLanes nearestIndexLanes(TextureWrap wrap, FloatLanes u,
                                                         IntLanes size) {
    IntLanes i = floorToIntLanes(u);
    if (wrap == TextureWrap::Repeat) i = i >= size ? subLanes(i, size) : i;
    return clampLanes(i, IntLanes{}, size - 1);
}
[[gnu::always_inline]] inline void linearIndexLanes(TextureWrap wrap, FloatLanes u, IntLanes size,
                                                    IntLanes& i0, IntLanes& i1, FloatLanes& alpha) {
    const FloatLanes shifted = u - 0.5f;
    const IntLanes i = floorToIntLanes(shifted);
    alpha = shifted - __builtin_convertvector(i, FloatLanes);
    i0 = i;
    i1 = addLanes(i, IntLanes{} + 1);
    switch (wrap) {
    case TextureWrap::Repeat:
        i0 = i0 < 0 ? addLanes(i0, size) : i0;
        i0 = i0 >= size ? subLanes(i0, size) : i0;
        i1 = i1 >= size ? subLanes(i1, size) : i1;
        break;
    case TextureWrap::ClampToEdge:
        i0 = clampLanes(i0, IntLanes{}, size - 1);
        i1 = clampLanes(i1, IntLanes{}, size - 1);
        break;
    case TextureWrap::Clamp:
        break;
    }
}
[[gnu::always_inline]] inline TexelLanes unpackTexels(IntLanes texel) {
    const float k = 1.0f / 255.0f;
    return {__builtin_convertvector(texel & 0xff, FloatLanes) * k,
            __builtin_convertvector((texel >> 8) & 0xff, FloatLanes) * k,
            __builtin_convertvector((texel >> 16) & 0xff, FloatLanes) * k,
            __builtin_convertvector((texel >> 24) & 0xff, FloatLanes) * k};
}
// The level of each lane: its size, and where its texels are.
struct LevelLanes {
    IntLanes width, height;
    Int64Lanes byteOffset;      // from level 0's texels, where levels differ between lanes
    const glm::u8vec4* uniform; // the one level's texels when every lane has the same level
};
[[gnu::always_inline]] inline LevelLanes levelLanes(const LevelTable& table, IntLanes level) {
    const int first = level[0];
    if (!anyLane(level != first))
        return {IntLanes{} + table.width[first], IntLanes{} + table.height[first], Int64Lanes{},
                table.texels[first]};
    LevelLanes r;
    r.uniform = nullptr;
    for (int k = 0; k < kLanes; ++k) {
        r.width[k] = table.width[level[k]];
        r.height[k] = table.height[level[k]];
        r.byteOffset[k] = table.byteOffset[level[k]];
    }
    return r;
}
// Texel `index` of each lane's level, as a little-endian RGBA word.
[[gnu::always_inline]] inline IntLanes gatherTexels(const LevelTable& table,
                                                    const LevelLanes& level, IntLanes index) {
#if defined(__AVX2__)
    if (level.uniform)
        return reinterpret_cast<IntLanes>(_mm256_i32gather_epi32(
            reinterpret_cast<const int*>(level.uniform), reinterpret_cast<__m256i>(index), 4));
    const Int64Lanes bytes = level.byteOffset + __builtin_convertvector(index, Int64Lanes) * 4;
    const int* base = reinterpret_cast<const int*>(table.texels[0]);
#if defined(__AVX512F__)
    // The masked form: GCC 12's unmasked one reads an uninitialised source (-Wmaybe-uninitialized).
    return reinterpret_cast<IntLanes>(_mm512_mask_i64gather_epi32(
        _mm256_setzero_si256(), __mmask8(0xff), reinterpret_cast<__m512i>(bytes), base, 1));
#else
    typedef std::int64_t Int64x4 __attribute__((vector_size(32)));
    const Int64x4 lo = __builtin_shufflevector(bytes, bytes, 0, 1, 2, 3);
    const Int64x4 hi = __builtin_shufflevector(bytes, bytes, 4, 5, 6, 7);
    const Int4 a =
        reinterpret_cast<Int4>(_mm256_i64gather_epi32(base, reinterpret_cast<__m256i>(lo), 1));
    const Int4 b =
        reinterpret_cast<Int4>(_mm256_i64gather_epi32(base, reinterpret_cast<__m256i>(hi), 1));
    return __builtin_shufflevector(a, b, 0, 1, 2, 3, 4, 5, 6, 7);
#endif
#else
    IntLanes r;
    for (int k = 0; k < kLanes; ++k) {
        const auto* texels =
            reinterpret_cast<const unsigned char*>(table.texels[0]) + level.byteOffset[k];
        if (level.uniform) texels = reinterpret_cast<const unsigned char*>(level.uniform);
        std::memcpy(&r[k], texels + std::size_t(index[k]) * 4, 4);
    }
    return r;
#endif
}

// Nearest (eq. 3.25) on level `level` of each lane.
[[gnu::always_inline]] inline TexelLanes nearestLanes(const LevelTable& table,
                                                      const TextureSampler& sampler, IntLanes level,
                                                      FloatLanes s, FloatLanes t) {
    const LevelLanes lanes = levelLanes(table, level);
    const IntLanes w = lanes.width, h = lanes.height;
    const IntLanes i = nearestIndexLanes(
        sampler.wrapS, wrapLanes(sampler.wrapS, s, __builtin_convertvector(w, FloatLanes)), w);
    const IntLanes j = nearestIndexLanes(
        sampler.wrapT, wrapLanes(sampler.wrapT, t, __builtin_convertvector(h, FloatLanes)), h);
    return unpackTexels(gatherTexels(table, lanes, addLanes(mulLanes(j, w), i)));
}

// Linear (eq. 3.27) on level `level` of each lane; `border` is borderTexel() of the sampler.
[[gnu::always_inline]] inline TexelLanes linearLanes(const LevelTable& table,
                                                     const TextureSampler& sampler,
                                                     const glm::vec4& border, IntLanes level,
                                                     FloatLanes s, FloatLanes t) {
    const LevelLanes lanes = levelLanes(table, level);
    const IntLanes w = lanes.width, h = lanes.height;
    IntLanes i0, i1, j0, j1;
    FloatLanes alpha, beta;
    linearIndexLanes(sampler.wrapS,
                     wrapLanes(sampler.wrapS, s, __builtin_convertvector(w, FloatLanes)), w, i0, i1,
                     alpha);
    linearIndexLanes(sampler.wrapT,
                     wrapLanes(sampler.wrapT, t, __builtin_convertvector(h, FloatLanes)), h, j0, j1,
                     beta);
    // Indices outside the level are the border (Clamp) or come from non-finite coordinates: they
    // read texel 0, and Clamp's then take the border colour.
    const IntLanes in0 = (i0 >= 0) & (i0 < w), in1 = (i1 >= 0) & (i1 < w);
    const IntLanes jn0 = (j0 >= 0) & (j0 < h), jn1 = (j1 >= 0) & (j1 < h);
    const IntLanes v00 = in0 & jn0, v10 = in1 & jn0, v01 = in0 & jn1, v11 = in1 & jn1;
    const IntLanes row0 = mulLanes(j0, w), row1 = mulLanes(j1, w);
    const IntLanes x00 = v00 & addLanes(row0, i0), x10 = v10 & addLanes(row0, i1);
    const IntLanes x01 = v01 & addLanes(row1, i0), x11 = v11 & addLanes(row1, i1);
    TexelLanes f00 = unpackTexels(gatherTexels(table, lanes, x00));
    TexelLanes f10 = unpackTexels(gatherTexels(table, lanes, x10));
    TexelLanes f01 = unpackTexels(gatherTexels(table, lanes, x01));
    TexelLanes f11 = unpackTexels(gatherTexels(table, lanes, x11));
    if (sampler.wrapS == TextureWrap::Clamp || sampler.wrapT == TextureWrap::Clamp) {
        auto toBorder = [&](TexelLanes & f, IntLanes valid) __attribute__((always_inline)) {
            f.r = valid ? f.r : border.r;
            f.g = valid ? f.g : border.g;
            f.b = valid ? f.b : border.b;
            f.a = valid ? f.a : border.a;
        };
        toBorder(f00, v00);
        toBorder(f10, v10);
        toBorder(f01, v01);
        toBorder(f11, v11);
    }
    // eq. 3.27 in sampleLinear's order: (1-a)(1-b) t00 + a(1-b) t10 + (1-a)b t01 + ab t11.
    const FloatLanes w00 = (1.0f - alpha) * (1.0f - beta), w10 = alpha * (1.0f - beta);
    const FloatLanes w01 = (1.0f - alpha) * beta, w11 = alpha * beta;
    auto blend = [&](FloatLanes c00, FloatLanes c10, FloatLanes c01, FloatLanes c11)
        __attribute__((always_inline)) {
        return w00 * c00 + w10 * c10 + w01 * c01 + w11 * c11;
    };
    return {blend(f00.r, f10.r, f01.r, f11.r), blend(f00.g, f10.g, f01.g, f11.g),
            blend(f00.b, f10.b, f01.b, f11.b), blend(f00.a, f10.a, f01.a, f11.a)};
}

inline TexelLanes selectTexels(IntLanes mask, const TexelLanes& a, const TexelLanes& b) {
    return {mask ? a.r : b.r, mask ? a.g : b.g, mask ? a.b : b.b, mask ? a.a : b.a};
}

} // namespace texture_lanes_detail

// borderTexel() of raster/texture.cpp: the border colour converted like a texel of the format.
inline glm::vec4 borderTexelOf(TextureFormat format, glm::vec4 border) {
    border = glm::clamp(border, 0.0f, 1.0f);
    switch (format) {
    case TextureFormat::Luminance:
        return {border.r, border.r, border.r, 1.0f};
    case TextureFormat::LuminanceAlpha:
        return {border.r, border.r, border.r, border.a};
    case TextureFormat::Rgb:
        return {border.r, border.g, border.b, 1.0f};
    case TextureFormat::Rgba:
        break;
    }
    return border;
}

// sampleTexture() per lane: lane k samples (s[k], t[k]) at level of detail lambda[k].
[[gnu::always_inline]] inline TexelLanes
sampleTextureLanes(const LevelTable& table, TextureFormat format, const TextureSampler& sampler,
                   FloatLanes s, FloatLanes t, FloatLanes lambda, IntLanes active) {
    using namespace texture_lanes_detail;
    const TextureFilter minFilter = sampler.minFilter;
    const float c = (sampler.magFilter == TextureFilter::Linear &&
                     (minFilter == TextureFilter::NearestMipmapNearest ||
                      minFilter == TextureFilter::NearestMipmapLinear))
                        ? 0.5f
                        : 0.0f;
    const IntLanes all = IntLanes{} - 1;
    const IntLanes magnified = ~(lambda > c);
    const bool magLinear = sampler.magFilter == TextureFilter::Linear;
    const bool minLinear = minFilter == TextureFilter::Linear ||
                           minFilter == TextureFilter::LinearMipmapNearest ||
                           minFilter == TextureFilter::LinearMipmapLinear;
    const IntLanes useLinear =
        magnified ? (magLinear ? all : IntLanes{}) : (minLinear ? all : IntLanes{});
    // Per lane: level d1, and for the LINEAR_MIPMAP filters a second level d2 blended by frac
    // (eq. 3.28) where `blended`.
    IntLanes d1 = IntLanes{}, d2 = IntLanes{}, blended = IntLanes{};
    FloatLanes frac = FloatLanes{};
    const int last = table.last;
    switch (minFilter) {
    case TextureFilter::Nearest:
    case TextureFilter::Linear:
        break;
    case TextureFilter::NearestMipmapNearest:
    case TextureFilter::LinearMipmapNearest: {
        // 3.8.9: d = ceil(lambda + 1/2) - 1 for lambda > 1/2, else 0; at most the last level.
        const FloatLanes clampedLambda =
            lambda < 1000.0f ? lambda : 1000.0f; // std::min's selection
        IntLanes d = __builtin_convertvector(ceilLanes(clampedLambda + 0.5f), IntLanes) - 1;
        d = last < d ? last : d;
        d1 = lambda <= 0.5f ? IntLanes{} : d;
        break;
    }
    case TextureFilter::NearestMipmapLinear:
    case TextureFilter::LinearMipmapLinear: {
        const IntLanes atLast = lambda >= float(last);
        const FloatLanes floorLambda = floorLanes(lambda);
        const IntLanes d = __builtin_convertvector(floorLambda, IntLanes);
        d1 = atLast ? IntLanes{} + last : d;
        d2 = d + 1;
        frac = lambda - __builtin_convertvector(d, FloatLanes);
        blended = ~atLast;
        break;
    }
    }
    const IntLanes minified = ~magnified & active;
    d1 = minified ? d1 : IntLanes{};
    blended &= minified;
    d2 = blended ? d2 : IntLanes{};
    const glm::vec4 border = borderTexelOf(format, sampler.borderColor);
    auto filtered = [&](IntLanes level, IntLanes lanes) __attribute__((always_inline)) {
        const bool anyLinear = anyLane(useLinear & lanes), anyNearest = anyLane(~useLinear & lanes);
        if (!anyNearest) return linearLanes(table, sampler, border, level, s, t);
        if (!anyLinear) return nearestLanes(table, sampler, level, s, t);
        return selectTexels(useLinear, linearLanes(table, sampler, border, level, s, t),
                            nearestLanes(table, sampler, level, s, t));
    };
    TexelLanes result = filtered(d1, active);
    if (anyLane(blended)) {
        const TexelLanes second = filtered(d2, blended);
        const FloatLanes keep = 1.0f - frac;
        const TexelLanes mixed = {
            keep * result.r + frac * second.r, keep * result.g + frac * second.g,
            keep * result.b + frac * second.b, keep * result.a + frac * second.a};
        result = selectTexels(blended, mixed, result);
    }
    return result;
}

// A fragment colour per lane, components in [0, 1].
struct ColorLanes {
    FloatLanes r, g, b, a;
};

// textureEnvironment() per lane (3.8.13, table 3.22).
[[gnu::always_inline]] inline ColorLanes
textureEnvironmentLanes(TextureEnvMode mode, TextureFormat format, const ColorLanes& f,
                        const TexelLanes& tex, glm::vec4 envColor) {
    const bool hasAlpha = format == TextureFormat::LuminanceAlpha || format == TextureFormat::Rgba;
    switch (mode) {
    case TextureEnvMode::Replace:
        return {tex.r, tex.g, tex.b, hasAlpha ? tex.a : f.a};
    case TextureEnvMode::Modulate:
        return {f.r * tex.r, f.g * tex.g, f.b * tex.b, hasAlpha ? f.a * tex.a : f.a};
    case TextureEnvMode::Decal:
        if (format == TextureFormat::Rgb) return {tex.r, tex.g, tex.b, f.a};
        if (format == TextureFormat::Rgba) {
            const FloatLanes keep = 1.0f - tex.a;
            return {f.r * keep + tex.r * tex.a, f.g * keep + tex.g * tex.a,
                    f.b * keep + tex.b * tex.a, f.a};
        }
        return f;
    case TextureEnvMode::Blend:
        return {f.r * (1.0f - tex.r) + envColor.r * tex.r,
                f.g * (1.0f - tex.g) + envColor.g * tex.g,
                f.b * (1.0f - tex.b) + envColor.b * tex.b, hasAlpha ? f.a * tex.a : f.a};
    case TextureEnvMode::Add: {
        auto sum = [](FloatLanes x, FloatLanes y) {
            const FloatLanes v = x + y;
            return 1.0f < v ? FloatLanes{} + 1.0f : v; // glm::min's selection
        };
        return {sum(f.r, tex.r), sum(f.g, tex.g), sum(f.b, tex.b), hasAlpha ? f.a * tex.a : f.a};
    }
    }
    return f;
}

// packRgba8() per lane (2.14.9: round(c * 255) after clamping to [0, 1]; NaN gives 0).
[[gnu::always_inline]] inline IntLanes packRgba8Lanes(const ColorLanes& c) {
    auto q = [](FloatLanes v) {
        v = v > 0.0f ? v : 0.0f; // NaN too
        v = v < 1.0f ? v : 1.0f;
        return __builtin_convertvector(v * 255.0f + 0.5f, IntLanes);
    };
    return q(c.r) | q(c.g) << 8 | q(c.b) << 16 | q(c.a) << 24;
}

} // namespace facet
