// frontends/window/view_session.h keys without a display: every model gets the key, the
// refusals, and the P key's command line: run as `facet render`, it writes byte for byte the
// picture the session drew, after drags, in walkthrough, with a cut and cap, fog, a material,
// an anaglyph, orthographic.
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/window/view_session.h"
#include "tests/support/parse_args.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>
#include <iostream>
#include <sstream>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

ViewSession openSession(std::vector<std::string> options, const std::string& shot) {
    options.insert(options.begin(), {kSample, "-o", "x.png"});
    ViewRequest request;
    request.start = test::parseRenderArgs(options);
    request.screenshot = test::scratchPath("view_keys", shot);
    ViewSession session = makeViewSession(request);
    std::ostringstream err;
    openModels(session, {kSample}, true, err);
    EXPECT_EQ(session.models.size(), 1u);
    EXPECT_TRUE(session.models.front()->scene) << err.str();
    return session;
}

void keys(ViewSession& session, std::initializer_list<const char*> names, bool shift = false) {
    for (const char* name : names) EXPECT_TRUE(viewKeySession(session, name, shift)) << name;
}

// The printed command, run in-process: its PNG equals the session's picture.
void expectRenderMatches(ViewSession& session) {
    const RenderArguments arguments = sessionRenderArguments(session);
    EXPECT_TRUE(arguments.notes.empty());
    const std::string line = shellCommand(arguments.words);
    SCOPED_TRACE(line);
    std::remove(session.request.screenshot.c_str());
    std::ostringstream out, err;
    ASSERT_EQ(runFacetCommandLine(arguments.words, out, err), 0) << err.str();
    const Image image = readImage(session.request.screenshot);
    ASSERT_EQ(image.width, session.picture.width);
    ASSERT_EQ(image.height, session.picture.height);
    EXPECT_TRUE(image.rgba == topDownRgba(session.picture)) << "the pictures differ";
}

constexpr int kWidth = 160, kHeight = 133; // a 160 x 120 picture above the status line

TEST(ViewKeysSession, KeysChangeEveryModelAndTheStartOfLaterFiles) {
    ViewRequest request;
    request.start = test::parseRenderArgs({kSample, kSample, "-o", "x.png"});
    ViewSession session = makeViewSession(request);
    std::ostringstream err;
    openModels(session, {kSample, kSample}, true, err);
    ASSERT_TRUE(session.tiled);
    keys(session, {"G", "Tab"});
    for (const auto& m : session.models) {
        EXPECT_TRUE(m->controller.settings.grid.enabled);
        EXPECT_EQ(m->controller.settings.display.style, DisplayStyle::Wireframe);
    }
    EXPECT_TRUE(session.request.start.view.grid.enabled);
    // Stereo is refused on a sheet, as the menu refuses it (the key is still taken).
    EXPECT_TRUE(viewKeySession(session, "E", false));
    for (const auto& m : session.models)
        EXPECT_EQ(m->controller.settings.stereo.mode, StereoMode::Off);
    EXPECT_EQ(session.request.start.view.stereo.mode, StereoMode::Off);
    // A held toggle acts once: its repeats are taken and do nothing.
    EXPECT_TRUE(viewKeySession(session, "G", false, true));
    for (const auto& m : session.models) EXPECT_TRUE(m->controller.settings.grid.enabled);
    // Not one of view_keys.h's: for keyAction().
    EXPECT_FALSE(viewKeySession(session, "S", false));
    EXPECT_FALSE(viewKeySession(session, "P", false));
    EXPECT_FALSE(viewKeySession(session, "1", false));
}

TEST(ViewKeysSession, InWalkthroughSWalksAndOrthographicRefusesStereo) {
    Renderer renderer(2);
    ViewSession session = openSession({}, "walk_s.png");
    drawSession(session, renderer, kWidth, kHeight);
    EXPECT_FALSE(viewKeySession(session, "S", false)); // the screenshot
    keys(session, {"Space"});
    drawSession(session, renderer, kWidth, kHeight);
    keys(session, {"S"});
    ASSERT_TRUE(session.models.front()->controller.camera);
    EXPECT_FALSE(viewKeySession(session, "F2", false));
    ViewSession ortho = openSession({"--camera-orthographic"}, "ortho.png");
    keys(ortho, {"E"});
    EXPECT_EQ(ortho.models.front()->controller.settings.stereo.mode, StereoMode::Off);
}

