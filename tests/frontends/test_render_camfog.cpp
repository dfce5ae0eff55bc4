// Tests of `facet render` --fog*, --camera-azimuth-angle / -elevation-angle / -orthographic,
// --grid, --walk and --turntable (frontends/cli/{fog,camera,grid,turntable}_options.h): every bad
// value exits 2 naming the option, goldens of the sample, turntable frames equal to the
// azimuth renders, the animated GIF decoded back with giflib.
#include "formats/io/gif_writer.h"
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/turntable_options.h"
#include "tests/support/golden_scenes.h"
#include "tests/support/image_compare.h"
#include "tests/support/test_files.h"

#include <algorithm>
#include <filesystem>
#include <gif_lib.h>
#include <gtest/gtest.h>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

test::RunResult run(const std::vector<std::string>& args) {
    return test::runCapturing(runFacetCommandLine, args);
}

std::string scratch(const std::string& name) {
    return test::scratchPath("frontends_camfog", name);
}

// `render SAMPLE -o OUT` small and iso, then `extra`; an -o in `extra` replaces OUT.
std::vector<std::string> sampleArgs(const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args{"render", kSample, "--resolution", "40,30",
                                  "--up",   "+Z",    "--view",       "iso"};
    if (std::find(extra.begin(), extra.end(), "-o") == extra.end())
        args.insert(args.end(), {"-o", out});
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

TEST(RenderCamFog, EveryBadValueExitsTwoNamingTheOption) {
    const std::string out = scratch("bad.png");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--fog", "fog"}, "--fog"},
        {{"--fog", "linear", "--fog-start", "x"}, "--fog-start"},
        {{"--fog", "linear", "--fog-start", "nan"}, "--fog-start"},
        {{"--fog", "linear", "--fog-end", "inf"}, "--fog-end"},
        {{"--fog", "linear", "--fog-start", "5", "--fog-end", "5"}, "--fog-end"},
        {{"--fog", "linear", "--fog-start", "5", "--fog-end", "2"}, "--fog-end"},
        {{"--fog", "exp", "--fog-density", "0"}, "--fog-density"},
        {{"--fog", "exp", "--fog-density", "-1"}, "--fog-density"},
        {{"--fog", "exp", "--fog-color", "2,0,0"}, "--fog-color"},
        {{"--fog", "exp", "--fog-color", "1,1"}, "--fog-color"},
        {{"--fog-start", "1"}, "--fog-start"},
        {{"--fog-end", "1"}, "--fog-end"},
        {{"--fog-density", "1"}, "--fog-density"},
        {{"--fog-color", "1,1,1"}, "--fog-color"},
        {{"--fog", "linear", "--fog-density", "1"}, "--fog-density"},
        {{"--fog", "exp2", "--fog-start", "1"}, "--fog-start"},
        {{"--fog", "exp", "--fog-end", "1"}, "--fog-end"},
        {{"--fog", "none", "--fog-start", "1"}, "--fog-start"},
        {{"--fog", "none", "--fog-density", "1"}, "--fog-density"},
        {{"--fog", "none", "--fog-color", "1,0,0"}, "--fog-color"},
        {{"--camera-azimuth-angle", "abc"}, "--camera-azimuth-angle"},
        {{"--camera-azimuth-angle", "nan"}, "--camera-azimuth-angle"},
        {{"--camera-elevation-angle", "inf"}, "--camera-elevation-angle"},
        {{"--camera-elevation-angle", "10deg"}, "--camera-elevation-angle"},
        {{"--camera-orthographic=yes please"}, "--camera-orthographic"},
        {{"--camera-parallel-scale", "2"}, "--camera-parallel-scale"},
        {{"--camera-orthographic", "--camera-parallel-scale", "0"}, "--camera-parallel-scale"},
        {{"--camera-orthographic", "--camera-parallel-scale", "-1"}, "--camera-parallel-scale"},
        {{"--camera-orthographic", "--camera-parallel-scale", "x"}, "--camera-parallel-scale"},
        {{"--camera-orthographic", "--camera-parallel-scale", "inf"}, "--camera-parallel-scale"},
        {{"--camera-orthographic", "--camera-parallel-scale", "1e-60"}, "--camera-parallel-scale"},
        {{"--grid-color", "1,2,3"}, "--grid-color"},
        {{"--grid=yes please"}, "--grid"},
        {{"--walk=maybe"}, "--walk"},
        {{"--turntable", "2", "--turntable-delay", "x", "-o", scratch("t.gif")},
         "--turntable-delay"},
        {{"--grid", "--grid-color", "a,b,c"}, "--grid-color"},
        {{"--grid-color", "1,1,1"}, "--grid-color"},
        {{"--walk", "--viewpoint", "1"}, "--walk"},
        {{"--turntable", "0"}, "--turntable"},
        {{"--turntable", "-3"}, "--turntable"},
        {{"--turntable", "x"}, "--turntable"},
        {{"--turntable", "3601"}, "--turntable"},
        {{"--turntable", "4", "--turntable-delay", "5", "-o", scratch("t.gif")},
         "--turntable-delay"},
        {{"--turntable-delay", "50"}, "--turntable-delay"},
        {{"--turntable", "4", "--turntable-delay", "50", "-o", scratch("t_%d.png")},
         "--turntable-delay"},
        {{"--turntable", "4"}, "--output"}, // bad.png: no frame number
        {{"--turntable", "4", "-o", scratch("t_%s.png")}, "--output"},
        {{"--turntable", "4", "-o", scratch("t_%d_%d.png")}, "--output"},
        {{"--turntable", "4", "-o", scratch("t_%ld.png")}, "--output"},
        {{"--turntable", "4", "-o", scratch("t_%5000d.png")}, "--output"},
        {{"--turntable", "4", "-o", scratch("t_%.png")}, "--output"},
        {{"--turntable", "4", "-o", scratch("t_100%.png")}, "--output"},
        {{"--turntable", "4", "--benchmark", "2", "-o", scratch("t_%d.png")}, "--turntable"},
    };
    for (const auto& [extra, option] : cases) {
        test::RunResult r = run(sampleArgs(out, extra));
        std::string line;
        for (const std::string& e : extra) line += e + " ";
        EXPECT_EQ(r.code, 2) << line << "\n" << r.err;
        EXPECT_NE(r.err.find(option), std::string::npos) << line << "\n" << r.err;
    }
    // --walk with --view: the sample arguments have --view iso.
    test::RunResult walk = run(sampleArgs(out, {"--walk"}));
    EXPECT_EQ(walk.code, 2);
    EXPECT_NE(walk.err.find("--walk"), std::string::npos) << walk.err;
}

