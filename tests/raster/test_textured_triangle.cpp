// The textured / fogged triangle path (raster/textured_triangle.h, raster/varyings.h) through the
// Renderer: same coverage and depth as the untextured path, exact texels on a pixel-aligned
// quad, the texture matrix, perspective-correct coordinates, fog by eye depth, incomplete
// textures, thread-count invariance, bad input; and every bit against the per-quad scalar walk.
#include "raster/compare_func.h"
#include "raster/framebuffer.h"
#include "raster/simd.h"
#include "raster/texture.h"
#include "raster/textured_triangle.h"
#include "raster_test_util.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <stdexcept>
#include <vector>

namespace facet::test {
namespace {

struct Quad {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> texCoords;
    std::vector<std::uint32_t> indices{0, 1, 2, 0, 2, 3};
    VertexArrays arrays() const { return {positions, {}, {}, texCoords}; }
};

// A window-space quad [x0, x1] x [y0, y1] at depth z with texture coordinates [0, sMax] x [0,
// tMax].
Quad quad(float x0, float y0, float x1, float y1, float z = 0.0f, float sMax = 1.0f,
          float tMax = 1.0f) {
    Quad q;
    q.positions = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
    q.texCoords = {{0, 0}, {sMax, 0}, {sMax, tMax}, {0, tMax}};
    return q;
}

// A 4x4 RGBA texture whose texel (i, j) is (40 i + 10, 40 j + 10, 7, 255).
Texture gridTexture() {
    std::vector<std::uint8_t> bytes;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            bytes.insert(bytes.end(),
                         {std::uint8_t(40 * i + 10), std::uint8_t(40 * j + 10), 7, 255});
    return makeTexture(4, 4, TextureFormat::Rgba, bytes);
}

Framebuffer render(const PipelineState& s, const VertexArrays& va,
                   std::span<const std::uint32_t> indices, int w, int h, int threads = 2) {
    Renderer r(threads);
    Framebuffer fb;
    fb.resize(w, h);
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawTriangles(fb, s, va, indices);
    r.finish();
    return fb;
}

TEST(TexturedTriangle, CoversTheSamePixelsWithTheSameDepthAsTheUntexturedPath) {
    // Micro, small and large triangles, odd positions, shared edges: a white 1x1 texture under
    // Modulate leaves the constant colour, so both paths must give identical buffers.
    TriangleSoup soup;
    for (int k = 0; k < 40; ++k) {
        const float x = 3.3f + 7.1f * float(k % 8), y = 2.7f + 9.3f * float(k / 8);
        soup.add({x, y}, {x + 1.3f + 0.4f * float(k % 5), y + 0.35f}, {x + 0.2f, y + 1.1f},
                 -0.3f + 0.01f * float(k));
    }
    soup.add({0.5f, 0.5f}, {123.2f, 3.7f}, {60.1f, 90.3f}, 0.2f);     // large
    soup.add({123.2f, 3.7f}, {127.9f, 95.1f}, {60.1f, 90.3f}, -0.4f); // shares an edge
    soup.add({10.25f, 70.5f}, {40.75f, 72.0f}, {20.5f, 99.5f}, 0.1f); // small
    std::vector<glm::vec2> texCoords(soup.positions.size(), glm::vec2(0.5f));
    PipelineState s = windowState(128, 100);
    s.depthTest = true;
    s.depthFunc = CompareFunc::LessEqual;
    s.currentColor = {0.2f, 0.6f, 0.9f, 1.0f};
    const VertexArrays plain{soup.positions, {}, {}, {}};
    const Framebuffer expected = render(s, plain, soup.indices, 128, 100);
    const Texture white =
        makeTexture(1, 1, TextureFormat::Rgb, std::vector<std::uint8_t>{255, 255, 255});
    s.texture.enabled = true;
    s.texture.texture = &white;
    s.texture.sampler.minFilter = TextureFilter::Nearest;
    const VertexArrays textured{soup.positions, {}, {}, texCoords};
    const Framebuffer actual = render(s, textured, soup.indices, 128, 100);
    EXPECT_EQ(actual.color, expected.color);
    EXPECT_EQ(actual.depth, expected.depth);
    std::size_t covered = 0;
    for (std::uint32_t p : expected.color) covered += p != 0;
    EXPECT_GT(covered, 3000u);
}

TEST(TexturedTriangle, NearestTexelsOnAPixelAlignedQuad) {
    // An 8x8-pixel quad over a 4x4 texture with Replace: each texel covers 2x2 pixels exactly.
    const Texture tex = gridTexture();
    const Quad q = quad(0, 0, 8, 8);
    PipelineState s = windowState(8, 8);
    s.texture.enabled = true;
    s.texture.texture = &tex;
    s.texture.envMode = TextureEnvMode::Replace;
    s.texture.sampler.minFilter = TextureFilter::Nearest;
    s.texture.sampler.magFilter = TextureFilter::Nearest;
    const Framebuffer fb = render(s, q.arrays(), q.indices, 8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            EXPECT_EQ(unpackRgba8(fb.colorAt(x, y)),
                      glm::u8vec4(40 * (x / 2) + 10, 40 * (y / 2) + 10, 7, 255))
                << x << "," << y;
}

TEST(TexturedTriangle, LinearMagnificationBlendsNeighbours) {
    // Same quad, Linear magnification: pixel centre x + 1/2 maps to u = (x + 1/2) / 2, so
    // u - 1/2 = x/2 - 1/4; pixel 3 gives texels 1 and 2 at alpha 1/4 (40*1.25 + 10 = 60).
    const Texture tex = gridTexture();
    const Quad q = quad(0, 0, 8, 8);
    PipelineState s = windowState(8, 8);
    s.texture.enabled = true;
    s.texture.texture = &tex;
    s.texture.envMode = TextureEnvMode::Replace;
    s.texture.sampler.minFilter = TextureFilter::Linear;
    s.texture.sampler.wrapS = s.texture.sampler.wrapT = TextureWrap::ClampToEdge;
    const Framebuffer fb = render(s, q.arrays(), q.indices, 8, 8);
    EXPECT_EQ(unpackRgba8(fb.colorAt(3, 0)).r, 60);
    EXPECT_EQ(unpackRgba8(fb.colorAt(0, 0)).r, 10); // clamped to the edge texel
    EXPECT_EQ(unpackRgba8(fb.colorAt(4, 0)).r, 80); // texels 1, 2 at alpha 3/4: 40 * 1.75 + 10
}

TEST(TexturedTriangle, TextureMatrixScalesCoordinates) {
    // The texture matrix scales s and t by 2 under Repeat: the 8x8 quad shows the texture twice,
    // each texel on one pixel.
    const Texture tex = gridTexture();
    const Quad q = quad(0, 0, 8, 8);
    PipelineState s = windowState(8, 8);
    s.texture.enabled = true;
    s.texture.texture = &tex;
    s.texture.envMode = TextureEnvMode::Replace;
    s.texture.sampler.minFilter = TextureFilter::Nearest;
    s.texture.sampler.magFilter = TextureFilter::Nearest;
    s.textureMatrix = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 2.0f, 1.0f));
    const Framebuffer fb = render(s, q.arrays(), q.indices, 8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            EXPECT_EQ(unpackRgba8(fb.colorAt(x, y)),
                      glm::u8vec4(40 * (x % 4) + 10, 40 * (y % 4) + 10, 7, 255));
}

TEST(TexturedTriangle, CurrentTexCoordWithoutAnArray) {
    const Texture tex = gridTexture();
    Quad q = quad(0, 0, 8, 8);
    q.texCoords.clear();
    PipelineState s = windowState(8, 8);
    s.texture.enabled = true;
    s.texture.texture = &tex;
    s.texture.envMode = TextureEnvMode::Replace;
    s.texture.sampler.minFilter = TextureFilter::Nearest;
    s.texture.sampler.magFilter = TextureFilter::Nearest; // constant coordinates: magnified
    s.currentTexCoord = {0.6f, 0.9f, 0.0f, 1.0f};         // texel (2, 3)
    const Framebuffer fb = render(s, q.arrays(), q.indices, 8, 8);
    EXPECT_EQ(unpackRgba8(fb.colorAt(5, 2)), glm::u8vec4(90, 130, 7, 255));
}

TEST(TexturedTriangle, TexGenObjectAndEyeLinear) {
    // s = x / 8 from an object plane, t = y / 8 from an eye plane (identity modelview): the
    // quad's own texture coordinates (all zero here) are replaced.
    const Texture tex = gridTexture();
    Quad q = quad(0, 0, 8, 8);
    for (auto& tc : q.texCoords) tc = {0.0f, 0.0f};
    PipelineState s = windowState(8, 8);
    s.texture.enabled = true;
    s.texture.texture = &tex;
    s.texture.envMode = TextureEnvMode::Replace;
    s.texture.sampler.minFilter = TextureFilter::Nearest;
    s.texture.sampler.magFilter = TextureFilter::Nearest;
    s.texture.texGen[0] = {true, TexGenMode::ObjectLinear, {0.125f, 0, 0, 0}, {}};
    s.texture.texGen[1] = {
        true, TexGenMode::EyeLinear, {}, eyeClipPlane(s.modelview, {0, 0.125f, 0, 0})};
    const Framebuffer fb = render(s, q.arrays(), q.indices, 8, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            EXPECT_EQ(unpackRgba8(fb.colorAt(x, y)),
                      glm::u8vec4(40 * (x / 2) + 10, 40 * (y / 2) + 10, 7, 255));
}

TEST(TexturedTriangle, IncompleteTextureDrawsAsIfDisabled) {
    const Texture tex = gridTexture(); // no mipmaps
    const Quad q = quad(0, 0, 8, 8);
    PipelineState s = windowState(8, 8);
    s.currentColor = {0.3f, 0.4f, 0.5f, 1.0f};
    const Framebuffer plain = render(s, q.arrays(), q.indices, 8, 8);
    s.texture.enabled = true;
    s.texture.texture = &tex;
    s.texture.sampler.minFilter = TextureFilter::LinearMipmapLinear; // needs the chain
    EXPECT_EQ(render(s, q.arrays(), q.indices, 8, 8).color, plain.color);
    s.texture.texture = nullptr;
    EXPECT_EQ(render(s, q.arrays(), q.indices, 8, 8).color, plain.color);
}

TEST(TexturedTriangle, CoordinatesArePerspectiveCorrect) {
    // A floor quad in perspective textured with two halves (s < 1/2 black, s >= 1/2 white): the
    // boundary is the projection of the quad's centre line, not the screen-space midpoint.
    const Texture halves =
        makeTexture(2, 1, TextureFormat::Luminance, std::vector<std::uint8_t>{0, 255});
    Quad q;
    q.positions = {{-1, 0, -1}, {-1, 0, -9}, {1, 0, -9}, {1, 0, -1}}; // s along -z
    q.texCoords = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    PipelineState s;
    s.viewport = {0, 0, 64, 64};
    s.projection = glm::perspective(glm::radians(60.0f), 1.0f, 0.5f, 20.0f);
    s.modelview = glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0));
    s.texture.enabled = true;
    s.texture.texture = &halves;
    s.texture.envMode = TextureEnvMode::Replace;
    s.texture.sampler.minFilter = TextureFilter::Nearest;
    s.texture.sampler.magFilter = TextureFilter::Nearest;
    const Framebuffer fb = render(s, q.arrays(), q.indices, 64, 64);
    // z = -5 is the centre line: its window y from the projection.
    const glm::vec4 clip = s.projection * s.modelview * glm::vec4(0, 0, -5, 1);
    const float yCentre = (clip.y / clip.w * 0.5f + 0.5f) * 64.0f;
    const int x = 32;
    for (int y = 0; y < 64; ++y) {
        const glm::u8vec4 c = unpackRgba8(fb.colorAt(x, y));
        if (c.a == 0) continue; // not covered
        if (float(y) + 0.5f < yCentre - 1.0f) {
            EXPECT_EQ(c.r, 0) << y;
        }
        if (float(y) + 0.5f > yCentre + 1.0f) {
            EXPECT_EQ(c.r, 255) << y;
        }
    }
    // Affine interpolation would put the boundary at the midpoint of the quad's screen extent,
    // several pixels off: the test above would then fail for rows in between.
    const glm::vec4 nearClip = s.projection * s.modelview * glm::vec4(0, 0, -1, 1);
    const glm::vec4 farClip = s.projection * s.modelview * glm::vec4(0, 0, -9, 1);
    const float affine = ((nearClip.y / nearClip.w + farClip.y / farClip.w) * 0.25f + 0.5f) * 64;
    EXPECT_GT(std::fabs(affine - yCentre), 4.0f);
}

TEST(TexturedTriangle, FogBlendsByEyeDepth) {
    // An orthographic quad at z_eye = -4 (object z = -4, identity modelview), linear fog from 2
    // to 10: f = 6/8 everywhere.
    const Quad q = quad(0, 0, 8, 8, -4.0f);
    PipelineState s;
    s.viewport = {0, 0, 8, 8};
    s.projection = glm::ortho(0.0f, 8.0f, 0.0f, 8.0f, 1.0f, 20.0f);
    s.currentColor = {0.0f, 1.0f, 0.2f, 0.6f};
    s.fog.enabled = true;
    s.fog.mode = FogMode::Linear;
    s.fog.start = 2.0f;
    s.fog.end = 10.0f;
    s.fog.color = {1.0f, 0.0f, 0.6f, 1.0f};
    const Framebuffer fb = render(s, q.arrays(), q.indices, 8, 8);
    const glm::vec4 expected = applyFog(s.fog, 0.75f, s.currentColor);
    EXPECT_EQ(fb.colorAt(3, 5), packRgba8(expected));
    EXPECT_EQ(unpackRgba8(fb.colorAt(3, 5)), glm::u8vec4(64, 191, 77, 153));
}

TEST(TexturedTriangle, ImageIsIdenticalForAnyThreadCount) {
    // A lit, mipmapped, fogged sphere cut by the near plane (clipped vertices carry varyings).
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> texCoords;
    std::vector<std::uint32_t> indices;
    const int rings = 40, segments = 60;
    for (int j = 0; j <= rings; ++j)
        for (int i = 0; i <= segments; ++i) {
            const float theta = float(M_PI) * j / rings, phi = 2 * float(M_PI) * i / segments;
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                              std::sin(theta) * std::sin(phi));
            positions.push_back(n);
            normals.push_back(n);
            texCoords.push_back({4.0f * i / segments, 2.0f * j / rings});
        }
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < segments; ++i) {
            const std::uint32_t a = j * (segments + 1) + i, b = a + 1, c = a + segments + 1,
                                d = c + 1;
            indices.insert(indices.end(), {a, c, b, b, c, d});
        }
    std::vector<std::uint8_t> bytes;
    for (int y = 0; y < 37; ++y)
        for (int x = 0; x < 50; ++x)
            bytes.insert(bytes.end(), {std::uint8_t(x * 5), std::uint8_t(y * 7),
                                       std::uint8_t(((x / 5 + y / 5) & 1) * 255)});
    Texture tex = makeTexture(50, 37, TextureFormat::Rgb, bytes);
    buildMipmaps(tex);
    PipelineState s;
    s.viewport = {0, 0, 203, 150};
    s.projection = glm::perspective(glm::radians(50.0f), 203.0f / 150.0f, 1.2f, 10.0f);
    s.modelview = glm::lookAt(glm::vec3(0.3f, 0.5f, 2.0f), glm::vec3(0), glm::vec3(0, 1, 0));
    s.lighting = true;
    s.lights[0].enabled = true;
    s.depthTest = true;
    s.texture.enabled = true;
    s.texture.texture = &tex;
    s.texture.sampler.minFilter = TextureFilter::LinearMipmapLinear;
    s.fog.enabled = true;
    s.fog.mode = FogMode::Exp2;
    s.fog.density = 0.4f;
    s.fog.color = {0.5f, 0.5f, 0.6f, 1.0f};
    const VertexArrays va{positions, normals, {}, texCoords};
    const Framebuffer one = render(s, va, indices, 203, 150, 1);
    EXPECT_EQ(render(s, va, indices, 203, 150, 2).color, one.color);
    EXPECT_EQ(render(s, va, indices, 203, 150, 8).color, one.color);
    std::size_t covered = 0;
    for (std::uint32_t p : one.color) covered += p != 0;
    EXPECT_GT(covered, 8000u);
}

