// Blending (OpenGL 2.1, 4.1.8, GL 1.4's factors and equations) on every rasteriser path: exact
// colour bytes against blendPixel() applied fragment by fragment in drawing order, the lane form
// against the scalar one for every factor pair and equation, hand-computed bytes of the llvmpipe
// arithmetic, and 1, 2 and 8 threads identical.
#include "fragment_ops_test_util.h"
#include "raster/blend.h"
#include "raster/fragment_ops.h"

#include <gtest/gtest.h>

namespace facet::test {
namespace {

const BlendFactor kFactors[] = {BlendFactor::Zero,
                                BlendFactor::One,
                                BlendFactor::SrcColor,
                                BlendFactor::OneMinusSrcColor,
                                BlendFactor::DstColor,
                                BlendFactor::OneMinusDstColor,
                                BlendFactor::SrcAlpha,
                                BlendFactor::OneMinusSrcAlpha,
                                BlendFactor::DstAlpha,
                                BlendFactor::OneMinusDstAlpha,
                                BlendFactor::SrcAlphaSaturate,
                                BlendFactor::ConstantColor,
                                BlendFactor::OneMinusConstantColor,
                                BlendFactor::ConstantAlpha,
                                BlendFactor::OneMinusConstantAlpha};
const BlendEquation kEquations[] = {BlendEquation::Add, BlendEquation::Subtract,
                                    BlendEquation::ReverseSubtract, BlendEquation::Min,
                                    BlendEquation::Max};

std::uint32_t rgba(int r, int g, int b, int a) {
    return std::uint32_t(r) | std::uint32_t(g) << 8 | std::uint32_t(b) << 16 |
           std::uint32_t(a) << 24;
}

BlendSetup setupOf(BlendFactor src, BlendFactor dst, BlendEquation eq = BlendEquation::Add,
                   glm::vec4 color = {0, 0, 0, 0}) {
    return prepareBlend(Blend{true, src, dst, eq, color});
}

TEST(Blending, HandComputedBytes) {
    const std::uint32_t src = rgba(200, 100, 50, 128), dst = rgba(10, 20, 30, 255);
    // SRC_ALPHA / ONE_MINUS_SRC_ALPHA (128, 127), each product (t + (t >> 8) + 128) >> 8:
    // r = 200 * 128 -> 100, 10 * 127 -> 5: 105; g = 50 + 10; b = 25 + 15; a = 64 + 127.
    EXPECT_EQ(blendPixel(setupOf(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha), src, dst),
              rgba(105, 60, 40, 191));
    // ONE / ONE saturates.
    EXPECT_EQ(blendPixel(setupOf(BlendFactor::One, BlendFactor::One), src, dst),
              rgba(210, 120, 80, 255));
    // DST_COLOR / ZERO (modulate): (t + (t >> 8) + 128) >> 8, t = 200 * 10 = 2000: 8;
    // 100 * 20 = 2000: 8; 50 * 30 = 1500: 6; 128 * 255 = 32640: 128.
    EXPECT_EQ(blendPixel(setupOf(BlendFactor::DstColor, BlendFactor::Zero), src, dst),
              rgba(8, 8, 6, 128));
    // REVERSE_SUBTRACT ONE / ONE: d - s clamped at 0.
    EXPECT_EQ(
        blendPixel(setupOf(BlendFactor::One, BlendFactor::One, BlendEquation::ReverseSubtract), src,
                   dst),
        rgba(0, 0, 0, 127));
    EXPECT_EQ(
        blendPixel(setupOf(BlendFactor::Zero, BlendFactor::Zero, BlendEquation::Min), src, dst),
        rgba(10, 20, 30, 128));
    EXPECT_EQ(
        blendPixel(setupOf(BlendFactor::Zero, BlendFactor::Zero, BlendEquation::Max), src, dst),
        rgba(200, 100, 50, 255));
    // SRC_ALPHA_SATURATE / ONE over a destination alpha of 200: f = min(128, 55) = 55 for RGB,
    // 255 for alpha: r = 200 * 55 = 11000: (11000 + 42 + 128) >> 8 = 43, plus 10.
    EXPECT_EQ(blendPixel(setupOf(BlendFactor::SrcAlphaSaturate, BlendFactor::One), src,
                         rgba(10, 20, 30, 200)),
              rgba(53, 42, 41, 255));
    // CONSTANT_ALPHA / ONE_MINUS_CONSTANT_ALPHA with glBlendColor alpha 0.25 (64, 191):
    // r = 200 * 64 -> 50, 10 * 191 -> 7: 57.
    EXPECT_EQ(blendPixel(setupOf(BlendFactor::ConstantAlpha, BlendFactor::OneMinusConstantAlpha,
                                 BlendEquation::Add, {0, 0, 0, 0.25f}),
                         src, dst) &
                  0xff,
              57u);
}

// lp_build_mul_norm's approximation of x * f / 255: the rounded value except at a few products
// just above a half (136.502 gives 136), and exact at f = 0 and f = 255.
TEST(Blending, ProductsAreRoundedQuotientsWithinAByte) {
    BlendSetup b = setupOf(BlendFactor::DstColor, BlendFactor::Zero);
    int rounded = 0;
    for (int x = 0; x < 256; ++x)
        for (int f = 0; f < 256; ++f) {
            const int got = int(blendPixel(b, rgba(x, 0, 0, 0), rgba(f, 0, 0, 0)) & 0xff);
            ASSERT_NEAR(got, x * f / 255.0, 0.51) << x << " " << f;
            rounded += got == (x * f + 127) / 255;
            if (f == 255) {
                ASSERT_EQ(got, x);
            }
            if (f == 0) {
                ASSERT_EQ(got, 0);
            }
        }
    EXPECT_GT(rounded, 65536 - 200);
}

TEST(Blending, LanesEqualPixelsForEveryFactorAndEquation) {
    std::mt19937 rng(99);
    std::uniform_int_distribution<std::uint32_t> word;
    for (BlendFactor src : kFactors)
        for (BlendFactor dst : kFactors)
            for (BlendEquation eq : kEquations) {
                const BlendSetup b = setupOf(src, dst, eq, {0.3f, 0.7f, 0.1f, 0.55f});
                for (int round = 0; round < 8; ++round) {
                    IntLanes s, d;
                    for (int k = 0; k < kLanes; ++k) {
                        s[k] = std::int32_t(word(rng));
                        d[k] = std::int32_t(word(rng));
                    }
                    if (round == 0) { // the extremes
                        s = IntLanes{0, -1, 0, -1, 0x00ffffff, -1, 0x7f7f7f7f, 0x01010101};
                        d = IntLanes{
                            0, 0, -1, -1, -1, 0x00ffffff, std::int32_t(0x80808080u), 0x01010101};
                    }
                    const IntLanes r = blendLanes(b, s, d);
                    for (int k = 0; k < kLanes; ++k)
                        ASSERT_EQ(std::uint32_t(r[k]),
                                  blendPixel(b, std::uint32_t(s[k]), std::uint32_t(d[k])))
                            << int(src) << " " << int(dst) << " " << int(eq);
                }
            }
}

TEST(Blending, OneZeroAndOpaqueOrClearSourcesAreExact) {
    std::mt19937 rng(5);
    std::uniform_int_distribution<std::uint32_t> word;
    const BlendSetup replace = setupOf(BlendFactor::One, BlendFactor::Zero);
    const BlendSetup keep = setupOf(BlendFactor::Zero, BlendFactor::One);
    const BlendSetup over = setupOf(BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha);
    for (int i = 0; i < 10000; ++i) {
        const std::uint32_t s = word(rng), d = word(rng);
        ASSERT_EQ(blendPixel(replace, s, d), s);
        ASSERT_EQ(blendPixel(keep, s, d), d);
        ASSERT_EQ(blendPixel(over, s | 0xff000000u, d), s | 0xff000000u); // opaque source
        ASSERT_EQ(blendPixel(over, s & 0x00ffffffu, d), d);               // clear source
    }
}

class BlendScenes : public ::testing::TestWithParam<OpsScene> {};

// The blended scene (depth test off, as transparent passes do with depth writes off) equals
// blendPixel() then the colour mask applied to each fragment in order over the old colour.
TEST_P(BlendScenes, EveryFragmentBlendedInOrder) {
    const OpsScene scene = GetParam();
    struct Case {
        Blend blend;
        ColorMask mask;
    };
    const Case cases[] = {
        {{true, BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha}, {}},
        {{true, BlendFactor::One, BlendFactor::One}, {}},
        {{true, BlendFactor::DstColor, BlendFactor::SrcAlphaSaturate,
          BlendEquation::ReverseSubtract},
         {true, false, true, true}},
        {{true,
          BlendFactor::ConstantColor,
          BlendFactor::OneMinusSrcColor,
          BlendEquation::Max,
          {0.2f, 0.9f, 0.4f, 0.6f}},
         {}},
    };
    for (const Case& c : cases) {
        const auto unblended = [&](PipelineState& s, int) {
            s.depthTest = false;
            s.colorMask = {};
        };
        ColorBuffer expected(std::size_t(kOpsWidth) * kOpsHeight, packRgba8(kOpsOldColor));
        FragmentState f;
        f.blend = prepareBlend(c.blend);
        f.colorBits = colorWriteBits(c.mask);
        std::size_t fragments = 0;
        forEachOpsElement(scene, unblended, [&](const Framebuffer& fb) {
            for (std::size_t p = 0; p < expected.size(); ++p)
                if (fb.stencil[p] != 0) {
                    ASSERT_EQ(fb.stencil[p], 1) << "an element wrote a pixel twice";
                    expected[p] = fragmentColorPixel(f, fb.color[p], expected[p]);
                    ++fragments;
                }
        });
        ASSERT_GT(fragments, 2000u);
        for (int threads : {1, 2, 8}) {
            const OpsFrame frame = drawOpsScene(scene, threads, [&](PipelineState& s, int) {
                s.depthTest = false;
                s.blend = c.blend;
                s.colorMask = c.mask;
            });
            std::size_t wrong = 0;
            for (std::size_t p = 0; p < expected.size(); ++p)
                wrong += frame.color[p] != expected[p];
            EXPECT_EQ(wrong, 0u) << "src " << int(c.blend.src) << ", " << threads << " threads";
            EXPECT_TRUE(frame.stencil.empty());
        }
    }
}

// Blending ONE / ZERO with ADD is the unblended write: the fragment_ops path must give the plain
// path's bytes (depth test on, both passes).
TEST_P(BlendScenes, OneZeroEqualsThePlainPath) {
    const OpsFrame plain = drawOpsScene(GetParam(), 2, [](PipelineState&, int) {});
    const OpsFrame ops =
        drawOpsScene(GetParam(), 2, [](PipelineState& s, int) { s.blend.enabled = true; });
    EXPECT_TRUE(ops.color == plain.color);
    EXPECT_TRUE(ops.depth == plain.depth);
}

INSTANTIATE_TEST_SUITE_P(AllPaths, BlendScenes,
                         ::testing::Values(OpsScene::Triangles, OpsScene::TexturedTriangles,
                                           OpsScene::FoggedTriangles, OpsScene::Lines,
                                           OpsScene::Points, OpsScene::PolygonLines),
                         [](const auto& p) { return std::string(opsSceneName(p.param)); });

// 2.14.1: the lit colour's alpha is the material's diffuse alpha, and a texture's alpha
// modulates it (3.8.13, MODULATE): what blending reads as the source alpha.
TEST(Blending, FragmentAlphaIsDiffuseAlphaTimesTextureAlpha) {
    TriangleSoup quad;
    quad.add({0, 0}, {16, 0}, {16, 16});
    quad.add({0, 0}, {16, 16}, {0, 16});
    std::vector<glm::vec3> normals(quad.positions.size(), glm::vec3(0, 0, 1));
    for (bool textured : {false, true}) {
        Renderer r(1);
        Framebuffer fb;
        fb.resize(16, 16);
        r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
        PipelineState s = windowState(16, 16);
        s.lighting = true;
        s.frontMaterial.diffuse = {0.8f, 0.8f, 0.8f, 0.4f};
        const Texture texture =
            makeTexture(1, 1, TextureFormat::Rgba, std::vector<std::uint8_t>{255, 255, 255, 128});
        std::vector<glm::vec2> st(quad.positions.size(), glm::vec2(0.5f, 0.5f));
        VertexArrays arrays{quad.positions, normals, {}};
        if (textured) {
            s.texture.enabled = true;
            s.texture.texture = &texture;
            arrays.texCoords = st;
        }
        r.drawTriangles(fb, s, arrays, quad.indices);
        r.finish();
        const int alpha = int(fb.colorAt(8, 8) >> 24);
        EXPECT_EQ(alpha, textured ? quantizeUnorm8(0.4f * (128.0f / 255.0f)) : 102) << textured;
    }
}

} // namespace
} // namespace facet::test