TEST(RenderCamFog, GoodValuesAreAccepted) {
    for (const std::vector<std::string>& extra :
         {std::vector<std::string>{"--fog", "linear", "--fog-start", "-1", "--fog-end", "200"},
          {"--fog", "exp", "--fog-density", "0.01", "--fog-color", "1,1,1"},
          {"--camera-azimuth-angle", "-725.5", "--camera-elevation-angle", "90"},
          {"--camera-orthographic", "--camera-position", "0,-200,50"},
          {"--camera-orthographic", "--camera-parallel-scale", "30"},
          {"--grid", "--grid-color", "0,1,0"}}) {
        test::RunResult r = run(sampleArgs(scratch("good.png"), extra));
        EXPECT_EQ(r.code, 0) << r.err;
    }
    test::RunResult walk = run({"render", kSample, "-o", scratch("walk.png"), "--resolution",
                                "40,30", "--up", "+Z", "--walk", "--camera-view-angle", "50"});
    EXPECT_EQ(walk.code, 0) << walk.err;
}

TEST(RenderCamFog, FramePatterns) {
    EXPECT_TRUE(isFramePattern("spin_%03d.png"));
    EXPECT_TRUE(isFramePattern("%i"));
    EXPECT_TRUE(isFramePattern("100%%_%-4u.png"));
    EXPECT_FALSE(isFramePattern("spin.png"));
    EXPECT_FALSE(isFramePattern("%d%d"));
    EXPECT_FALSE(isFramePattern("%x.png"));
    EXPECT_FALSE(isFramePattern("%n"));
    EXPECT_EQ(framePath("spin_%03d.png", 7), "spin_007.png");
    EXPECT_EQ(framePath("100%%_%d", 12), "100%_12");
}

