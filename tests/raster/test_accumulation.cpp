// The accumulation buffer (OpenGL 2.1, 4.2.4): LOAD, ACCUM, ADD, MULT, RETURN and the
// accumulation clear, exact to the byte; ordered with the draws; thread-count invariant.
#include "raster/accumulation.h"
#include "raster/renderer.h"
#include "raster_test_util.h"

#include <gtest/gtest.h>
#include <random>

namespace facet::test {
namespace {

std::uint32_t rgba(int r, int g, int b, int a) {
    return std::uint32_t(r) | (std::uint32_t(g) << 8) | (std::uint32_t(b) << 16) |
           (std::uint32_t(a) << 24);
}

// A 256 x 1 framebuffer whose pixel i is (i, 255 - i, i / 2, 255).
Framebuffer rampFramebuffer() {
    Framebuffer fb;
    fb.resize(256, 1);
    for (int i = 0; i < 256; ++i) fb.color[std::size_t(i)] = rgba(i, 255 - i, i / 2, 255);
    return fb;
}

void fillColor(Framebuffer& fb, std::uint32_t c) {
    std::fill(fb.color.begin(), fb.color.end(), c);
}

TEST(Accumulation, NotAllocatedUntilUsed) {
    Renderer r(2);
    Framebuffer fb;
    fb.resize(40, 30);
    r.clear(fb, kClearColor | kClearDepth, glm::vec4(0.5f));
    r.finish();
    EXPECT_TRUE(fb.accumulation.values.empty());
    r.accumulate(fb, AccumOp::Load, 1.0f);
    EXPECT_EQ(fb.accumulation.values.size(), 40u * 30u);
    EXPECT_EQ(fb.accumulation.width, 40);
    fb.resize(20, 10); // sized again at its next use
    r.accumulate(fb, AccumOp::Mult, 1.0f);
    EXPECT_EQ(fb.accumulation.values.size(), 20u * 10u);
}

TEST(Accumulation, LoadOneReturnOneGivesBackEveryByte) {
    Renderer r(2);
    Framebuffer fb = rampFramebuffer();
    const ColorBuffer before = fb.color;
    r.accumulate(fb, AccumOp::Load, 1.0f);
    fillColor(fb, 0);
    r.accumulate(fb, AccumOp::Return, 1.0f);
    EXPECT_EQ(fb.color, before);
    EXPECT_FLOAT_EQ(fb.accumulation.values[100].r, 100.0f / 255.0f);
    EXPECT_FLOAT_EQ(fb.accumulation.values[100].g, 155.0f / 255.0f);
}

TEST(Accumulation, TwoPassHalfAndHalfMerge) {
    Renderer r(1);
    Framebuffer fb;
    fb.resize(2, 1);
    fb.color = {rgba(100, 0, 255, 255), rgba(10, 20, 30, 40)};
    r.accumulate(fb, AccumOp::Load, 0.5f);
    fb.color = {rgba(200, 255, 0, 255), rgba(12, 21, 30, 41)};
    r.accumulate(fb, AccumOp::Accum, 0.5f);
    r.accumulate(fb, AccumOp::Return, 1.0f);
    // 150; 127.5 rounds up; 127.5; 255. Then 11, 20.5 -> 21, 30, 40.5 -> 41.
    EXPECT_EQ(fb.color[0], rgba(150, 128, 128, 255));
    EXPECT_EQ(fb.color[1], rgba(11, 21, 30, 41));
}

TEST(Accumulation, MultAndAddAndClamping) {
    Renderer r(1);
    Framebuffer fb;
    fb.resize(1, 1);
    fb.color = {rgba(100, 200, 0, 255)};
    r.accumulate(fb, AccumOp::Load, 1.0f);
    r.accumulate(fb, AccumOp::Mult, 0.5f); // 50, 100, 0, 127.5
    r.accumulate(fb, AccumOp::Return, 1.0f);
    EXPECT_EQ(fb.color[0], rgba(50, 100, 0, 128));
    r.accumulate(fb, AccumOp::Add, 0.25f); // + 63.75
    r.accumulate(fb, AccumOp::Return, 1.0f);
    EXPECT_EQ(fb.color[0], rgba(114, 164, 64, 191));
    r.accumulate(fb, AccumOp::Return, 2.0f); // 227.5, 327.5 -> 255, 127.5, 382.5 -> 255
    EXPECT_EQ(fb.color[0], rgba(228, 255, 128, 255));
    r.accumulate(fb, AccumOp::Add, -1.0f); // every channel below 0: RETURN clamps to 0
    r.accumulate(fb, AccumOp::Return, 1.0f);
    EXPECT_EQ(fb.color[0], rgba(0, 0, 0, 0));
}

TEST(Accumulation, ReturnWritesThroughTheColorMask) {
    Renderer r(2);
    Framebuffer fb = rampFramebuffer();
    r.accumulate(fb, AccumOp::Load, 1.0f);
    fillColor(fb, rgba(7, 8, 9, 10));
    r.accumulate(fb, AccumOp::Return, 1.0f, ColorMask{true, false, true, false});
    for (int i = 0; i < 256; ++i) ASSERT_EQ(fb.color[std::size_t(i)], rgba(i, 8, i / 2, 10)) << i;
    r.accumulate(fb, AccumOp::Return, 0.0f, ColorMask{false, false, false, false});
    EXPECT_EQ(fb.color[3], rgba(3, 8, 1, 10)); // all masked: nothing written
}

TEST(Accumulation, ClearSetsTheValueClampedAndIgnoresTheColorMask) {
    Renderer r(2);
    Framebuffer fb;
    fb.resize(3, 70); // more than one task of rows
    fillColor(fb, 0);
    PipelineState masked;
    masked.colorMask = ColorMask{false, false, false, false};
    r.clear(fb, kClearAccum, ClearValues{.accum = glm::vec4(0.2f, 0.4f, 0.6f, 1.0f)}, masked);
    EXPECT_EQ(fb.color[0], 0u); // the colour buffer is not cleared
    r.accumulate(fb, AccumOp::Return, 1.0f);
    for (std::uint32_t c : fb.color) ASSERT_EQ(c, rgba(51, 102, 153, 255));
    // [-1, 1]: -3 becomes -1, so RETURN -0.5 gives 0.5 (unclamped it would be 1.5 -> 255).
    r.clear(fb, kClearAccum, ClearValues{.accum = glm::vec4(-3.0f, 2.0f, 0.0f, -1.0f)},
            PipelineState{});
    r.accumulate(fb, AccumOp::Return, -0.5f);
    EXPECT_EQ(fb.color[5], rgba(128, 0, 0, 128));
}

// glAccum reads the colour buffer as the draws and clears before it leave it, and a clear or
// draw after it does not reach the values it loaded.
TEST(Accumulation, OrderedWithDrawsAndClears) {
    Renderer r(2);
    Framebuffer fb;
    fb.resize(64, 64);
    PipelineState state = windowState(64, 64);
    state.currentColor = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
    TriangleSoup left;
    left.add({0, 0}, {32, 0}, {32, 64});
    left.add({0, 0}, {32, 64}, {0, 64});
    r.clear(fb, kClearColor | kClearDepth, glm::vec4(0, 0, 1, 1));
    r.drawTriangles(fb, state, {left.positions, {}, {}}, left.indices);
    r.accumulate(fb, AccumOp::Load, 1.0f);
    r.clear(fb, kClearColor, glm::vec4(0, 1, 0, 1)); // after the LOAD: not in the buffer
    r.accumulate(fb, AccumOp::Return, 1.0f);
    r.finish();
    EXPECT_EQ(fb.colorAt(5, 5), rgba(255, 0, 0, 255));
    EXPECT_EQ(fb.colorAt(40, 5), rgba(0, 0, 255, 255));
}

ColorBuffer randomAccumulationFrame(int threads) {
    Renderer r(threads);
    Framebuffer fb;
    fb.resize(133, 171);
    std::mt19937 rng(99);
    std::uniform_int_distribution<std::uint32_t> word;
    for (auto& c : fb.color) c = word(rng);
    r.clear(fb, kClearAccum, ClearValues{.accum = glm::vec4(0.1f, -0.2f, 0.3f, 0.0f)},
            PipelineState{});
    r.accumulate(fb, AccumOp::Accum, 0.37f);
    for (auto& c : fb.color) c = word(rng);
    r.accumulate(fb, AccumOp::Accum, 0.61f);
    r.accumulate(fb, AccumOp::Mult, 1.3f);
    r.accumulate(fb, AccumOp::Add, 0.01f);
    r.accumulate(fb, AccumOp::Return, 0.9f, ColorMask{true, true, true, false});
    return fb.color;
}

TEST(Accumulation, ThreadCountInvariant) {
    const ColorBuffer one = randomAccumulationFrame(1);
    EXPECT_EQ(randomAccumulationFrame(2), one);
    EXPECT_EQ(randomAccumulationFrame(8), one);
}

} // namespace
} // namespace facet::test
