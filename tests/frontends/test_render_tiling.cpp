// Tests of `facet render a b c -o sheet.png` (frontends/cli/tiling_options.h, render_sheet.h)
// and of frontends/viewer/sheet.h: options and their bad values, the cells, the cell of a
// file that cannot be read, the exit code, the goldens of two sheets.
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/render_command.h"
#include "frontends/viewer/caption.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/sheet.h"
#include "tests/support/golden_scenes.h"
#include "tests/support/image_compare.h"
#include "tests/support/parse_args.h"
#include "tests/support/test_files.h"

#include <filesystem>
#include <gtest/gtest.h>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";
const std::string kCube = std::string(FACET_TEST_DATA_DIR) + "/stl/cube_ascii.stl";
const std::string kTwoSolids = std::string(FACET_TEST_DATA_DIR) + "/stl/two_solids_ascii.stl";
const std::string kBroken = std::string(FACET_TEST_DATA_DIR) + "/vrml/tiling_broken_v2.wrl";

test::RunResult run(const std::vector<std::string>& args) {
    return test::runCapturing(runFacetCommandLine, args);
}

std::string scratch(const std::string& name) {
    return test::scratchPath("frontends_tiling", name);
}

// `render ARGS...` as the CLI parses it (tests/support/parse_args.h).
constexpr auto parse = test::parseRenderArgs;

TEST(RenderTiling, SeveralModelsMakeASheetAndTileChoosesItsGrid) {
    RenderRequest r = parse({"a.stl", "b.wrl", "-o", "x.png", "c.stl"});
    EXPECT_EQ(r.models, (std::vector<std::string>{"a.stl", "b.wrl", "c.stl"}));
    EXPECT_EQ(r.output, "x.png");
    ASSERT_TRUE(r.tile);
    EXPECT_TRUE(r.tile->automatic);
    r = parse({"a.stl", "b.stl", "--tile", "1x2", "-o", "x.png"});
    EXPECT_EQ(r.tile, (TileChoice{false, {1, 2}}));
    // One model with --tile: a sheet of one cell, with its caption.
    r = parse({"a.stl", "-o", "x.png", "--tile", "auto"});
    EXPECT_EQ(r.tile, TileChoice{});
    EXPECT_FALSE(parse({"a.stl", "-o", "x.png"}).tile);
}

// Every bad value exits 2 with a message naming the option.
TEST(RenderTiling, BadValuesExitTwoNamingTheOption) {
    const std::string out = scratch("bad.png");
    struct Case {
        std::vector<std::string> extra;
        std::string option;
    };
    const std::vector<Case> cases{
        {{kCube, "--tile", "3"}, "--tile"},
        {{kCube, "--tile", "0x1"}, "--tile"},
        {{kCube, "--tile", "2x"}, "--tile"},
        {{kCube, "--tile", "many"}, "--tile"},
        {{kCube, kCube, "--tile", "2x1"}, "--tile"},                 // 2 cells, 3 models
        {{kCube, "--tile", "5x1", "--resolution", "4,4"}, "--tile"}, // 5 columns, 4 px
        {{kCube, "--tile", "1x9", "--resolution", "4,8"}, "--tile"}, // 9 rows, 8 px
        {{kCube, kCube, "--resolution", "1,2"}, "--tile"},           // auto: nothing fits
        {{kCube, "--viewpoint", "1"}, "--viewpoint"},
        {{"--tile", "1x1", "--viewpoint", "1"}, "--viewpoint"},
        {{kCube, "--benchmark", "2"}, "--benchmark"},
        {{"--tile", "1x1", "--benchmark", "2"}, "--benchmark"},
    };
    for (const Case& c : cases) {
        std::vector<std::string> args{"render", kSample, "-o", out};
        args.insert(args.end(), c.extra.begin(), c.extra.end());
        test::RunResult r = run(args);
        EXPECT_EQ(r.code, 2) << c.extra.back() << "\n" << r.err;
        EXPECT_NE(r.err.find(c.option), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(out));
    }
}

Image cellOf(const Image& image, const CellRect& cell) {
    Image out;
    out.width = cell.width;
    out.height = cell.height;
    const int top = image.height - (cell.y + cell.height); // the image is top-down
    for (int y = 0; y < cell.height; ++y)
        for (int x = 0; x < cell.width; ++x)
            for (int k = 0; k < 4; ++k)
                out.rgba.push_back(image.rgba[(std::size_t(top + y) * std::size_t(image.width) +
                                               std::size_t(cell.x + x)) *
                                                  4 +
                                              std::size_t(k)]);
    return out;
}

