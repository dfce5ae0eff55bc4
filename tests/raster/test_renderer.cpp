// Renderer behaviour: thread-count invariance, depth ordering, culling, flat and smooth
// shading, perspective-correct colours, user clip planes, bad input.
#include "raster_test_util.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace facet::test {
namespace {

struct SphereMesh {
    std::vector<glm::vec3> positions, normals;
    std::vector<std::uint32_t> indices;
};

SphereMesh uvSphere(int rings, int segments, float radius) {
    SphereMesh m;
    for (int j = 0; j <= rings; ++j) {
        float theta = float(M_PI) * j / rings;
        for (int i = 0; i <= segments; ++i) {
            float phi = 2 * float(M_PI) * i / segments;
            glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        std::sin(theta) * std::sin(phi));
            m.positions.push_back(radius * n);
            m.normals.push_back(n);
        }
    }
    for (int j = 0; j < rings; ++j)
        for (int i = 0; i < segments; ++i) {
            std::uint32_t a = j * (segments + 1) + i, b = a + 1, c = a + segments + 1, d = c + 1;
            m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
        }
    return m;
}

PipelineState litCamera(int w, int h) {
    PipelineState s;
    s.viewport = {0, 0, w, h};
    s.projection = glm::perspective(glm::radians(40.0f), float(w) / h, 0.5f, 20.0f);
    s.modelview = glm::lookAt(glm::vec3(0.5f, 0.8f, 3.2f), glm::vec3(0), glm::vec3(0, 1, 0));
    s.lighting = true;
    s.normalize = true;
    s.lights[0].enabled = true;
    s.depthTest = true;
    s.frontMaterial.specular = {0.7f, 0.7f, 0.7f, 1};
    s.frontMaterial.shininess = 40;
    s.lightModel.twoSide = true;
    s.backMaterial.diffuse = {0.9f, 0.2f, 0.2f, 1};
    return s;
}

ColorBuffer renderSphereScene(int threads) {
    const int w = 301, h = 203; // not a multiple of the tile size
    Renderer r(threads);
    Framebuffer fb;
    fb.resize(w, h);
    SphereMesh sphere = uvSphere(60, 90, 1.0f);
    PipelineState s = litCamera(w, h);
    // A user clip plane cuts the sphere open (two-sided lighting shows the inside in red), and
    // the near plane cuts a second, large sphere around the camera.
    s.clipPlanes[0] = {true, eyeClipPlane(s.modelview, {0.3f, -1.0f, 0.2f, 0.25f})};
    r.clear(fb, kClearColor | kClearDepth, {0.1f, 0.2f, 0.3f, 1});
    r.drawTriangles(fb, s, {sphere.positions, sphere.normals, {}}, sphere.indices);
    PipelineState s2 = litCamera(w, h);
    s2.modelview = glm::translate(s2.modelview, glm::vec3(0.5f, 0.8f, 3.0f));
    s2.shadeModel = ShadeModel::Flat;
    SphereMesh big = uvSphere(20, 30, 0.7f);
    r.drawTriangles(fb, s2, {big.positions, big.normals, {}}, big.indices);
    r.finish();
    EXPECT_GT(r.lastFrameStats().trianglesClipped, 0u);
    return fb.color;
}

TEST(Renderer, ImageIsIdenticalForAnyThreadCount) {
    auto one = renderSphereScene(1);
    std::size_t lit = 0;
    for (auto p : one) lit += p != packRgba8({0.1f, 0.2f, 0.3f, 1});
    EXPECT_GT(lit, one.size() / 8);
    for (int t : {2, 3, 8}) EXPECT_TRUE(renderSphereScene(t) == one) << t << " threads";
}