TEST(TexturedTriangle, RejectsTexCoordsOfTheWrongLength) {
    const Quad q = quad(0, 0, 8, 8);
    const std::vector<glm::vec2> three(3);
    Renderer r(1);
    Framebuffer fb;
    fb.resize(8, 8);
    EXPECT_THROW(r.drawTriangles(fb, windowState(8, 8), {q.positions, {}, {}, three}, q.indices),
                 std::invalid_argument);
}

// The 8-lane stamp walk against the per-quad scalar walk it replaced, kept here verbatim as the
// oracle (2x2 quads, per-pixel sampleTexture() and shadeFragment()): random triangles, clip
// rectangles, depth states, colours, texture sizes, formats, filters, wraps, environment modes
// and fog must give the same colour and depth bits.

// The oracle's own copy of the edge function and top-left rule of raster/edge_function.h
// (makeEdge(), fillRuleBias()), written out so that it does not share a defect with the code under
// test: E(p) = A p.x + B p.y + C, C biased by -1 on edges that are neither top nor left.
// test_texture's coverage test pins the textured and untextured paths to the same pixels.
struct Edge {
    std::int64_t a, b, c;
    bool topLeft;
};

Edge makeEdge(const ShadedVertex& p, const ShadedVertex& q) {
    Edge e;
    e.a = std::int64_t(p.y) - q.y;
    e.b = std::int64_t(q.x) - p.x;
    e.c = -(e.a * p.x + e.b * p.y);
    e.topLeft = e.a > 0 || (e.a == 0 && e.b < 0);
    if (!e.topLeft) e.c -= 1;
    return e;
}

