// frontends/window/view_session.h without a display: the menus' actions on the models, the
// status line, the window composed from the picture and the status line.
#include "frontends/viewer/recent_files.h"
#include "frontends/window/view_session.h"
#include "tests/support/image_compare.h"
#include "tests/support/parse_args.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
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
    menuSession(menu, {MenuCommand::DisplayStyle, int(DisplayStyle::Wireframe)}, std::cerr);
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
    menuSession(session, {MenuCommand::Grid, 1}, std::cerr);
    const ViewController& c = session.models.front()->controller;
    EXPECT_TRUE(c.settings.grid.enabled);
    EXPECT_TRUE(c.start.grid.enabled);
    EXPECT_TRUE(session.request.start.view.grid.enabled);
    EXPECT_TRUE(shownSettings(session).grid.enabled);
    menuSession(session, {MenuCommand::View, int(ViewName::Top)}, std::cerr);
    EXPECT_EQ(session.models.front()->controller.settings.standardView, ViewName::Top);
    EXPECT_TRUE(session.models.front()->controller.settings.grid.enabled);
    menuSession(session, {MenuCommand::Reset}, std::cerr);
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
        menuSession(session, {command}, std::cerr);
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
    menuSession(session, {MenuCommand::Orthographic, 1}, std::cerr);
    const Camera& camera = *session.models.front()->controller.camera;
    EXPECT_TRUE(camera.orthographic);
    EXPECT_EQ(camera.orthographicHalfHeight, glm::length(camera.focalPoint - camera.position) *
                                                 std::tan(glm::radians(camera.viewAngle) * 0.5f));
    EXPECT_TRUE(session.models.front()->controller.settings.camera.orthographic);
    menuSession(session, {MenuCommand::Orthographic, 0}, std::cerr);
    EXPECT_FALSE(session.models.front()->controller.camera->orthographic);
}

TEST(ViewSessionMenus, StereoIsRefusedOnASheetAsRenderRefusesIt) {
    ViewRequest request;
    request.start = test::parseRenderArgs({kSample, kSample, "-o", "x.png"});
    ViewSession session = makeViewSession(request);
    std::ostringstream err;
    openModels(session, {kSample, kSample}, true, err);
    ASSERT_TRUE(session.tiled);
    menuSession(session, {MenuCommand::Stereo, int(StereoMode::Anaglyph)}, std::cerr);
    for (const auto& m : session.models)
        EXPECT_EQ(m->controller.settings.stereo.mode, StereoMode::Off);
    EXPECT_EQ(session.request.start.view.stereo.mode, StereoMode::Off);
    menuSession(session, {MenuCommand::Grid, 1}, std::cerr);
    for (const auto& m : session.models) EXPECT_TRUE(m->controller.settings.grid.enabled);
}

MenuAction withPath(MenuCommand command, std::string path) {
    MenuAction a{command};
    a.path = std::move(path);
    return a;
}

MenuAction withValue(MenuCommand command, glm::vec3 value) {
    MenuAction a{command};
    a.value = value;
    return a;
}

TEST(ViewSessionMenus, FitFramesTheModelAgainFromTheDirectionShown) {
    Renderer renderer(2);
    ViewSession session = openSession({});
    drawSession(session, renderer, 160, 133);
    const Camera start = *session.models.front()->lastCamera;
    wheelSession(session, -6.0f, {80, 60}); // far out
    dragSession(session, CameraMotion::Pan, glm::vec2(25, 10));
    drawSession(session, renderer, 160, 133);
    ASSERT_GT(glm::length(session.models.front()->controller.camera->position - start.position),
              10.0f);
    menuSession(session, {MenuCommand::Fit}, std::cerr);
    // The front view's direction is exact: the fit is the start's fitted front camera.
    const Camera& fitted = *session.models.front()->controller.camera;
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(fitted.position[i], start.position[i], 1e-3f) << i;
        EXPECT_NEAR(fitted.focalPoint[i], start.focalPoint[i], 1e-3f) << i;
        EXPECT_NEAR(fitted.viewUp[i], start.viewUp[i], 1e-6f) << i;
    }
    EXPECT_EQ(session.models.front()->controller.pivot,
              session.models.front()->controller.bounds.center());
}