TEST(ViewKeysSession, PrintedCommandOfTheStartStateAndOfKeyChanges) {
    Renderer renderer(2);
    ViewSession session = openSession({"--view", "iso", "--up", "+Z"}, "start.png");
    drawSession(session, renderer, kWidth, kHeight);
    expectRenderMatches(session);
    keys(session, {"N", "N", "N", "Tab", "Tab", "Tab", "G"}); // a preset, solid+edges, grid
    drawSession(session, renderer, kWidth, kHeight);
    expectRenderMatches(session);
    const std::string line = shellCommand(sessionRenderArguments(session).words);
    EXPECT_NE(line.find("--mode solid+edges"), std::string::npos) << line;
    EXPECT_NE(line.find("--grid"), std::string::npos) << line;
    EXPECT_NE(line.find("--up +Z"), std::string::npos) << line;
    EXPECT_NE(line.find("--view iso"), std::string::npos) << line;
}

TEST(ViewKeysSession, PrintedCommandAfterDragsAndTheWheel) {
    Renderer renderer(2);
    ViewSession session = openSession({"--view", "front"}, "drags.png");
    drawSession(session, renderer, kWidth, kHeight);
    const auto before = session.picture.color;
    dragSession(session, CameraMotion::Rotate, glm::vec2(37, -21));
    drawSession(session, renderer, kWidth, kHeight);
    dragSession(session, CameraMotion::Pan, glm::vec2(-9, 5));
    drawSession(session, renderer, kWidth, kHeight);
    dragSession(session, CameraMotion::Zoom, glm::vec2(0, -13));
    drawSession(session, renderer, kWidth, kHeight);
    wheelSession(session, 1.5f, {40, 30});
    drawSession(session, renderer, kWidth, kHeight);
    ASSERT_TRUE(session.models.front()->controller.camera);
    EXPECT_NE(session.picture.color, before); // the comparison below can fail
    expectRenderMatches(session);
    const std::string line = shellCommand(sessionRenderArguments(session).words);
    EXPECT_NE(line.find("--camera-position"), std::string::npos) << line;
    EXPECT_EQ(line.find("--view"), std::string::npos) << line;
    // With the grid (near/far then enclose it) and a fixed clipping range.
    keys(session, {"G"});
    drawSession(session, renderer, kWidth, kHeight);
    expectRenderMatches(session);
    ViewSession clipped = openSession({"--camera-clipping-range", "50,400"}, "clipped.png");
    drawSession(clipped, renderer, kWidth, kHeight);
    dragSession(clipped, CameraMotion::Rotate, glm::vec2(-50, 12));
    drawSession(clipped, renderer, kWidth, kHeight);
    expectRenderMatches(clipped);
}

TEST(ViewKeysSession, PrintedCommandInWalkthrough) {
    Renderer renderer(2);
    ViewSession session = openSession({"--grid"}, "walk.png");
    drawSession(session, renderer, kWidth, kHeight);
    keys(session, {"Space"});
    drawSession(session, renderer, kWidth, kHeight);
    EXPECT_TRUE(session.models.front()->controller.settings.camera.walk);
    expectRenderMatches(session); // --walk itself
    const auto walkStart = session.picture.color;
    keys(session,
         {"W", "W", "Up", "A", "PageUp", "Right", "Right", "Right", "PageDown", "PageDown"});
    drawSession(session, renderer, kWidth, kHeight);
    for (int i = 0; i < 12; ++i) {
        keys(session, {"W"}); // into the model: no collision
        drawSession(session, renderer, kWidth, kHeight);
    }
    EXPECT_NE(session.picture.color, walkStart);
    expectRenderMatches(session);
}

TEST(ViewKeysSession, PrintedCommandWithCutCapFogAndMaterial) {
    Renderer renderer(2);
    ViewSession session = openSession({"--view", "iso"}, "cut.png");
    drawSession(session, renderer, kWidth, kHeight);
    keys(session, {"C", "X", ".", ".", "V"}); // xz, moved, capped
    drawSession(session, renderer, kWidth, kHeight);
    expectRenderMatches(session);
    keys(session, {"]", "]", "[", "]", ","}); // tilted: explicit coefficients
    dragSession(session, CameraMotion::Rotate, glm::vec2(20, 10));
    drawSession(session, renderer, kWidth, kHeight);
    expectRenderMatches(session);
    keys(session, {"F", "=", "="}); // linear fog, denser
    drawSession(session, renderer, kWidth, kHeight);
    keys(session, {"N"}, true); // the last preset
    drawSession(session, renderer, kWidth, kHeight);
    expectRenderMatches(session);
    menuSession(session, {MenuCommand::Fog, 1 + int(FogMode::Exp2)}, std::cerr);
    drawSession(session, renderer, kWidth, kHeight);
    keys(session, {"-"});
    drawSession(session, renderer, kWidth, kHeight);
    expectRenderMatches(session);
}

