// Points (3.3): the squares of sizes 1, 2 and 3 around sub-pixel positions, size rounding and
// clamping, clipping by the vertex, the depth test, lighting (front colour) and flat colours, and
// fog and texturing with the vertex's coordinates (3.8, 3.10).
#include "raster/fog.h"
#include "raster/point_raster.h"
#include "raster/texture.h"
#include "raster_test_util.h"

#include <cmath>
#include <gtest/gtest.h>
#include <set>
#include <utility>

namespace facet::test {
namespace {

using PixelSet = std::set<std::pair<int, int>>;

PixelSet drawnPixels(const Framebuffer& fb) {
    PixelSet out;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x)
            if (fb.colorAt(x, y) != 0) out.insert({x, y});
    return out;
}

PixelSet square(int x0, int y0, int size) {
    PixelSet s;
    for (int y = y0; y < y0 + size; ++y)
        for (int x = x0; x < x0 + size; ++x) s.insert({x, y});
    return s;
}

// One point of `size` at window position p through the Renderer.
PixelSet pointPixelsAt(glm::vec2 p, float size, int threads = 1) {
    Renderer r(threads);
    Framebuffer fb;
    fb.resize(16, 12);
    PipelineState s = windowState(16, 12);
    s.pointSize = size;
    const std::vector<glm::vec3> positions{{p, 0.0f}};
    const std::vector<std::uint32_t> indices{0};
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawPoints(fb, s, {positions, {}, {}}, indices);
    r.finish();
    return drawnPixels(fb);
}

TEST(PointRaster, SquaresOfSizeOneTwoThree) {
    EXPECT_EQ(pointPixelsAt({3.7f, 2.2f}, 1), square(3, 2, 1));
    // Even size: centred on the pixel corner nearest the point, (4, 2).
    EXPECT_EQ(pointPixelsAt({3.7f, 2.2f}, 2), square(3, 1, 2));
    // Odd size: centred on the centre of the point's pixel, (3.5, 2.5).
    EXPECT_EQ(pointPixelsAt({3.7f, 2.2f}, 3), square(2, 1, 3));
    EXPECT_EQ(pointPixelsAt({3.2f, 2.7f}, 2), square(2, 2, 2));
    // Exactly on a pixel corner.
    EXPECT_EQ(pointPixelsAt({5.0f, 5.0f}, 1), square(5, 5, 1));
    EXPECT_EQ(pointPixelsAt({5.0f, 5.0f}, 2), square(4, 4, 2));
    // Sizes round to the nearest integer.
    EXPECT_EQ(pointPixelsAt({8.5f, 6.5f}, 2.6f), square(7, 5, 3));
    EXPECT_EQ(pointPixelsAt({8.5f, 6.5f}, 0.2f), square(8, 6, 1));
}

TEST(PointRaster, SizesRoundAndClamp) {
    EXPECT_EQ(pointSizePixels(0.0f), 1);
    EXPECT_EQ(pointSizePixels(2.4f), 2);
    EXPECT_EQ(pointSizePixels(2.5f), 3);
    EXPECT_EQ(pointSizePixels(1e9f), kMaxPointSize);
    EXPECT_EQ(pointSizePixels(-3.0f), 1);
    EXPECT_EQ(pointSizePixels(std::nanf("")), 1);
    const PixelRect r = pointPixels({5 * 256 + 10, 7 * 256 + 200}, 4);
    EXPECT_EQ(r.x0, 3);
    EXPECT_EQ(r.y0, 6);
    EXPECT_EQ(r.x1, 7);
    EXPECT_EQ(r.y1, 10);
}

TEST(PointRaster, ClippedByItsVertexOnly) {
    // A big point whose centre is inside the viewport is cut by the viewport edge...
    PixelSet expected;
    for (int y = 3; y < 8; ++y)
        for (int x = 0; x < 3; ++x) expected.insert({x, y});
    EXPECT_EQ(pointPixelsAt({0.2f, 5.5f}, 5), expected);
    // ... one whose centre is outside the clip volume is dropped, though it would overlap it.
    EXPECT_TRUE(pointPixelsAt({-0.2f, 5.5f}, 5).empty());
    EXPECT_TRUE(pointPixelsAt({8.5f, 12.3f}, 9).empty());
    // Near/far and user planes drop it too.
    Renderer r(1);
    Framebuffer fb;
    fb.resize(16, 12);
    PipelineState s = windowState(16, 12);
    const std::vector<glm::vec3> positions{{4.5f, 4.5f, 0.0f}, {6.5f, 4.5f, 1.5f}, {9.5f, 4.5f, 0}};
    const std::vector<std::uint32_t> indices{0, 1, 2};
    s.clipPlanes[2] = {true, eyeClipPlane(s.modelview, {-1, 0, 0, 8})}; // keep x <= 8
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawPoints(fb, s, {positions, {}, {}}, indices);
    r.finish();
    EXPECT_EQ(drawnPixels(fb), square(4, 4, 1));
    EXPECT_EQ(r.lastFrameStats().pointsSubmitted, 3u);
    EXPECT_EQ(r.lastFrameStats().pointsBinned, 1u);
}

TEST(PointRaster, DepthTestAndColours) {
    Renderer r(2);
    Framebuffer fb;
    fb.resize(16, 12);
    PipelineState s = windowState(16, 12);
    s.depthTest = true;
    s.pointSize = 3;
    // Two overlapping points; the second is farther (window z 0.75 > 0.25) and loses where they
    // overlap.
    const std::vector<glm::vec3> positions{{5.5f, 5.5f, 0.5f}, {6.5f, 5.5f, -0.5f}};
    const std::vector<glm::u8vec4> colors{{255, 0, 0, 255}, {0, 255, 0, 255}};
    const std::vector<std::uint32_t> indices{0, 1};
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawPoints(fb, s, {positions, {}, colors}, indices);
    r.finish();
    PixelSet both = square(4, 4, 3);
    for (auto p : square(5, 4, 3)) both.insert(p);
    EXPECT_EQ(drawnPixels(fb), both);
    for (int y = 4; y < 7; ++y) {
        EXPECT_EQ(unpackRgba8(fb.colorAt(4, y)), glm::u8vec4(255, 0, 0, 255));
        EXPECT_EQ(unpackRgba8(fb.colorAt(6, y)), glm::u8vec4(255, 0, 0, 255));
        EXPECT_EQ(unpackRgba8(fb.colorAt(7, y)), glm::u8vec4(0, 255, 0, 255));
        EXPECT_FLOAT_EQ(fb.depthAt(6, y), 0.25f);
        EXPECT_FLOAT_EQ(fb.depthAt(7, y), 0.75f);
    }
}

TEST(PointRaster, LitWithTheFrontColour) {
    // Two-sided lighting does not apply to points (2.14.1): the front material's emission.
    Renderer r(1);
    Framebuffer fb;
    fb.resize(8, 8);
    PipelineState s = windowState(8, 8);
    s.lighting = true;
    s.lightModel.twoSide = true;
    s.lightModel.ambient = {0, 0, 0, 1};
    s.frontMaterial = {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0.2f, 0.4f, 0.6f, 1}, 0};
    s.backMaterial = {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {1, 0, 0, 1}, 0};
    s.currentNormal = {0, 0, -1}; // facing away from the viewer: still the front colour
    const std::vector<glm::vec3> positions{{3.5f, 3.5f, 0}};
    const std::vector<std::uint32_t> indices{0};
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawPoints(fb, s, {positions, {}, {}}, indices);
    r.finish();
    EXPECT_EQ(unpackRgba8(fb.colorAt(3, 3)), glm::u8vec4(51, 102, 153, 255));
}

