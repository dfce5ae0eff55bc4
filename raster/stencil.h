// raster/stencil.h: the stencil test and its actions (OpenGL 2.1, 4.1.5, with GL 1.4's
// INCR_WRAP / DECR_WRAP), for one fragment or for SIMD lanes, shared by every rasteriser.
//
// Contract
// - The stencil plane holds one std::uint8_t per pixel (Framebuffer::stencil). Lane functions
//   work on int32 lanes (raster/simd.h) holding values 0..255; loadStencilBytes() and
//   storeStencilBytes() move 4 or 8 consecutive bytes of a row into and out of such lanes.
// - stencilPasses(): (ref & valueMask) func (stored & valueMask), GL's operand order (Less passes
//   when the masked reference is below the masked stored value; raster/compare_func.h). `ref` must
//   already be clamped to [0, 255] (clampedStencil() does it once per draw).
// - stencilAction(): the new value of one StencilOp (state.h lists them), before the write mask;
//   stencilWrite() applies the write mask: (new & writeMask) | (old & ~writeMask).
// - Pure functions: usable from any thread.
#pragma once

#include "raster/compare_func.h"
#include "raster/simd.h"
#include "raster/state.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace facet {

// The state a draw's rasterisers read: ref clamped to the 8 bits of the plane (4.1.5).
inline StencilState clampedStencil(StencilState s) {
    s.ref = std::clamp(s.ref, 0, 255);
    return s;
}

inline bool stencilPasses(const StencilState& s, std::uint8_t stored) {
    return compareFunc(s.func, s.ref & s.valueMask, stored & s.valueMask, false, true);
}

inline std::uint8_t stencilAction(StencilOp op, std::uint8_t s, int ref) {
    switch (op) {
    case StencilOp::Keep:
        return s;
    case StencilOp::Zero:
        return 0;
    case StencilOp::Replace:
        return static_cast<std::uint8_t>(ref);
    case StencilOp::Incr:
        return s == 255 ? s : static_cast<std::uint8_t>(s + 1);
    case StencilOp::Decr:
        return s == 0 ? s : static_cast<std::uint8_t>(s - 1);
    case StencilOp::Invert:
        return static_cast<std::uint8_t>(~s);
    case StencilOp::IncrWrap:
        return static_cast<std::uint8_t>(s + 1);
    case StencilOp::DecrWrap:
        return static_cast<std::uint8_t>(s - 1);
    }
    return s;
}

inline std::uint8_t stencilWrite(std::uint8_t value, std::uint8_t old, std::uint8_t writeMask) {
    return static_cast<std::uint8_t>((value & writeMask) | (old & ~writeMask));
}

// Lanes: all-true (-1) where the test passes.
template <typename I>
inline I stencilPassLanes(const StencilState& s, I stored) {
    const I ref = I{} + (s.ref & s.valueMask);
    return compareFunc(s.func, ref, stored & std::int32_t(s.valueMask), I{}, I{} - 1);
}

template <typename I>
inline I stencilActionLanes(StencilOp op, I s, std::int32_t ref) {
    switch (op) {
    case StencilOp::Keep:
        return s;
    case StencilOp::Zero:
        return I{};
    case StencilOp::Replace:
        return I{} + ref;
    case StencilOp::Incr:
        return s < 255 ? s + 1 : s;
    case StencilOp::Decr:
        return s > 0 ? s - 1 : s;
    case StencilOp::Invert:
        return s ^ 0xff;
    case StencilOp::IncrWrap:
        return (s + 1) & 0xff;
    case StencilOp::DecrWrap:
        return (s - 1) & 0xff;
    }
    return s;
}

typedef std::uint8_t StencilBytes4 __attribute__((vector_size(4)));
typedef std::uint8_t StencilBytes8 __attribute__((vector_size(8)));

inline Int4 loadStencilBytes4(const std::uint8_t* p) {
    StencilBytes4 b;
    std::memcpy(&b, p, sizeof b);
    return __builtin_convertvector(b, Int4);
}
inline IntLanes loadStencilBytes8(const std::uint8_t* p) {
    StencilBytes8 b;
    std::memcpy(&b, p, sizeof b);
    return __builtin_convertvector(b, IntLanes);
}
inline void storeStencilBytes4(Int4 v, std::uint8_t* p) {
    const StencilBytes4 b = __builtin_convertvector(v, StencilBytes4);
    std::memcpy(p, &b, sizeof b);
}
inline void storeStencilBytes8(IntLanes v, std::uint8_t* p) {
    const StencilBytes8 b = __builtin_convertvector(v, StencilBytes8);
    std::memcpy(p, &b, sizeof b);
}

} // namespace facet
