// raster/color_mask.h: glColorMask (OpenGL 2.1, 4.2.2), the one rule for writing a colour under
// a per-channel mask.
//
// Contract
// - ColorMask is GL's state: one flag per channel, all on by default (table 6.21). A channel
//   whose flag is off keeps the framebuffer's old byte; the others take the new one. Depth is
//   not affected (it has its own mask, PipelineState::depthMask).
// - colorWriteBits() turns it into the byte mask of a packed RGBA8 word (raster/framebuffer.h:
//   R in the lowest byte): 0xff in each enabled channel's byte.
// - maskedColor() is the written value, (new & m) | (old & ~m), for a scalar word or a lane
//   vector (raster/simd.h). Every colour write that can be masked goes through it: triangles,
//   lines, points and clears (4.2.3: Clear writes through the colour mask).
// - A mask with all bits set is kAllChannels; the rasterisers pick their unmasked code once per
//   draw for it, so an all-on mask reads no old colour and costs nothing per pixel.
#pragma once

#include <cstdint>

namespace facet {

struct ColorMask {
    bool r = true, g = true, b = true, a = true;
    bool operator==(const ColorMask&) const = default;
};

constexpr std::uint32_t kAllChannels = 0xffffffffu;

constexpr std::uint32_t colorWriteBits(ColorMask m) {
    return (m.r ? 0x000000ffu : 0u) | (m.g ? 0x0000ff00u : 0u) | (m.b ? 0x00ff0000u : 0u) |
           (m.a ? 0xff000000u : 0u);
}

// The word written where `incoming` meets `old` under the byte mask `bits` (4.2.2).
inline std::uint32_t maskedColor(std::uint32_t incoming, std::uint32_t old, std::uint32_t bits) {
    return (incoming & bits) | (old & ~bits);
}
// The same, lane by lane (an int32 lane vector of raster/simd.h).
template <typename I>
inline I maskedColorLanes(I incoming, I old, std::uint32_t bits) {
    const auto m = static_cast<std::int32_t>(bits);
    return (incoming & m) | (old & ~m);
}

} // namespace facet