TEST(Renderer, DepthTestKeepsTheNearerSurfaceInEitherOrder) {
    const int w = 32, h = 32;
    TriangleSoup nearQuad, farQuad;
    nearQuad.add({4, 4}, {28, 4}, {28, 28}, 0.5f); // ortho: z_eye 0.5 -> window z 0.25 (nearer)
    farQuad.add({0, 0}, {32, 0}, {0, 32}, -0.5f);
    for (int order = 0; order < 2; ++order) {
        Renderer r(2);
        Framebuffer fb;
        fb.resize(w, h);
        r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 1});
        PipelineState s = windowState(w, h);
        s.depthTest = true;
        PipelineState red = s, green = s;
        red.currentColor = {1, 0, 0, 1};
        green.currentColor = {0, 1, 0, 1};
        if (order == 0) {
            r.drawTriangles(fb, red, {nearQuad.positions, {}, {}}, nearQuad.indices);
            r.drawTriangles(fb, green, {farQuad.positions, {}, {}}, farQuad.indices);
        } else {
            r.drawTriangles(fb, green, {farQuad.positions, {}, {}}, farQuad.indices);
            r.drawTriangles(fb, red, {nearQuad.positions, {}, {}}, nearQuad.indices);
        }
        r.finish();
        EXPECT_EQ(fb.colorAt(20, 10), packRgba8({1, 0, 0, 1})) << "order " << order;
        EXPECT_EQ(fb.colorAt(2, 2), packRgba8({0, 1, 0, 1})) << "order " << order;
        EXPECT_FLOAT_EQ(fb.depthAt(20, 10), 0.25f);
    }
}

TEST(Renderer, DepthMaskOffLeavesDepthAndLaterDrawsWin) {
    const int w = 16, h = 16;
    TriangleSoup quad;
    quad.add({0, 0}, {16, 0}, {0, 16}, 0.0f);
    Renderer r(1);
    Framebuffer fb;
    fb.resize(w, h);
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 1}, 0.75f);
    PipelineState s = windowState(w, h);
    s.depthTest = true;
    s.depthMask = false;
    r.drawTriangles(fb, s, {quad.positions, {}, {}}, quad.indices);
    r.finish();
    EXPECT_EQ(fb.colorAt(2, 2), packRgba8({1, 1, 1, 1}));
    EXPECT_FLOAT_EQ(fb.depthAt(2, 2), 0.75f);
}

TEST(Renderer, BackFaceCullingAndFrontFace) {
    const int w = 16, h = 16;
    TriangleSoup ccw, cw;
    ccw.add({0, 0}, {16, 0}, {0, 16});
    cw.add({0, 0}, {0, 16}, {16, 0});
    auto drawn = [&](const TriangleSoup& t, CullMode cull, FrontFace ff) {
        Renderer r(1);
        Framebuffer fb;
        fb.resize(w, h);
        r.clear(fb, kClearColor, {0, 0, 0, 0});
        PipelineState s = windowState(w, h);
        s.cull = cull;
        s.frontFace = ff;
        r.drawTriangles(fb, s, {t.positions, {}, {}}, t.indices);
        r.finish();
        return fb.colorAt(2, 2) != 0;
    };
    EXPECT_TRUE(drawn(ccw, CullMode::Back, FrontFace::CCW));
    EXPECT_FALSE(drawn(cw, CullMode::Back, FrontFace::CCW));
    EXPECT_TRUE(drawn(cw, CullMode::Front, FrontFace::CCW));
    EXPECT_FALSE(drawn(ccw, CullMode::Front, FrontFace::CCW));
    EXPECT_TRUE(drawn(cw, CullMode::Back, FrontFace::CW));
    EXPECT_FALSE(drawn(ccw, CullMode::FrontAndBack, FrontFace::CCW));
    EXPECT_TRUE(drawn(cw, CullMode::None, FrontFace::CCW));
}

