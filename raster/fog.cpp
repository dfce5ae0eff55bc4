#include "raster/fog.h"

#include "raster/simd.h"

#include <algorithm>

namespace facet {

float fogFactor(const Fog& fog, float c) {
    float f = 1.0f;
    switch (fog.mode) {
    case FogMode::Linear:
        if (fog.end == fog.start)
            f = c < fog.end ? 1.0f : 0.0f;
        else
            f = (fog.end - c) / (fog.end - fog.start);
        break;
    case FogMode::Exp:
    case FogMode::Exp2: {
        // e^(-x) = 1 / e^x with x >= 0 (c = |z_eye| >= 0, density >= 0): powLanes' domain.
        float x = std::max(0.0f, fog.density * c);
        if (fog.mode == FogMode::Exp2) x *= x;
        const FloatLanes ex =
            powLanes(FloatLanes{} + 2.71828183f, FloatLanes{} + std::min(x, 80.0f));
        f = 1.0f / ex[0];
        break;
    }
    }
    return std::clamp(f, 0.0f, 1.0f);
}

} // namespace facet