TEST(PointRaster, SameForAnyThreadCount) {
    for (int t : {2, 3, 8}) EXPECT_EQ(pointPixelsAt({7.3f, 6.1f}, 7, t), square(4, 3, 7)) << t;
}

// Points at eye depths 0.25, 0.5 and 1 (window units, modelview the identity: |z_eye| = |z|),
// size 3, with texture coordinates s = 0.1, 0.4, 0.9 on a 4 x 1 texture.
struct FogTexturePoints {
    std::vector<glm::vec3> positions{
        {3.5f, 3.5f, -0.25f}, {8.5f, 3.5f, -0.5f}, {13.5f, 8.5f, -1.0f}};
    std::vector<glm::u8vec4> colors{{255, 255, 255, 255}, {255, 128, 0, 255}, {0, 0, 255, 255}};
    std::vector<glm::vec2> texCoords{{0.1f, 0.5f}, {0.4f, 0.5f}, {0.9f, 0.5f}};
    std::vector<std::uint32_t> indices{0, 1, 2};
    Texture texture =
        makeTexture(4, 1, TextureFormat::Rgb,
                    std::vector<std::uint8_t>{255, 0, 0, 0, 255, 0, 0, 0, 255, 200, 200, 200});

    Framebuffer draw(const PipelineState& s, int threads) const {
        Renderer r(threads);
        Framebuffer fb;
        fb.resize(16, 12);
        VertexArrays arrays{positions, {}, colors};
        arrays.texCoords = texCoords;
        r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
        r.drawPoints(fb, s, arrays, indices);
        r.finish();
        return fb;
    }
};

