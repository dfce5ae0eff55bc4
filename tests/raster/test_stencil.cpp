// The stencil test (OpenGL 2.1, 4.1.5, with GL 1.4's INCR_WRAP / DECR_WRAP) on every rasteriser
// path (triangles: micro, row-span, stamp and large-triangle walks; textured and fogged
// triangles; lines, points, polygon-mode edges and vertices) and on glClear (4.2.3). Exact
// stencil values against a per-fragment count made with the plain path, exact colour and depth
// against the plain path, for 1, 2 and 8 threads.
#include "fragment_ops_test_util.h"
#include "raster/stencil.h"

#include <gtest/gtest.h>

namespace facet::test {
namespace {

const OpsScene kAllScenes[] = {OpsScene::Triangles,       OpsScene::TexturedTriangles,
                               OpsScene::FoggedTriangles, OpsScene::Lines,
                               OpsScene::Points,          OpsScene::PolygonLines};

TEST(Stencil, ActionsOnEveryValue) {
    for (int v = 0; v < 256; ++v) {
        const auto s = std::uint8_t(v);
        EXPECT_EQ(stencilAction(StencilOp::Keep, s, 77), v);
        EXPECT_EQ(stencilAction(StencilOp::Zero, s, 77), 0);
        EXPECT_EQ(stencilAction(StencilOp::Replace, s, 77), 77);
        EXPECT_EQ(stencilAction(StencilOp::Incr, s, 77), std::min(v + 1, 255));
        EXPECT_EQ(stencilAction(StencilOp::Decr, s, 77), std::max(v - 1, 0));
        EXPECT_EQ(stencilAction(StencilOp::Invert, s, 77), 255 - v);
        EXPECT_EQ(stencilAction(StencilOp::IncrWrap, s, 77), (v + 1) % 256);
        EXPECT_EQ(stencilAction(StencilOp::DecrWrap, s, 77), (v + 255) % 256);
    }
    // The lane form gives the same values.
    for (StencilOp op :
         {StencilOp::Keep, StencilOp::Zero, StencilOp::Replace, StencilOp::Incr, StencilOp::Decr,
          StencilOp::Invert, StencilOp::IncrWrap, StencilOp::DecrWrap})
        for (int v0 = 0; v0 < 256; v0 += 8) {
            IntLanes s;
            for (int k = 0; k < kLanes; ++k) s[k] = v0 + k;
            const IntLanes r = stencilActionLanes(op, s, 77);
            for (int k = 0; k < kLanes; ++k)
                ASSERT_EQ(r[k], stencilAction(op, std::uint8_t(v0 + k), 77)) << int(op);
        }
    EXPECT_EQ(stencilWrite(0xab, 0x12, 0xf0), 0xa2);
    EXPECT_EQ(clampedStencil(StencilState{true, CompareFunc::Always, 300}).ref, 255);
    EXPECT_EQ(clampedStencil(StencilState{true, CompareFunc::Always, -4}).ref, 0);
}

TEST(Stencil, ComparisonsUseTheMaskedReferenceFirst) {
    // (ref & mask) func (stored & mask): Less passes when the reference is below.
    StencilState s;
    s.ref = 0x15;
    s.valueMask = 0x0f; // ref & mask = 5
    struct Case {
        CompareFunc func;
        bool below, equal, above; // results for stored & mask = 9, 5, 2
    };
    const Case cases[] = {
        {CompareFunc::Never, false, false, false},      {CompareFunc::Less, true, false, false},
        {CompareFunc::Equal, false, true, false},       {CompareFunc::LessEqual, true, true, false},
        {CompareFunc::Greater, false, false, true},     {CompareFunc::NotEqual, true, false, true},
        {CompareFunc::GreaterEqual, false, true, true}, {CompareFunc::Always, true, true, true}};
    for (const Case& c : cases) {
        s.func = c.func;
        EXPECT_EQ(stencilPasses(s, 0xf9), c.below) << int(c.func);
        EXPECT_EQ(stencilPasses(s, 0x35), c.equal) << int(c.func);
        EXPECT_EQ(stencilPasses(s, 0x02), c.above) << int(c.func);
        const IntLanes lanes = stencilPassLanes(s, IntLanes{0xf9, 0x35, 0x02, 0, 0, 0, 0, 0});
        EXPECT_EQ(lanes[0] != 0, c.below);
        EXPECT_EQ(lanes[1] != 0, c.equal);
        EXPECT_EQ(lanes[2] != 0, c.above);
    }
}

class StencilScenes : public ::testing::TestWithParam<OpsScene> {};

// Stencil on with ALWAYS / KEEP: the fragment_ops path must give the plain path's colour and
// depth bit for bit, and leave the stencil plane as it was.
TEST_P(StencilScenes, AlwaysKeepEqualsThePlainPath) {
    const OpsFrame plain = drawOpsScene(GetParam(), 2, [](PipelineState&, int) {});
    const OpsFrame ops =
        drawOpsScene(GetParam(), 2, [](PipelineState& s, int) { s.stencil.enabled = true; });
    EXPECT_TRUE(ops.color == plain.color);
    EXPECT_TRUE(ops.depth == plain.depth);
    ASSERT_EQ(ops.stencil.size(), ops.color.size());
    for (std::uint8_t v : ops.stencil) ASSERT_EQ(v, 0);
    EXPECT_TRUE(plain.stencil.empty()) << "a frame without stencil allocated the plane";
}

// Exact counts: depth-pass fragments (dppass INCR_WRAP), depth-fail fragments (dpfail
// INCR_WRAP), all fragments with the depth test off, and stencil-fail fragments (NEVER, fail
// INCR_WRAP: then neither depth nor colour changes).
TEST_P(StencilScenes, ActionsCountTheFragmentsOfEachOutcome) {
    const OpsScene scene = GetParam();
    const std::vector<int> all = opsFragmentCounts(scene, false);
    const std::vector<int> passing = opsFragmentCounts(scene, true);
    std::size_t twice = 0;
    for (int c : all) twice += c >= 2;
    ASSERT_GT(twice, 200u) << "too few pixels with overlapping fragments";
    struct Run {
        const char* name;
        StencilState stencil;
        bool depthTest;
        std::function<int(std::size_t)> expected;
    };
    const Run runs[] = {
        {"dppass",
         {true, CompareFunc::Always, 0, 0xff, StencilOp::Keep, StencilOp::Keep,
          StencilOp::IncrWrap},
         true,
         [&](std::size_t p) { return passing[p] & 0xff; }},
        {"dpfail",
         {true, CompareFunc::Always, 0, 0xff, StencilOp::Keep, StencilOp::IncrWrap,
          StencilOp::Keep},
         true,
         [&](std::size_t p) { return (all[p] - passing[p]) & 0xff; }},
        {"depth off",
         {true, CompareFunc::Always, 0, 0xff, StencilOp::Keep, StencilOp::Zero, StencilOp::Incr},
         false,
         [&](std::size_t p) { return std::min(all[p], 255); }},
        {"parity", // the cut-section caps: INVERT with depth off
         {true, CompareFunc::Always, 0, 0xff, StencilOp::Keep, StencilOp::Keep, StencilOp::Invert},
         false,
         [&](std::size_t p) { return (all[p] & 1) ? 0xff : 0; }},
        {"sfail",
         {true, CompareFunc::Never, 0, 0xff, StencilOp::IncrWrap, StencilOp::Zero, StencilOp::Zero},
         true,
         [&](std::size_t p) { return all[p] & 0xff; }},
    };
    for (const Run& run : runs) {
        OpsFrame first;
        for (int threads : {1, 2, 8}) {
            const OpsFrame f = drawOpsScene(scene, threads, [&](PipelineState& s, int) {
                s.stencil = run.stencil;
                s.depthTest = run.depthTest;
                if (run.stencil.func == CompareFunc::Never) return;
                s.colorMask = {false, false, false, false};
            });
            ASSERT_EQ(f.stencil.size(), f.color.size());
            std::size_t wrong = 0;
            for (std::size_t p = 0; p < f.stencil.size(); ++p)
                wrong += f.stencil[p] != run.expected(p);
            EXPECT_EQ(wrong, 0u) << run.name << ", " << threads << " threads";
            if (threads == 1)
                first = f;
            else
                EXPECT_TRUE(f.stencil == first.stencil && f.color == first.color &&
                            f.depth == first.depth)
                    << run.name << ", " << threads << " threads";
        }
        if (run.stencil.func == CompareFunc::Never) {
            // Every fragment failed the stencil test: colour and depth untouched.
            for (std::uint32_t c : first.color) ASSERT_EQ(c, packRgba8(kOpsOldColor));
            for (float d : first.depth) ASSERT_EQ(d, 1.0f);
        }
    }
}

// The stencil test as a mask: stencil cleared to 1 inside a box (a scissored clear) and to 0
// elsewhere; EQUAL 1 draws exactly what the scissor test draws, NOTEQUAL 1 the rest.
TEST_P(StencilScenes, EqualToAScissoredClearIsTheScissor) {
    const Scissor box{true, 13, 9, 77, 90};
    const auto prepare = [&](Renderer& r, Framebuffer& fb) {
        PipelineState c;
        r.clear(fb, kClearStencil, ClearValues{{}, 1, 0}, c);
        c.scissor = box;
        r.clear(fb, kClearStencil, ClearValues{{}, 1, 1}, c);
    };
    const OpsFrame scissored =
        drawOpsScene(GetParam(), 2, [&](PipelineState& s, int) { s.scissor = box; });
    const OpsFrame plain = drawOpsScene(GetParam(), 2, [](PipelineState&, int) {});
    for (int threads : {1, 2, 8}) {
        const OpsFrame equal = drawOpsScene(
            GetParam(), threads,
            [](PipelineState& s, int) {
                s.stencil.enabled = true;
                s.stencil.func = CompareFunc::Equal;
                s.stencil.ref = 1;
            },
            prepare);
        EXPECT_TRUE(equal.color == scissored.color) << threads << " threads";
        EXPECT_TRUE(equal.depth == scissored.depth) << threads << " threads";
        const OpsFrame notEqual = drawOpsScene(
            GetParam(), threads,
            [](PipelineState& s, int) {
                s.stencil.enabled = true;
                s.stencil.func = CompareFunc::NotEqual;
                s.stencil.ref = 1;
            },
            prepare);
        std::size_t wrong = 0;
        for (int y = 0; y < kOpsHeight; ++y)
            for (int x = 0; x < kOpsWidth; ++x) {
                const std::size_t i = std::size_t(y) * kOpsWidth + x;
                const bool in =
                    x >= box.x && x < box.x + box.width && y >= box.y && y < box.y + box.height;
                if (in)
                    wrong += notEqual.color[i] != packRgba8(kOpsOldColor);
                else
                    wrong += notEqual.color[i] != plain.color[i];
                wrong += notEqual.stencil[i] != (in ? 1 : 0);
            }
        EXPECT_EQ(wrong, 0u) << threads << " threads";
    }
}

INSTANTIATE_TEST_SUITE_P(AllPaths, StencilScenes, ::testing::ValuesIn(kAllScenes),
                         [](const auto& p) { return std::string(opsSceneName(p.param)); });

// REPLACE through a write mask, and a clear through the write mask (4.2.3).
TEST(Stencil, ReplaceAndClearGoThroughTheWriteMask) {
    TriangleSoup quad;
    quad.add({0, 0}, {kOpsWidth, 0}, {kOpsWidth, kOpsHeight});
    quad.add({0, 0}, {kOpsWidth, kOpsHeight}, {0, kOpsHeight});
    Renderer r(2);
    Framebuffer fb;
    fb.resize(kOpsWidth, kOpsHeight);
    PipelineState c;
    r.clear(fb, kClearStencil, ClearValues{{}, 1, 0x3c}, c);
    c.stencil.writeMask = 0x0f;
    r.clear(fb, kClearStencil, ClearValues{{}, 1, 0x1a5}, c); // 0x1a5 & 0xff = 0xa5
    r.finish();
    for (std::uint8_t v : fb.stencil) ASSERT_EQ(v, 0x35);
    PipelineState s = windowState(kOpsWidth, kOpsHeight);
    s.stencil = {
        true, CompareFunc::Equal, 0x05, 0x0f, StencilOp::Zero, StencilOp::Zero, StencilOp::Replace,
        0xf0};
    s.stencil.ref = 0xc5;
    r.drawTriangles(fb, s, {quad.positions, {}, {}}, quad.indices);
    r.finish();
    for (std::uint8_t v : fb.stencil) ASSERT_EQ(v, 0xc5); // (0xc5 & 0xf0) | (0x35 & 0x0f)
    // A write mask of 0 leaves a stencil clear out.
    c.stencil.writeMask = 0;
    r.clear(fb, kClearStencil, ClearValues{{}, 1, 0}, c);
    r.finish();
    for (std::uint8_t v : fb.stencil) ASSERT_EQ(v, 0xc5);
}

TEST(Stencil, DecrementsStopAtZeroAndWrap) {
    TriangleSoup quad;
    quad.add({0, 0}, {kOpsWidth, 0}, {kOpsWidth, kOpsHeight});
    quad.add({0, 0}, {kOpsWidth, kOpsHeight}, {0, kOpsHeight});
    for (StencilOp op : {StencilOp::Decr, StencilOp::DecrWrap}) {
        Renderer r(2);
        Framebuffer fb;
        fb.resize(kOpsWidth, kOpsHeight);
        r.clear(fb, kClearStencil, ClearValues{{}, 1, 2}, PipelineState{});
        PipelineState s = windowState(kOpsWidth, kOpsHeight);
        s.stencil.enabled = true;
        s.stencil.depthPass = op;
        for (int k = 0; k < 3; ++k) r.drawTriangles(fb, s, {quad.positions, {}, {}}, quad.indices);
        r.finish();
        for (std::uint8_t v : fb.stencil) ASSERT_EQ(v, op == StencilOp::Decr ? 0 : 255);
    }
}

// Frames that never use stencil leave the plane unallocated; resize keeps an allocated one.
TEST(Stencil, PlaneIsAllocatedOnFirstUse) {
    Renderer r(2);
    Framebuffer fb;
    fb.resize(kOpsWidth, kOpsHeight);
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 1});
    r.finish();
    EXPECT_TRUE(fb.stencil.empty());
    r.clear(fb, kClearStencil, ClearValues{{}, 1, 9}, PipelineState{});
    r.finish();
    ASSERT_EQ(fb.stencil.size(), fb.color.size());
    EXPECT_EQ(fb.stencilAt(5, 7), 9);
    fb.resize(40, 30);
    EXPECT_EQ(fb.stencil.size(), 1200u);
}

} // namespace
} // namespace facet::test