std::size_t pixelsOf(const Image& image, glm::u8vec4 color) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
        n += image.rgba[i] == color.r && image.rgba[i + 1] == color.g &&
             image.rgba[i + 2] == color.b && image.rgba[i + 3] == color.a;
    return n;
}

// A model's cell is the frame renderFrameInCell() draws (the front view, fitted to the cell's
// picture part) with its caption; the empty cell keeps the background.
TEST(RenderTiling, EachCellHoldsItsModelFittedAndCaptioned) {
    const std::string out = scratch("three.png");
    test::RunResult r = run({"render", kSample, kCube, kTwoSolids, "-o", out, "--resolution",
                             "300,200", "--up", "+Z", "--threads", "2"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "wrote " + out + " (300x200, 3 models in 2x2 cells)\n");
    const Image sheet = readImage(out);
    ASSERT_EQ(sheet.width, 300);
    ASSERT_EQ(sheet.height, 200);
    const std::vector<CellRect> cells = tileCells({2, 2}, 300, 200);

    ViewSettings view;
    view.up = UpAxis::PosZ;
    const ViewSettings cellSettings = sheetCellSettings(view);
    EXPECT_EQ(cellSettings.standardView, ViewName::Front);
    const std::vector<std::string> models{kSample, kCube, kTwoSolids};
    for (std::size_t i = 0; i < models.size(); ++i) {
        const Scene scene = loadModel(models[i], StlOptions{});
        FrameResources resources = prepareFrameResources(scene);
        Renderer renderer(1);
        Framebuffer fb;
        fb.resize(300, 200);
        clearSheet(renderer, fb, cellSettings);
        drawModelCell(renderer, scene, cellSettings, cells[i], captionName(models[i]), resources,
                      fb);
        const Image alone = test::toImage(fb);
        test::ImageDiff d =
            test::compareImages(cellOf(sheet, cells[i]), cellOf(alone, cells[i]), 0);
        EXPECT_EQ(d.differingPixels, 0u) << i << d.firstDifferences;
        // Nothing outside the cell changed.
        EXPECT_EQ(pixelsOf(alone, {51, 51, 51, 255}) -
                      pixelsOf(cellOf(alone, cells[i]), {51, 51, 51, 255}),
                  std::size_t(300 * 200 - cells[i].width * cells[i].height))
            << i;
        // The caption is there: white on the 0.2 grey background, in the strip.
        const CellLayout layout = cellLayout(cells[i]);
        EXPECT_GT(pixelsOf(cellOf(sheet, layout.caption), {255, 255, 255, 255}), 30u) << i;
    }
    // The fourth cell is empty: all background (0.2 -> 51).
    const Image empty = cellOf(sheet, cells[3]);
    EXPECT_EQ(pixelsOf(empty, {51, 51, 51, 255}), std::size_t(cells[3].width * cells[3].height));
}

// A file that cannot be read gets its message in its cell; the others render, the sheet is
// written, the exit code is 1.
TEST(RenderTiling, AFileThatFailsGetsItsMessageAndTheSheetIsWrittenWithExitOne) {
    const std::string out = scratch("failing.png");
    std::filesystem::remove(out);
    const std::string missing = scratch("no_such_model.stl");
    test::RunResult r = run(
        {"render", kSample, kBroken, missing, "-o", out, "--resolution", "300,200", "--up", "+Z"});
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.out, "wrote " + out + " (300x200, 3 models in 2x2 cells, 2 failed)\n");
    EXPECT_NE(r.err.find(kBroken + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
    ASSERT_TRUE(std::filesystem::exists(out));
    const Image sheet = readImage(out);
    const std::vector<CellRect> cells = tileCells({2, 2}, 300, 200);
    // The failing cells hold white text in their picture part, the message.
    for (std::size_t i : {1u, 2u})
        EXPECT_GT(pixelsOf(cellOf(sheet, cellLayout(cells[i]).picture), {255, 255, 255, 255}), 100u)
            << i;
    // The good model is drawn as in a sheet without the failures.
    const std::string good = scratch("good.png");
    ASSERT_EQ(run({"render", kSample, kCube, "-o", good, "--resolution", "300,200", "--up", "+Z",
                   "--tile", "2x2"})
                  .code,
              0);
    test::ImageDiff d =
        test::compareImages(cellOf(sheet, cells[0]), cellOf(readImage(good), cells[0]), 0);
    EXPECT_EQ(d.differingPixels, 0u) << d.firstDifferences;
}

// frame.h: at cell (0, 0) of a framebuffer of the cell's size, renderFrameInCell() gives
// renderFrame()'s pixels (the scissored clear and draws of a cell change nothing there); at an
// offset, the same picture moved, but for a few edge pixels whose snapped vertices moved.
TEST(RenderTiling, FrameInACellIsTheFrameOfTheCellsSize) {
    const Scene scene = loadModel(kSample, StlOptions{});
    FrameResources resources = prepareFrameResources(scene);
    ViewSettings view;
    view.up = UpAxis::PosZ;
    view.standardView = ViewName::Iso;
    Renderer renderer(2);
    Framebuffer whole, cell;
    renderFrame(renderer, scene, view, 90, 70, resources, whole);
    cell.resize(90, 70);
    renderFrameInCell(renderer, scene, view, {0, 0, 90, 70}, resources, cell);
    test::ImageDiff d = test::compareImages(test::toImage(cell), test::toImage(whole), 0);
    EXPECT_EQ(d.differingPixels, 0u) << d.firstDifferences;

    Framebuffer sheet;
    sheet.resize(200, 150);
    renderer.clear(sheet, kClearColor | kClearDepth, glm::vec4(1, 0, 0, 1));
    renderer.finish();
    const CellRect at{37, 51, 90, 70};
    renderFrameInCell(renderer, scene, view, at, resources, sheet);
    const Image moved = cellOf(test::toImage(sheet), at);
    d = test::compareImages(moved, test::toImage(whole), 0);
    EXPECT_LT(d.differingPixels, 20u) << d.firstDifferences;
    // Outside the cell the red clear is untouched.
    EXPECT_EQ(pixelsOf(test::toImage(sheet), {255, 0, 0, 255}), std::size_t(200 * 150 - 90 * 70));
}

TEST(RenderTiling, MessagesInCellsNameTheFileNotItsFolder) {
    EXPECT_EQ(captionName("/a/b/c.stl"), "c.stl");
    EXPECT_EQ(captionName("c.stl"), "c.stl");
    EXPECT_EQ(messageForCell("/a/b/c.wrl:3:4: error: x in /a/b/c.wrl", "/a/b/c.wrl"),
              "c.wrl:3:4: error: x in c.wrl");
    EXPECT_EQ(messageForCell("other", "/a/b/c.wrl"), "other");
}

TEST(RenderTiling, AnUnwritableSheetExitsOne) {
    const std::string out = scratch("no_dir/x.png");
    std::filesystem::remove_all(std::filesystem::path(out).parent_path());
    test::RunResult r = run({"render", kSample, kCube, "-o", out, "--resolution", "60,40"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
}

// The same sheet for 1 and 3 threads (the portable stage checks 1, 2 and 8 on the goldens).
TEST(RenderTiling, SheetIsTheSameForEveryThreadCount) {
    const std::string one = scratch("t1.png"), three = scratch("t3.png");
    for (auto [path, threads] : {std::pair{one, "1"}, std::pair{three, "3"}})
        ASSERT_EQ(run({"render", kSample, kCube, kTwoSolids, "-o", path, "--resolution", "200,120",
                       "--view", "iso", "--threads", threads})
                      .code,
                  0);
    test::ImageDiff d = test::compareImages(readImage(three), readImage(one), 0);
    EXPECT_EQ(d.differingPixels, 0u) << d.firstDifferences;
}

// The goldens (their command lines: tests/support/golden_scenes.cpp). Regenerate one with
// FACET_UPDATE_GOLDEN=1 and this test's filter only, and look at it.
void expectGoldenSheet(const std::string& name) {
    const test::GoldenScene& scene = test::goldenScene(name);
    const std::string out = scratch(name + ".png");
    test::RunResult r = run(test::renderArguments(scene, out));
    ASSERT_EQ(r.code, scene.exitCode) << r.err;
    EXPECT_TRUE(test::matchesGolden(readImage(out), name));
}

TEST(RenderTilingGolden, ThreeModels) {
    expectGoldenSheet("frontends_tiling_three_models");
}

TEST(RenderTilingGolden, FailingFile) {
    expectGoldenSheet("frontends_tiling_failing_file");
}

} // namespace
} // namespace facet