TEST(ViewKeysSession, PrintedCommandOfAnAnaglyphAndOfOrthographic) {
    Renderer renderer(2);
    ViewSession session = openSession({}, "anaglyph.png");
    drawSession(session, renderer, kWidth, kHeight);
    keys(session, {"E", "O"});
    drawSession(session, renderer, kWidth, kHeight);
    dragSession(session, CameraMotion::Rotate, glm::vec2(-25, 8));
    drawSession(session, renderer, kWidth, kHeight);
    keys(session, {"Right", "Right"}); // the eyes wider
    drawSession(session, renderer, kWidth, kHeight);
    EXPECT_TRUE(session.models.front()->controller.settings.stereo.eyeSeparation);
    expectRenderMatches(session);
    ViewSession ortho = openSession({"--view", "top"}, "ortho_moved.png");
    drawSession(ortho, renderer, kWidth, kHeight);
    menuSession(ortho, {MenuCommand::Orthographic, 1}, std::cerr);
    drawSession(ortho, renderer, kWidth, kHeight);
    expectRenderMatches(ortho); // fitted orthographic: --camera-orthographic
    dragSession(ortho, CameraMotion::Rotate, glm::vec2(15, 15));
    drawSession(ortho, renderer, kWidth, kHeight);
    dragSession(ortho, CameraMotion::Zoom, glm::vec2(0, 9));
    drawSession(ortho, renderer, kWidth, kHeight);
    expectRenderMatches(ortho); // moved: --camera-parallel-scale
}

TEST(ViewKeysSession, PrintedCommandSideBySideAndWithTheTextureOffAndOn) {
    Renderer renderer(2);
    ViewSession session = openSession({"--stereo", "side-by-side"}, "side.png");
    drawSession(session, renderer, kWidth, kHeight);
    dragSession(session, CameraMotion::Rotate, glm::vec2(12, -7));
    drawSession(session, renderer, kWidth, kHeight);
    EXPECT_EQ(session.picture.width, kWidth); // two eyes of 80
    expectRenderMatches(session);
    const std::string wood = std::string(FACET_TEST_DATA_DIR) + "/images/wood.png";
    ViewSession textured = openSession({"--texture", wood, "--view", "iso"}, "texture.png");
    drawSession(textured, renderer, kWidth, kHeight);
    const auto withTexture = textured.picture.color;
    keys(textured, {"T"});
    drawSession(textured, renderer, kWidth, kHeight);
    EXPECT_NE(textured.picture.color, withTexture);
    expectRenderMatches(textured);
    keys(textured, {"T"});
    drawSession(textured, renderer, kWidth, kHeight);
    EXPECT_EQ(textured.picture.color, withTexture);
    expectRenderMatches(textured);
}

TEST(ViewKeysSession, PrintsOneShellLine) {
    Renderer renderer(1);
    ViewSession session = openSession({}, "print one.png");
    drawSession(session, renderer, kWidth, kHeight);
    std::ostringstream out, err;
    printRenderCommand(session, out, err);
    EXPECT_EQ(out.str(), "facet render " + kSample + " -o '" + session.request.screenshot +
                             "' --resolution 160,120\n");
    EXPECT_EQ(err.str(), "");
    // A sheet's moved cameras cannot be printed: a note says so.
    ViewRequest request;
    request.start = test::parseRenderArgs({kSample, kSample, "-o", "x.png"});
    ViewSession sheet = makeViewSession(request);
    openModels(sheet, {kSample, kSample}, true, err);
    drawSession(sheet, renderer, kWidth, kHeight);
    dragSession(sheet, CameraMotion::Rotate, glm::vec2(10, 0));
    std::ostringstream sheetOut, sheetErr;
    printRenderCommand(sheet, sheetOut, sheetErr);
    EXPECT_EQ(sheetOut.str().rfind("facet render " + kSample + " " + kSample + " -o", 0), 0u)
        << sheetOut.str();
    EXPECT_NE(sheetErr.str().find("facet view: note: the moved cameras of a sheet"),
              std::string::npos)
        << sheetErr.str();
}

} // namespace
} // namespace facet
