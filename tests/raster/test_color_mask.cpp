// glColorMask (OpenGL 2.1, 4.2.2) on every colour write: triangles (micro, row-span, stamp and
// large-triangle paths, textured and fogged), lines, points and clears (4.2.3). A masked frame
// must equal the unmasked frame in the enabled channels and the old colour in the others, byte
// for byte; depth is written as without the mask.
#include "raster/color_mask.h"
#include "raster/texture.h"
#include "raster_test_util.h"

#include <gtest/gtest.h>
#include <random>

namespace facet::test {
namespace {

// Not multiples of the tile size or the stamp: the last tile column is 5 pixels wide (the
// stamp walk of narrow clips) and stamps hang over the right and top edges (the per-pixel path).
constexpr int kWidth = 133, kHeight = 71;
const glm::vec4 kOldColor{0.1f, 0.45f, 0.7f, 0.3f};

enum class Scene { Triangles, TexturedTriangles, Lines, Points };

struct RandomGeometry {
    std::vector<glm::vec3> positions;
    std::vector<glm::u8vec4> colors;
    std::vector<glm::vec2> texCoords;
    std::vector<std::uint32_t> indices;
};

// Triangles of every size (micro, small, large), each vertex with its own colour and depth, so
// depth tests fail for some fragments and pass for others.
RandomGeometry randomGeometry(int perPrimitive, int count) {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> x(-10, kWidth + 10), y(-10, kHeight + 10);
    std::uniform_real_distribution<float> z(-0.9f, 0.9f), unit(0, 1);
    std::uniform_int_distribution<int> byte(0, 255);
    const float sizes[] = {1.5f, 6, 20, 90};
    RandomGeometry g;
    for (int i = 0; i < count; ++i) {
        const glm::vec2 centre{x(rng), y(rng)};
        const float size = sizes[i % 4];
        for (int k = 0; k < perPrimitive; ++k) {
            g.indices.push_back(std::uint32_t(g.positions.size()));
            g.positions.push_back(
                {centre + size * glm::vec2(unit(rng) - 0.5f, unit(rng) - 0.5f), z(rng)});
            g.colors.push_back({byte(rng), byte(rng), byte(rng), byte(rng)});
            g.texCoords.push_back({unit(rng) * 2, unit(rng) * 2});
        }
    }
    return g;
}

struct Frame {
    ColorBuffer color;
    DepthBuffer depth;
};

// The scene drawn over kOldColor (depth cleared to 1) with `mask`.
Frame drawScene(Scene scene, ColorMask mask, int threads) {
    Renderer r(threads);
    Framebuffer fb;
    fb.resize(kWidth, kHeight);
    r.clear(fb, kClearColor | kClearDepth, kOldColor);
    PipelineState s = windowState(kWidth, kHeight);
    s.colorMask = mask;
    s.depthTest = true;
    const Texture texture =
        makeTexture(2, 2, TextureFormat::Rgba,
                    std::vector<std::uint8_t>{255, 40, 0, 200, 10, 250, 90, 255, 0, 60, 255, 128,
                                              200, 200, 200, 30});
    const int per = scene == Scene::Lines ? 2 : scene == Scene::Points ? 1 : 3;
    const RandomGeometry g = randomGeometry(per, 400);
    VertexArrays arrays{g.positions, {}, g.colors};
    arrays.texCoords = g.texCoords;
    for (int pass = 0; pass < 2; ++pass) {
        // The second pass: GL_LEQUAL (the general depth path) and flat shading.
        if (pass == 1) {
            s.depthFunc = CompareFunc::LessEqual;
            s.shadeModel = ShadeModel::Flat;
            s.lineWidth = 3;
            s.pointSize = 4;
        }
        switch (scene) {
        case Scene::Triangles:
            r.drawTriangles(fb, s, arrays, g.indices);
            break;
        case Scene::TexturedTriangles: {
            // Pass 0 textured (the fragment queue), pass 1 fogged only (the stamp write of
            // raster/textured_triangle.cpp).
            PipelineState t = s;
            t.texture.enabled = pass == 0;
            t.texture.texture = &texture;
            t.texture.sampler.minFilter = TextureFilter::Nearest;
            t.texture.sampler.magFilter = TextureFilter::Nearest;
            t.fog.enabled = pass == 1;
            t.fog.color = {0.9f, 0.1f, 0.5f, 0.7f};
            r.drawTriangles(fb, t, arrays, g.indices);
            break;
        }
        case Scene::Lines:
            r.drawLines(fb, s, arrays, g.indices);
            break;
        case Scene::Points:
            r.drawPoints(fb, s, arrays, g.indices);
            break;
        }
    }
    r.finish();
    return {fb.color, fb.depth};
}

const ColorMask kOneChannel[] = {{true, false, false, false},
                                 {false, true, false, false},
                                 {false, false, true, false},
                                 {false, false, false, true}};

class ColorMaskScenes : public ::testing::TestWithParam<Scene> {};

TEST_P(ColorMaskScenes, EachChannelAloneKeepsTheOtherBytesOfTheOldColour) {
    const Frame unmasked = drawScene(GetParam(), ColorMask{}, 2);
    const std::uint32_t old = packRgba8(kOldColor);
    std::size_t drawn = 0;
    for (std::uint32_t p : unmasked.color) drawn += p != old;
    ASSERT_GT(drawn, unmasked.color.size() / 4); // the scene writes many pixels
    for (const ColorMask& mask : kOneChannel) {
        const std::uint32_t bits = colorWriteBits(mask);
        const Frame masked = drawScene(GetParam(), mask, 2);
        std::size_t wrong = 0;
        for (std::size_t i = 0; i < masked.color.size(); ++i)
            wrong += masked.color[i] != ((unmasked.color[i] & bits) | (old & ~bits));
        EXPECT_EQ(wrong, 0u) << "bits " << std::hex << bits;
        EXPECT_TRUE(masked.depth == unmasked.depth) << "bits " << std::hex << bits;
    }
}

TEST_P(ColorMaskScenes, AllChannelsOffWritesDepthOnly) {
    const Frame unmasked = drawScene(GetParam(), ColorMask{}, 2);
    const Frame masked = drawScene(GetParam(), ColorMask{false, false, false, false}, 2);
    for (std::uint32_t p : masked.color) ASSERT_EQ(p, packRgba8(kOldColor));
    EXPECT_TRUE(masked.depth == unmasked.depth);
    std::size_t written = 0;
    for (float d : masked.depth) written += d != 1.0f;
    EXPECT_GT(written, masked.depth.size() / 4);
}

TEST_P(ColorMaskScenes, SameForOneTwoAndEightThreads) {
    const ColorMask mask{true, false, true, false};
    const Frame one = drawScene(GetParam(), mask, 1);
    for (int threads : {2, 8}) {
        const Frame other = drawScene(GetParam(), mask, threads);
        EXPECT_TRUE(other.color == one.color) << threads << " threads";
        EXPECT_TRUE(other.depth == one.depth) << threads << " threads";
    }
}

INSTANTIATE_TEST_SUITE_P(AllPrimitives, ColorMaskScenes,
                         ::testing::Values(Scene::Triangles, Scene::TexturedTriangles, Scene::Lines,
                                           Scene::Points));

TEST(ColorMask, WriteBitsAreTheBytesOfPackRgba8) {
    EXPECT_EQ(colorWriteBits({}), kAllChannels);
    EXPECT_EQ(colorWriteBits({false, false, false, false}), 0u);
    EXPECT_EQ(colorWriteBits(kOneChannel[0]), packRgba8({1, 0, 0, 0}));
    EXPECT_EQ(colorWriteBits(kOneChannel[1]), packRgba8({0, 1, 0, 0}));
    EXPECT_EQ(colorWriteBits(kOneChannel[2]), packRgba8({0, 0, 1, 0}));
    EXPECT_EQ(colorWriteBits(kOneChannel[3]), packRgba8({0, 0, 0, 1}));
    EXPECT_EQ(maskedColor(0x11223344u, 0xaabbccddu, 0x00ff00ffu), 0xaa22cc44u);
}

// 4.2.3: Clear writes through the colour mask, in tiles with and without primitives (the
// streaming clear of empty tiles and the in-cache clear), and depth is cleared whatever it is.
TEST(ColorMask, ClearWritesOnlyTheEnabledChannels) {
    const glm::vec4 clearColor{0.9f, 0.05f, 0.6f, 1.0f};
    TriangleSoup small;
    small.add({2, 2}, {10, 2}, {2, 10}, 0.5f);
    for (int threads : {1, 2, 8})
        for (const ColorMask& mask : kOneChannel) {
            Renderer r(threads);
            Framebuffer fb;
            fb.resize(kWidth, kHeight);
            r.clear(fb, kClearColor | kClearDepth, kOldColor, 0.25f);
            PipelineState s = windowState(kWidth, kHeight);
            s.colorMask = {false, false, false, false}; // touches tile 0 only, writes nothing
            r.drawTriangles(fb, s, {small.positions, {}, {}}, small.indices);
            r.clear(fb, kClearColor | kClearDepth, clearColor, 0.75f, mask);
            r.finish();
            const std::uint32_t bits = colorWriteBits(mask);
            const std::uint32_t want =
                maskedColor(packRgba8(clearColor), packRgba8(kOldColor), bits);
            std::size_t wrong = 0;
            for (std::uint32_t p : fb.color) wrong += p != want;
            EXPECT_EQ(wrong, 0u) << threads << " threads, bits " << std::hex << bits;
            for (float d : fb.depth) ASSERT_EQ(d, 0.75f);
        }
}

TEST(ColorMask, ClearWithEveryChannelMaskedClearsDepthOnly) {
    Renderer r(2);
    Framebuffer fb;
    fb.resize(kWidth, kHeight);
    r.clear(fb, kClearColor | kClearDepth, kOldColor, 0.25f);
    r.clear(fb, kClearColor | kClearDepth, {1, 1, 1, 1}, 0.5f, {false, false, false, false});
    r.finish();
    for (std::uint32_t p : fb.color) ASSERT_EQ(p, packRgba8(kOldColor));
    for (float d : fb.depth) ASSERT_EQ(d, 0.5f);
}

// A fragment that passes the depth test with every channel masked still writes depth
// (depthMask on), so a later draw behind it fails the test.
TEST(ColorMask, MaskedFragmentStillHidesWhatIsBehindIt) {
    const int w = 24, h = 24;
    TriangleSoup nearQuad, farQuad;
    nearQuad.add({0, 0}, {24, 0}, {0, 24}, 0.5f); // window z 0.25
    farQuad.add({0, 0}, {48, 0}, {0, 48}, -0.5f); // window z 0.75, covers the framebuffer
    Renderer r(2);
    Framebuffer fb;
    fb.resize(w, h);
    r.clear(fb, kClearColor | kClearDepth, kOldColor);
    PipelineState s = windowState(w, h);
    s.depthTest = true;
    PipelineState hidden = s;
    hidden.colorMask = {false, false, false, false};
    r.drawTriangles(fb, hidden, {nearQuad.positions, {}, {}}, nearQuad.indices);
    s.currentColor = {1, 0, 0, 1};
    r.drawTriangles(fb, s, {farQuad.positions, {}, {}}, farQuad.indices);
    r.finish();
    EXPECT_FLOAT_EQ(fb.depthAt(5, 5), 0.25f);
    EXPECT_EQ(fb.colorAt(5, 5), packRgba8(kOldColor));
    EXPECT_EQ(fb.colorAt(20, 20), packRgba8({1, 0, 0, 1})); // outside the near triangle
}

} // namespace
} // namespace facet::test
