// glPolygonOffset (3.6.5): o = m * factor + 2^-24 * units, m = max(|dz/dx|, |dz/dy|) of the
// polygon's window depth plane, added to its depth and clamped to [0, 1]; FILL applies to filled
// polygons, LINE / POINT to the edges / vertices of polygons in those modes (with the polygon's
// m), never to drawLines / drawPoints. The scenes use depths and slopes that are powers of two,
// so that every expected depth is exact.
#include "raster/polygon_offset.h"
#include "raster_test_util.h"

#include <functional>
#include <gtest/gtest.h>

namespace facet::test {
namespace {

constexpr int kW = 64, kH = 64;

Framebuffer render(const std::function<void(Renderer&, Framebuffer&)>& draw, int threads = 2) {
    Renderer r(threads);
    Framebuffer fb;
    fb.resize(kW, kH);
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    draw(r, fb);
    r.finish();
    return fb;
}

PipelineState depthState() {
    PipelineState s = windowState(kW, kH); // window z = (1 - object z) / 2
    s.depthTest = true;
    s.depthFunc = CompareFunc::Always; // every fragment writes its depth
    return s;
}

// A triangle whose window depth falls from 0.5 + moved at x = 8 to 0.25 + moved at x = 40:
// dz/dx = -2^-7, dz/dy = 0, so m = 2^-7. The object z giving window depth d is 1 - 2 d, exact for
// the depths used here, so SlopedTriangle(o) is where the offset triangle's vertices must end up.
struct SlopedTriangle {
    explicit SlopedTriangle(float moved = 0)
        : positions{{8, 8, 1 - 2 * (0.5f + moved)},
                    {40, 8, 1 - 2 * (0.25f + moved)},
                    {8, 40, 1 - 2 * (0.5f + moved)}} {}
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> triangle{0, 1, 2};
    VertexArrays arrays() const { return {positions, {}, {}}; }
};
constexpr float kSlope = 1.0f / 128.0f;

std::size_t coveredCount(const Framebuffer& fb) {
    std::size_t n = 0;
    for (auto p : fb.color) n += p != 0;
    return n;
}

// Every pixel the plain picture drew has depth offsetDepth(plain, o) in `got`, the same colour,
// and no other pixel changed.
void expectMovedBy(const Framebuffer& plain, const Framebuffer& got, float o) {
    ASSERT_GT(coveredCount(plain), 100u);
    EXPECT_TRUE(plain.color == got.color);
    for (std::size_t i = 0; i < plain.depth.size(); ++i) {
        const float expected = plain.color[i] != 0 ? offsetDepth(plain.depth[i], o) : 1.0f;
        ASSERT_EQ(got.depth[i], expected) << "pixel " << i;
    }
}

TEST(PolygonOffset, FormulaIsMaxSlopeTimesFactorPlusUnitsOfTwoToTheMinus24) {
    ShadedVertex a{}, b{}, c{};
    a = {0, 0, 0.5f, 1, {}, {}};
    b = {64 * kSubpixelOne, 0, 0.25f, 1, {}, {}};
    c = {0, 32 * kSubpixelOne, 0.75f, 1, {}, {}};
    EXPECT_EQ(maxDepthSlope(a, b, c), 1.0f / 128.0f); // |dz/dy| = 0.25 / 32 beats 0.25 / 64
    PolygonOffset offset;
    offset.factor = 2;
    offset.units = 3;
    EXPECT_EQ(polygonDepthOffset(offset, a, b, c), 2.0f / 128.0f + 3.0f / 16777216.0f);
    EXPECT_EQ(kMinResolvableDepth, 1.0f / 16777216.0f);
    ShadedVertex collinear = c;
    collinear.x = 128 * kSubpixelOne, collinear.y = 0;
    EXPECT_EQ(maxDepthSlope(a, b, collinear), 0.0f); // no plane: m = 0
    EXPECT_EQ(offsetDepth(0.75f, 0.5f), 1.0f);
    EXPECT_EQ(offsetDepth(0.25f, -0.5f), 0.0f);
}

TEST(PolygonOffset, FillMovesEveryFragmentDepthBySlopeAndUnits) {
    const SlopedTriangle t;
    const PipelineState s = depthState();
    const Framebuffer plain = render(
        [&](Renderer& r, Framebuffer& fb) { r.drawTriangles(fb, s, t.arrays(), t.triangle); });
    for (const auto& [factor, units] : {std::pair{1.0f, 1.0f}, {2.0f, -4.0f}, {0.0f, 8.0f}}) {
        PipelineState offset = s;
        offset.polygonOffset = {factor, units, true, false, false};
        const Framebuffer got = render([&](Renderer& r, Framebuffer& fb) {
            r.drawTriangles(fb, offset, t.arrays(), t.triangle);
        });
        const float o = kSlope * factor + units / 16777216.0f;
        expectMovedBy(plain, got, o);
        const SlopedTriangle moved(o);
        const Framebuffer expected = render([&](Renderer& r, Framebuffer& fb) {
            r.drawTriangles(fb, s, moved.arrays(), t.triangle);
        });
        EXPECT_TRUE(got.depth == expected.depth);
    }
}

TEST(PolygonOffset, FillClampsToTheDepthRange) {
    const SlopedTriangle t;
    const PipelineState s = depthState();
    for (float units : {16777216.0f * 0.75f, -16777216.0f * 0.75f}) {
        PipelineState offset = s;
        offset.polygonOffset = {0, units, true, false, false};
        const Framebuffer got = render([&](Renderer& r, Framebuffer& fb) {
            r.drawTriangles(fb, offset, t.arrays(), t.triangle);
        });
        std::size_t clamped = 0;
        for (std::size_t i = 0; i < got.depth.size(); ++i)
            if (got.color[i] != 0) {
                EXPECT_EQ(got.depth[i], units > 0 ? 1.0f : 0.0f);
                ++clamped;
            }
        EXPECT_GT(clamped, 100u);
    }
}

TEST(PolygonOffset, OffsetDecidesBetweenCoplanarPolygons) {
    TriangleSoup quad;
    quad.add({8, 8}, {56, 8}, {56, 56});
    quad.add({8, 8}, {56, 56}, {8, 56});
    const std::vector<glm::u8vec4> red(quad.positions.size(), {255, 0, 0, 255});
    const std::vector<glm::u8vec4> blue(quad.positions.size(), {0, 0, 255, 255});
    PipelineState s = depthState();
    s.depthFunc = CompareFunc::Less;
    for (float units : {0.0f, -1.0f, 1.0f}) {
        PipelineState second = s;
        second.polygonOffset = {0, units, units != 0, false, false};
        const Framebuffer fb = render([&](Renderer& r, Framebuffer& f) {
            r.drawTriangles(f, s, {quad.positions, {}, red}, quad.indices);
            r.drawTriangles(f, second, {quad.positions, {}, blue}, quad.indices);
        });
        const std::uint32_t winner = units < 0 ? packRgba8({0, 0, 1, 1}) : packRgba8({1, 0, 0, 1});
        std::size_t n = 0;
        for (auto p : fb.color)
            if (p != 0) {
                EXPECT_EQ(p, winner) << "units " << units;
                ++n;
            }
        EXPECT_EQ(n, 48u * 48u);
    }
}

TEST(PolygonOffset, LineAndPointModesUseThePolygonsSlope) {
    const SlopedTriangle t;
    for (PolygonMode mode : {PolygonMode::Line, PolygonMode::Point}) {
        PipelineState s = depthState();
        s.polygonModeFront = s.polygonModeBack = mode;
        s.pointSize = 3;
        const Framebuffer plain = render(
            [&](Renderer& r, Framebuffer& fb) { r.drawTriangles(fb, s, t.arrays(), t.triangle); });
        PipelineState offset = s;
        offset.polygonOffset = {1, 2, false, mode == PolygonMode::Line, mode == PolygonMode::Point};
        const Framebuffer got = render([&](Renderer& r, Framebuffer& fb) {
            r.drawTriangles(fb, offset, t.arrays(), t.triangle);
        });
        // The edges / vertices of the triangle whose vertex depths are moved by o, drawn
        // without offset: the line and point rasterisers interpolate from the moved vertices.
        const SlopedTriangle moved(kSlope + 2.0f / 16777216.0f);
        const Framebuffer expected = render([&](Renderer& r, Framebuffer& fb) {
            r.drawTriangles(fb, s, moved.arrays(), t.triangle);
        });
        ASSERT_GT(coveredCount(plain), 10u);
        EXPECT_TRUE(plain.color == got.color);
        EXPECT_TRUE(expected.depth == got.depth);
        EXPECT_FALSE(plain.depth == got.depth);
    }
}

TEST(PolygonOffset, EachEnableAppliesOnlyToItsOwnMode) {
    const SlopedTriangle t;
    const std::vector<std::uint32_t> edges{0, 1, 1, 2, 2, 0};
    PipelineState s = depthState();
    s.polygonOffset = {4, 64, true, true, true};
    // drawLines / drawPoints are no polygons: never offset.
    PipelineState plain = s;
    plain.polygonOffset = {};
    const auto lines = [&](const PipelineState& st) {
        return render(
            [&](Renderer& r, Framebuffer& fb) { r.drawLines(fb, st, t.arrays(), edges); });
    };
    const auto points = [&](const PipelineState& st) {
        return render(
            [&](Renderer& r, Framebuffer& fb) { r.drawPoints(fb, st, t.arrays(), t.triangle); });
    };
    EXPECT_TRUE(lines(s).depth == lines(plain).depth);
    EXPECT_TRUE(points(s).depth == points(plain).depth);
    // An enable of another mode does not offset a polygon.
    const auto polygons = [&](const PipelineState& st, PolygonMode mode) {
        PipelineState m = st;
        m.polygonModeFront = m.polygonModeBack = mode;
        return render(
            [&](Renderer& r, Framebuffer& fb) { r.drawTriangles(fb, m, t.arrays(), t.triangle); });
    };
    for (PolygonMode mode : {PolygonMode::Fill, PolygonMode::Line, PolygonMode::Point}) {
        PipelineState others = s;
        others.polygonOffset.fill = mode != PolygonMode::Fill;
        others.polygonOffset.line = mode != PolygonMode::Line;
        others.polygonOffset.point = mode != PolygonMode::Point;
        EXPECT_TRUE(polygons(others, mode).depth == polygons(plain, mode).depth);
        EXPECT_FALSE(polygons(s, mode).depth == polygons(plain, mode).depth);
    }
}

TEST(PolygonOffset, FogAndTextureCoordinatesFollowTheOffsetVertices) {
    // The varyings path (fog) with offset: colours as without offset, depth moved.
    const SlopedTriangle t;
    PipelineState s = depthState();
    s.fog.enabled = true;
    s.fog.mode = FogMode::Linear;
    s.fog.color = {0, 0, 1, 1};
    s.fog.start = -1;
    s.fog.end = 1;
    s.currentColor = {1, 0, 0, 1};
    const Framebuffer plain = render(
        [&](Renderer& r, Framebuffer& fb) { r.drawTriangles(fb, s, t.arrays(), t.triangle); });
    PipelineState offset = s;
    offset.polygonOffset = {0, 16, true, false, false};
    const Framebuffer got = render(
        [&](Renderer& r, Framebuffer& fb) { r.drawTriangles(fb, offset, t.arrays(), t.triangle); });
    expectMovedBy(plain, got, 16.0f / 16777216.0f);
}

TEST(PolygonOffset, SameBytesForEveryThreadCountWithClipping) {
    // A perspective fan crossing the near plane, filled with offset and drawn again in Line
    // mode with offset, over many tiles.
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
    for (int i = 0; i < 40; ++i)
        for (int j = 0; j < 40; ++j) {
            const auto base = static_cast<std::uint32_t>(positions.size());
            const float x = -2.0f + 0.1f * float(i), y = -2.0f + 0.1f * float(j);
            const float z = -0.5f - 0.6f * float(i + j) / 80.0f - 0.05f * float((i * 7 + j) % 5);
            positions.push_back({x, y, z});
            positions.push_back({x + 0.1f, y, z - 0.03f});
            positions.push_back({x, y + 0.1f, z + 0.02f});
            indices.insert(indices.end(), {base, base + 1, base + 2});
        }
    PipelineState fill;
    fill.projection = glm::perspective(1.2f, 1.0f, 0.7f, 10.0f);
    fill.viewport = {0, 0, kW, kH};
    fill.depthTest = true;
    fill.fog.enabled = true;
    fill.fog.mode = FogMode::Linear;
    fill.fog.end = 3;
    fill.polygonOffset = {1, 1, true, false, false};
    PipelineState wire = fill;
    wire.polygonOffset = {-1, -1, false, true, false};
    wire.polygonModeFront = wire.polygonModeBack = PolygonMode::Line;
    wire.currentColor = {0, 1, 0, 1};
    const VertexArrays arrays{positions, {}, {}};
    auto draw = [&](Renderer& r, Framebuffer& fb) {
        r.drawTriangles(fb, fill, arrays, indices);
        r.drawTriangles(fb, wire, arrays, indices);
    };
    const Framebuffer one = render(draw, 1);
    ASSERT_GT(coveredCount(one), 1000u);
    for (int threads : {2, 8}) {
        const Framebuffer other = render(draw, threads);
        EXPECT_TRUE(one.color == other.color) << threads;
        EXPECT_TRUE(one.depth == other.depth) << threads;
    }
}

} // namespace
} // namespace facet::test
