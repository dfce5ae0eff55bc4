// tests/frontends/test_framebuffer_image.cpp: frontends/viewer/framebuffer_image.h -- the view of
// a bottom-up Framebuffer as top-down rows, and the PNG written from it.
#include "frontends/viewer/framebuffer_image.h"

#include <gtest/gtest.h>

namespace facet {
namespace {

TEST(FramebufferImage, RowsAreTopDownWithoutACopy) {
    Framebuffer fb;
    fb.resize(3, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 3; ++x) fb.colorAt(x, y) = 0xff000000u | std::uint32_t(y * 16 + x);
    const ImageRows rows = framebufferRows(fb);
    EXPECT_EQ(rows.width, 3);
    EXPECT_EQ(rows.height, 4);
    EXPECT_EQ(rows.top, reinterpret_cast<const std::uint8_t*>(&fb.colorAt(0, 3)));
    EXPECT_EQ(rows.rowStride, -12);
    const std::vector<std::uint8_t> topDown = topDownRgba(fb);
    for (int y = 0; y < 4; ++y)
        for (int i = 0; i < 12; ++i)
            EXPECT_EQ(rows.top[std::ptrdiff_t(y) * rows.rowStride + i], topDown[y * 12 + i]);
    const Image image = framebufferImage(fb);
    EXPECT_EQ(image.width, 3);
    EXPECT_EQ(image.height, 4);
    EXPECT_TRUE(image.rgba == topDown);
    // The PNG of the view is the PNG of the copy.
    EXPECT_TRUE(encodePng(rows) == encodePng({3, 4, image.rgba.data(), 12}));
}

TEST(FramebufferImage, AnEmptyFramebufferIsAnErrorWhenWritten) {
    Framebuffer fb;
    EXPECT_THROW(encodePng(framebufferRows(fb)), std::runtime_error);
}

} // namespace
} // namespace facet