TEST(Renderer, FlatShadingUsesTheLastVertex) {
    const int w = 16, h = 16;
    std::vector<glm::vec3> pos = {{0, 0, 0}, {16, 0, 0}, {0, 16, 0}};
    std::vector<glm::u8vec4> col = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}};
    std::vector<std::uint32_t> idx = {0, 1, 2};
    for (auto mode : {ShadeModel::Flat, ShadeModel::Smooth}) {
        Renderer r(1);
        Framebuffer fb;
        fb.resize(w, h);
        r.clear(fb, kClearColor, {0, 0, 0, 0});
        PipelineState s = windowState(w, h);
        s.shadeModel = mode;
        r.drawTriangles(fb, s, {pos, {}, col}, idx);
        r.finish();
        if (mode == ShadeModel::Flat) {
            EXPECT_EQ(fb.colorAt(1, 1), packRgba8({0, 0, 1, 1}));
            EXPECT_EQ(fb.colorAt(10, 2), packRgba8({0, 0, 1, 1}));
        } else {
            // Pixel (1,1): centre (1.5, 1.5): weights v1 = 1.5/16, v2 = 1.5/16, v0 = 13/16.
            glm::u8vec4 c = unpackRgba8(fb.colorAt(1, 1));
            EXPECT_EQ(c, glm::u8vec4(quantizeUnorm8(13.0f / 16), quantizeUnorm8(1.5f / 16),
                                     quantizeUnorm8(1.5f / 16), 255));
        }
    }
}

TEST(Renderer, ColoursArePerspectiveCorrect) {
    // A quad receding in depth, black at the near edge and white at the far edge. In window space
    // the projected midpoint (where the colour must be exactly grey 0.5) is not halfway up.
    const int w = 64, h = 64;
    PipelineState s;
    s.viewport = {0, 0, w, h};
    s.projection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
    std::vector<glm::vec3> pos = {{-1, -1, -1}, {1, -1, -1}, {1, -1, -9}, {-1, -1, -9}};
    std::vector<glm::u8vec4> col = {
        {0, 0, 0, 255}, {0, 0, 0, 255}, {255, 255, 255, 255}, {255, 255, 255, 255}};
    std::vector<std::uint32_t> idx = {0, 1, 2, 0, 2, 3};
    Renderer r(1);
    Framebuffer fb;
    fb.resize(w, h);
    r.clear(fb, kClearColor, {1, 0, 0, 1});
    r.drawTriangles(fb, s, {pos, {}, col}, idx);
    r.finish();
    // The 3D midpoint (0, -1, -5) projects to y_ndc = -1/5 -> window y = 25.6: row 25 (centre
    // 25.5) sees depth just below... compute the exact expected colour at row 25's centre.
    // Window y = 32 + 32 * (-1 / z) with z the eye depth: z(y) = 32 / (32 - y); colour = (z - 1)
    // / 8.
    for (int y : {5, 15, 25, 27}) {
        float yc = y + 0.5f;
        float z = 32.0f / (32.0f - yc);
        float want = (z - 1.0f) / 8.0f;
        glm::u8vec4 c = unpackRgba8(fb.colorAt(32, y));
        EXPECT_NEAR(c.r, want * 255, 1.01f) << "row " << y;
    }
}

TEST(Renderer, UserClipPlaneCutsAlongThePlane) {
    const int w = 32, h = 32;
    TriangleSoup quad;
    quad.add({0, 0}, {32, 0}, {32, 32});
    quad.add({0, 0}, {32, 32}, {0, 32});
    PipelineState s = windowState(w, h);
    s.clipPlanes[3] = {true, eyeClipPlane(s.modelview, {-1, 0, 0, 10.0f})}; // keep x <= 10
    Renderer r(2);
    Framebuffer fb;
    fb.resize(w, h);
    r.clear(fb, kClearColor, {0, 0, 0, 0});
    r.drawTriangles(fb, s, {quad.positions, {}, {}}, quad.indices);
    r.finish();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) ASSERT_EQ(fb.colorAt(x, y) != 0, x < 10) << x << "," << y;
}

