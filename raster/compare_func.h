// raster/compare_func.h: GL's eight comparison functions (OpenGL 2.1, 4.1.5 and 4.1.6), the one
// home of the rule for the depth test and the stencil test of every rasteriser.
//
// Contract
// - compareFunc(f, incoming, stored, no, yes) compares an incoming value with a stored one, in
//   GL's operand order: LESS passes when incoming < stored. The depth test passes the fragment's
//   z and the depth buffer's value; the stencil test the masked reference and the masked stored
//   value (glStencilFunc: "(ref & mask) func (stencil & mask)").
// - Scalars give bool, SIMD lanes (raster/simd.h) a lane mask: `no` and `yes` are the all-false
//   and all-true results of that type. depthPasses() is the scalar depth test.
// - Pure functions: usable from any thread.
#pragma once

#include "raster/state.h"

namespace facet {

template <typename M, typename T>
inline M compareFunc(CompareFunc f, T incoming, T stored, M no, M yes) {
    switch (f) {
    case CompareFunc::Never:
        return no;
    case CompareFunc::Less:
        return incoming < stored;
    case CompareFunc::Equal:
        return incoming == stored;
    case CompareFunc::LessEqual:
        return incoming <= stored;
    case CompareFunc::Greater:
        return incoming > stored;
    case CompareFunc::NotEqual:
        return incoming != stored;
    case CompareFunc::GreaterEqual:
        return incoming >= stored;
    case CompareFunc::Always:
        return yes;
    }
    return no;
}

inline bool depthPasses(CompareFunc f, float z, float stored) {
    return compareFunc(f, z, stored, false, true);
}

} // namespace facet