TEST(RenderCamFog, ViewpointInMillimetresFallsBackToTheFittedCamera) {
    const std::string model =
        std::string(FACET_TEST_DATA_DIR) + "/vrml/viewpoint_millimetres_v2.wrl";
    const std::string out = scratch("mm.png"), fitted = scratch("mm_fitted.png");
    test::RunResult r = run({"render", model, "-o", out, "--resolution", "40,30"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning: viewpoint 1 \"Front (mm)\""), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("the fitted camera is used instead"), std::string::npos) << r.err;
    ASSERT_EQ(run({"render", model, "-o", fitted, "--resolution", "40,30", "--view", "front"}).code,
              0);
    EXPECT_EQ(test::readText(out), test::readText(fitted)); // the front view, fitted
    // Asked for, it is drawn as asked: the box is a dot, nearly all background.
    const std::string asked = scratch("mm_asked.png");
    r = run({"render", model, "-o", asked, "--resolution", "40,30", "--viewpoint", "1"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("drawn as --viewpoint asks"), std::string::npos) << r.err;
    EXPECT_NE(test::readText(asked), test::readText(fitted));
}

TEST(RenderCamFog, FogOptionReplacesTheFilesFogNode) {
    // The same world with and without its VRML Fog node: with --fog the pictures are equal (the
    // option replaces the node entirely), without it they differ (the node is drawn).
    const std::string withFog =
        std::string(FACET_TEST_DATA_DIR) + "/vrml/conformance/fog_linear_v2.wrl";
    std::string text = test::readText(withFog);
    const std::size_t at = text.find("Fog { color");
    ASSERT_NE(at, std::string::npos);
    text.erase(at, text.find('}', at) + 1 - at);
    const std::string withoutFog = scratch("fog_removed_v2.wrl");
    test::writeText(withoutFog, text);
    auto render = [&](const std::string& model, const std::string& png,
                      std::vector<std::string> extra) {
        std::vector<std::string> args{"render", model, "-o", png, "--resolution", "64,48"};
        args.insert(args.end(), extra.begin(), extra.end());
        EXPECT_EQ(run(args).code, 0) << model;
        return test::readText(png);
    };
    const std::vector<std::string> fog{"--fog", "exp",         "--fog-density",
                                       "0.08",  "--fog-color", "1,0,0"};
    EXPECT_EQ(render(withFog, scratch("fog_a.png"), fog),
              render(withoutFog, scratch("fog_b.png"), fog));
    EXPECT_NE(render(withFog, scratch("fog_c.png"), {}),
              render(withoutFog, scratch("fog_d.png"), {}));
    // --fog none: no fog at all, the file's included.
    EXPECT_EQ(render(withFog, scratch("fog_e.png"), {"--fog", "none"}),
              render(withoutFog, scratch("fog_f.png"), {}));
}

void expectGolden(const std::string& name) {
    const std::string out = scratch(name + ".png");
    test::RunResult r = run(test::renderArguments(test::goldenScene(name), out));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(test::matchesGolden(readImage(out), name));
}

TEST(RenderCamFogGolden, FogLinear) {
    expectGolden("frontends_bracket_fog_linear");
}
TEST(RenderCamFogGolden, FogExp2) {
    expectGolden("frontends_bracket_fog_exp2");
}
TEST(RenderCamFogGolden, Azimuth30Elevation20) {
    expectGolden("frontends_bracket_azimuth30_elevation20");
}
TEST(RenderCamFogGolden, Orthographic) {
    expectGolden("frontends_bracket_orthographic");
}
TEST(RenderCamFogGolden, Grid) {
    expectGolden("frontends_bracket_grid");
}
TEST(RenderCamFogGolden, WalkOnTheFoggedGrid) {
    expectGolden("frontends_bracket_walk_grid_fog");
}

TEST(RenderCamFogGolden, OptionsChangeThePicture) {
    // Each golden differs from the plain iso picture, so none of the options is a no-op.
    const std::string plain = test::readText(test::goldenPath("frontends_bracket_iso"));
    for (const char* name : {"frontends_bracket_fog_linear", "frontends_bracket_fog_exp2",
                             "frontends_bracket_azimuth30_elevation20",
                             "frontends_bracket_orthographic", "frontends_bracket_grid"})
        EXPECT_NE(test::readText(test::goldenPath(name)), plain) << name;
}

TEST(RenderTurntable, FramesEqualTheAzimuthRendersByteForByte) {
    const test::GoldenScene& iso = test::goldenScene("frontends_bracket_iso");
    const std::string pattern = scratch("spin_%03d.png");
    for (int k = 0; k < 4; ++k) std::filesystem::remove(framePath(pattern, k));
    test::RunResult r = run(test::renderArguments(iso, pattern, {"--turntable", "4"}));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("(4 frames, 200x150)"), std::string::npos) << r.out;
    for (int k = 0; k < 4; ++k) {
        const std::string single = scratch("azimuth_" + std::to_string(k) + ".png");
        ASSERT_EQ(run(test::renderArguments(iso, single,
                                            {"--camera-azimuth-angle", std::to_string(90 * k)}))
                      .code,
                  0);
        const std::string frame = test::readText(framePath(pattern, k));
        ASSERT_FALSE(frame.empty()) << framePath(pattern, k);
        EXPECT_EQ(frame, test::readText(single)) << "frame " << k;
    }
    // The frames differ from each other: the camera turns.
    EXPECT_NE(test::readText(framePath(pattern, 0)), test::readText(framePath(pattern, 1)));
    EXPECT_FALSE(std::filesystem::exists(framePath(pattern, 4)));
}