TEST(Renderer, RejectsBadIndicesAndArrays) {
    Renderer r(1);
    Framebuffer fb;
    fb.resize(4, 4);
    std::vector<glm::vec3> pos(3);
    std::vector<glm::vec3> normals(2);
    std::vector<std::uint32_t> bad = {0, 1, 3};
    PipelineState s = windowState(4, 4);
    EXPECT_THROW(r.drawTriangles(fb, s, {pos, {}, {}}, bad), std::out_of_range);
    std::vector<std::uint32_t> good = {0, 1, 2};
    EXPECT_THROW(r.drawTriangles(fb, s, {pos, normals, {}}, good), std::invalid_argument);
}

TEST(Renderer, ViewportScissorsGuardBandTriangles) {
    // A triangle much larger than the viewport is drawn only inside the viewport.
    const int w = 40, h = 30;
    TriangleSoup big;
    big.add({-5000, -5000}, {9000, -5000}, {-5000, 9000});
    PipelineState s = windowState(20, 10);
    s.viewport = {10, 10, 20, 10};
    s.projection = glm::ortho(10.0f, 30.0f, 10.0f, 20.0f, -1.0f, 1.0f);
    Renderer r(1);
    Framebuffer fb;
    fb.resize(w, h);
    r.clear(fb, kClearColor, {0, 0, 0, 0});
    r.drawTriangles(fb, s, {big.positions, {}, {}}, big.indices);
    r.finish();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            ASSERT_EQ(fb.colorAt(x, y) != 0, x >= 10 && x < 30 && y >= 10 && y < 20)
                << x << "," << y;
}

} // namespace
} // namespace facet::test

namespace facet::test {
namespace {

TEST(Renderer, ClearsTakeEffectInOrderWithDraws) {
    const int w = 70, h = 70; // more than one tile
    TriangleSoup nearQuad, farQuad;
    nearQuad.add({0, 0}, {70, 0}, {70, 70}, 0.5f);
    nearQuad.add({0, 0}, {70, 70}, {0, 70}, 0.5f);
    farQuad.add({0, 0}, {70, 0}, {0, 70}, -0.5f);
    Renderer r(2);
    Framebuffer fb;
    fb.resize(w, h);
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 1, 1});
    r.finish(); // a clear alone reaches the framebuffer at finish()
    EXPECT_EQ(fb.colorAt(69, 69), packRgba8({0, 0, 1, 1}));
    EXPECT_FLOAT_EQ(fb.depthAt(69, 69), 1.0f);

    PipelineState s = windowState(w, h);
    s.depthTest = true;
    PipelineState green = s, red = s;
    green.currentColor = {0, 1, 0, 1};
    red.currentColor = {1, 0, 0, 1};
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 1});
    r.drawTriangles(fb, green, {nearQuad.positions, {}, {}}, nearQuad.indices);
    r.clear(fb, kClearDepth, {1, 1, 1, 1}); // depth only: the green stays, the far quad now passes
    r.drawTriangles(fb, red, {farQuad.positions, {}, {}}, farQuad.indices);
    r.finish();
    EXPECT_EQ(fb.colorAt(5, 5),
              packRgba8({1, 0, 0, 1})); // far quad drawn over after the depth clear
    EXPECT_EQ(fb.colorAt(65, 65), packRgba8({0, 1, 0, 1})); // outside the far quad: still green
}

} // namespace
} // namespace facet::test

