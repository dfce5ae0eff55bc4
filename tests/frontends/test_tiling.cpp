// Tests of frontends/viewer/tiling.h (the sheet's grid and cells, exact rectangles) and
// frontends/viewer/caption.h (text as triangles, fitted and wrapped to a cell).
#include "frontends/viewer/caption.h"
#include "frontends/viewer/tiling.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

namespace facet {
namespace {

TEST(Tiling, ParsesAutoAndColumnsByRows) {
    EXPECT_EQ(parseTileChoice("auto"), TileChoice{});
    EXPECT_EQ(parseTileChoice("3x2"), (TileChoice{false, {3, 2}}));
    EXPECT_EQ(parseTileChoice("1x1"), (TileChoice{false, {1, 1}}));
    EXPECT_EQ(parseTileChoice("4096x4096"), (TileChoice{false, {4096, 4096}}));
    for (const char* bad : {"", "x", "3x", "x2", "0x2", "2x0", "-1x2", "3X2", "3x2x1", "3 x2",
                            "+3x2", "4097x1", "1x4097", "Auto", "2.5x2", "99999999999x1"})
        EXPECT_FALSE(parseTileChoice(bad)) << bad;
}

TEST(Tiling, AutoGridHasTheMostSquareCells) {
    // 3 models in 1000 x 600: 3x1 cells 333 x 600 (1.8), 2x2 500 x 300 (1.67), 1x3 1000 x 200.
    EXPECT_EQ(autoTileGrid(3, 1000, 600), (TileGrid{2, 2}));
    EXPECT_EQ(autoTileGrid(3, 1800, 600), (TileGrid{3, 1})); // square cells exactly
    EXPECT_EQ(autoTileGrid(3, 600, 1800), (TileGrid{1, 3}));
    EXPECT_EQ(autoTileGrid(1, 1000, 600), (TileGrid{1, 1}));
    // A tie in squareness (2 and 1/2 from square) and in empty cells: more columns.
    EXPECT_EQ(autoTileGrid(2, 500, 500), (TileGrid{2, 1}));
    // 4 in a square image: 2x2. 5: 3x2 (333 x 500) and 2x3 (500 x 333) are equally far from
    // square with one empty cell each: more columns.
    EXPECT_EQ(autoTileGrid(4, 1000, 1000), (TileGrid{2, 2}));
    EXPECT_EQ(autoTileGrid(5, 1000, 1000), (TileGrid{3, 2}));
    // 7 in 1000 x 600: 4x2 250 x 300 (1.2) against 3x3 333 x 200 (1.67).
    EXPECT_EQ(autoTileGrid(7, 1000, 600), (TileGrid{4, 2}));
    // No empty column: 5 models never get 4x2 (the same rows as 3x2 with a column unused).
    for (int n = 1; n <= 40; ++n) {
        const TileGrid g = *autoTileGrid(n, 997, 401);
        EXPECT_GE(g.columns * g.rows, n);
        EXPECT_LT((g.columns - 1) * g.rows, n) << n;
        EXPECT_LT(g.columns * (g.rows - 1), n) << n;
    }
    // The image too small for the grids: columns and rows need a pixel each.
    EXPECT_EQ(autoTileGrid(3, 1, 600), (TileGrid{1, 3}));
    EXPECT_EQ(autoTileGrid(3, 2, 2), (TileGrid{2, 2}));
    EXPECT_FALSE(autoTileGrid(3, 1, 2));
    EXPECT_FALSE(autoTileGrid(0, 100, 100));
}

TEST(Tiling, CellsTileTheImageRowByRowFromTheTopLeft) {
    // 10 x 7 in 3 x 2: columns [0,3) [3,6) [6,10), rows from the top [0,3) [3,7); GL's y is up.
    const std::vector<CellRect> cells = tileCells({3, 2}, 10, 7);
    const std::vector<CellRect> expected{{0, 4, 3, 3}, {3, 4, 3, 3}, {6, 4, 4, 3},
                                         {0, 0, 3, 4}, {3, 0, 3, 4}, {6, 0, 4, 4}};
    EXPECT_EQ(cells, expected);
    EXPECT_EQ(tileCells({1, 1}, 1000, 600), (std::vector<CellRect>{{0, 0, 1000, 600}}));
    // Every pixel in exactly one cell.
    for (TileGrid g : {TileGrid{3, 2}, TileGrid{7, 5}, TileGrid{13, 1}}) {
        const int w = 101, h = 37;
        std::vector<int> covered(std::size_t(w * h), 0);
        for (const CellRect& c : tileCells(g, w, h))
            for (int y = c.y; y < c.y + c.height; ++y)
                for (int x = c.x; x < c.x + c.width; ++x) ++covered[std::size_t(y * w + x)];
        EXPECT_TRUE(std::all_of(covered.begin(), covered.end(), [](int n) { return n == 1; }));
    }
}

TEST(Caption, LayoutPutsTheCaptionStripAtTheBottom) {
    // min(500, 300) / 120 = 2 pixels per unit: a 26-pixel strip.
    CellLayout l = cellLayout({500, 0, 500, 300});
    EXPECT_EQ(l.scale, 2);
    EXPECT_EQ(l.caption, (CellRect{500, 0, 500, 26}));
    EXPECT_EQ(l.picture, (CellRect{500, 26, 500, 274}));
    l = cellLayout({0, 100, 119, 400});
    EXPECT_EQ(l.scale, 1);
    EXPECT_EQ(l.caption, (CellRect{0, 100, 119, 13}));
    // Not higher than twice the strip: no caption.
    l = cellLayout({0, 0, 100, 26});
    EXPECT_EQ(l.caption.height, 0);
    EXPECT_EQ(l.picture, (CellRect{0, 0, 100, 26}));
    EXPECT_EQ(cellLayout({0, 0, 100, 27}).caption.height, 13);
}

TEST(Caption, TextIsMeasuredFittedAndWrappedInFontUnits) {
    EXPECT_EQ(printableText("a\xc3\xa9\tb\n"), "a??\?b\n");
    EXPECT_EQ(textWidth("A"), 6);
    EXPECT_EQ(textWidth(""), 0);
    EXPECT_EQ(textWidth("\xc3\xa9"), 2 * textWidth("?"));
    const int aaa = textWidth("AAA");
    EXPECT_EQ(fitText("AAA", aaa), "AAA");
    const std::string cut = fitText("AAAAAAAAAA", aaa + textWidth("..."));
    EXPECT_EQ(cut, "AAA...");
    EXPECT_EQ(fitText("AAAA", 1), "");
    EXPECT_EQ(withEllipsis("AB", 100), "AB...");

    const int w = textWidth("one two");
    EXPECT_EQ(wrapText("one two three", w), (std::vector<std::string>{"one two", "three"}));
    EXPECT_EQ(wrapText("one\n\ntwo", w), (std::vector<std::string>{"one", "", "two"}));
    // A word longer than the line is cut at the line's end.
    const std::vector<std::string> long_ = wrapText("abcdefghijklmnop", textWidth("abcde"));
    ASSERT_GE(long_.size(), 3u);
    EXPECT_EQ(long_[0], "abcde");
    for (const std::string& line : long_) EXPECT_LE(textWidth(line), textWidth("abcde"));
    // Even a line narrower than one character makes progress.
    EXPECT_EQ(wrapText("ab", 1), (std::vector<std::string>{"a", "b"}));
}

// Every vertex of every glyph rectangle lies on the scale's pixel grid, inside the line box.
TEST(Caption, GlyphRectanglesLieOnThePixelGridInsideTheLineBox) {
    TextMesh mesh;
    appendText(mesh, "Hg|", 10, 50, 3);
    ASSERT_FALSE(mesh.positions.empty());
    EXPECT_EQ(mesh.indices.size() * 4, mesh.positions.size() * 6); // two triangles per quad
    const int width = textWidth("Hg|") * 3;
    for (const glm::vec3& p : mesh.positions) {
        EXPECT_EQ(std::fmod(p.x - 10.0f, 3.0f), 0.0f);
        EXPECT_EQ(std::fmod(50.0f - p.y, 3.0f), 0.0f);
        EXPECT_GE(p.x, 10.0f);
        EXPECT_LE(p.x, 10.0f + float(width));
        EXPECT_LE(p.y, 50.0f);
        EXPECT_GE(p.y, 50.0f - 10.0f * 3.0f); // descenders end 9 units (+1 shift) down
    }
}

TEST(Caption, CaptionIsCentredInTheStripAndMessagesWrapInThePicture) {
    const CellLayout l = cellLayout({100, 0, 240, 240}); // scale 2, strip 26 px
    TextMesh caption = captionText(l, "cube.stl");
    float minX = 1e9f, maxX = -1e9f, minY = 1e9f, maxY = -1e9f;
    for (const glm::vec3& p : caption.positions) {
        minX = std::min(minX, p.x), maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
    }
    const int w = textWidth("cube.stl") * 2;
    EXPECT_EQ(int(minX), 100 + (240 - w) / 2); // 'c' starts at its box's left edge
    EXPECT_LE(maxX, float(100 + (240 - w) / 2 + w));
    EXPECT_LE(maxY, 26.0f - 4.0f);
    EXPECT_GE(minY, 0.0f);

    TextMesh message = messageText(l, std::string(400, 'W'));
    ASSERT_FALSE(message.positions.empty());
    for (const glm::vec3& p : message.positions) {
        EXPECT_GE(p.x, 104.0f);
        EXPECT_LE(p.x, 100.0f + 240.0f - 4.0f);
        EXPECT_GE(p.y, 26.0f);
        EXPECT_LE(p.y, 240.0f - 4.0f);
    }
    // A cell too small for any text: nothing.
    EXPECT_TRUE(messageText(cellLayout({0, 0, 3, 3}), "error").positions.empty());
}

// drawText() covers exactly the pixels of the glyph rectangles, in the colour given, and nothing
// else: the pixel-centre rule on rectangles whose edges are pixel edges.
TEST(Caption, DrawnTextCoversExactlyTheGlyphRectangles) {
    const int w = 40, h = 30;
    TextMesh mesh;
    appendText(mesh, "Hi", 3, 25, 2);
    std::vector<int> expected(std::size_t(w * h), 0);
    for (std::size_t q = 0; q < mesh.positions.size(); q += 4) {
        float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
        for (std::size_t k = q; k < q + 4; ++k) {
            x0 = std::min(x0, mesh.positions[k].x), x1 = std::max(x1, mesh.positions[k].x);
            y0 = std::min(y0, mesh.positions[k].y), y1 = std::max(y1, mesh.positions[k].y);
        }
        for (int y = int(y0); y < int(y1); ++y)
            for (int x = int(x0); x < int(x1); ++x) expected[std::size_t(y * w + x)] = 1;
    }
    for (int threads : {1, 2}) {
        Renderer renderer(threads);
        Framebuffer fb;
        fb.resize(w, h);
        renderer.clear(fb, kClearColor | kClearDepth, glm::vec4(0, 0, 1, 1));
        drawText(renderer, fb, mesh, glm::vec3(1, 0.5f, 0));
        renderer.finish();
        int drawn = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const bool text = expected[std::size_t(y * w + x)] == 1;
                drawn += text;
                // RGBA8 with R in the lowest byte.
                EXPECT_EQ(fb.colorAt(x, y), text ? 0xff0080ffu : 0xffff0000u) << x << "," << y;
            }
        EXPECT_GT(drawn, 20);
    }
}

TEST(Caption, ContrastingColourFollowsTheLuma) {
    EXPECT_EQ(contrastingColor(glm::vec3(0.2f)), glm::vec3(1.0f));
    EXPECT_EQ(contrastingColor(glm::vec3(1.0f)), glm::vec3(0.0f));
    EXPECT_EQ(contrastingColor(glm::vec3(0.0f, 0.9f, 0.0f)), glm::vec3(0.0f)); // luma 0.53
    EXPECT_EQ(contrastingColor(glm::vec3(0.0f, 0.0f, 1.0f)), glm::vec3(1.0f)); // luma 0.11
}

} // namespace
} // namespace facet