struct Plane {
    float a0, ax, ay;
    float at(float fx, float fy) const { return (a0 + ay * fy) + ax * fx; }
};

// The oracle's copy of planeGeometry() and PlaneGeometry::plane() of raster/plane_equation.h (same
// expressions, so depth agrees bit for bit with the untextured stamp paths).
struct PlaneSetup {
    float dx1, dy1, dx2, dy2, invDet;
    PlaneSetup(const ShadedVertex& v0, const ShadedVertex& v1, const ShadedVertex& v2) {
        const float inv256 = 1.0f / kSubpixelOne;
        const std::int64_t area2 = (std::int64_t(v1.x) - v0.x) * (std::int64_t(v2.y) - v0.y) -
                                   (std::int64_t(v2.x) - v0.x) * (std::int64_t(v1.y) - v0.y);
        dx1 = float(v1.x - v0.x) * inv256;
        dy1 = float(v1.y - v0.y) * inv256;
        dx2 = float(v2.x - v0.x) * inv256;
        dy2 = float(v2.y - v0.y) * inv256;
        invDet = 1.0f / (float(area2) * (inv256 * inv256));
    }
    Plane plane(float a0, float a1, float a2) const {
        const float d1 = a1 - a0, d2 = a2 - a0;
        return Plane{a0, (d1 * dy2 - d2 * dy1) * invDet, (d2 * dx1 - d1 * dx2) * invDet};
    }
};

