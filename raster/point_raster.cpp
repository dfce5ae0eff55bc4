#include "raster/point_raster.h"

#include "raster/compare_func.h"
#include "raster/fragment_ops.h"
#include "raster/framebuffer.h"

#include <algorithm>
#include <cmath>

namespace facet {

int pointSizePixels(float size) {
    if (!(size >= 1.5f)) return 1; // NaN, 0 and anything that rounds to 0 or 1
    return static_cast<int>(std::min(std::lround(size), long(kMaxPointSize)));
}

PixelRect pointPixels(glm::ivec2 position, int size) {
    // floor(p - (s - 1) / 2) on the 24.8 grid: (s - 1) / 2 pixels is (s - 1) * 128.
    const std::int64_t half = std::int64_t(size - 1) * (kSubpixelOne / 2);
    const int x0 = static_cast<int>((std::int64_t(position.x) - half) >> kSubpixelBits);
    const int y0 = static_cast<int>((std::int64_t(position.y) - half) >> kSubpixelBits);
    return {x0, y0, x0 + size, y0 + size};
}

namespace {

void fillPoint(const TileTarget& target, const PixelRect& clip, const FragmentState& fragment,
               const ShadedVertex& v, const PixelRect& square, std::uint32_t packed) {
    const int x0 = std::max(square.x0, clip.x0), x1 = std::min(square.x1, clip.x1);
    const int y0 = std::max(square.y0, clip.y0), y1 = std::min(square.y1, clip.y1);
    if (fragment.fragmentOps) { // stencil and blending (raster/fragment_ops.h), per draw
        for (int y = y0; y < y1; ++y) {
            const std::size_t row = std::size_t(y) * std::size_t(target.stride);
            for (int x = x0; x < x1; ++x) {
                const std::size_t i = row + std::size_t(x);
                if (!fragmentTestPixel(fragment, v.z, target.depth[i], target.stencil + i))
                    continue;
                target.color[i] = fragmentColorPixel(fragment, packed, target.color[i]);
            }
        }
        return;
    }
    for (int y = y0; y < y1; ++y) {
        const std::size_t row = std::size_t(y) * std::size_t(target.stride);
        for (int x = x0; x < x1; ++x) {
            if (fragment.depthTest) {
                float& stored = target.depth[row + std::size_t(x)];
                if (!depthPasses(fragment.depthFunc, v.z, stored)) continue;
                if (fragment.depthMask) stored = v.z;
            }
            std::uint32_t& stored = target.color[row + std::size_t(x)];
            stored = maskedColor(packed, stored, fragment.colorBits); // 4.2.2
        }
    }
}

} // namespace

void rasterizePoint(const TileTarget& target, const PixelRect& clip, const FragmentState& fragment,
                    const ShadedVertex& v, const glm::vec4& color, int size) {
    fillPoint(target, clip, fragment, v, pointPixels({v.x, v.y}, size), packRgba8(color));
}

void rasterizePointVaryings(const TileTarget& target, const PixelRect& clip,
                            const FragmentState& fragment, const FragmentPipeline& pipeline,
                            const ShadedVertex& v, const glm::vec4& color, int size,
                            const VertexVaryings& varyings) {
    const PixelRect square = pointPixels({v.x, v.y}, size);
    if (std::max(square.x0, clip.x0) >= std::min(square.x1, clip.x1) ||
        std::max(square.y0, clip.y0) >= std::min(square.y1, clip.y1))
        return; // not in this tile: nothing to sample
    const glm::vec2 st = pipeline.texturing
                             ? glm::vec2(varyings.s / varyings.q, varyings.t / varyings.q)
                             : glm::vec2(0.0f, 0.0f);
    const float lambda = 0.0f; // 3.8.8: rho = 1 for a point
    const glm::vec4 shaded = shadeFragment(pipeline, color, st, lambda, varyings.fog);
    fillPoint(target, clip, fragment, v, square, packRgba8(shaded));
}

} // namespace facet