TEST(ViewSessionMenus, WalkIsTheSpaceKey) {
    ViewSession menu = openSession({});
    menuSession(menu, {MenuCommand::Walk}, std::cerr);
    ViewSession key = openSession({});
    EXPECT_TRUE(viewKeySession(key, "Space", false));
    for (const ViewSession* s : {&menu, &key}) {
        EXPECT_TRUE(s->models.front()->controller.settings.camera.walk);
        EXPECT_TRUE(s->request.start.view.camera.walk);
    }
    menuSession(menu, {MenuCommand::Walk}, std::cerr);
    EXPECT_FALSE(menu.models.front()->controller.settings.camera.walk);
}

TEST(ViewSessionMenus, MouseMapSwitchesTheDragMap) {
    ViewSession session = openSession({});
    EXPECT_EQ(menuContext(session).mouse, MouseMap::Modern);
    menuSession(session, {MenuCommand::MouseMap, int(MouseMap::Thesis)}, std::cerr);
    EXPECT_EQ(session.request.mouse, MouseMap::Thesis);
    EXPECT_EQ(menuContext(session).mouse, MouseMap::Thesis);
}

TEST(ViewSessionMenus, ContextHasTheModelsBoxFogDefaultsAndFocalDistance) {
    Renderer renderer(1);
    ViewSession session = openSession({});
    drawSession(session, renderer, 160, 133);
    const MenuContext context = menuContext(session);
    const ViewModel& m = *session.models.front();
    EXPECT_EQ(context.bounds.min, m.resources->bounds.min);
    EXPECT_EQ(context.bounds.max, m.resources->bounds.max);
    EXPECT_EQ(context.focalDistance,
              glm::length(m.lastCamera->focalPoint - m.lastCamera->position));
    EXPECT_EQ(context.fog.end, defaultFogDistances(*m.lastCamera, m.resources->bounds).end);
    EXPECT_EQ(context.directory, std::string(FACET_SOURCE_DIR) + "/samples");
    EXPECT_FALSE(context.fileFog);
    EXPECT_FALSE(context.sheet);
}

TEST(ViewSessionMenus, SlidersGiveRendersPictures) {
    Renderer renderer(2);
    ViewSession menu = openSession({});
    menuSession(menu, {MenuCommand::Cut, int(CutPlaneKind::XZ)}, std::cerr);
    menuSession(menu, withValue(MenuCommand::CutOffset, {-5.0f, 0, 0}), std::cerr);
    menuSession(menu, {MenuCommand::CutCap, 1}, std::cerr);
    menuSession(menu, {MenuCommand::Fog, 1 + int(FogMode::Exp)}, std::cerr);
    menuSession(menu, withValue(MenuCommand::FogDensity, {0.004f, 0, 0}), std::cerr);
    menuSession(menu, withValue(MenuCommand::Background, {0.5f, 0.25f, 0.0f}), std::cerr);
    menuSession(menu, withValue(MenuCommand::Color, {0.0f, 0.5f, 1.0f}), std::cerr);
    drawSession(menu, renderer, 160, 133);
    ViewSession cli = openSession({"--cut", "xz", "--cut-offset", "-5", "--cut-cap", "--fog", "exp",
                                   "--fog-density", "0.004", "--background-color", "0.5,0.25,0",
                                   "--color", "0,0.5,1"});
    drawSession(cli, renderer, 160, 133);
    EXPECT_EQ(menu.picture.color, cli.picture.color);
}

TEST(ViewSessionMenus, ATextureImageFromTheMenuIsRendersTextureAndABadOneIsRefused) {
    Renderer renderer(2);
    const std::string image = std::string(FACET_TEST_DATA_DIR) + "/images/wood.png";
    ViewSession menu = openSession({});
    menuSession(menu, withPath(MenuCommand::TextureImage, image), std::cerr);
    menuSession(menu, {MenuCommand::TextureMapping, int(TextureMapping::Box)}, std::cerr);
    drawSession(menu, renderer, 160, 133);
    ViewSession cli = openSession({"--texture", image, "--texture-mapping", "box"});
    drawSession(cli, renderer, 160, 133);
    EXPECT_EQ(menu.picture.color, cli.picture.color);

    std::ostringstream err;
    const std::string missing = test::testOutputPath("no_such_image.png");
    menuSession(menu, withPath(MenuCommand::TextureImage, missing), err);
    EXPECT_NE(err.str().find(missing), std::string::npos) << err.str();
    EXPECT_EQ(menu.models.front()->controller.settings.texture.image, image) << "kept";
    drawSession(menu, renderer, 160, 133);
    EXPECT_EQ(menu.picture.color, cli.picture.color) << "the old texture is still drawn";

    menuSession(menu, withPath(MenuCommand::TextureImage, ""), std::cerr);
    drawSession(menu, renderer, 160, 133);
    ViewSession plain = openSession({});
    drawSession(plain, renderer, 160, 133);
    EXPECT_EQ(menu.picture.color, plain.picture.color);
}