// Attribute planes of a/w: [0] 1/w, [1..4] colour, [5..7] s, t, q, [8] fog coordinate.
constexpr int kPlaneCount = 9;

void referenceRasterizeTriangleVaryings(const TileTarget& target, const PixelRect& clip,
                                        const FragmentState& fragment,
                                        const FragmentPipeline& pipeline, const ShadedVertex& v0,
                                        const ShadedVertex& v1, const ShadedVertex& v2,
                                        const TriangleColors& colors, const VertexVaryings& a0,
                                        const VertexVaryings& a1, const VertexVaryings& a2) {
    const int half = kSubpixelOne / 2;
    const std::int32_t minX = std::min({v0.x, v1.x, v2.x}), maxX = std::max({v0.x, v1.x, v2.x});
    const std::int32_t minY = std::min({v0.y, v1.y, v2.y}), maxY = std::max({v0.y, v1.y, v2.y});
    const int fullX0 = (minX - half + kSubpixelOne - 1) >> kSubpixelBits;
    const int fullX1 = (maxX - half) >> kSubpixelBits;
    const int fullY0 = (minY - half + kSubpixelOne - 1) >> kSubpixelBits;
    const int fullY1 = (maxY - half) >> kSubpixelBits;
    const int px0 = std::max(clip.x0, fullX0), px1 = std::min(clip.x1 - 1, fullX1);
    const int py0 = std::max(clip.y0, fullY0), py1 = std::min(clip.y1 - 1, fullY1);
    if (px0 > px1 || py0 > py1) return;
    // The micro-triangle rule of rasterizeTriangle(), decided from the whole triangle.
    const bool micro = (fullX1 - fullX0 + 1) * (fullY1 - fullY0 + 1) <= 4;

    const Edge e0 = makeEdge(v1, v2), e1 = makeEdge(v2, v0), e2 = makeEdge(v0, v1);
    const PlaneSetup setup(v0, v1, v2);
    const Plane pz = setup.plane(v0.z, v1.z, v2.z);
    const std::int64_t area2 = (std::int64_t(v1.x) - v0.x) * (std::int64_t(v2.y) - v0.y) -
                               (std::int64_t(v2.x) - v0.x) * (std::int64_t(v1.y) - v0.y);
    const float invArea = 1.0f / float(area2);
    const std::int64_t bias1 = e1.topLeft ? 0 : 1, bias2 = e2.topLeft ? 0 : 1;

    const glm::vec4 &c0 = *colors.c[0], &c1 = *colors.c[1], &c2 = *colors.c[2];
    const bool uniformColor = colors.flat || (c0 == c1 && c1 == c2);
    const glm::vec4 flatColor = colors.flat ? *colors.c[colors.provoking] : c0;
    const bool texturing = pipeline.texturing;
    const TextureLevel* base = texturing ? &pipeline.texture->levels[0] : nullptr;

    // The attribute planes, built at the first quad with a visible pixel (hidden triangles, such
    // as a sphere's back half drawn after its front, never build them). One lane per plane: each
    // lane does exactly PlaneSetup::plane()'s arithmetic.
    bool havePlanes = false;
    Plane planes[kPlaneCount] = {}; // zero only to keep the compiler sure of it
    auto buildPlanes = [&] {
        havePlanes = true;
        const VertexVaryings* va[3] = {&a0, &a1, &a2};
        const ShadedVertex* v[3] = {&v0, &v1, &v2};
        FloatLanes value[3];
        for (int k = 0; k < 3; ++k) {
            const glm::vec4& c = *colors.c[k];
            value[k] =
                FloatLanes{1.0f, c.r, c.g, c.b, c.a, va[k]->s, va[k]->t, va[k]->q} * v[k]->invW;
        }
        const FloatLanes d1 = value[1] - value[0], d2 = value[2] - value[0];
        const FloatLanes ax = (d1 * setup.dy2 - d2 * setup.dy1) * setup.invDet;
        const FloatLanes ay = (d2 * setup.dx1 - d1 * setup.dx2) * setup.invDet;
        for (int k = 0; k < 8; ++k) planes[k] = Plane{value[0][k], ax[k], ay[k]};
        planes[8] = setup.plane(a0.fog * v0.invW, a1.fog * v1.invW, a2.fog * v2.invW);
    };
    // Plane values at the quad's four pixel centres, in the scalar order (a0 + ay fy) + ax fx.
    auto at = [](const Plane& p, Float4 fx, Float4 fy) { return (p.a0 + p.ay * fy) + p.ax * fx; };
    const Float4 laneX = {0, 1, 0, 1}, laneY = {0, 0, 1, 1};

    // Quads of 2x2 pixels aligned to even coordinates; quad pixel k is (x + (k & 1), y + (k >> 1)).
    for (int qy = py0 & ~1; qy <= py1; qy += 2) {
        for (int qx = px0 & ~1; qx <= px1; qx += 2) {
            bool covered[4];
            bool any = false;
            for (int k = 0; k < 4; ++k) {
                const int x = qx + (k & 1), y = qy + (k >> 1);
                const std::int64_t cx = std::int64_t(x) * kSubpixelOne + half;
                const std::int64_t cy = std::int64_t(y) * kSubpixelOne + half;
                covered[k] = x >= px0 && x <= px1 && y >= py0 && y <= py1 &&
                             ((e0.a * cx + e0.b * cy + e0.c) | (e1.a * cx + e1.b * cy + e1.c) |
                              (e2.a * cx + e2.b * cy + e2.c)) >= 0;
                any |= covered[k];
            }
            if (!any) continue;
            // fx = (x * 256 + 128 - x0) / 256 from the exact integers (as triangle_raster.cpp):
            // the lane offsets add exact small integers.
            const Float4 fx = (laneX * float(kSubpixelOne) +
                               float(std::int64_t(qx) * kSubpixelOne + half - v0.x)) *
                              (1.0f / kSubpixelOne);
            const Float4 fy = (laneY * float(kSubpixelOne) +
                               float(std::int64_t(qy) * kSubpixelOne + half - v0.y)) *
                              (1.0f / kSubpixelOne);
            // Depth first (no alpha test: GL's result, and hidden quads skip texturing).
            if (fragment.depthTest) {
                any = false;
                const Float4 zPlane = at(pz, fx, fy);
                for (int k = 0; k < 4; ++k) {
                    if (!covered[k]) continue;
                    const int x = qx + (k & 1), y = qy + (k >> 1);
                    float z = zPlane[k];
                    if (micro) {
                        const std::int64_t cx = std::int64_t(x) * kSubpixelOne + half;
                        const std::int64_t cy = std::int64_t(y) * kSubpixelOne + half;
                        const float b1 = float(e1.a * cx + e1.b * cy + e1.c + bias1) * invArea;
                        const float b2 = float(e2.a * cx + e2.b * cy + e2.c + bias2) * invArea;
                        z = v0.z + b1 * (v1.z - v0.z) + b2 * (v2.z - v0.z);
                    }
                    float& stored = target.depth[std::size_t(y) * target.stride + x];
                    covered[k] = depthPasses(fragment.depthFunc, z, stored);
                    if (covered[k] && fragment.depthMask) stored = z;
                    any |= covered[k];
                }
                if (!any) continue;
            }
            if (!havePlanes) buildPlanes();
            // Perspective-correct attributes at the four centres (helpers included for the
            // texture coordinates' differences).
            const Float4 w = 1.0f / at(planes[0], fx, fy);
            Float4 s = {}, t = {};
            float lambda = 0.0f;
            if (texturing) {
                // (s/w) / (q/w) = s/q: w cancels, one division for the projective divide.
                const Float4 invQ = 1.0f / at(planes[7], fx, fy);
                s = at(planes[5], fx, fy) * invQ;
                t = at(planes[6], fx, fy) * invQ;
                // The upper-left pixel is k = 2 (x even, y odd).
                lambda =
                    textureLambda(*base, {s[3] - s[2], t[3] - t[2]}, {s[2] - s[0], t[2] - t[0]});
            }
            Float4 r = {}, g = {}, b = {}, a = {}, fog = {};
            if (!uniformColor) {
                auto clamp01 = [](Float4 x) {
                    x = x > 0.0f ? x : 0.0f;
                    return x < 1.0f ? x : 1.0f;
                };
                r = clamp01(at(planes[1], fx, fy) * w);
                g = clamp01(at(planes[2], fx, fy) * w);
                b = clamp01(at(planes[3], fx, fy) * w);
                a = clamp01(at(planes[4], fx, fy) * w);
            }
            if (pipeline.fog) fog = at(planes[8], fx, fy) * w;
            for (int k = 0; k < 4; ++k) {
                if (!covered[k]) continue;
                const int x = qx + (k & 1), y = qy + (k >> 1);
                const glm::vec4 color =
                    uniformColor ? flatColor : glm::vec4(r[k], g[k], b[k], a[k]);
                target.color[std::size_t(y) * target.stride + x] =
                    packRgba8(shadeFragment(pipeline, color, {s[k], t[k]}, lambda, fog[k]));
            }
        }
    }
}

