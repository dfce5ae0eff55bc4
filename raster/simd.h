// raster/simd.h: the lane (SIMD vector) types of the pipeline's hot loops and their helpers.
//
// Contract
// - GCC vector extensions: the compiler maps them onto the target's SIMD (AVX-512, AVX2, or SSE
//   pairs). Lane arithmetic is IEEE single precision with no contraction (-ffp-contract=off) and
//   no approximate reciprocals, so a lane computes exactly what the scalar code would, whatever the
//   vector width or the CPU.
// - Helpers here are pure functions; functions returning vectors are inline (a vector return
//   through a call would change the ABI between AVX-512 and other builds).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace facet {

// The lane count of every hot loop: one AVX2 register of floats. Code that means "one lane per
// vertex / pixel / triangle" uses kLanes and these names, never a literal 8.
constexpr int kLanes = 8;
// kLanes floats, int32 (also lane masks: -1 true, 0 false, as vector comparisons give), int64.
typedef float FloatLanes __attribute__((vector_size(kLanes * sizeof(float))));
typedef std::int32_t IntLanes __attribute__((vector_size(kLanes * sizeof(std::int32_t))));
typedef std::int64_t Int64Lanes __attribute__((vector_size(kLanes * sizeof(std::int64_t))));
// Four floats / int32: an RGBA value, or one 4-pixel row of a stamp.
typedef float Float4 __attribute__((vector_size(4 * sizeof(float))));
typedef std::int32_t Int4 __attribute__((vector_size(4 * sizeof(std::int32_t))));

inline bool anyLane(IntLanes m) {
#if defined(__AVX__)
    return !_mm256_testz_si256(reinterpret_cast<__m256i>(m), reinterpret_cast<__m256i>(m));
#else
    std::int32_t any = 0;
    for (int k = 0; k < kLanes; ++k) any |= m[k];
    return any != 0;
#endif
}

inline FloatLanes select(IntLanes mask, FloatLanes a, FloatLanes b) {
    return mask ? a : b;
}

inline FloatLanes sqrtLanes(FloatLanes v) {
#if defined(__AVX__)
    return reinterpret_cast<FloatLanes>(_mm256_sqrt_ps(reinterpret_cast<__m256>(v)));
#else
    FloatLanes r;
    for (int k = 0; k < kLanes; ++k) r[k] = std::sqrt(v[k]);
    return r;
#endif
}

// floor per lane (exact, as std::floor) and ceil.
inline FloatLanes floorLanes(FloatLanes v) {
#if defined(__AVX__)
    return reinterpret_cast<FloatLanes>(
        _mm256_round_ps(reinterpret_cast<__m256>(v), _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
#else
    FloatLanes r;
    for (int k = 0; k < kLanes; ++k) r[k] = std::floor(v[k]);
    return r;
#endif
}
inline FloatLanes ceilLanes(FloatLanes v) {
#if defined(__AVX__)
    return reinterpret_cast<FloatLanes>(
        _mm256_round_ps(reinterpret_cast<__m256>(v), _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC));
#else
    FloatLanes r;
    for (int k = 0; k < kLanes; ++k) r[k] = std::ceil(v[k]);
    return r;
#endif
}

// Round to nearest, ties to even (the default rounding mode), as std::lrint does per lane.
inline IntLanes roundToInt(FloatLanes v) {
#if defined(__AVX__)
    return reinterpret_cast<IntLanes>(_mm256_cvtps_epi32(reinterpret_cast<__m256>(v)));
#else
    IntLanes r;
    for (int k = 0; k < kLanes; ++k) r[k] = static_cast<std::int32_t>(std::lrint(v[k]));
    return r;
#endif
}

// log2 per lane for x > 0, relative error below 1e-6 (log2Deterministic() of raster/texture.h
// per lane; the first half of powLanes).
[[gnu::always_inline]] inline FloatLanes log2Lanes(FloatLanes x) {
    const IntLanes bits = reinterpret_cast<IntLanes>(x);
    IntLanes e = ((bits >> 23) & 0xff) - 127;
    FloatLanes m = reinterpret_cast<FloatLanes>((bits & 0x7fffff) | 0x3f800000);
    const IntLanes big = m > 1.41421356f;
    m = select(big, m * 0.5f, m);
    e -= big; // big is -1 where true
    const FloatLanes t = (m - 1.0f) / (m + 1.0f);
    const FloatLanes t2 = t * t;
    const FloatLanes series =
        t * (1.0f + t2 * (1.0f / 3 + t2 * (1.0f / 5 + t2 * (1.0f / 7 + t2 * (1.0f / 9)))));
    return __builtin_convertvector(e, FloatLanes) + series * 2.88539008f;
}

// x^y for x >= 0, y >= 0, as exp2(y * log2(x)) with polynomials: relative error below 2e-6 for
// the exponents GL allows (0..128), deterministic on every CPU (IEEE operations only). 0^y = 0 for
// y > 0 and x^0 = 1, as pow().
inline FloatLanes powLanes(FloatLanes x, FloatLanes y) {
    const FloatLanes log2x = log2Lanes(x);
    FloatLanes z = y * log2x;
    z = z < 126.0f ? z : 126.0f;
    const IntLanes underflow = z < -126.0f;
    z = z > -126.0f ? z : -126.0f;
    // 2^z = 2^i * 2^f, f in [0, 1): 2^f = e^(f ln2) by its Taylor series to the 7th power.
    FloatLanes fi =
        __builtin_convertvector(__builtin_convertvector(z, IntLanes), FloatLanes); // trunc
    fi = select(fi > z, fi - 1.0f, fi);                                            // floor
    const FloatLanes f = (z - fi) * 0.693147181f;
    const FloatLanes p =
        1.0f +
        f * (1.0f +
             f * (0.5f +
                  f * (1.0f / 6 +
                       f * (1.0f / 24 + f * (1.0f / 120 + f * (1.0f / 720 + f * (1.0f / 5040)))))));
    const IntLanes scale = (__builtin_convertvector(fi, IntLanes) + 127) << 23;
    FloatLanes r = p * reinterpret_cast<FloatLanes>(scale);
    r = select(underflow | (x <= 0.0f), FloatLanes{}, r);
    return select(y == 0.0f, FloatLanes{} + 1.0f, r);
}

} // namespace facet