std::string writeTriangleStl(const std::string& name, float size) {
    const std::string path = test::testOutputPath("view_session/" + name);
    std::ofstream out(path);
    out << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex " << size
        << " 0 0\nvertex 0 " << size << " 0\nendloop\nendfacet\nendsolid t\n";
    return path;
}

TEST(ViewSessionMenus, ReloadReadsTheFileAgainAndKeepsTheCamera) {
    Renderer renderer(1);
    const std::string path = writeTriangleStl("reload.stl", 1.0f);
    ViewRequest request;
    request.start = test::parseRenderArgs({path, "-o", "x.png"});
    ViewSession session = makeViewSession(request);
    std::ostringstream err;
    openModels(session, {path}, true, err);
    drawSession(session, renderer, 160, 133);
    dragSession(session, CameraMotion::Rotate, glm::vec2(20, 5));
    const Camera moved = *session.models.front()->controller.camera;
    writeTriangleStl("reload.stl", 3.0f);
    menuSession(session, {MenuCommand::Reload}, err);
    const ViewModel& m = *session.models.front();
    ASSERT_TRUE(m.scene) << err.str();
    EXPECT_EQ(m.resources->bounds.max, glm::vec3(3, 3, 0));
    EXPECT_EQ(m.controller.bounds.max, glm::vec3(3, 3, 0));
    ASSERT_TRUE(m.controller.camera);
    EXPECT_EQ(m.controller.camera->position, moved.position);
    // A file that cannot be read now shows its error in its place.
    std::filesystem::remove(path);
    menuSession(session, {MenuCommand::Reload}, err);
    EXPECT_FALSE(session.models.front()->scene);
    EXPECT_NE(session.models.front()->error.find(path), std::string::npos);
}

TEST(ViewSessionWatch, AChangedFileIsReadAgainOnceItHasStoppedChanging) {
    const std::string path = writeTriangleStl("watch.stl", 1.0f);
    ViewRequest request;
    request.start = test::parseRenderArgs({path, "-o", "x.png"});
    ViewSession session = makeViewSession(request);
    std::ostringstream err;
    openModels(session, {path}, true, err);
    ASSERT_TRUE(session.models.front()->scene);
    EXPECT_FALSE(reloadChangedModels(session, err)) << "unchanged";
    writeTriangleStl("watch.stl", 12.5f); // a different size: a different stamp
    EXPECT_FALSE(reloadChangedModels(session, err)) << "just changed: wait one more look";
    EXPECT_EQ(session.models.front()->resources->bounds.max, glm::vec3(1, 1, 0));
    EXPECT_TRUE(reloadChangedModels(session, err));
    EXPECT_EQ(session.models.front()->resources->bounds.max, glm::vec3(12.5f, 12.5f, 0));
    EXPECT_NE(err.str().find(path + ": changed on disk, reading it again"), std::string::npos);
    EXPECT_FALSE(reloadChangedModels(session, err)) << "read: unchanged again";
    // Still changing at every look: left alone.
    writeTriangleStl("watch.stl", 2.0f);
    EXPECT_FALSE(reloadChangedModels(session, err));
    writeTriangleStl("watch.stl", 30.0f);
    EXPECT_FALSE(reloadChangedModels(session, err));
    EXPECT_EQ(session.models.front()->resources->bounds.max, glm::vec3(12.5f, 12.5f, 0));
    // Removed: read again, its error shown in its place; back: read again.
    std::filesystem::remove(path);
    EXPECT_FALSE(reloadChangedModels(session, err));
    EXPECT_TRUE(reloadChangedModels(session, err));
    EXPECT_FALSE(session.models.front()->scene);
    EXPECT_FALSE(reloadChangedModels(session, err));
    writeTriangleStl("watch.stl", 4.0f);
    reloadChangedModels(session, err);
    EXPECT_TRUE(reloadChangedModels(session, err));
    ASSERT_TRUE(session.models.front()->scene);
    EXPECT_EQ(session.models.front()->resources->bounds.max, glm::vec3(4, 4, 0));
}