TEST(PointRaster, FogIsTheFogFormulaOfTheVertexDistance) {
    const FogTexturePoints points;
    PipelineState s = windowState(16, 12);
    s.pointSize = 3;
    s.fog.enabled = true;
    s.fog.color = {0.5f, 0.0f, 1.0f, 1.0f};
    const float distance[3] = {0.25f, 0.5f, 1.0f};
    const glm::ivec2 corner[3] = {{2, 2}, {7, 2}, {12, 7}};
    for (FogMode mode : {FogMode::Linear, FogMode::Exp, FogMode::Exp2}) {
        s.fog.mode = mode;
        s.fog.start = 0.0f;
        s.fog.end = 1.25f;
        s.fog.density = 1.7f;
        const Framebuffer fb = points.draw(s, 1);
        for (int k = 0; k < 3; ++k) {
            const glm::vec4 color = glm::vec4(points.colors[k]) / 255.0f;
            const std::uint32_t expected =
                packRgba8(applyFog(s.fog, fogFactor(s.fog, distance[k]), color));
            for (auto [x, y] : square(corner[k].x, corner[k].y, 3))
                EXPECT_EQ(fb.colorAt(x, y), expected) << int(mode) << " point " << k;
        }
    }
    // By hand, Linear to 1.25 at distance 1: f = 0.2, so blue (0, 0, 1) becomes
    // (0.4, 0, 1) -> (102, 0, 255).
    s.fog.mode = FogMode::Linear;
    EXPECT_EQ(unpackRgba8(points.draw(s, 1).colorAt(13, 8)), glm::u8vec4(102, 0, 255, 255));
}

TEST(PointRaster, TexturedWithTheVertexCoordinates) {
    // Every fragment of a point samples at its vertex's (s, t): texel floor(4 s) = 0, 1, 3 with
    // NEAREST; modulated by the vertex colour (3.8.13). rho = 1 (3.8.8): magnified, so the
    // magnification filter applies even with a mipmapping minification filter.
    FogTexturePoints points;
    buildMipmaps(points.texture);
    PipelineState s = windowState(16, 12);
    s.pointSize = 3;
    s.texture.enabled = true;
    s.texture.texture = &points.texture;
    s.texture.sampler.minFilter = TextureFilter::LinearMipmapLinear;
    s.texture.sampler.magFilter = TextureFilter::Nearest;
    const Framebuffer fb = points.draw(s, 2);
    EXPECT_EQ(unpackRgba8(fb.colorAt(3, 3)), glm::u8vec4(255, 0, 0, 255));
    EXPECT_EQ(unpackRgba8(fb.colorAt(2, 4)), glm::u8vec4(255, 0, 0, 255));
    EXPECT_EQ(unpackRgba8(fb.colorAt(9, 2)), glm::u8vec4(0, 128, 0, 255));
    EXPECT_EQ(unpackRgba8(fb.colorAt(14, 9)), glm::u8vec4(0, 0, 200, 255));
    // With fog too, for any thread count.
    s.fog.enabled = true;
    s.fog.mode = FogMode::Exp;
    s.fog.density = 0.9f;
    s.fog.color = {0.2f, 0.7f, 0.1f, 1};
    const Framebuffer one = points.draw(s, 1);
    const glm::vec4 texel(0, 0, 200.0f / 255.0f, 1);
    EXPECT_EQ(one.colorAt(13, 8), packRgba8(applyFog(s.fog, fogFactor(s.fog, 1.0f), texel)));
    for (int t : {2, 8}) EXPECT_TRUE(points.draw(s, t).color == one.color) << t << " threads";
}

} // namespace
} // namespace facet::test