struct Target {
    int width, height;
    std::vector<std::uint32_t> color;
    std::vector<float> depth;
    TileTarget tile() { return {color.data(), depth.data(), width, height}; }
};

Texture randomTexture(std::mt19937& rng, int w, int h, TextureFormat format) {
    std::uniform_int_distribution<int> byte(0, 255);
    std::vector<std::uint8_t> bytes(std::size_t(w) * h * componentCount(format));
    for (auto& b : bytes) b = std::uint8_t(byte(rng));
    Texture t = makeTexture(w, h, format, bytes);
    buildMipmaps(t);
    return t;
}

TEST(TexturedTriangleLanes, SameBitsAsTheScalarQuadPath) {
    std::mt19937 rng(1234);
    const TextureFormat formats[] = {TextureFormat::Luminance, TextureFormat::LuminanceAlpha,
                                     TextureFormat::Rgb, TextureFormat::Rgba};
    const TextureFilter filters[] = {TextureFilter::Nearest,
                                     TextureFilter::Linear,
                                     TextureFilter::NearestMipmapNearest,
                                     TextureFilter::LinearMipmapNearest,
                                     TextureFilter::NearestMipmapLinear,
                                     TextureFilter::LinearMipmapLinear};
    const TextureWrap wraps[] = {TextureWrap::Repeat, TextureWrap::ClampToEdge, TextureWrap::Clamp};
    const TextureEnvMode modes[] = {TextureEnvMode::Modulate, TextureEnvMode::Replace,
                                    TextureEnvMode::Decal, TextureEnvMode::Blend,
                                    TextureEnvMode::Add};
    const CompareFunc funcs[] = {
        CompareFunc::Less,     CompareFunc::LessEqual,    CompareFunc::Equal,  CompareFunc::Greater,
        CompareFunc::NotEqual, CompareFunc::GreaterEqual, CompareFunc::Always, CompareFunc::Never};
    const int sizes[][2] = {{256, 256}, {16, 16}, {5, 3}, {1, 7}, {64, 8}};
    std::vector<Texture> textures;
    for (int i = 0; i < 12; ++i)
        textures.push_back(randomTexture(rng, sizes[i % 5][0], sizes[i % 5][1], formats[i % 4]));
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };

    constexpr int kW = 67, kH = 53; // odd sizes: stamps cross the buffer's and clip's edges
    Target got{kW, kH, {}, {}}, want{kW, kH, {}, {}};
    std::size_t differentColor = 0, differentDepth = 0, written = 0;
    for (int round = 0; round < 3000; ++round) {
        FragmentPipeline p;
        p.texturing = pick(8) != 0;
        const Texture& texture = textures[std::size_t(pick(int(textures.size())))];
        if (p.texturing) {
            p.texture = &texture;
            p.levels = makeLevelTable(texture);
            p.sampler.minFilter = filters[pick(6)];
            p.sampler.magFilter = pick(2) ? TextureFilter::Linear : TextureFilter::Nearest;
            p.sampler.wrapS = wraps[pick(3)];
            p.sampler.wrapT = wraps[pick(3)];
            p.sampler.borderColor = {unit(rng), unit(rng), unit(rng), unit(rng)};
            p.envMode = modes[pick(5)];
            p.envColor = {unit(rng), unit(rng), unit(rng), unit(rng)};
        }
        p.fog = !p.texturing || pick(4) == 0;
        p.fogState.enabled = p.fog;
        p.fogState.mode = FogMode(pick(3));
        p.fogState.color = {unit(rng), unit(rng), unit(rng), unit(rng)};
        p.fogState.density = unit(rng);
        p.fogState.start = unit(rng) * 2.0f;
        p.fogState.end = p.fogState.start + unit(rng) * 3.0f;
        FragmentState fs;
        fs.depthTest = pick(5) != 0;
        fs.depthFunc = funcs[pick(8)];
        fs.depthMask = pick(4) != 0;

        // Triangle sizes from micro (a pixel or two) to larger than the buffer.
        const float scales[] = {1.5f, 4.0f, 12.0f, 40.0f, 120.0f};
        const float scale = scales[pick(5)];
        const float cx = unit(rng) * kW, cy = unit(rng) * kH;
        ShadedVertex v[3];
        VertexVaryings a[3];
        glm::vec4 c[3];
        for (int k = 0; k < 3; ++k) {
            v[k].x = std::int32_t((cx + (unit(rng) - 0.5f) * scale) * kSubpixelOne);
            v[k].y = std::int32_t((cy + (unit(rng) - 0.5f) * scale) * kSubpixelOne);
            v[k].z = unit(rng);
            v[k].invW = 0.2f + unit(rng) * 2.0f;
            a[k] = {(unit(rng) - 0.3f) * 3.0f, (unit(rng) - 0.3f) * 3.0f,
                    pick(3) == 0 ? 0.5f + unit(rng) : 1.0f, unit(rng) * 4.0f};
            c[k] = {unit(rng), unit(rng), unit(rng), unit(rng)};
        }
        // Counter-clockwise, positive area (the renderer's contract).
        const std::int64_t area =
            (std::int64_t(v[1].x) - v[0].x) * (std::int64_t(v[2].y) - v[0].y) -
            (std::int64_t(v[2].x) - v[0].x) * (std::int64_t(v[1].y) - v[0].y);
        if (area == 0) continue;
        if (area < 0) {
            std::swap(v[1], v[2]);
            std::swap(a[1], a[2]);
            std::swap(c[1], c[2]);
        }
        if (pick(4) == 0) c[1] = c[2] = c[0];
        const TriangleColors colors{{&c[0], &c[1], &c[2]}, pick(6) == 0, pick(3)};
        // Whole buffer, a tile-like rectangle, or odd edges.
        PixelRect clip{0, 0, kW, kH};
        if (pick(2)) clip = {pick(20), pick(20), 20 + pick(kW - 19), 20 + pick(kH - 19)};

        got.color.assign(std::size_t(kW) * kH, 0);
        got.depth.resize(std::size_t(kW) * kH);
        for (auto& d : got.depth) d = pick(3) ? unit(rng) : 1.0f;
        for (auto& px : got.color) px = std::uint32_t(rng());
        want = got;
        const std::vector<std::uint32_t> before = got.color;
        rasterizeTriangleVaryings(got.tile(), clip, fs, p, v[0], v[1], v[2], colors, a[0], a[1],
                                  a[2]);
        referenceRasterizeTriangleVaryings(want.tile(), clip, fs, p, v[0], v[1], v[2], colors, a[0],
                                           a[1], a[2]);
        for (std::size_t i = 0; i < got.color.size(); ++i) {
            differentColor += got.color[i] != want.color[i];
            differentDepth += got.depth[i] != want.depth[i];
            written += want.color[i] != before[i];
        }
        if (differentColor + differentDepth > 0) {
            ADD_FAILURE() << "round " << round << ": " << differentColor << " colours, "
                          << differentDepth << " depths differ";
            break;
        }
    }
    EXPECT_EQ(differentColor, 0u);
    EXPECT_EQ(differentDepth, 0u);
    EXPECT_GT(written, 100000u); // the comparison saw real fragments
}

} // namespace
} // namespace facet::test