namespace facet::test {
namespace {

// Every depth function (4.1.5) against a stored depth below, equal to and above the fragment's,
// on all three rasteriser paths (micro, small, large triangles).
TEST(Renderer, DepthFunctionsCompareAsGlSays) {
    struct Case {
        CompareFunc f;
        bool below, equal, above; // passes when stored < z, stored == z, stored > z
    };
    const Case cases[] = {
        {CompareFunc::Never, false, false, false},      {CompareFunc::Less, false, false, true},
        {CompareFunc::Equal, false, true, false},       {CompareFunc::LessEqual, false, true, true},
        {CompareFunc::Greater, true, false, false},     {CompareFunc::NotEqual, true, false, true},
        {CompareFunc::GreaterEqual, true, true, false}, {CompareFunc::Always, true, true, true}};
    const int w = 200, h = 100;
    TriangleSoup tris;
    tris.add({10.2f, 10.2f}, {11.9f, 10.2f}, {10.2f, 11.9f}); // micro: pixel (10,10)
    tris.add({20, 20}, {40, 20}, {20, 40});                   // small: pixel (22,22)
    tris.add({-50, -50}, {300, -50}, {-50, 300});             // large: pixel (150,30)
    const std::pair<int, int> probes[] = {{10, 10}, {22, 22}, {150, 30}};
    for (const Case& c : cases)
        for (auto [stored, expect] :
             {std::pair{0.25f, c.below}, {0.5f, c.equal}, {0.75f, c.above}}) {
            Renderer r(1);
            Framebuffer fb;
            fb.resize(w, h);
            r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0}, stored);
            PipelineState s = windowState(w, h); // z = 0 in the ortho volume: window depth 0.5
            s.depthTest = true;
            s.depthFunc = c.f;
            r.drawTriangles(fb, s, {tris.positions, {}, {}}, tris.indices);
            r.finish();
            for (auto [x, y] : probes) {
                EXPECT_EQ(fb.colorAt(x, y) != 0, expect)
                    << int(c.f) << " stored " << stored << " at " << x << "," << y;
                EXPECT_FLOAT_EQ(fb.depthAt(x, y), expect ? 0.5f : stored);
            }
        }
}

} // namespace
} // namespace facet::test

namespace facet::test {
namespace {

// More threads than binning ranges (64): every triangle must still reach the tiles, and the
// picture must equal the one-thread picture. 300k triangles make more than 64 ranges' worth.
TEST(Renderer, ManyThreadsDrawEveryTriangle) {
    const int w = 96, h = 64;
    std::vector<glm::vec3> pos;
    std::vector<std::uint32_t> idx;
    const int n = 390; // 390 x 390 quads = 304k triangles tiling the window
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) pos.push_back({w * float(i) / n, h * float(j) / n, 0});
    std::vector<glm::u8vec4> col(pos.size());
    for (std::size_t k = 0; k < col.size(); ++k)
        col[k] = {std::uint8_t(k * 7), std::uint8_t(k * 13), 200, 255};
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            idx.insert(idx.end(), {a, b, d, a, d, c});
        }
    auto render = [&](int threads) {
        Renderer r(threads);
        EXPECT_EQ(r.threadCount(), threads);
        Framebuffer fb;
        fb.resize(w, h);
        r.clear(fb, kClearColor, {0, 0, 0, 0});
        r.drawTriangles(fb, windowState(w, h), {pos, {}, col}, idx);
        r.finish();
        EXPECT_EQ(r.lastFrameStats().trianglesSubmitted, idx.size() / 3);
        return fb.color;
    };
    const ColorBuffer one = render(1);
    for (std::uint32_t p : one) ASSERT_NE(p, 0u); // the grid covers every pixel
    EXPECT_TRUE(render(70) == one);
}

} // namespace
} // namespace facet::test

