#include "raster/framebuffer.h"

#include <cstdint>
#include <cstring>
#include <gtest/gtest.h>

namespace facet {

TEST(Framebuffer, QuantizeRoundsToNearestAndClamps) {
    EXPECT_EQ(quantizeUnorm8(0.0f), 0);
    EXPECT_EQ(quantizeUnorm8(1.0f), 255);
    EXPECT_EQ(quantizeUnorm8(-0.5f), 0);
    EXPECT_EQ(quantizeUnorm8(2.0f), 255);
    EXPECT_EQ(quantizeUnorm8(0.5f), 128); // 127.5 rounds up
    EXPECT_EQ(quantizeUnorm8(127.49f / 255.0f), 127);
    EXPECT_EQ(quantizeUnorm8(std::nanf("")), 0);
}

TEST(Framebuffer, PackIsRgbaInMemoryOrder) {
    std::uint32_t p = packRgba8({1.0f, 0.0f, 0.5f, 1.0f});
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(&p);
    EXPECT_EQ(bytes[0], 255);
    EXPECT_EQ(bytes[1], 0);
    EXPECT_EQ(bytes[2], 128);
    EXPECT_EQ(bytes[3], 255);
    EXPECT_EQ(unpackRgba8(p), glm::u8vec4(255, 0, 128, 255));
}

TEST(Framebuffer, TopDownFlipsRows) {
    Framebuffer fb;
    fb.resize(2, 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 2; ++x) fb.colorAt(x, y) = std::uint32_t(y * 10 + x);
    auto rgba = topDownRgba(fb);
    ASSERT_EQ(rgba.size(), 24u);
    EXPECT_EQ(rgba[0], 20); // top-left of the image = (0, 2) in GL
    EXPECT_EQ(rgba[4], 21);
    EXPECT_EQ(rgba[16], 0); // bottom row
}

TEST(Framebuffer, FrameMemoryIsAlignedForTheClearAndForHugePages) {
    // Small buffers start on a cache line, 2 MiB and more on a 2 MiB boundary (madvise'd as huge
    // pages): what the streaming clear and the first-touch cost rely on.
    for (std::size_t bytes : {std::size_t(1), std::size_t(4096), (std::size_t(2) << 20) - 1}) {
        void* p = allocateFrameMemory(bytes);
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % 64, 0u) << bytes;
        std::memset(p, 1, bytes);
        freeFrameMemory(p, bytes);
    }
    for (std::size_t bytes : {std::size_t(2) << 20, (std::size_t(5) << 20) + 3}) {
        void* p = allocateFrameMemory(bytes);
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % (std::size_t(2) << 20), 0u) << bytes;
        std::memset(p, 1, bytes);
        freeFrameMemory(p, bytes);
    }
    Framebuffer fb;
    fb.resize(1920, 1080);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(fb.color.data()) % (std::size_t(2) << 20), 0u);
    EXPECT_EQ(fb.color[1920 * 1080 - 1], 0u) << "resize() still zero-fills";
    EXPECT_EQ(fb.depth[0], 0.0f);
}

} // namespace facet
