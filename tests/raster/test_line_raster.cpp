// Lines (3.4): exact pixel sets of the diamond-exit rule (horizontal, vertical, diagonal, x- and
// y-major, endpoints on and inside diamonds), closed polylines touching each pixel once, wide
// lines, clipping against near/far and user planes, depth and colour along the segment, a
// brute-force check of the rule on random segments, and fog and texturing along the segment
// (3.8, 3.10).
#include "raster/fog.h"
#include "raster/line_raster.h"
#include "raster/texture.h"
#include "raster_test_util.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <set>
#include <utility>

namespace facet::test {
namespace {

using PixelSet = std::set<std::pair<int, int>>;

constexpr int kW = 48, kH = 40;
const glm::vec4 kWhite{1, 1, 1, 1};

// Pixels written by rasterizeLine for a -> b given in pixels (snapped to the 24.8 grid here).
PixelSet linePixels(glm::vec2 a, glm::vec2 b, int width = 1, PixelRect clip = {0, 0, kW, kH}) {
    std::vector<std::uint32_t> color(std::size_t(kW) * kH, 0);
    std::vector<float> depth(color.size(), 1.0f);
    const TileTarget target{color.data(), depth.data(), kW, kH};
    ShadedVertex va{}, vb{};
    va.x = int(std::lround(a.x * kSubpixelOne));
    va.y = int(std::lround(a.y * kSubpixelOne));
    vb.x = int(std::lround(b.x * kSubpixelOne));
    vb.y = int(std::lround(b.y * kSubpixelOne));
    va.invW = vb.invW = 1;
    rasterizeLine(target, clip, FragmentState{}, va, vb, kWhite, kWhite, width);
    PixelSet out;
    for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x)
            if (color[std::size_t(y) * kW + x] != 0) out.insert({x, y});
    return out;
}

PixelSet row(int y, int x0, int x1) { // x0..x1 inclusive
    PixelSet s;
    for (int x = x0; x <= x1; ++x) s.insert({x, y});
    return s;
}
PixelSet column(int x, int y0, int y1) {
    PixelSet s;
    for (int y = y0; y <= y1; ++y) s.insert({x, y});
    return s;
}

// The rule of 3.4.1 by geometry, exactly: positions scaled by 2^40 more than the 24.8 grid, the
// spec's perturbation (-e, -e^2) taken as (-2^20, -1) units (2^-28 and 2^-48 pixels: below any
// distance the 24.8 grid can make matter, with e^2 below e times any non-zero slope there), and
// the open diamond |x - x_c| + |y - y_c| < 1/2 as four strict half-planes met by the segment a'
// b' (Liang-Barsky with exact fractions).
PixelSet referencePixels(glm::ivec2 a24, glm::ivec2 b24) {
    __extension__ typedef __int128 Big; // GCC and clang; exact products of 2^56 values
    const Big scale = Big(1) << 40, ex = Big(1) << 20, ey = 1;
    const Big ax = a24.x * scale - ex, ay = a24.y * scale - ey;
    const Big bx = b24.x * scale - ex, by = b24.y * scale - ey;
    const Big half = 128 * scale;
    PixelSet out;
    if (a24 == b24) return out;
    auto inside = [&](Big x, Big y, Big cx, Big cy) {
        const Big u = x - cx, v = y - cy;
        return (u < 0 ? -u : u) + (v < 0 ? -v : v) < half;
    };
    for (int j = 0; j < kH; ++j)
        for (int i = 0; i < kW; ++i) {
            const Big cx = (Big(i) * 256 + 128) * scale, cy = (Big(j) * 256 + 128) * scale;
            if (inside(bx, by, cx, cy)) continue; // b' inside: not produced
            // t in [0, 1] with s_x (x - cx) + s_y (y - cy) - half < 0 for all four sign pairs.
            Big loNum = 0, loDen = 1, hiNum = 1, hiDen = 1; // t > lo (or >= 0), t < hi (or <= 1)
            bool empty = false;
            for (int sx : {-1, 1})
                for (int sy : {-1, 1}) {
                    const Big g0 = sx * (ax - cx) + sy * (ay - cy) - half;
                    const Big g1 = sx * (bx - cx) + sy * (by - cy) - half;
                    if (g0 >= 0 && g1 >= 0) empty = true;
                    if (g0 < 0 && g1 < 0) continue;
                    const Big num = g0, den = g0 - g1; // the crossing t = num / den
                    const Big n = den < 0 ? -num : num, d = den < 0 ? -den : den;
                    if (g0 < 0) { // feasible below the crossing
                        if (n * hiDen < hiNum * d) hiNum = n, hiDen = d;
                    } else if (n * loDen > loNum * d) {
                        loNum = n, loDen = d;
                    }
                }
            if (!empty && loNum * hiDen < hiNum * loDen) out.insert({i, j});
        }
    return out;
}

TEST(LineRaster, HorizontalFromCentreToCentre) {
    // a's pixel is left (produced), b's pixel is not: one fragment per column, 5 in all.
    EXPECT_EQ(linePixels({0.5f, 0.5f}, {5.5f, 0.5f}), row(0, 0, 4));
    EXPECT_EQ(linePixels({5.5f, 3.5f}, {0.5f, 3.5f}), row(3, 1, 5)); // reversed: the other end
}

TEST(LineRaster, VerticalFromCentreToCentre) {
    EXPECT_EQ(linePixels({2.5f, 1.5f}, {2.5f, 6.5f}), column(2, 1, 5));
    EXPECT_EQ(linePixels({2.5f, 6.5f}, {2.5f, 1.5f}), column(2, 2, 6));
}

TEST(LineRaster, DiagonalFromCentreToCentre) {
    EXPECT_EQ(linePixels({0.5f, 0.5f}, {4.5f, 4.5f}), (PixelSet{{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
    EXPECT_EQ(linePixels({0.5f, 4.5f}, {4.5f, 0.5f}), (PixelSet{{0, 4}, {1, 3}, {2, 2}, {3, 1}}));
}

TEST(LineRaster, XMajorAndYMajorSlopes) {
    // x-major: one pixel per column, the row whose diamond the line crosses.
    EXPECT_EQ(linePixels({0.5f, 0.5f}, {8.5f, 3.5f}),
              (PixelSet{{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}, {6, 2}, {7, 3}}));
    // y-major: one pixel per row. In row 4 the line passes x = 3.0, the corner between two
    // diamonds: the spec's -e in x gives it to the left one.
    EXPECT_EQ(linePixels({1.5f, 0.5f}, {4.5f, 8.5f}),
              (PixelSet{{1, 0}, {1, 1}, {2, 2}, {2, 3}, {2, 4}, {3, 5}, {3, 6}, {4, 7}}));
}

TEST(LineRaster, EndpointsInsideAndOnDiamonds) {
    // Ends inside a diamond off its centre: the start's pixel is produced, the end's is not.
    EXPECT_EQ(linePixels({0.7f, 0.6f}, {4.3f, 0.6f}), row(0, 0, 3));
    // An end outside every diamond (a pixel corner): the last crossed pixel is produced.
    EXPECT_EQ(linePixels({1.0f, 1.0f}, {5.0f, 1.0f}), row(0, 1, 4));
    // The end on the right corner of pixel 2's diamond counts as inside it (the spec's -e), so
    // pixel 2 is not produced; the segment starting there produces it.
    EXPECT_EQ(linePixels({0.5f, 0.5f}, {3.0f, 0.5f}), row(0, 0, 1));
    EXPECT_EQ(linePixels({3.0f, 0.5f}, {5.5f, 0.5f}), row(0, 2, 4));
    // Zero length: nothing.
    EXPECT_TRUE(linePixels({3.5f, 3.5f}, {3.5f, 3.5f}).empty());
}

TEST(LineRaster, ClosedPolylineTouchesEachPixelOnce) {
    // A rectangle and a 45-degree diamond with corners on pixel centres and a pentagon with
    // corners elsewhere inside diamonds: per pixel, the number of segments that wrote it. (A
    // corner outside every diamond may be touched by both of its segments: GL allows that.)
    const std::vector<std::vector<glm::vec2>> loops = {
        {{2.5f, 2.5f}, {12.5f, 2.5f}, {12.5f, 8.5f}, {2.5f, 8.5f}},
        {{26.5f, 1.5f}, {31.5f, 6.5f}, {26.5f, 11.5f}, {21.5f, 6.5f}},
        {{5.3f, 14.6f}, {20.7f, 16.4f}, {22.25f, 30.6f}, {12.4f, 37.3f}, {3.6f, 25.4f}}};
    const std::size_t expectedCount[] = {2 * (10 + 6), 4 * 5, 0};
    for (std::size_t l = 0; l < loops.size(); ++l) {
        std::map<std::pair<int, int>, int> hits;
        std::size_t total = 0;
        const auto& loop = loops[l];
        for (std::size_t k = 0; k < loop.size(); ++k)
            for (auto p : linePixels(loop[k], loop[(k + 1) % loop.size()])) {
                ++hits[p];
                ++total;
            }
        for (const auto& [pixel, count] : hits)
            EXPECT_EQ(count, 1) << "loop " << l << " pixel " << pixel.first << "," << pixel.second;
        if (expectedCount[l] != 0) {
            EXPECT_EQ(total, expectedCount[l]) << "loop " << l;
        }
        EXPECT_GE(total, 20u);
    }
}

TEST(LineRaster, RandomSegmentsFollowTheDiamondExitRule) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> coordX(2 * 256, (kW - 2) * 256),
        coordY(2 * 256, (kH - 2) * 256);
    std::uniform_int_distribution<int> snapKind(0, 3);
    int checked = 0;
    for (int n = 0; n < 3000; ++n) {
        glm::ivec2 a(coordX(rng), coordY(rng)), b(coordX(rng), coordY(rng));
        // Many ends on pixel centres, edges and corners, where the tie breaks matter.
        auto snapTo = [&](glm::ivec2 p) {
            switch (snapKind(rng)) {
            case 0:
                return (p / 256) * 256 + 128; // centre
            case 1:
                return (p / 256) * 256; // corner
            case 2:
                return glm::ivec2((p.x / 256) * 256 + 128, (p.y / 256) * 256); // edge midpoint
            default:
                return p;
            }
        };
        a = snapTo(a);
        b = snapTo(b);
        if (n % 5 == 0) b.y = a.y + (b.x - a.x); // slope exactly 1
        if (n % 7 == 0) b.y = a.y;               // horizontal
        if (b.y < 0 || b.y >= kH * 256) continue;
        const PixelSet got = linePixels(glm::vec2(a) / 256.0f, glm::vec2(b) / 256.0f);
        ASSERT_EQ(got, referencePixels(a, b)) << a.x << "," << a.y << " -> " << b.x << "," << b.y;
        // At most one pixel per major-axis step, and inside lineBounds.
        const PixelRect box = lineBounds(a, b, 1);
        std::set<int> majors;
        for (auto [x, y] : got) {
            EXPECT_TRUE(x >= box.x0 && x <= box.x1 && y >= box.y0 && y <= box.y1);
            majors.insert(lineIsXMajor(a, b) ? x : y);
        }
        EXPECT_EQ(majors.size(), got.size());
        ++checked;
    }
    EXPECT_GT(checked, 2000);
}

TEST(LineRaster, WideLinesReplicateAlongTheMinorAxis) {
    // Width 3, x-major: the segment moved down by 1, columns of 3 upwards from its pixels.
    PixelSet expected;
    for (int y : {4, 5, 6})
        for (auto p : row(y, 0, 5)) expected.insert(p);
    EXPECT_EQ(linePixels({0.5f, 5.5f}, {6.5f, 5.5f}, 3), expected);
    // Width 2: moved down by 1/2 onto the row boundary, which belongs to the row below.
    expected.clear();
    for (int y : {4, 5})
        for (auto p : row(y, 0, 5)) expected.insert(p);
    EXPECT_EQ(linePixels({0.5f, 5.5f}, {6.5f, 5.5f}, 2), expected);
    // Width 3, y-major: rows of 3 to the right of the segment moved left by 1.
    expected.clear();
    for (int x : {9, 10, 11})
        for (auto p : column(x, 2, 7)) expected.insert(p);
    EXPECT_EQ(linePixels({10.5f, 2.5f}, {10.5f, 8.5f}, 3), expected);
    // A diagonal of width 4 has 4 fragments in each of its columns.
    const PixelSet diagonal = linePixels({2.5f, 10.5f}, {12.5f, 20.5f}, 4);
    EXPECT_EQ(diagonal.size(), 40u);
    EXPECT_EQ(lineWidthPixels(0.0f), 1);
    EXPECT_EQ(lineWidthPixels(1.49f), 1);
    EXPECT_EQ(lineWidthPixels(2.5f), 3);
    EXPECT_EQ(lineWidthPixels(1e6f), kMaxLineWidth);
    EXPECT_EQ(lineWidthPixels(std::nanf("")), 1);
}

TEST(LineRaster, OnlyPixelsInsideTheClipRectangle) {
    const PixelSet whole = linePixels({0.5f, 3.5f}, {40.5f, 30.5f}, 2);
    PixelSet pieces;
    for (int ty = 0; ty < kH; ty += 16)
        for (int tx = 0; tx < kW; tx += 16)
            for (auto p : linePixels({0.5f, 3.5f}, {40.5f, 30.5f}, 2,
                                     {tx, ty, std::min(kW, tx + 16), std::min(kH, ty + 16)}))
                EXPECT_TRUE(pieces.insert(p).second);
    EXPECT_EQ(pieces, whole); // tiles change no pixel
}

// Through the Renderer: 24x16 window, drawLines with window-unit positions.
struct LineScene {
    std::vector<glm::vec3> positions;
    std::vector<glm::u8vec4> colors;
    std::vector<std::uint32_t> indices;
    void add(glm::vec3 a, glm::vec3 b, glm::u8vec4 ca = {255, 255, 255, 255},
             glm::u8vec4 cb = {255, 255, 255, 255}) {
        const auto base = static_cast<std::uint32_t>(positions.size());
        positions.insert(positions.end(), {a, b});
        colors.insert(colors.end(), {ca, cb});
        indices.insert(indices.end(), {base, base + 1});
    }
};

PixelSet drawnPixels(const Framebuffer& fb) {
    PixelSet out;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x)
            if (fb.colorAt(x, y) != 0) out.insert({x, y});
    return out;
}

TEST(LineRaster, RendererClipsAgainstNearFarAndUserPlanes) {
    Renderer r(2);
    Framebuffer fb;
    fb.resize(24, 8);
    PipelineState s = windowState(24, 8); // z_window = (1 - z) / 2: z in [-1, 1] is kept
    LineScene scene;
    scene.add({0.5f, 2.5f, -3.0f}, {20.5f, 2.5f, 3.0f}); // kept for x in [7.17, 13.83]
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawLines(fb, s, {scene.positions, {}, {}}, scene.indices);
    r.finish();
    EXPECT_EQ(drawnPixels(fb), row(2, 7, 12));
    EXPECT_EQ(r.lastFrameStats().linesSubmitted, 1u);
    EXPECT_EQ(r.lastFrameStats().linesBinned, 1u);

    // A user plane keeps x <= 10.
    s.clipPlanes[0] = {true, eyeClipPlane(s.modelview, {-1, 0, 0, 10})};
    LineScene flat;
    flat.add({0.5f, 4.5f, 0}, {20.5f, 4.5f, 0});
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawLines(fb, s, {flat.positions, {}, {}}, flat.indices);
    r.finish();
    // It ends at x = 10.0, the right corner of pixel 9's diamond, which counts as inside it.
    EXPECT_EQ(drawnPixels(fb), row(4, 0, 8));
    // Entirely outside: nothing binned.
    s.clipPlanes[0] = {true, eyeClipPlane(s.modelview, {-1, 0, 0, -30})};
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawLines(fb, s, {flat.positions, {}, {}}, flat.indices);
    r.finish();
    EXPECT_TRUE(drawnPixels(fb).empty());
    EXPECT_EQ(r.lastFrameStats().linesBinned, 0u);
}

TEST(LineRaster, DepthAndColourAlongTheSegment) {
    Renderer r(1);
    Framebuffer fb;
    fb.resize(24, 8);
    PipelineState s = windowState(24, 8);
    s.depthTest = true;
    LineScene scene;
    // z from 0.5 to -0.5: window depth from 0.25 to 0.75; red to blue.
    scene.add({0.5f, 1.5f, 0.5f}, {20.5f, 1.5f, -0.5f}, {255, 0, 0, 255}, {0, 0, 255, 255});
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawLines(fb, s, {scene.positions, {}, scene.colors}, scene.indices);
    r.finish();
    // Pixel 10's centre is half way: t = 0.5.
    EXPECT_FLOAT_EQ(fb.depthAt(10, 1), 0.5f);
    EXPECT_FLOAT_EQ(fb.depthAt(0, 1), 0.25f);
    EXPECT_EQ(unpackRgba8(fb.colorAt(10, 1)), glm::u8vec4(128, 0, 128, 255));
    EXPECT_EQ(unpackRgba8(fb.colorAt(0, 1)), glm::u8vec4(255, 0, 0, 255));
    // Flat shading: the second vertex's colour everywhere (2.14.7).
    s.shadeModel = ShadeModel::Flat;
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawLines(fb, s, {scene.positions, {}, scene.colors}, scene.indices);
    r.finish();
    for (auto [x, y] : drawnPixels(fb))
        EXPECT_EQ(unpackRgba8(fb.colorAt(x, y)), glm::u8vec4(0, 0, 255, 255));
    EXPECT_EQ(drawnPixels(fb), row(1, 0, 19));
    // The depth test: a line behind the first (z = -0.9 everywhere) shows only where it is
    // nearer, i.e. nowhere, with GL_LESS.
    s.shadeModel = ShadeModel::Smooth;
    LineScene behind;
    behind.add({0.5f, 1.5f, -0.9f}, {20.5f, 1.5f, -0.9f}, {0, 255, 0, 255}, {0, 255, 0, 255});
    r.drawLines(fb, s, {behind.positions, {}, behind.colors}, behind.indices);
    r.finish();
    for (auto [x, y] : drawnPixels(fb)) EXPECT_NE(unpackRgba8(fb.colorAt(x, y)).g, 255);
}

TEST(LineRaster, PerspectiveCorrectColour) {
    // A segment receding in depth: the colour at a fragment follows the eye-space parameter, not
    // the window one (3.4.1 with the 1/w weights).
    Renderer r(1);
    Framebuffer fb;
    fb.resize(64, 8);
    PipelineState s;
    s.viewport = {0, 0, 64, 8};
    s.projection = glm::perspective(glm::radians(60.0f), 8.0f, 0.5f, 100.0f);
    LineScene scene;
    scene.add({-3.0f, 0, -1.0f}, {6.0f, 0, -12.0f}, {255, 0, 0, 255}, {0, 0, 255, 255});
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawLines(fb, s, {scene.positions, {}, scene.colors}, scene.indices);
    r.finish();
    const PixelSet pixels = drawnPixels(fb);
    ASSERT_GT(pixels.size(), 20u);
    // At the window midpoint of the segment most of the eye-space length is still ahead: the
    // colour is still mostly red, which a linear window-space blend would not give.
    const glm::vec4 ca = s.projection * glm::vec4(-3, 0, -1, 1);
    const glm::vec4 cb = s.projection * glm::vec4(6, 0, -12, 1);
    const float xa = (ca.x / ca.w + 1) * 32, xb = (cb.x / cb.w + 1) * 32;
    const int mid = int((xa + xb) / 2);
    for (auto [x, y] : pixels)
        if (x == mid) {
            EXPECT_GT(unpackRgba8(fb.colorAt(x, y)).r, 170) << x;
        }
}

TEST(LineRaster, SameImageForAnyThreadCount) {
    // Long wide segments across many tiles, cut by the near plane and a user plane, smooth
    // colours, over a filled triangle: byte-identical for 1, 2, 3 and 8 threads.
    LineScene scene;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> x(-40.0f, 340.0f), y(-30.0f, 230.0f), z(-1.6f, 1.6f);
    std::uniform_int_distribution<int> c(0, 255);
    for (int k = 0; k < 3000; ++k)
        scene.add({x(rng), y(rng), z(rng)}, {x(rng), y(rng), z(rng)},
                  {std::uint8_t(c(rng)), std::uint8_t(c(rng)), 90, 255},
                  {40, std::uint8_t(c(rng)), std::uint8_t(c(rng)), 255});
    TriangleSoup soup;
    soup.add({10, 10}, {290, 40}, {120, 190}, 0.2f);
    auto render = [&](int threads) {
        Renderer r(threads);
        Framebuffer fb;
        fb.resize(301, 203);
        PipelineState s = windowState(301, 203);
        s.depthTest = true;
        s.clipPlanes[0] = {true, eyeClipPlane(s.modelview, {1, 1, 0, -60})};
        r.clear(fb, kClearColor | kClearDepth, {0.1f, 0.2f, 0.3f, 1});
        r.drawTriangles(fb, s, {soup.positions, {}, {}}, soup.indices);
        s.lineWidth = 3;
        r.drawLines(fb, s, {scene.positions, {}, scene.colors}, scene.indices);
        r.finish();
        EXPECT_EQ(r.lastFrameStats().linesSubmitted, 3000u);
        return fb.color;
    };
    const ColorBuffer one = render(1);
    for (int t : {2, 3, 8}) EXPECT_TRUE(render(t) == one) << t << " threads";
}

TEST(LineRaster, BinningReachesEveryTileTheSegmentWrites) {
    // Identity matrices on a 512x256 viewport: window = (ndc + 1) * (256, 128) exactly, so the
    // Renderer sees the same 24.8 ends as a direct rasterizeLine over the whole image, and the
    // two pixel sets must be equal for long, wide, steep and shallow segments.
    const int w = 512, h = 256;
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> px(-20 * 256, (w + 20) * 256), py(-20 * 256, (h + 20) * 256);
    std::uniform_int_distribution<int> width(1, 7);
    Renderer r(2);
    Framebuffer fb;
    fb.resize(w, h);
    PipelineState s;
    s.viewport = {0, 0, w, h};
    std::vector<std::uint32_t> direct(std::size_t(w) * h);
    std::vector<float> depth(direct.size(), 1.0f);
    const std::vector<std::uint32_t> indices{0, 1};
    for (int n = 0; n < 300; ++n) {
        const glm::ivec2 a(px(rng), py(rng));
        glm::ivec2 b(px(rng), py(rng));
        if (n % 3 == 0) b.y = a.y + (b.y - a.y) / 16; // shallow
        s.lineWidth = float(width(rng));
        auto ndc = [&](glm::ivec2 p) {
            return glm::vec3(float(p.x) / (256.0f * 256.0f) - 1.0f,
                             float(p.y) / (256.0f * 128.0f) - 1.0f, 0.0f);
        };
        const std::vector<glm::vec3> positions{ndc(a), ndc(b)};
        r.clear(fb, kClearColor, {0, 0, 0, 0});
        r.drawLines(fb, s, {positions, {}, {}}, indices);
        r.finish();
        std::fill(direct.begin(), direct.end(), 0u);
        ShadedVertex va{}, vb{};
        va.x = a.x, va.y = a.y, vb.x = b.x, vb.y = b.y;
        va.invW = vb.invW = 1;
        rasterizeLine({direct.data(), depth.data(), w, h}, {0, 0, w, h}, FragmentState{}, va, vb,
                      kWhite, kWhite, lineWidthPixels(s.lineWidth));
        ASSERT_TRUE(direct == std::vector<std::uint32_t>(fb.color.begin(), fb.color.end()))
            << n << ": " << a.x << "," << a.y << " -> " << b.x << "," << b.y << " width "
            << s.lineWidth;
    }
}

TEST(LineRaster, RejectsBadIndicesAndArraysAndIgnoresAnIncompleteSegment) {
    Renderer r(1);
    Framebuffer fb;
    fb.resize(8, 8);
    PipelineState s = windowState(8, 8);
    const std::vector<glm::vec3> positions{{0.5f, 0.5f, 0}, {6.5f, 0.5f, 0}, {6.5f, 6.5f, 0}};
    const std::vector<std::uint32_t> bad{0, 3};
    EXPECT_THROW(r.drawLines(fb, s, {positions, {}, {}}, bad), std::out_of_range);
    EXPECT_THROW(r.drawPoints(fb, s, {positions, {}, {}}, bad), std::out_of_range);
    const std::vector<glm::u8vec4> twoColors(2);
    const std::vector<std::uint32_t> ok{0, 1, 2};
    EXPECT_THROW(r.drawLines(fb, s, {positions, {}, twoColors}, ok), std::invalid_argument);
    const std::vector<glm::vec3> oneNormal(1);
    EXPECT_THROW(r.drawPoints(fb, s, {positions, oneNormal, {}}, ok), std::invalid_argument);
    // Three indices: one segment; the third index starts nothing (glDrawElements(GL_LINES, 3)).
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawLines(fb, s, {positions, {}, {}}, ok);
    r.finish();
    EXPECT_EQ(drawnPixels(fb), row(0, 0, 5));
    EXPECT_EQ(r.lastFrameStats().linesSubmitted, 1u);
}

// ---- Fog and texturing (3.8, 3.10): every fragment of a line is textured and fogged.

// A white line from (0.5, 1.5) to (16.5, 1.5) at eye depths zA -> zB (window units, modelview
// the identity, so |z_eye| = |z|): pixel x has t = x / 16 exactly.
Framebuffer fogLine(const PipelineState& s, float zA, float zB, int threads = 1) {
    Renderer r(threads);
    Framebuffer fb;
    fb.resize(24, 8);
    LineScene scene;
    scene.add({0.5f, 1.5f, zA}, {16.5f, 1.5f, zB});
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawLines(fb, s, {scene.positions, {}, scene.colors}, scene.indices);
    r.finish();
    return fb;
}

TEST(LineRaster, FogAlongTheSegmentIsTheFogFormula) {
    PipelineState s = windowState(24, 8);
    s.fog.enabled = true;
    s.fog.color = {0.0f, 0.25f, 1.0f, 1.0f};
    // Eye depths 0.25 and 0.75: the fog coordinate at pixel x is 0.25 + x / 32 (exact here).
    for (FogMode mode : {FogMode::Linear, FogMode::Exp, FogMode::Exp2}) {
        s.fog.mode = mode;
        s.fog.start = 0.125f;
        s.fog.end = 1.0f;
        s.fog.density = 1.5f;
        const Framebuffer fb = fogLine(s, -0.25f, -0.75f);
        EXPECT_EQ(drawnPixels(fb), row(1, 0, 15));
        for (int x : {0, 4, 8, 12, 15}) {
            const float c = 0.25f + float(x) / 32.0f;
            const glm::vec4 expected = applyFog(s.fog, fogFactor(s.fog, c), kWhite);
            EXPECT_EQ(fb.colorAt(x, 1), packRgba8(expected)) << int(mode) << " pixel " << x;
        }
    }
    // By hand, Linear from 0 to 1 at pixel 8 (c = 1/2): halfway to the fog colour.
    s.fog.mode = FogMode::Linear;
    s.fog.start = 0.0f;
    const Framebuffer fb = fogLine(s, -0.25f, -0.75f);
    EXPECT_EQ(unpackRgba8(fb.colorAt(8, 1)), glm::u8vec4(128, 159, 255, 255));
    // Fog off: white.
    s.fog.enabled = false;
    EXPECT_EQ(fogLine(s, -0.25f, -0.75f).colorAt(8, 1), packRgba8(kWhite));
}

TEST(LineRaster, FogCoordinateIsPerspectiveCorrect) {
    // A receding segment in linear fog from 0 to 16: the fog factor at each fragment follows the
    // eye-space distance of the point of the segment under its centre, not the window parameter.
    Framebuffer fb;
    fb.resize(64, 8);
    PipelineState s;
    s.viewport = {0, 0, 64, 8};
    s.projection = glm::perspective(glm::radians(60.0f), 8.0f, 0.5f, 100.0f);
    s.fog.enabled = true;
    s.fog.mode = FogMode::Linear;
    s.fog.start = 0.0f;
    s.fog.end = 16.0f;
    LineScene scene;
    const glm::vec3 a{-3.0f, 0, -1.0f}, b{6.0f, 0, -12.0f};
    scene.add(a, b);
    Renderer r(1);
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawLines(fb, s, {scene.positions, {}, scene.colors}, scene.indices);
    r.finish();
    const PixelSet pixels = drawnPixels(fb);
    ASSERT_GT(pixels.size(), 20u);
    for (auto [x, y] : pixels) {
        // The eye point whose window x is the pixel centre: x_ndc is a ratio of lines in u.
        const double xc = (x + 0.5) / 32.0 - 1.0, p00 = s.projection[0][0];
        // x_ndc(u) = p00 (a.x + u dx) / -(a.z + u dz), solved for u.
        const double dx = b.x - a.x, dz = b.z - a.z;
        const double u = (-xc * a.z - p00 * a.x) / (p00 * dx + xc * dz);
        const double distance = -(a.z + std::clamp(u, 0.0, 1.0) * dz);
        const double expected = 255.0 * (16.0 - distance) / 16.0;
        EXPECT_NEAR(unpackRgba8(fb.colorAt(x, y)).r, expected, 1.5) << x;
    }
}

// A w x 1 texture whose texel i is (16 i, 255 - 16 i, 7 i, 255).
Texture rampTexture(int w) {
    std::vector<std::uint8_t> bytes(std::size_t(w) * 4);
    for (int i = 0; i < w; ++i) {
        bytes[std::size_t(4 * i)] = std::uint8_t(16 * i);
        bytes[std::size_t(4 * i + 1)] = std::uint8_t(255 - 16 * i);
        bytes[std::size_t(4 * i + 2)] = std::uint8_t(7 * i);
        bytes[std::size_t(4 * i + 3)] = 255;
    }
    return makeTexture(w, 1, TextureFormat::Rgba, bytes);
}

PipelineState texturedState(const Texture& texture, int w, int h) {
    PipelineState s = windowState(w, h);
    s.texture.enabled = true;
    s.texture.texture = &texture;
    s.texture.sampler.minFilter = TextureFilter::Nearest;
    s.texture.sampler.magFilter = TextureFilter::Nearest;
    s.texture.envMode = TextureEnvMode::Replace;
    return s;
}

TEST(LineRaster, TexturedLineSamplesTheTexelsAlongIt) {
    const Texture texture = rampTexture(4);
    PipelineState s = texturedState(texture, 24, 8);
    // s from 0 to 1 over pixels 0..15 (t = x / 16): texel floor(4 s) = floor(x / 4).
    LineScene scene;
    scene.add({0.5f, 1.5f, 0}, {16.5f, 1.5f, 0}, {255, 0, 0, 255}, {255, 0, 0, 255});
    const std::vector<glm::vec2> st{{0.0f, 0.5f}, {1.0f, 0.5f}};
    auto draw = [&](const PipelineState& state, int threads) {
        Renderer r(threads);
        Framebuffer fb;
        fb.resize(24, 8);
        r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
        VertexArrays arrays{scene.positions, {}, scene.colors};
        arrays.texCoords = st;
        r.drawLines(fb, state, arrays, scene.indices);
        r.finish();
        return fb;
    };
    const Framebuffer fb = draw(s, 1);
    EXPECT_EQ(drawnPixels(fb), row(1, 0, 15));
    // Replace with an RGBA texture: the texel itself (3.8.13, table 3.22).
    for (int x = 0; x < 16; ++x)
        EXPECT_EQ(unpackRgba8(fb.colorAt(x, 1)), texture.levels[0].texels[std::size_t(x / 4)]) << x;
    // Modulate with the red line colour: (R_t, 0, 0, A_t) (3.8.13, table 3.22).
    s.texture.envMode = TextureEnvMode::Modulate;
    const Framebuffer modulated = draw(s, 2);
    for (int x = 0; x < 16; ++x)
        EXPECT_EQ(unpackRgba8(modulated.colorAt(x, 1)), glm::u8vec4(16 * (x / 4), 0, 0, 255)) << x;
}

TEST(LineRaster, TextureCoordinatesArePerspectiveCorrect) {
    // The receding segment of PerspectiveCorrectColour with s from 0 to 1 on a 16-texel ramp: the
    // texel at each fragment is that of the eye-space point under its centre.
    const Texture texture = rampTexture(16);
    Framebuffer fb;
    fb.resize(64, 8);
    PipelineState s = texturedState(texture, 64, 8);
    s.projection = glm::perspective(glm::radians(60.0f), 8.0f, 0.5f, 100.0f);
    LineScene scene;
    const glm::vec3 a{-3.0f, 0, -1.0f}, b{6.0f, 0, -12.0f};
    scene.add(a, b);
    const std::vector<glm::vec2> st{{0.0f, 0.5f}, {1.0f, 0.5f}};
    VertexArrays arrays{scene.positions, {}, scene.colors};
    arrays.texCoords = st;
    Renderer r(1);
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawLines(fb, s, arrays, scene.indices);
    r.finish();
    const PixelSet pixels = drawnPixels(fb);
    ASSERT_GT(pixels.size(), 20u);
    int checked = 0;
    for (auto [x, y] : pixels) {
        const double xc = (x + 0.5) / 32.0 - 1.0, p00 = s.projection[0][0];
        const double dx = b.x - a.x, dz = b.z - a.z;
        const double u = std::clamp((-xc * a.z - p00 * a.x) / (p00 * dx + xc * dz), 0.0, 1.0);
        const double texel = 16.0 * u;
        if (std::abs(texel - std::round(texel)) < 0.05) continue; // on a texel boundary
        EXPECT_EQ(unpackRgba8(fb.colorAt(x, y)).r, 16 * int(texel)) << x;
        ++checked;
    }
    EXPECT_GT(checked, 15);
}

TEST(LineRaster, LevelOfDetailIsTheDerivativeAlongTheSegment) {
    // 3.8.8 for a line: rho = |d(u, v)/dl|. A 16 x 1 texture with a uniform colour per level;
    // s runs 0 -> 4 over 16 pixels of length: rho = 4 * 16 / 16 = 4, lambda = 2, and
    // NEAREST_MIPMAP_NEAREST takes level ceil(2 + 1/2) - 1 = 2, horizontal or diagonal (where
    // the larger of the per-axis derivatives, llvmpipe's rho, would give lambda 1.5 and level 1).
    Texture texture;
    for (int level = 0, w = 16; w >= 1; ++level, w /= 2) {
        TextureLevel l;
        l.width = w;
        l.height = 1;
        l.texels.assign(std::size_t(w), glm::u8vec4(40 * level, 255 - 40 * level, 0, 255));
        texture.levels.push_back(l);
    }
    PipelineState s = texturedState(texture, 24, 24);
    s.texture.sampler.minFilter = TextureFilter::NearestMipmapNearest;
    const glm::u8vec4 level2(80, 175, 0, 255);
    struct Case {
        glm::vec3 a, b;
        float sEnd;
    };
    const Case cases[] = {{{0.5f, 1.5f, 0}, {16.5f, 1.5f, 0}, 4.0f},
                          {{2.5f, 0.5f, 0}, {2.5f, 16.5f, 0}, 4.0f},
                          {{0.5f, 0.5f, 0}, {16.5f, 16.5f, 0}, 4.0f * std::sqrt(2.0f)}};
    for (const Case& c : cases) {
        LineScene scene;
        scene.add(c.a, c.b);
        const std::vector<glm::vec2> st{{0.0f, 0.5f}, {c.sEnd, 0.5f}};
        VertexArrays arrays{scene.positions, {}, scene.colors};
        arrays.texCoords = st;
        Renderer r(1);
        Framebuffer fb;
        fb.resize(24, 24);
        r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
        r.drawLines(fb, s, arrays, scene.indices);
        r.finish();
        const PixelSet pixels = drawnPixels(fb);
        EXPECT_EQ(pixels.size(), 16u);
        for (auto [x, y] : pixels)
            EXPECT_EQ(unpackRgba8(fb.colorAt(x, y)), level2) << x << "," << y;
    }
}

TEST(LineRaster, ClippedFoggedTexturedLinesKeepTheirCoordinates) {
    // A segment cut by the near plane (window z in [0, 1] keeps object z in [-1, 1]) after a draw
    // without varyings that clipped too: the new end carries the clipped fog and texture
    // coordinates, at the index of its vertex.
    const Texture texture = rampTexture(16);
    PipelineState s = texturedState(texture, 24, 8);
    s.fog.enabled = true;
    s.fog.mode = FogMode::Linear;
    s.fog.start = 0.0f;
    s.fog.end = 4.0f;
    s.fog.color = {0, 0, 1, 1};
    LineScene plain, scene;
    plain.add({0.5f, 4.5f, -3.0f}, {20.5f, 4.5f, 3.0f});
    // x from 0.5 to 16.5 with z from -1 to 3: kept for x <= 8.5 (z <= 1), s = (x - 0.5) / 16.
    scene.add({0.5f, 1.5f, -1.0f}, {16.5f, 1.5f, 3.0f});
    const std::vector<glm::vec2> st{{0.0f, 0.5f}, {1.0f, 0.5f}};
    VertexArrays arrays{scene.positions, {}, scene.colors};
    arrays.texCoords = st;
    Renderer r(2);
    Framebuffer fb;
    fb.resize(24, 8);
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.drawLines(fb, windowState(24, 8), {plain.positions, {}, {}}, plain.indices);
    r.drawLines(fb, s, arrays, scene.indices);
    r.finish();
    PixelSet kept;
    for (auto [x, y] : drawnPixels(fb))
        if (y == 1) kept.insert({x, y});
    EXPECT_EQ(kept, row(1, 0, 7));
    for (int x = 0; x < 8; ++x) {
        // Texel floor(16 s) = x. The fog coordinate interpolates the ends' |z_eye| = 1 and 3 (2 at
        // the cut): 1 + x / 8, exact here.
        const float c = 1.0f + float(x) / 8.0f;
        const glm::vec4 texel = glm::vec4(texture.levels[0].texels[std::size_t(x)]) / 255.0f;
        EXPECT_EQ(fb.colorAt(x, 1), packRgba8(applyFog(s.fog, fogFactor(s.fog, c), texel))) << x;
    }
}

TEST(LineRaster, FoggedTexturedLinesSameForAnyThreadCount) {
    Texture texture = rampTexture(16);
    buildMipmaps(texture);
    LineScene scene;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> x(-40.0f, 340.0f), y(-30.0f, 230.0f), z(-1.6f, 1.6f);
    std::vector<glm::vec2> st;
    for (int k = 0; k < 2000; ++k) {
        scene.add({x(rng), y(rng), z(rng)}, {x(rng), y(rng), z(rng)});
        st.push_back({x(rng) / 50.0f, 0.5f});
        st.push_back({y(rng) / 50.0f, 0.5f});
    }
    auto render = [&](int threads) {
        Renderer r(threads);
        Framebuffer fb;
        fb.resize(301, 203);
        PipelineState s = texturedState(texture, 301, 203);
        s.texture.sampler.minFilter = TextureFilter::LinearMipmapLinear;
        s.texture.sampler.magFilter = TextureFilter::Linear;
        s.texture.envMode = TextureEnvMode::Modulate;
        s.fog.enabled = true;
        s.fog.mode = FogMode::Exp;
        s.fog.density = 0.8f;
        s.depthTest = true;
        s.lineWidth = 2;
        VertexArrays arrays{scene.positions, {}, scene.colors};
        arrays.texCoords = st;
        r.clear(fb, kClearColor | kClearDepth, {0.1f, 0.2f, 0.3f, 1});
        r.drawLines(fb, s, arrays, scene.indices);
        r.finish();
        return fb.color;
    };
    const ColorBuffer one = render(1);
    for (int t : {2, 8}) EXPECT_TRUE(render(t) == one) << t << " threads";
}

} // namespace
} // namespace facet::test
