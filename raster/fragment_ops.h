// raster/fragment_ops.h: the per-fragment operations of draws that use the stencil test or
// blending (OpenGL 2.1, 4.1.5, 4.1.8), for one fragment or for SIMD lanes: the path every
// rasteriser takes when FragmentState::fragmentOps is set (raster/tile_target.h), chosen per draw.
//
// Contract
// - fragmentTestPixel() / fragmentTestLanes(): the stencil test, then the depth test, in 4.1.5's
//   order, with their writes: the stencil value changes by the state's fail / depthFail /
//   depthPass action (depthPass when the depth test is disabled) through the stencil write mask;
//   depth is written where both tests pass and the depth mask is on. They return whether (which
//   lanes) the fragment goes on to the colour write. With the stencil test disabled, the stencil
//   plane is neither read nor written (the pointers and lanes may then be anything).
// - The lane form works on values the caller loaded (depth only when the depth test is on,
//   stencil only when the stencil test is on) and leaves the results in them for the caller to
//   store; `mask` is the covered lanes, lanes outside it keep their values.
// - fragmentColorPixel() / fragmentColorLanes(): the colour written over `old`: blended with it
//   when blending is on (4.1.8, raster/blend.h), then through the colour mask (4.2.2).
// - Pure functions: usable from any thread.
#pragma once

#include "raster/blend.h"
#include "raster/color_mask.h"
#include "raster/compare_func.h"
#include "raster/stencil.h"
#include "raster/tile_target.h"

namespace facet {

inline bool fragmentTestPixel(const FragmentState& f, float z, float& depth,
                              std::uint8_t* stencil) {
    const bool depthPass = !f.depthTest || depthPasses(f.depthFunc, z, depth);
    if (f.stencil.enabled) {
        const StencilState& s = f.stencil;
        const std::uint8_t old = *stencil;
        if (!stencilPasses(s, old)) {
            *stencil = stencilWrite(stencilAction(s.fail, old, s.ref), old, s.writeMask);
            return false;
        }
        const StencilOp op = depthPass ? s.depthPass : s.depthFail;
        *stencil = stencilWrite(stencilAction(op, old, s.ref), old, s.writeMask);
    }
    if (!depthPass) return false;
    if (f.depthTest && f.depthMask) depth = z;
    return true;
}

template <typename F, typename I>
inline I fragmentTestLanes(const FragmentState& f, I mask, F z, F& depth, I& stencil) {
    I depthPass = mask;
    if (f.depthTest) depthPass &= compareFunc(f.depthFunc, z, depth, I{}, I{} - 1);
    I pass = depthPass;
    if (f.stencil.enabled) {
        const StencilState& s = f.stencil;
        const I stencilPass = mask & stencilPassLanes(s, stencil);
        pass = stencilPass & depthPass;
        I value = stencil;
        const I failed = mask & ~stencilPass, depthFailed = stencilPass & ~depthPass;
        if (s.fail != StencilOp::Keep)
            value = failed ? stencilActionLanes(s.fail, stencil, s.ref) : value;
        if (s.depthFail != StencilOp::Keep)
            value = depthFailed ? stencilActionLanes(s.depthFail, stencil, s.ref) : value;
        if (s.depthPass != StencilOp::Keep)
            value = pass ? stencilActionLanes(s.depthPass, stencil, s.ref) : value;
        const std::int32_t wm = s.writeMask;
        stencil = (value & wm) | (stencil & ~wm);
    }
    if (f.depthTest && f.depthMask) depth = pass ? z : depth;
    return pass;
}

inline std::uint32_t fragmentColorPixel(const FragmentState& f, std::uint32_t color,
                                        std::uint32_t old) {
    if (f.blend.enabled) color = blendPixel(f.blend, color, old);
    return maskedColor(color, old, f.colorBits);
}

template <typename I>
inline I fragmentColorLanes(const FragmentState& f, I color, I old) {
    if (f.blend.enabled) color = blendLanes(f.blend, color, old);
    return maskedColorLanes(color, old, f.colorBits);
}

} // namespace facet