TEST(ViewSessionMenus, OpenReplacesOrAddsAndRemembersTheFile) {
    ViewSession session = openSession({});
    session.recentFile = test::testOutputPath("view_session/state/facet/recent-files");
    std::filesystem::remove(session.recentFile);
    const std::string other = writeTriangleStl("open.stl", 2.0f);
    MenuAction add = withPath(MenuCommand::Open, other);
    add.choice = 1;
    menuSession(session, add, std::cerr);
    ASSERT_EQ(session.models.size(), 2u);
    EXPECT_TRUE(session.tiled);
    menuSession(session, withPath(MenuCommand::Open, kSample), std::cerr);
    ASSERT_EQ(session.models.size(), 1u);
    EXPECT_FALSE(session.tiled);
    const std::string sample = std::filesystem::path(kSample).lexically_normal().string();
    EXPECT_EQ(session.recent, (std::vector<std::string>{sample, other}));
    EXPECT_EQ(readRecentFiles(session.recentFile), session.recent);
    // A file that cannot be read is not remembered.
    std::ostringstream err;
    menuSession(session, withPath(MenuCommand::Open, other + ".missing"), err);
    EXPECT_EQ(session.recent.size(), 2u);
}

TEST(RecentFiles, NewestFirstWithoutDuplicatesAtMostTen) {
    std::vector<std::string> recent;
    for (int i = 0; i < 12; ++i) addRecentFile(recent, "/m/" + std::to_string(i) + ".stl");
    ASSERT_EQ(recent.size(), kMaxRecentFiles);
    EXPECT_EQ(recent.front(), "/m/11.stl");
    EXPECT_EQ(recent.back(), "/m/2.stl");
    addRecentFile(recent, "/m/./5.stl");
    EXPECT_EQ(recent.front(), "/m/5.stl");
    EXPECT_EQ(std::count(recent.begin(), recent.end(), "/m/5.stl"), 1);
    addRecentFile(recent, "relative.stl");
    EXPECT_EQ(recent.front(),
              (std::filesystem::current_path() / "relative.stl").lexically_normal().string());
}

TEST(RecentFiles, WrittenByRenameAndReadBackAndErrorsSaySo) {
    const std::string file = test::testOutputPath("recent_files/sub/dir/recent-files");
    std::filesystem::remove_all(std::filesystem::path(file).parent_path());
    std::string error;
    EXPECT_TRUE(readRecentFiles(file).empty()) << "missing: empty";
    ASSERT_TRUE(writeRecentFiles(file, {"/a.stl", "/b.wrl"}, error)) << error;
    EXPECT_EQ(readRecentFiles(file), (std::vector<std::string>{"/a.stl", "/b.wrl"}));
    EXPECT_EQ(std::distance(
                  std::filesystem::directory_iterator(std::filesystem::path(file).parent_path()),
                  std::filesystem::directory_iterator()),
              1)
        << "no temporary left";
    // A path under a regular file cannot be made.
    const std::string blocked = file + "/below/recent-files";
    EXPECT_FALSE(writeRecentFiles(blocked, {"/a.stl"}, error));
    EXPECT_NE(error.find(file), std::string::npos) << error;
    EXPECT_TRUE(writeRecentFiles("", {"/a.stl"}, error)) << "no file: nothing kept";
}

TEST(RecentFiles, PathFollowsXdgStateHomeThenHome) {
    const char* state = std::getenv("XDG_STATE_HOME");
    const char* home = std::getenv("HOME");
    const std::string savedState = state ? state : "", savedHome = home ? home : "";
    setenv("XDG_STATE_HOME", "/tmp/state", 1);
    EXPECT_EQ(recentFilesPath(), "/tmp/state/facet/recent-files");
    unsetenv("XDG_STATE_HOME");
    setenv("HOME", "/home/u", 1);
    EXPECT_EQ(recentFilesPath(), "/home/u/.local/state/facet/recent-files");
    unsetenv("HOME");
    EXPECT_EQ(recentFilesPath(), "");
    if (state) setenv("XDG_STATE_HOME", savedState.c_str(), 1);
    if (home) setenv("HOME", savedHome.c_str(), 1);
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