TEST(RenderTurntable, AnimatedGifDecodesToTheQuantisedFrames) {
    const test::GoldenScene& iso = test::goldenScene("frontends_bracket_iso");
    const std::string gifPath = scratch("spin.gif");
    std::filesystem::remove(gifPath);
    test::RunResult r =
        run(test::renderArguments(iso, gifPath, {"--turntable", "4", "--turntable-delay", "250"}));
    ASSERT_EQ(r.code, 0) << r.err;
    int error = 0;
    GifFileType* gif = DGifOpenFileName(gifPath.c_str(), &error);
    ASSERT_NE(gif, nullptr) << GifErrorString(error);
    ASSERT_EQ(DGifSlurp(gif), GIF_OK) << GifErrorString(gif->Error);
    EXPECT_EQ(gif->SWidth, 200);
    EXPECT_EQ(gif->SHeight, 150);
    ASSERT_EQ(gif->ImageCount, 4);
    ASSERT_NE(gif->SColorMap, nullptr);
    EXPECT_EQ(gif->SColorMap->ColorCount, 256);
    for (int k = 0; k < gif->ImageCount; ++k) {
        GraphicsControlBlock control{};
        ASSERT_EQ(DGifSavedExtensionToGCB(gif, k, &control), GIF_OK);
        EXPECT_EQ(control.DelayTime, 25); // 250 ms
        // Each frame is the azimuth render, mapped to the 6x7x6 cube.
        const std::string single = scratch("gif_azimuth_" + std::to_string(k) + ".png");
        ASSERT_EQ(run(test::renderArguments(iso, single,
                                            {"--camera-azimuth-angle", std::to_string(90 * k)}))
                      .code,
                  0);
        const Image expected = readImage(single);
        const SavedImage& frame = gif->SavedImages[k];
        ASSERT_EQ(frame.ImageDesc.Width, 200);
        ASSERT_EQ(frame.ImageDesc.Height, 150);
        int wrong = 0;
        for (int i = 0; i < 200 * 150; ++i) {
            const std::uint8_t* p = expected.rgba.data() + 4 * i;
            if (frame.RasterBits[i] != quantiseToCube(p[0], p[1], p[2])) ++wrong;
        }
        EXPECT_EQ(wrong, 0) << "frame " << k;
    }
    // The loop extension (NETSCAPE2.0) comes before the first frame.
    bool loops = false;
    for (int i = 0; i < gif->SavedImages[0].ExtensionBlockCount; ++i) {
        const ExtensionBlock& b = gif->SavedImages[0].ExtensionBlocks[i];
        if (b.Function == APPLICATION_EXT_FUNC_CODE && b.ByteCount == 11 &&
            std::string(reinterpret_cast<const char*>(b.Bytes), 11) == "NETSCAPE2.0")
            loops = true;
    }
    EXPECT_TRUE(loops);
    DGifCloseFile(gif, &error);
}

TEST(RenderTurntable, CubeQuantisationAndPalette) {
    EXPECT_EQ(quantiseToCube(0, 0, 0), 0);
    EXPECT_EQ(quantiseToCube(255, 255, 255), 251); // (5 * 7 + 6) * 6 + 5
    EXPECT_EQ(quantiseToCube(51, 0, 0), 42);       // red level 1: 51 = 255 / 5
    EXPECT_EQ(quantiseToCube(0, 42, 0), 6);        // green level 1 of 6
    EXPECT_EQ(quantiseToCube(0, 0, 25), 0);        // rounds down below half a step
    EXPECT_EQ(quantiseToCube(0, 0, 26), 1);
}

TEST(RenderTurntable, UnwritableOutputExitsOneNamingIt) {
    const std::string folder =
        std::filesystem::path(scratch("x")).parent_path().string() + "/no_dir";
    std::filesystem::remove_all(folder);
    test::RunResult r = run(sampleArgs(folder + "/spin.gif", {"--turntable", "2"}));
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(folder + "/spin.gif"), std::string::npos) << r.err;
    r = run(sampleArgs(folder + "/spin_%d.png", {"--turntable", "2"}));
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(folder + "/spin_0.png"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(folder));
}

} // namespace
} // namespace facet