namespace facet::test {
namespace {

TEST(Renderer, BinningEightAtATimeMatchesOneByOne) {
    // One draw of many triangles takes the binner's 8-lane path (groups of eight small triangles
    // inside the clip volume); the same triangles drawn one per draw take the scalar path. Both
    // must cull, orient and bin alike: same pixels and the same counters, for every culling mode
    // and front face, with zero-area triangles, triangles between pixel centres, tiny and
    // larger ones, clockwise and counter-clockwise.
    const int w = 160, h = 96;
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> x(-2.0f, 162.0f), y(-2.0f, 98.0f), z(-0.9f, 0.9f);
    std::uniform_real_distribution<float> tiny(-1.2f, 1.2f), small(-9.0f, 9.0f);
    std::uniform_int_distribution<int> kind(0, 3), channel(0, 255);
    std::vector<glm::vec3> positions;
    std::vector<glm::u8vec4> colors;
    std::vector<std::uint32_t> indices;
    for (int t = 0; t < 803; ++t) { // not a multiple of 8: the scalar tail too
        const glm::vec2 base(x(rng), y(rng));
        const int k = kind(rng);
        for (int v = 0; v < 3; ++v) {
            glm::vec2 p = base;
            if (k == 0) p += glm::vec2(tiny(rng), tiny(rng));
            if (k == 1) p += glm::vec2(small(rng), small(rng));
            if (k == 2) p += glm::vec2(float(v), float(v)) * 2.0f; // zero area
            if (k == 3) p += glm::vec2(tiny(rng), small(rng));
            positions.push_back({p, z(rng)});
            colors.push_back(glm::u8vec4(channel(rng), channel(rng), channel(rng), 255));
            indices.push_back(static_cast<std::uint32_t>(indices.size()));
        }
    }
    for (CullMode cull : {CullMode::None, CullMode::Back, CullMode::Front, CullMode::FrontAndBack})
        for (FrontFace face : {FrontFace::CCW, FrontFace::CW}) {
            PipelineState s = windowState(w, h);
            s.depthTest = true;
            s.cull = cull;
            s.frontFace = face;
            Renderer together(2), apart(2);
            Framebuffer a, b;
            a.resize(w, h);
            b.resize(w, h);
            together.clear(a, kClearColor | kClearDepth, {0, 0, 0, 0});
            together.drawTriangles(a, s, {positions, {}, colors}, indices);
            together.finish();
            apart.clear(b, kClearColor | kClearDepth, {0, 0, 0, 0});
            for (std::size_t t = 0; t < indices.size() / 3; ++t)
                apart.drawTriangles(b, s, {positions, {}, colors},
                                    std::span(indices).subspan(3 * t, 3));
            apart.finish();
            const RenderStats sa = together.lastFrameStats(), sb = apart.lastFrameStats();
            SCOPED_TRACE(testing::Message() << "cull " << int(cull) << " face " << int(face));
            EXPECT_EQ(sa.trianglesSubmitted, sb.trianglesSubmitted);
            EXPECT_EQ(sa.trianglesCulled, sb.trianglesCulled);
            EXPECT_EQ(sa.trianglesBinned, sb.trianglesBinned);
            if (cull != CullMode::FrontAndBack) {
                EXPECT_GT(sa.trianglesBinned, 100u);
            }
            ASSERT_EQ(a.color, b.color);
            ASSERT_EQ(a.depth, b.depth);
        }
}

// Every counter of lastFrameStats(), including the draws skipped for an empty viewport, which are
// submitted but never binned.
TEST(Renderer, FrameStatsCountSkippedDraws) {
    const int w = 64, h = 64;
    TriangleSoup soup;
    soup.add({4, 4}, {40, 4}, {4, 40});     // counter-clockwise: front, binned
    soup.add({4, 4}, {4, 40}, {40, 40});    // clockwise: culled
    soup.add({10, 10}, {20, 10}, {30, 10}); // zero area: culled
    PipelineState s = windowState(w, h);
    s.cull = CullMode::Back;
    PipelineState empty = s;
    empty.viewport = {0, 0, 0, h};
    const std::vector<std::uint32_t> lineIndices = {0, 1, 1, 2};
    const std::vector<std::uint32_t> pointIndices = {0, 1, 2};
    for (int threads : {1, 3}) {
        Renderer r(threads);
        Framebuffer fb;
        fb.resize(w, h);
        r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 1});
        r.drawTriangles(fb, empty, {soup.positions, {}, {}}, soup.indices);
        r.drawTriangles(fb, s, {soup.positions, {}, {}}, soup.indices);
        r.drawLines(fb, empty, {soup.positions, {}, {}}, lineIndices);
        r.drawLines(fb, s, {soup.positions, {}, {}}, lineIndices);
        r.drawPoints(fb, empty, {soup.positions, {}, {}}, pointIndices);
        r.drawPoints(fb, s, {soup.positions, {}, {}}, pointIndices);
        r.finish();
        const RenderStats st = r.lastFrameStats();
        EXPECT_EQ(st.trianglesSubmitted, 6u) << threads;
        EXPECT_EQ(st.trianglesCulled, 2u) << threads;
        EXPECT_EQ(st.trianglesClipped, 0u) << threads;
        EXPECT_EQ(st.trianglesBinned, 1u) << threads;
        EXPECT_EQ(st.linesSubmitted, 4u) << threads;
        EXPECT_EQ(st.linesBinned, 2u) << threads;
        EXPECT_EQ(st.pointsSubmitted, 6u) << threads;
        EXPECT_EQ(st.pointsBinned, 3u) << threads;

