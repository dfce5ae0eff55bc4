// The scissor test (OpenGL 2.1, 4.1.2) on every rasteriser path and on glClear (4.2.3): a
// scissored frame equals the unscissored frame inside the box and the old content outside it,
// byte for byte (colour and depth), for 1, 2 and 8 threads.
#include "fragment_ops_test_util.h"

#include <gtest/gtest.h>

namespace facet::test {
namespace {

// Crosses tile boundaries (64) and stamp columns, and hangs over the top edge.
const Scissor kBox{true, 13, 9, 77, 90};

bool insideBox(const Scissor& box, int x, int y) {
    return x >= box.x && x < box.x + box.width && y >= box.y && y < box.y + box.height;
}

class ScissorScenes : public ::testing::TestWithParam<OpsScene> {};

TEST_P(ScissorScenes, InsideTheBoxAsUnscissoredOutsideUntouched) {
    const OpsFrame plain = drawOpsScene(GetParam(), 2, [](PipelineState&, int) {});
    const std::uint32_t old = packRgba8(kOpsOldColor);
    for (int threads : {1, 2, 8}) {
        const OpsFrame cut =
            drawOpsScene(GetParam(), threads, [](PipelineState& s, int) { s.scissor = kBox; });
        std::size_t wrong = 0, drawnInside = 0;
        for (int y = 0; y < kOpsHeight; ++y)
            for (int x = 0; x < kOpsWidth; ++x) {
                const std::size_t i = std::size_t(y) * kOpsWidth + x;
                if (insideBox(kBox, x, y)) {
                    wrong += cut.color[i] != plain.color[i] || cut.depth[i] != plain.depth[i];
                    drawnInside += plain.color[i] != old;
                } else {
                    wrong += cut.color[i] != old || cut.depth[i] != 1.0f;
                }
            }
        EXPECT_EQ(wrong, 0u) << threads << " threads";
        EXPECT_GT(drawnInside, 500u);
    }
}

TEST_P(ScissorScenes, EmptyOrNegativeBoxDrawsNothing) {
    for (const Scissor& box : {Scissor{true, 10, 10, 0, 30}, Scissor{true, 10, 10, -5, 30},
                               Scissor{true, 500, 0, 10, 10}}) {
        const OpsFrame cut =
            drawOpsScene(GetParam(), 2, [&](PipelineState& s, int) { s.scissor = box; });
        for (std::uint32_t p : cut.color) ASSERT_EQ(p, packRgba8(kOpsOldColor));
        for (float d : cut.depth) ASSERT_EQ(d, 1.0f);
    }
}

TEST_P(ScissorScenes, DisabledBoxIsIgnored) {
    const OpsFrame plain = drawOpsScene(GetParam(), 2, [](PipelineState&, int) {});
    const OpsFrame off = drawOpsScene(GetParam(), 2, [](PipelineState& s, int) {
        s.scissor = kBox;
        s.scissor.enabled = false;
    });
    EXPECT_TRUE(off.color == plain.color);
    EXPECT_TRUE(off.depth == plain.depth);
}

INSTANTIATE_TEST_SUITE_P(AllPaths, ScissorScenes,
                         ::testing::Values(OpsScene::Triangles, OpsScene::TexturedTriangles,
                                           OpsScene::FoggedTriangles, OpsScene::Lines,
                                           OpsScene::Points, OpsScene::PolygonLines),
                         [](const auto& p) { return std::string(opsSceneName(p.param)); });

// 4.2.3: Clear writes only inside the scissor box, through the colour mask, in tiles with and
// without primitives (the in-cache and the streaming clear).
TEST(Scissor, ClearWritesOnlyInsideTheBox) {
    const glm::vec4 clearColor{0.9f, 0.05f, 0.6f, 1.0f};
    TriangleSoup small;
    small.add({2, 2}, {10, 2}, {2, 10}, 0.5f);
    for (int threads : {1, 2, 8})
        for (const ColorMask& mask : {ColorMask{}, ColorMask{true, false, true, false}}) {
            Renderer r(threads);
            Framebuffer fb;
            fb.resize(kOpsWidth, kOpsHeight);
            r.clear(fb, kClearColor | kClearDepth, kOpsOldColor, 0.25f);
            PipelineState s = windowState(kOpsWidth, kOpsHeight);
            s.colorMask = {false, false, false, false}; // touches tile 0 only, writes nothing
            r.drawTriangles(fb, s, {small.positions, {}, {}}, small.indices);
            PipelineState clearState;
            clearState.scissor = kBox;
            clearState.colorMask = mask;
            r.clear(fb, kClearColor | kClearDepth, ClearValues{clearColor, 0.75f}, clearState);
            r.finish();
            const std::uint32_t inside =
                maskedColor(packRgba8(clearColor), packRgba8(kOpsOldColor), colorWriteBits(mask));
            std::size_t wrong = 0;
            for (int y = 0; y < kOpsHeight; ++y)
                for (int x = 0; x < kOpsWidth; ++x) {
                    const bool in = insideBox(kBox, x, y);
                    wrong += fb.colorAt(x, y) != (in ? inside : packRgba8(kOpsOldColor));
                    wrong += fb.depthAt(x, y) != (in ? 0.75f : 0.25f);
                }
            EXPECT_EQ(wrong, 0u) << threads << " threads";
        }
}

TEST(Scissor, ClearWithAnEmptyBoxClearsNothing) {
    Renderer r(2);
    Framebuffer fb;
    fb.resize(kOpsWidth, kOpsHeight);
    r.clear(fb, kClearColor | kClearDepth, kOpsOldColor, 0.25f);
    PipelineState clearState;
    clearState.scissor = {true, 5, 5, 0, 0};
    r.clear(fb, kClearColor | kClearDepth, ClearValues{{1, 1, 1, 1}, 0.5f}, clearState);
    clearState.scissor = {true, -50, -50, 20, 20}; // wholly below and left of the framebuffer
    r.clear(fb, kClearColor | kClearDepth, ClearValues{{1, 1, 1, 1}, 0.5f}, clearState);
    r.finish();
    for (std::uint32_t p : fb.color) ASSERT_EQ(p, packRgba8(kOpsOldColor));
    for (float d : fb.depth) ASSERT_EQ(d, 0.25f);
}

// The state overload with the scissor off is the plain clear, and a box larger than the
// framebuffer (with x + width beyond INT_MAX) clears it all.
TEST(Scissor, UnscissoredAndHugeBoxClearsEqualThePlainClear) {
    Renderer r(2);
    Framebuffer a, b, c;
    for (Framebuffer* fb : {&a, &b, &c}) fb->resize(kOpsWidth, kOpsHeight);
    r.clear(a, kClearColor | kClearDepth, {0.3f, 0.6f, 0.9f, 1.0f}, 0.5f);
    r.finish();
    r.clear(b, kClearColor | kClearDepth, ClearValues{{0.3f, 0.6f, 0.9f, 1.0f}, 0.5f},
            PipelineState{});
    r.finish();
    PipelineState huge;
    huge.scissor = {true, -10, -10, 0x7fffffff, 0x7fffffff};
    r.clear(c, kClearColor | kClearDepth, ClearValues{{0.3f, 0.6f, 0.9f, 1.0f}, 0.5f}, huge);
    r.finish();
    EXPECT_TRUE(a.color == b.color && a.depth == b.depth);
    EXPECT_TRUE(a.color == c.color && a.depth == c.depth);
}

} // namespace
} // namespace facet::test
