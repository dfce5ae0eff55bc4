#include "raster/accumulation.h"

#include "raster/color_mask.h"
#include "raster/framebuffer.h"

#include <algorithm>
#include <array>

namespace facet {

namespace {

// byte / 255 for every byte, computed once: the division is exact-rounded, so RETURN 1 of a
// LOAD 1 value rounds back to the byte.
const std::array<float, 256>& unormToFloat() {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[std::size_t(i)] = static_cast<float>(i) / 255.0f;
        return t;
    }();
    return table;
}

glm::vec4 colorOf(std::uint32_t p, const std::array<float, 256>& t) {
    return {t[p & 0xff], t[(p >> 8) & 0xff], t[(p >> 16) & 0xff], t[p >> 24]};
}

} // namespace

void ensureAccumulation(AccumulationBuffer& accum, int width, int height) {
    if (accum.width == width && accum.height == height &&
        accum.values.size() == static_cast<std::size_t>(width) * height)
        return;
    accum.width = width;
    accum.height = height;
    accum.values.assign(static_cast<std::size_t>(width) * height, glm::vec4(0.0f));
}

void applyAccumulation(AccumulationBuffer& accum, std::uint32_t* color, AccumOp op, float value,
                       std::uint32_t colorBits, int rowBegin, int rowEnd) {
    const std::array<float, 256>& t = unormToFloat();
    const std::size_t begin = static_cast<std::size_t>(rowBegin) * accum.width;
    const std::size_t end = static_cast<std::size_t>(rowEnd) * accum.width;
    glm::vec4* a = accum.values.data();
    switch (op) {
    case AccumOp::Load:
        for (std::size_t i = begin; i < end; ++i) a[i] = value * colorOf(color[i], t);
        break;
    case AccumOp::Accum:
        for (std::size_t i = begin; i < end; ++i) a[i] = a[i] + value * colorOf(color[i], t);
        break;
    case AccumOp::Add:
        for (std::size_t i = begin; i < end; ++i) a[i] = a[i] + glm::vec4(value);
        break;
    case AccumOp::Mult:
        for (std::size_t i = begin; i < end; ++i) a[i] = a[i] * value;
        break;
    case AccumOp::Return:
        if (colorBits == 0) break; // every channel masked: nothing is written (4.2.2)
        for (std::size_t i = begin; i < end; ++i) {
            const std::uint32_t returned = packRgba8(value * a[i]); // clamps, rounds (2.14.9)
            color[i] =
                colorBits == kAllChannels ? returned : maskedColor(returned, color[i], colorBits);
        }
        break;
    }
}

void clearAccumulationRows(AccumulationBuffer& accum, glm::vec4 value, int rowBegin, int rowEnd) {
    const glm::vec4 clamped = glm::clamp(value, glm::vec4(-1.0f), glm::vec4(1.0f));
    std::fill(accum.values.begin() + static_cast<std::ptrdiff_t>(rowBegin) * accum.width,
              accum.values.begin() + static_cast<std::ptrdiff_t>(rowEnd) * accum.width, clamped);
}

} // namespace facet
