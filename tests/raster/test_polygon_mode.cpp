// glPolygonMode (3.6.4): Line mode draws a triangle's three edges as drawLines would, Point mode
// its vertices as drawPoints would, after culling by the triangle's facing; the facing picks the
// mode and the two-sided colour; flat shading takes the triangle's provoking vertex; a triangle
// cut by the near plane keeps its facing; order with filled triangles is kept; the edges and
// vertices are textured and fogged as lines and points are (3.8, 3.10).
#include "raster/fog.h"
#include "raster/texture.h"
#include "raster_test_util.h"

#include <functional>
#include <gtest/gtest.h>

namespace facet::test {
namespace {

constexpr int kW = 80, kH = 70;

Framebuffer render(const std::function<void(Renderer&, Framebuffer&)>& draw, int threads = 2) {
    Renderer r(threads);
    Framebuffer fb;
    fb.resize(kW, kH);
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    draw(r, fb);
    r.finish();
    return fb;
}

std::size_t drawnCount(const Framebuffer& fb) {
    std::size_t n = 0;
    for (auto p : fb.color) n += p != 0;
    return n;
}

// Two triangles: the first counter-clockwise (front), the second clockwise (back).
struct TwoTriangles {
    std::vector<glm::vec3> positions{{3.3f, 4.1f, 0},   {37.8f, 9.6f, 0},  {14.2f, 31.7f, 0},
                                     {45.1f, 40.2f, 0}, {52.6f, 66.3f, 0}, {76.9f, 50.5f, 0}};
    std::vector<glm::u8vec4> colors{{255, 0, 0, 255},   {0, 255, 0, 255},   {0, 0, 255, 255},
                                    {255, 255, 0, 255}, {0, 255, 255, 255}, {255, 0, 255, 255}};
    std::vector<std::uint32_t> triangles{0, 1, 2, 3, 4, 5};
    std::vector<std::uint32_t> edges{0, 1, 1, 2, 2, 0, 3, 4, 4, 5, 5, 3};
    VertexArrays arrays() const { return {positions, {}, colors}; }
};

TEST(PolygonMode, LineModeDrawsTheEdgesAsLines) {
    const TwoTriangles t;
    for (ShadeModel shading : {ShadeModel::Smooth, ShadeModel::Flat}) {
        PipelineState s = windowState(kW, kH);
        s.shadeModel = shading;
        s.lineWidth = 2;
        PipelineState wire = s;
        wire.polygonModeFront = wire.polygonModeBack = PolygonMode::Line;
        const Framebuffer got = render([&](Renderer& r, Framebuffer& fb) {
            r.drawTriangles(fb, wire, t.arrays(), t.triangles);
        });
        const Framebuffer expected = render([&](Renderer& r, Framebuffer& fb) {
            if (shading == ShadeModel::Smooth) {
                r.drawLines(fb, s, t.arrays(), t.edges);
                return;
            }
            // Flat: every edge in the colour of its triangle's third vertex.
            std::vector<glm::u8vec4> provoking(6);
            for (int k = 0; k < 6; ++k) provoking[k] = t.colors[k < 3 ? 2 : 5];
            r.drawLines(fb, s, {t.positions, {}, provoking}, t.edges);
        });
        EXPECT_TRUE(got.color == expected.color);
        EXPECT_GT(drawnCount(got), 200u);
        EXPECT_LT(drawnCount(got), 800u); // edges, not interiors
    }
}

TEST(PolygonMode, PointModeDrawsTheVertices) {
    const TwoTriangles t;
    PipelineState s = windowState(kW, kH);
    s.pointSize = 3;
    PipelineState dots = s;
    dots.polygonModeFront = dots.polygonModeBack = PolygonMode::Point;
    const Framebuffer got = render(
        [&](Renderer& r, Framebuffer& fb) { r.drawTriangles(fb, dots, t.arrays(), t.triangles); });
    const Framebuffer expected =
        render([&](Renderer& r, Framebuffer& fb) { r.drawPoints(fb, s, t.arrays(), t.triangles); });
    EXPECT_TRUE(got.color == expected.color);
    EXPECT_EQ(drawnCount(got), 6u * 9u);
}

TEST(PolygonMode, CullingFirstThenTheModeOfTheFacing) {
    const TwoTriangles t;
    PipelineState s = windowState(kW, kH);
    // Front filled, back as lines: the CCW triangle filled, the CW one outlined.
    PipelineState mixed = s;
    mixed.polygonModeFront = PolygonMode::Fill;
    mixed.polygonModeBack = PolygonMode::Line;
    const Framebuffer got = render(
        [&](Renderer& r, Framebuffer& fb) { r.drawTriangles(fb, mixed, t.arrays(), t.triangles); });
    const Framebuffer expected = render([&](Renderer& r, Framebuffer& fb) {
        r.drawTriangles(fb, s, t.arrays(), std::span(t.triangles).subspan(0, 3));
        r.drawLines(fb, s, t.arrays(), std::span(t.edges).subspan(6, 6));
    });
    EXPECT_TRUE(got.color == expected.color);
    // Culling back faces removes the outline whatever its mode.
    mixed.cull = CullMode::Back;
    const Framebuffer culled = render(
        [&](Renderer& r, Framebuffer& fb) { r.drawTriangles(fb, mixed, t.arrays(), t.triangles); });
    const Framebuffer filledOnly = render([&](Renderer& r, Framebuffer& fb) {
        r.drawTriangles(fb, s, t.arrays(), std::span(t.triangles).subspan(0, 3));
    });
    EXPECT_TRUE(culled.color == filledOnly.color);
    mixed.cull = CullMode::FrontAndBack;
    EXPECT_EQ(drawnCount(render([&](Renderer& r, Framebuffer& fb) {
                  r.drawTriangles(fb, mixed, t.arrays(), t.triangles);
              })),
              0u);
}

TEST(PolygonMode, TwoSidedLightingColourOfTheFacing) {
    const TwoTriangles t;
    PipelineState s = windowState(kW, kH);
    s.lighting = true;
    s.lightModel.twoSide = true;
    s.lightModel.ambient = {0, 0, 0, 1};
    s.frontMaterial.emission = {1, 0, 0, 1};
    s.frontMaterial.ambient = s.frontMaterial.diffuse = {0, 0, 0, 1};
    s.backMaterial = s.frontMaterial;
    s.backMaterial.emission = {0, 0, 1, 1};
    s.polygonModeFront = s.polygonModeBack = PolygonMode::Line;
    const Framebuffer fb = render([&](Renderer& r, Framebuffer& target) {
        r.drawTriangles(target, s, {t.positions, {}, {}}, t.triangles);
    });
    std::size_t red = 0, blue = 0;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
            const glm::u8vec4 c = unpackRgba8(fb.colorAt(x, y));
            if (c == glm::u8vec4(255, 0, 0, 255)) red += y < 35; // the front triangle is below
            if (c == glm::u8vec4(0, 0, 255, 255)) blue += y >= 35;
        }
    EXPECT_EQ(red + blue, drawnCount(fb));
    EXPECT_GT(red, 50u);
    EXPECT_GT(blue, 50u);
}

TEST(PolygonMode, FacingOfATriangleCutByTheNearPlane) {
    // One vertex behind the eye: its window position is meaningless, the clipped polygon's area
    // decides. The floor seen from above is front-facing, so culling back faces keeps its edges.
    PipelineState s;
    s.viewport = {0, 0, kW, kH};
    s.projection = glm::perspective(glm::radians(60.0f), float(kW) / kH, 0.5f, 50.0f);
    s.modelview = glm::lookAt(glm::vec3(0, 2, 0), glm::vec3(0, 0, -5), glm::vec3(0, 1, 0));
    s.cull = CullMode::Back;
    s.polygonModeFront = s.polygonModeBack = PolygonMode::Line;
    const std::vector<glm::vec3> positions{{-4, 0, -8}, {0, 0, 6}, {4, 0, -8}}; // CCW from +y
    const std::vector<std::uint32_t> triangle{0, 1, 2};
    const std::vector<std::uint32_t> edges{0, 1, 1, 2, 2, 0};
    const Framebuffer got = render([&](Renderer& r, Framebuffer& fb) {
        r.drawTriangles(fb, s, {positions, {}, {}}, triangle);
    });
    PipelineState lines = s;
    lines.polygonModeFront = lines.polygonModeBack = PolygonMode::Fill;
    const Framebuffer expected = render([&](Renderer& r, Framebuffer& fb) {
        r.drawLines(fb, lines, {positions, {}, {}}, edges);
    });
    EXPECT_GT(drawnCount(got), 60u);
    EXPECT_TRUE(got.color == expected.color);
    s.cull = CullMode::Front;
    EXPECT_EQ(drawnCount(render([&](Renderer& r, Framebuffer& fb) {
                  r.drawTriangles(fb, s, {positions, {}, {}}, triangle);
              })),
              0u);
}

TEST(PolygonMode, WireframeOverFilledKeepsDrawOrderForAnyThreadCount) {
    // Filled quads, then their wireframe with GL_LEQUAL, then points: the same image for 1, 2,
    // 3 and 8 threads, and the wireframe is visible over the fill.
    TriangleSoup soup;
    for (int k = 0; k < 40; ++k) {
        const float x = 3.0f + float(k % 8) * 9.3f, y = 2.0f + float(k / 8) * 13.1f;
        soup.add({x, y}, {x + 8.1f, y + 1.2f}, {x + 2.3f, y + 11.7f}, 0.1f * float(k % 3));
    }
    auto draw = [&](Renderer& r, Framebuffer& fb) {
        PipelineState s = windowState(kW, kH);
        s.depthTest = true;
        s.depthFunc = CompareFunc::LessEqual;
        s.currentColor = {0.3f, 0.3f, 0.3f, 1};
        r.drawTriangles(fb, s, {soup.positions, {}, {}}, soup.indices);
        s.currentColor = {1, 1, 0, 1};
        s.polygonModeFront = s.polygonModeBack = PolygonMode::Line;
        r.drawTriangles(fb, s, {soup.positions, {}, {}}, soup.indices);
        s.currentColor = {1, 0, 0, 1};
        s.pointSize = 2;
        r.drawPoints(fb, s, {soup.positions, {}, {}}, soup.indices);
    };
    const Framebuffer one = render(draw, 1);
    std::size_t yellow = 0;
    for (auto p : one.color) yellow += p == packRgba8({1, 1, 0, 1});
    EXPECT_GT(yellow, 400u);
    for (int t : {2, 3, 8}) EXPECT_TRUE(render(draw, t).color == one.color) << t << " threads";
}

TEST(PolygonMode, EdgeFlagsHideTheEdgesInsideAPolygon) {
    // A quad as two triangles with their own vertices; the diagonal starts at the third vertex
    // of the first triangle and at the first of the second, whose flags are 0 (2.6.2).
    const std::vector<glm::vec3> positions{{10.5f, 10.5f, 0}, {60.5f, 12.5f, 0}, {55.5f, 58.5f, 0},
                                           {10.5f, 10.5f, 0}, {55.5f, 58.5f, 0}, {8.5f, 50.5f, 0}};
    const std::vector<std::uint8_t> flags{1, 1, 0, 0, 1, 1};
    const std::vector<std::uint32_t> triangles{0, 1, 2, 3, 4, 5};
    PipelineState s = windowState(kW, kH);
    PipelineState wire = s;
    wire.polygonModeFront = wire.polygonModeBack = PolygonMode::Line;
    const Framebuffer got = render([&](Renderer& r, Framebuffer& fb) {
        r.drawTriangles(fb, wire, {positions, {}, {}, {}, flags}, triangles);
    });
    const std::vector<std::uint32_t> outline{0, 1, 1, 2, 4, 5, 5, 3};
    const Framebuffer expected = render([&](Renderer& r, Framebuffer& fb) {
        r.drawLines(fb, s, {positions, {}, {}}, outline);
    });
    EXPECT_TRUE(got.color == expected.color);
    const Framebuffer allEdges = render([&](Renderer& r, Framebuffer& fb) {
        r.drawTriangles(fb, wire, {positions, {}, {}}, triangles);
    });
    EXPECT_GT(drawnCount(allEdges), drawnCount(got) + 30); // the diagonal, about 45 pixels
    // Point mode draws only the flagged vertices: of the first triangle, not its third.
    wire.polygonModeFront = wire.polygonModeBack = PolygonMode::Point;
    const Framebuffer dots = render([&](Renderer& r, Framebuffer& fb) {
        r.drawTriangles(fb, wire, {positions, {}, {}, {}, flags}, std::span(triangles).first(3));
    });
    EXPECT_EQ(drawnCount(dots), 2u);
    EXPECT_NE(dots.colorAt(10, 10), 0u);
    EXPECT_NE(dots.colorAt(60, 12), 0u);
    EXPECT_EQ(dots.colorAt(55, 58), 0u);
    // Edge flags must match the positions.
    Renderer r(1);
    Framebuffer fb;
    fb.resize(kW, kH);
    const std::vector<std::uint8_t> shortFlags{1, 1};
    EXPECT_THROW(r.drawTriangles(fb, wire, {positions, {}, {}, {}, shortFlags}, triangles),
                 std::invalid_argument);
}

TEST(PolygonModeFog, FoggedTexturedWireframeIsTheFoggedTexturedLines) {
    // The two triangles at depths along x, in fog and textured: Line mode gives exactly the
    // image of drawLines of their edges with the same state, Point mode that of drawPoints, for
    // 1, 2 and 8 threads; and fog changes the picture (it is applied at all).
    TwoTriangles t;
    for (std::size_t k = 0; k < t.positions.size(); ++k)
        t.positions[k].z = -t.positions[k].x / 80.0f;
    std::vector<glm::vec2> st;
    for (const glm::vec3& p : t.positions) st.push_back({p.x / 20.0f, p.y / 20.0f});
    std::vector<std::uint8_t> bytes;
    for (int k = 0; k < 16; ++k) {
        const auto v = std::uint8_t(k % 2 == (k / 4) % 2 ? 255 : 60);
        bytes.push_back(v);
    }
    Texture texture = makeTexture(4, 4, TextureFormat::Luminance, bytes);
    buildMipmaps(texture);
    PipelineState s = windowState(kW, kH);
    s.texture.enabled = true;
    s.texture.texture = &texture;
    s.texture.sampler.minFilter = TextureFilter::LinearMipmapLinear;
    s.fog.enabled = true;
    s.fog.mode = FogMode::Linear;
    s.fog.start = 0.0f;
    s.fog.end = 1.0f;
    s.fog.color = {0.0f, 0.3f, 1.0f, 1.0f};
    s.lineWidth = 2;
    s.pointSize = 3;
    VertexArrays arrays = t.arrays();
    arrays.texCoords = st;
    for (PolygonMode mode : {PolygonMode::Line, PolygonMode::Point}) {
        PipelineState wire = s;
        wire.polygonModeFront = wire.polygonModeBack = mode;
        auto edges = [&](Renderer& r, Framebuffer& fb) {
            r.drawTriangles(fb, wire, arrays, t.triangles);
        };
        const Framebuffer got = render(edges, 1);
        const Framebuffer expected = render([&](Renderer& r, Framebuffer& fb) {
            if (mode == PolygonMode::Line)
                r.drawLines(fb, s, arrays, t.edges);
            else
                r.drawPoints(fb, s, arrays, t.triangles);
        });
        EXPECT_TRUE(got.color == expected.color) << int(mode);
        for (int threads : {2, 8})
            EXPECT_TRUE(render(edges, threads).color == got.color) << threads << " threads";
        PipelineState clear = wire;
        clear.fog.enabled = false;
        const Framebuffer unfogged = render(
            [&](Renderer& r, Framebuffer& fb) { r.drawTriangles(fb, clear, arrays, t.triangles); });
        std::size_t changed = 0;
        for (std::size_t i = 0; i < got.color.size(); ++i)
            changed += got.color[i] != unfogged.color[i];
        EXPECT_GT(changed, mode == PolygonMode::Line ? 200u : 30u) << int(mode);
    }
    // A vertex of Point mode by hand, untextured: vertex 1 (green) at (37.8, 9.6) has the eye
    // distance 37.8 / 80, and linear fog from 0 to 1 gives f = 1 - 37.8 / 80.
    PipelineState dots = s;
    dots.texture.enabled = false;
    dots.polygonModeFront = dots.polygonModeBack = PolygonMode::Point;
    const Framebuffer fb = render([&](Renderer& r, Framebuffer& target) {
        r.drawTriangles(target, dots, arrays, t.triangles);
    });
    const float c = 37.8f / 80.0f;
    const glm::vec4 green(0, 1, 0, 1);
    EXPECT_EQ(fb.colorAt(37, 9), packRgba8(applyFog(dots.fog, fogFactor(dots.fog, c), green)));
}

} // namespace
} // namespace facet::test