        // A frame whose only draw is skipped reports it, and not the previous frame's counts.
        r.clear(fb, kClearColor, {0, 0, 0, 1});
        r.finish();
        r.drawTriangles(fb, empty, {soup.positions, {}, {}}, soup.indices);
        r.finish();
        const RenderStats skipped = r.lastFrameStats();
        EXPECT_EQ(skipped.trianglesSubmitted, 3u) << threads;
        EXPECT_EQ(skipped.trianglesBinned, 0u) << threads;
        EXPECT_EQ(skipped.linesSubmitted, 0u) << threads;
        EXPECT_EQ(skipped.pointsSubmitted, 0u) << threads;
    }
}

// A fogged triangle cut by the far plane keeps the fog coordinates of its new vertices after an
// untextured, unfogged draw in the same frame that was clipped too: the clipped vertices of the
// two draws share one list, and each one's varyings must sit at its own index (they were looked
// up at the index of the earlier draw's vertices, or past the end of the list).
TEST(Renderer, ClippedFoggedTriangleAfterAClippedPlainDraw) {
    const int w = 24, h = 12;
    // Window z = (1 - z) / 2: object z in [-1, 1] is kept; these triangles reach z = 3.
    TriangleSoup plain, fogged;
    plain.positions = {{1, 1, -3}, {10, 1, 3}, {1, 11, 0}};
    plain.indices = {0, 1, 2};
    fogged.positions = {{13, 1, -1}, {23, 1, 3}, {13, 11, 1}};
    fogged.indices = {0, 1, 2};
    PipelineState s = windowState(w, h);
    s.fog.enabled = true;
    s.fog.mode = FogMode::Linear;
    s.fog.start = 0.0f;
    s.fog.end = 4.0f;
    s.fog.color = {0, 0, 1, 1};
    s.currentColor = {1, 1, 1, 1};
    auto render = [&](bool withPlainDraw) {
        Renderer r(1);
        Framebuffer fb;
        fb.resize(w, h);
        r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
        if (withPlainDraw)
            r.drawTriangles(fb, windowState(w, h), {plain.positions, {}, {}}, plain.indices);
        r.drawTriangles(fb, s, {fogged.positions, {}, {}}, fogged.indices);
        r.finish();
        return fb;
    };
    const Framebuffer alone = render(false), after = render(true);
    int foggedPixels = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 12; x < w; ++x) {
            EXPECT_EQ(after.colorAt(x, y), alone.colorAt(x, y)) << x << ", " << y;
            const std::uint32_t c = alone.colorAt(x, y);
            if (c != 0 && (c & 0xffu) != 0xffu) ++foggedPixels; // red below 255: fogged
        }
    EXPECT_GT(foggedPixels, 10);
    // The clipped plain triangle is there too.
    EXPECT_NE(after.colorAt(3, 3), 0u);
}

} // namespace
} // namespace facet::test
