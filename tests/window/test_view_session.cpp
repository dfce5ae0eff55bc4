// frontends/window/view_session.h without a display: the menus' actions on the models, the
// status line, the window composed from the picture and the status line.
#include "frontends/window/view_session.h"
#include "tests/support/parse_args.h"

#include <cmath>
#include <gtest/gtest.h>
#include <sstream>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

ViewSession openSession(std::vector<std::string> options) {
    options.insert(options.begin(), {kSample, "-o", "x.png"});
    ViewRequest request;
    request.start = test::parseRenderArgs(options);
    ViewSession session = makeViewSession(request);
    std::ostringstream err;
    openModels(session, {kSample}, true, err);
    EXPECT_EQ(session.models.size(), 1u);
    EXPECT_TRUE(session.models.front()->scene) << err.str();
    return session;
}

TEST(ViewSessionMenus, WireframeFromTheMenuIsRendersModeWireframe) {
    Renderer renderer(2);
    ViewSession menu = openSession({});
    menuSession(menu, {MenuCommand::DisplayStyle, int(DisplayStyle::Wireframe)});
    drawSession(menu, renderer, 160, 133);
    ViewSession cli = openSession({"--mode", "wireframe"});
    drawSession(cli, renderer, 160, 133);
    ASSERT_EQ(menu.picture.width, 160);
    ASSERT_EQ(menu.picture.height, 120);
    EXPECT_EQ(menu.picture.color, cli.picture.color);
    ViewSession solid = openSession({});
    drawSession(solid, renderer, 160, 133);
    EXPECT_NE(solid.picture.color, menu.picture.color);
}

TEST(ViewSessionMenus, ASettingsChangeSurvivesViewKeysResetAndNewFiles) {
    ViewSession session = openSession({});
    menuSession(session, {MenuCommand::Grid, 1});
    const ViewController& c = session.models.front()->controller;
    EXPECT_TRUE(c.settings.grid.enabled);
    EXPECT_TRUE(c.start.grid.enabled);
    EXPECT_TRUE(session.request.start.view.grid.enabled);
    EXPECT_TRUE(shownSettings(session).grid.enabled);
    menuSession(session, {MenuCommand::View, int(ViewName::Top)});
    EXPECT_EQ(session.models.front()->controller.settings.standardView, ViewName::Top);
    EXPECT_TRUE(session.models.front()->controller.settings.grid.enabled);
    menuSession(session, {MenuCommand::Reset});
    EXPECT_FALSE(session.models.front()->controller.settings.standardView);
    EXPECT_TRUE(session.models.front()->controller.settings.grid.enabled);
    std::ostringstream err;
    openModels(session, {kSample}, true, err);
    EXPECT_TRUE(session.models.front()->controller.settings.grid.enabled);
}

TEST(ViewSessionMenus, WindowCommandsChangeNothing) {
    ViewSession session = openSession({});
    for (MenuCommand command :
         {MenuCommand::Screenshot, MenuCommand::WindowScreenshot, MenuCommand::Quit}) {
        menuSession(session, {command});
        EXPECT_EQ(session.models.front()->controller.settings.display.style, DisplayStyle::Solid);
        EXPECT_FALSE(session.models.front()->controller.camera);
    }
}

TEST(ViewSessionMenus, OrthographicSwitchesAMovedCamera) {
    Renderer renderer(2);
    ViewSession session = openSession({});
    drawSession(session, renderer, 160, 133);
    dragSession(session, CameraMotion::Rotate, glm::vec2(30, 0));
    ASSERT_TRUE(session.models.front()->controller.camera);
    menuSession(session, {MenuCommand::Orthographic, 1});
    const Camera& camera = *session.models.front()->controller.camera;
    EXPECT_TRUE(camera.orthographic);
    EXPECT_EQ(camera.orthographicHalfHeight, glm::length(camera.focalPoint - camera.position) *
                                                 std::tan(glm::radians(camera.viewAngle) * 0.5f));
    EXPECT_TRUE(session.models.front()->controller.settings.camera.orthographic);
    menuSession(session, {MenuCommand::Orthographic, 0});
    EXPECT_FALSE(session.models.front()->controller.camera->orthographic);
}

TEST(ViewSessionMenus, StereoIsRefusedOnASheetAsRenderRefusesIt) {
    ViewRequest request;
    request.start = test::parseRenderArgs({kSample, kSample, "-o", "x.png"});
    ViewSession session = makeViewSession(request);
    std::ostringstream err;
    openModels(session, {kSample, kSample}, true, err);
    ASSERT_TRUE(session.tiled);
    menuSession(session, {MenuCommand::Stereo, int(StereoMode::Anaglyph)});
    for (const auto& m : session.models)
        EXPECT_EQ(m->controller.settings.stereo.mode, StereoMode::Off);
    EXPECT_EQ(session.request.start.view.stereo.mode, StereoMode::Off);
    menuSession(session, {MenuCommand::Grid, 1});
    for (const auto& m : session.models) EXPECT_TRUE(m->controller.settings.grid.enabled);
}

TEST(ViewSessionStatus, ShowsSizeTrianglesModeAndFrameTime) {
    Renderer renderer(1);
    ViewSession session = openSession({"--mode", "solid+edges"});
    drawSession(session, renderer, 320, 253);
    const std::string text = statusText(session);
    EXPECT_EQ(text.rfind("bracket.stl   size 120 x 50 x 40   25024 triangles   solid+edges   ", 0),
              0u)
        << text;
    EXPECT_EQ(text.substr(text.size() - 3), " ms") << text;
}

TEST(ViewSessionWindow, ThePictureAboveTheStatusLine) {
    Renderer renderer(1);
    ViewSession session = openSession({});
    drawSession(session, renderer, 320, 253);
    ASSERT_EQ(session.layout.statusHeight, 13);
    composeWindow(session);
    const Framebuffer& w = session.window;
    ASSERT_EQ(w.width, 320);
    ASSERT_EQ(w.height, 253);
    for (int x = 0; x < 320; ++x) {
        // GL rows: the window's top is the picture's top, its bottom the status line's.
        EXPECT_EQ(w.colorAt(x, 252), session.picture.colorAt(x, 239)) << x;
        EXPECT_EQ(w.colorAt(x, 13), session.picture.colorAt(x, 0)) << x;
        EXPECT_EQ(w.colorAt(x, 12), session.status.colorAt(x, 12)) << x;
        EXPECT_EQ(w.colorAt(x, 0), session.status.colorAt(x, 0)) << x;
    }
}

} // namespace
} // namespace facet
