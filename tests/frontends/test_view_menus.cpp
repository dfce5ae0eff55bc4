// frontends/viewer/view_menus.h: the menu bar, built in headless ImGui frames and clicked with
// a simulated mouse, and each item's change against the `facet render` option it stands for.
#include "frontends/viewer/materials.h"
#include "frontends/viewer/ui_draw.h"
#include "frontends/viewer/view_menus.h"
#include "tests/support/image_compare.h"
#include "tests/support/parse_args.h"

#include <algorithm>
#include <cfloat>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <imgui.h>

namespace facet {
namespace {

// An ImGui context of its own (no ini file) with Facet's font texture, 640 x 480.
class MenuFrames {
public:
    MenuFrames() {
        context_ = ImGui::CreateContext();
        ImGui::SetCurrentContext(context_);
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.LogFilename = nullptr;
        io.DisplaySize = ImVec2(640, 480);
        io.DeltaTime = 1.0f / 60.0f;
        uiFontTexture(*io.Fonts, font_);
        frame(ImVec2(-FLT_MAX, -FLT_MAX), false);
    }
    ~MenuFrames() { ImGui::DestroyContext(context_); }

    // One frame with the mouse at `at`, the left button down or up; the actions it produced.
    std::vector<MenuAction> frame(ImVec2 at, bool down) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = at;
        io.MouseDown[0] = down;
        std::vector<MenuAction> actions;
        ImGui::NewFrame();
        viewMenuBar(settings, context, state, actions);
        ImGui::Render();
        return actions;
    }

    // Moves to the centre of `label`, presses and releases there, then one idle frame (so that a
    // menu opened by the click is laid out); every action of those frames.
    std::vector<MenuAction> click(const std::string& label) {
        const std::optional<MenuItemRect> item = findMenuItem(state, label);
        EXPECT_TRUE(item) << label << " is not drawn";
        if (!item) return {};
        const ImVec2 at((item->min.x + item->max.x) * 0.5f, (item->min.y + item->max.y) * 0.5f);
        std::vector<MenuAction> all;
        for (bool down : {false, true, false, false})
            for (const MenuAction& a : frame(at, down)) all.push_back(a);
        return all;
    }

    ViewSettings settings;
    MenuContext context;
    MenuBarState state;

private:
    ImGuiContext* context_ = nullptr;
    UiFontTexture font_;
};

TEST(ViewMenus, TheBarHasTheEightMenusInOrderAtTheTop) {
    MenuFrames ui;
    float x = -1.0f;
    for (const char* menu :
         {"File", "View", "Display", "Section", "Environment", "Walk", "Stereo", "Help"}) {
        const std::optional<MenuItemRect> item = findMenuItem(ui.state, menu);
        ASSERT_TRUE(item) << menu;
        EXPECT_GT(item->min.x, x) << menu;
        x = item->min.x;
        // The main menu bar is 13-pixel font + 2 x 3 frame padding = 19 rows from the top; its
        // labels' rectangles rows 1 to 18 of it.
        EXPECT_EQ(item->min.y, 1.0f) << menu;
        EXPECT_EQ(item->max.y, 18.0f) << menu;
    }
    EXPECT_FALSE(findMenuItem(ui.state, "Display/wireframe")) << "a closed menu draws no items";
}

// tests/window/test_view_window.sh clicks these places of the window (xdotool): keep the two in
// step.
TEST(ViewMenus, WhereTheWindowTestClicks) {
    MenuFrames ui;
    const std::optional<MenuItemRect> display = findMenuItem(ui.state, "Display");
    ASSERT_TRUE(display);
    EXPECT_EQ(display->min, glm::vec2(92, 1));
    EXPECT_EQ(display->max, glm::vec2(157, 18));
    ui.click("Display");
    EXPECT_EQ(findMenuItem(ui.state, "Display")->min, glm::vec2(92, 1)) << "the open menu's label";
    const std::optional<MenuItemRect> wireframe = findMenuItem(ui.state, "Display/wireframe");
    ASSERT_TRUE(wireframe);
    EXPECT_EQ(wireframe->min, glm::vec2(95, 59));
    EXPECT_EQ(wireframe->max, glm::vec2(309, 76)); // the menu is as wide as its colour editor
}

TEST(ViewMenus, ANarrowWindowGetsTheEightMenusInOne) {
    MenuFrames wide;
    const std::optional<MenuItemRect> help = findMenuItem(wide.state, "Help");
    ASSERT_TRUE(help);
    EXPECT_EQ(help->max.x, 461.0f) << "the bar's labels end here";
    EXPECT_FALSE(findMenuItem(wide.state, "Menu"));
    for (float width : {461.0f, 460.0f, 320.0f}) {
        MenuFrames ui;
        ImGui::GetIO().DisplaySize = ImVec2(width, 480);
        ui.frame(ImVec2(-FLT_MAX, -FLT_MAX), false);
        const bool compact = width < 461.0f;
        EXPECT_EQ(findMenuItem(ui.state, "Menu").has_value(), compact) << width;
        EXPECT_EQ(findMenuItem(ui.state, "Help").has_value(), !compact) << width;
        // (At 320 the Stereo submenu opens over the list, under the cursor: clicked at 460.)
        if (!compact || width < 400.0f) continue;
        ui.click("Menu");
        ASSERT_TRUE(findMenuItem(ui.state, "Stereo"));
        ui.click("Stereo");
        EXPECT_EQ(ui.click("Stereo/anaglyph"),
                  (std::vector<MenuAction>{{MenuCommand::Stereo, int(StereoMode::Anaglyph)}}));
    }
}

TEST(ViewMenus, ClickingDisplayThenWireframeGivesOneActionAndClosesTheMenu) {
    MenuFrames ui;
    EXPECT_TRUE(ui.click("Display").empty());
    ASSERT_TRUE(findMenuItem(ui.state, "Display/wireframe"));
    const std::vector<MenuAction> actions = ui.click("Display/wireframe");
    ASSERT_EQ(actions.size(), 1u);
    EXPECT_EQ(actions[0], (MenuAction{MenuCommand::DisplayStyle, int(DisplayStyle::Wireframe)}));
    EXPECT_FALSE(findMenuItem(ui.state, "Display/wireframe"));
    applyMenuAction(ui.settings, actions[0]);
    EXPECT_EQ(ui.settings.display.style, DisplayStyle::Wireframe);
}

TEST(ViewMenus, EveryMenuOpensAndItsItemsGiveTheirActions) {
    struct Case {
        const char* menu;
        const char* item;
        MenuAction action;
    };
    const Case cases[] = {
        {"File", "File/screenshot", {MenuCommand::Screenshot}},
        {"File", "File/window screenshot", {MenuCommand::WindowScreenshot}},
        {"File", "File/quit", {MenuCommand::Quit}},
        {"View", "View/iso", {MenuCommand::View, int(ViewName::Iso)}},
        {"View", "View/left", {MenuCommand::View, int(ViewName::Left)}},
        {"View", "View/orthographic", {MenuCommand::Orthographic, 1}},
        {"View", "View/reset", {MenuCommand::Reset}},
        {"Display", "Display/points", {MenuCommand::DisplayStyle, int(DisplayStyle::Points)}},
        {"Display", "Display/flat", {MenuCommand::Shading, int(ShadeModel::Flat)}},
        {"Section", "Section/xz", {MenuCommand::Cut, int(CutPlaneKind::XZ)}},
        {"Section", "Section/no cut", {MenuCommand::Cut, 0}},
        {"Section", "Section/cap", {MenuCommand::CutCap, 1}},
        {"Environment", "Environment/exp2", {MenuCommand::Fog, 1 + int(FogMode::Exp2)}},
        {"Environment", "Environment/no fog", {MenuCommand::Fog, 0}},
        {"Environment", "Environment/grid", {MenuCommand::Grid, 1}},
        {"Stereo", "Stereo/anaglyph", {MenuCommand::Stereo, int(StereoMode::Anaglyph)}},
        {"Stereo", "Stereo/pop out", {MenuCommand::Pop, int(StereoPop::Out)}},
        {"File", "File/reload", {MenuCommand::Reload}},
        {"File", "File/print as facet render", {MenuCommand::PrintCommand}},
        {"Walk", "Walk/walkthrough", {MenuCommand::Walk}},
        {"View", "View/fit", {MenuCommand::Fit}},
        {"View", "View/thesis", {MenuCommand::MouseMap, int(MouseMap::Thesis)}},
        {"Display", "Display/one-sided", {MenuCommand::Lighting, 0}},
        {"Section", "Section/hatch", {MenuCommand::CutHatch, 1}},
        {"Stereo", "Stereo/red/cyan", {MenuCommand::Glasses, int(AnaglyphGlasses::RedCyan)}},
        {"Stereo",
         "Stereo/green/magenta",
         {MenuCommand::Glasses, int(AnaglyphGlasses::GreenMagenta)}},
    };
    for (const Case& c : cases) {
        MenuFrames ui;
        ui.click(c.menu);
        const std::vector<MenuAction> actions = ui.click(c.item);
        ASSERT_EQ(actions.size(), 1u) << c.item;
        EXPECT_EQ(actions[0], c.action) << c.item;
    }
}

TEST(ViewMenus, ACheckedToggleTurnsOff) {
    MenuFrames ui;
    ui.settings.grid.enabled = true;
    ui.settings.camera.orthographic = true;
    ui.click("Environment");
    EXPECT_EQ(ui.click("Environment/grid"), (std::vector<MenuAction>{{MenuCommand::Grid, 0}}));
    ui.click("View");
    EXPECT_EQ(ui.click("View/orthographic"),
              (std::vector<MenuAction>{{MenuCommand::Orthographic, 0}}));
}

TEST(ViewMenus, MaterialsSubmenuListsDefaultAndEveryPreset) {
    MenuFrames ui;
    ui.click("Display");
    ui.click("material"); // a submenu opens on hover and click
    ASSERT_TRUE(findMenuItem(ui.state, "material/default"));
    for (const MaterialPreset& p : materialPresets())
        EXPECT_TRUE(findMenuItem(ui.state, "material/" + std::string(p.name))) << p.name;
    EXPECT_EQ(ui.click("material/gold"),
              (std::vector<MenuAction>{
                  {MenuCommand::Material,
                   int(std::find_if(materialPresets().begin(), materialPresets().end(),
                                    [](const MaterialPreset& p) { return p.name == "gold"; }) -
                       materialPresets().begin())}}));
}

// What `facet render` refuses is disabled: a click on it does nothing.
TEST(ViewMenus, StereoIsDisabledOnASheetAndWithOrthographicAndViceVersa) {
    const MenuAction anaglyph{MenuCommand::Stereo, int(StereoMode::Anaglyph)};
    const MenuAction sideBySide{MenuCommand::Stereo, int(StereoMode::SideBySide)};
    const MenuAction stereoOff{MenuCommand::Stereo, int(StereoMode::Off)};
    const MenuAction ortho{MenuCommand::Orthographic, 1};
    ViewSettings s;
    EXPECT_TRUE(menuActionAllowed(s, anaglyph, false));
    EXPECT_TRUE(menuActionAllowed(s, ortho, false));
    EXPECT_FALSE(menuActionAllowed(s, anaglyph, true));
    EXPECT_FALSE(menuActionAllowed(s, sideBySide, true));
    EXPECT_TRUE(menuActionAllowed(s, stereoOff, true));
    EXPECT_TRUE(menuActionAllowed(s, ortho, true));
    s.camera.orthographic = true;
    EXPECT_FALSE(menuActionAllowed(s, anaglyph, false));
    EXPECT_TRUE(menuActionAllowed(s, {MenuCommand::Orthographic, 0}, false));
    s.camera.orthographic = false;
    s.stereo.mode = StereoMode::Anaglyph;
    EXPECT_FALSE(menuActionAllowed(s, ortho, false));
    EXPECT_TRUE(menuActionAllowed(s, {MenuCommand::Grid, 1}, true));
    EXPECT_THROW(test::parseRenderArgs(
                     {"m.stl", "-o", "x.png", "--stereo", "anaglyph", "--camera-orthographic"}),
                 std::exception);
    EXPECT_THROW(test::parseRenderArgs({"m.stl", "n.stl", "-o", "x.png", "--stereo", "anaglyph"}),
                 std::exception);

    MenuFrames sheet;
    sheet.context.sheet = true;
    sheet.click("Stereo");
    EXPECT_TRUE(sheet.click("Stereo/anaglyph").empty());
    MenuFrames stereo;
    stereo.settings.stereo.mode = StereoMode::Anaglyph;
    stereo.click("View");
    EXPECT_TRUE(stereo.click("View/orthographic").empty());
}

TEST(ViewMenus, HelpKeysOpensTheKeysWindowWithoutAnAction) {
    MenuFrames ui;
    ui.click("Help");
    EXPECT_TRUE(ui.click("Help/keys").empty());
    EXPECT_TRUE(ui.state.keysOpen);
    EXPECT_FALSE(ui.state.aboutOpen);
    ui.click("Help");
    EXPECT_TRUE(ui.click("Help/about").empty());
    EXPECT_TRUE(ui.state.aboutOpen);
}

// Each settings item makes the change of the `facet render` option it stands for.
ViewSettings rendered(std::vector<std::string> options) {
    options.insert(options.begin(), {"m.stl", "-o", "x.png"});
    return test::parseRenderArgs(options).view;
}

ViewSettings applied(std::initializer_list<MenuAction> actions) {
    ViewSettings s = rendered({});
    for (const MenuAction& a : actions) {
        EXPECT_TRUE(changesSettings(a.command));
        applyMenuAction(s, a);
    }
    return s;
}

TEST(ViewMenus, SettingsChangesAreTheRenderOptions) {
    EXPECT_TRUE(applied({{MenuCommand::Orthographic, 1}}).camera.orthographic);
    EXPECT_EQ(rendered({"--camera-orthographic"}).camera.orthographic, true);
    for (DisplayStyle style : {DisplayStyle::Solid, DisplayStyle::Wireframe, DisplayStyle::Points,
                               DisplayStyle::SolidEdges, DisplayStyle::SolidWireframe}) {
        EXPECT_EQ(applied({{MenuCommand::DisplayStyle, int(style)}}).display.style,
                  rendered({"--mode", displayStyleName(style)}).display.style);
        EXPECT_EQ(applied({{MenuCommand::DisplayStyle, int(style)}}).display.style, style);
    }
    const auto presets = materialPresets();
    for (std::size_t i = 0; i < presets.size(); ++i) {
        const ViewSettings menu = applied({{MenuCommand::Material, int(i)}});
        const ViewSettings cli = rendered({"--material", std::string(presets[i].name)});
        EXPECT_EQ(menu.material.ambient, cli.material.ambient) << presets[i].name;
        EXPECT_EQ(menu.material.diffuse, cli.material.diffuse) << presets[i].name;
        EXPECT_EQ(menu.material.specular, cli.material.specular) << presets[i].name;
        EXPECT_EQ(menu.material.shininess, cli.material.shininess) << presets[i].name;
        EXPECT_TRUE(menu.overrideFileMaterials);
        EXPECT_TRUE(cli.overrideFileMaterials);
    }
    const ViewSettings byDefault =
        applied({{MenuCommand::Material, 0}, {MenuCommand::Material, -1}});
    EXPECT_EQ(byDefault.material.diffuse, rendered({"--material", "default"}).material.diffuse);
    EXPECT_EQ(byDefault.material.specular, glm::vec4(0, 0, 0, 1));
    EXPECT_EQ(applied({{MenuCommand::Shading, int(ShadeModel::Flat)}}).shading, ShadeModel::Flat);
    EXPECT_EQ(rendered({"--shading", "flat"}).shading, ShadeModel::Flat);
    EXPECT_EQ(applied({{MenuCommand::Shading, int(ShadeModel::Smooth)}}).shading,
              ShadeModel::Smooth);

    for (const char* plane : {"xy", "xz", "yz"}) {
        const CutPlaneKind kind = plane[1] == 'y'   ? CutPlaneKind::XY
                                  : plane[0] == 'x' ? CutPlaneKind::XZ
                                                    : CutPlaneKind::YZ;
        const ViewSettings menu =
            applied({{MenuCommand::Cut, int(CutPlaneKind::XY)}, {MenuCommand::Cut, int(kind)}});
        const ViewSettings cli = rendered({"--cut", plane});
        ASSERT_EQ(menu.cut.planes.size(), 1u);
        ASSERT_EQ(cli.cut.planes.size(), 1u);
        EXPECT_EQ(menu.cut.planes[0].kind, cli.cut.planes[0].kind) << plane;
        EXPECT_EQ(menu.cut.planes[0].kind, kind) << plane;
        EXPECT_EQ(menu.cut.planes[0].keepLarger, cli.cut.planes[0].keepLarger) << plane;
    }
    EXPECT_TRUE(applied({{MenuCommand::Cut, int(CutPlaneKind::YZ)}, {MenuCommand::Cut, 0}})
                    .cut.planes.empty());
    EXPECT_TRUE(applied({{MenuCommand::CutCap, 1}}).cut.cap);
    EXPECT_FALSE(applied({{MenuCommand::CutCap, 1}, {MenuCommand::CutCap, 0}}).cut.cap);
    EXPECT_EQ(rendered({"--cut", "xy", "--cut-cap"}).cut.cap, true);

    EXPECT_EQ(applied({{MenuCommand::Fog, 1}}).fog.mode, rendered({"--fog", "linear"}).fog.mode);
    EXPECT_EQ(applied({{MenuCommand::Fog, 2}}).fog.mode, rendered({"--fog", "exp"}).fog.mode);
    EXPECT_EQ(applied({{MenuCommand::Fog, 3}}).fog.mode, rendered({"--fog", "exp2"}).fog.mode);
    EXPECT_EQ(applied({{MenuCommand::Fog, 3}}).fog.mode, FogMode::Exp2);
    EXPECT_FALSE(applied({{MenuCommand::Fog, 3}, {MenuCommand::Fog, 0}}).fog.mode);

    EXPECT_TRUE(applied({{MenuCommand::Grid, 1}}).grid.enabled);
    EXPECT_EQ(rendered({"--grid"}).grid.enabled, true);
    EXPECT_FALSE(applied({{MenuCommand::Grid, 1}, {MenuCommand::Grid, 0}}).grid.enabled);

    EXPECT_EQ(applied({{MenuCommand::Stereo, int(StereoMode::Anaglyph)}}).stereo.mode,
              rendered({"--stereo", "anaglyph"}).stereo.mode);
    EXPECT_EQ(applied({{MenuCommand::Stereo, int(StereoMode::SideBySide)}}).stereo.mode,
              rendered({"--stereo", "side-by-side"}).stereo.mode);
    EXPECT_EQ(applied({{MenuCommand::Stereo, int(StereoMode::Anaglyph)},
                       {MenuCommand::Stereo, int(StereoMode::Off)}})
                  .stereo.mode,
              StereoMode::Off);
    EXPECT_EQ(applied({{MenuCommand::Pop, int(StereoPop::Out)}}).stereo.pop,
              rendered({"--stereo", "anaglyph", "--pop", "out"}).stereo.pop);
    EXPECT_EQ(applied({{MenuCommand::Pop, int(StereoPop::Out)}}).stereo.pop, StereoPop::Out);
}

MenuAction withValue(MenuCommand command, glm::vec3 value) {
    MenuAction a{command};
    a.value = value;
    return a;
}

MenuAction withPath(MenuCommand command, std::string path) {
    MenuAction a{command};
    a.path = std::move(path);
    return a;
}

TEST(ViewMenus, SliderColourAndTextureChangesAreTheRenderOptions) {
    const ViewSettings color = applied({withValue(MenuCommand::Color, {0.25f, 0.5f, 0.75f})});
    const ViewSettings cliColor = rendered({"--color", "0.25,0.5,0.75"});
    EXPECT_EQ(color.material.ambient, cliColor.material.ambient);
    EXPECT_EQ(color.material.diffuse, cliColor.material.diffuse);
    EXPECT_EQ(color.material.specular, cliColor.material.specular);
    EXPECT_TRUE(color.overrideFileMaterials);
    EXPECT_EQ(applied({{MenuCommand::Lighting, 0}}).twoSidedLighting,
              rendered({"--lighting", "one-sided"}).twoSidedLighting);
    EXPECT_FALSE(applied({{MenuCommand::Lighting, 0}}).twoSidedLighting);
    EXPECT_TRUE(applied({{MenuCommand::Lighting, 0}, {MenuCommand::Lighting, 1}}).twoSidedLighting);

    const std::string image = std::string(FACET_TEST_DATA_DIR) + "/images/wood.png";
    const ViewSettings textured =
        applied({withPath(MenuCommand::TextureImage, image),
                 {MenuCommand::TextureMapping, int(TextureMapping::Box)}});
    const ViewSettings cliTextured = rendered({"--texture", image, "--texture-mapping", "box"});
    EXPECT_EQ(textured.texture.image, cliTextured.texture.image);
    EXPECT_EQ(textured.texture.mapping, cliTextured.texture.mapping);
    EXPECT_FALSE(applied({withPath(MenuCommand::TextureImage, image),
                          {MenuCommand::TextureMapping, int(TextureMapping::Box)},
                          {MenuCommand::TextureMapping, -1}})
                     .texture.mapping);
    EXPECT_TRUE(applied({withPath(MenuCommand::TextureImage, image),
                         withPath(MenuCommand::TextureImage, "")})
                    .texture.image.empty());

    const ViewSettings cut = applied({{MenuCommand::Cut, int(CutPlaneKind::XY)},
                                      withValue(MenuCommand::CutOffset, {-2.5f, 0, 0}),
                                      {MenuCommand::CutHatch, 1}});
    const ViewSettings cliCut =
        rendered({"--cut", "xy", "--cut-offset", "-2.5", "--cut-cap", "--cut-hatch"});
    EXPECT_EQ(cut.cut.namedOffset, cliCut.cut.namedOffset);
    EXPECT_EQ(cut.cut.hatch, cliCut.cut.hatch);

    const ViewSettings linear = applied({{MenuCommand::Fog, 1 + int(FogMode::Linear)},
                                         withValue(MenuCommand::FogStart, {2.0f, 0, 0}),
                                         withValue(MenuCommand::FogEnd, {30.0f, 0, 0})});
    const ViewSettings cliLinear =
        rendered({"--fog", "linear", "--fog-start", "2", "--fog-end", "30"});
    EXPECT_EQ(linear.fog.start, cliLinear.fog.start);
    EXPECT_EQ(linear.fog.end, cliLinear.fog.end);
    const ViewSettings exp = applied({{MenuCommand::Fog, 1 + int(FogMode::Exp)},
                                      withValue(MenuCommand::FogDensity, {0.125f, 0, 0})});
    EXPECT_EQ(exp.fog.density, rendered({"--fog", "exp", "--fog-density", "0.125"}).fog.density);
    const ViewSettings none = applied({{MenuCommand::Fog, -1}});
    EXPECT_TRUE(none.fog.none);
    EXPECT_FALSE(none.fog.mode);
    EXPECT_TRUE(rendered({"--fog", "none"}).fog.none);
    EXPECT_FALSE(applied({{MenuCommand::Fog, -1}, {MenuCommand::Fog, 0}}).fog.none);
    EXPECT_FALSE(applied({{MenuCommand::Fog, -1}, {MenuCommand::Fog, 2}}).fog.none);

    EXPECT_EQ(applied({withValue(MenuCommand::Background, {1, 0.5f, 0})}).background,
              rendered({"--background-color", "1,0.5,0"}).background);

    const ViewSettings stereo = applied({{MenuCommand::Stereo, int(StereoMode::Anaglyph)},
                                         {MenuCommand::Glasses, int(AnaglyphGlasses::RedCyan)},
                                         withValue(MenuCommand::EyeSeparation, {0.5f, 0, 0}),
                                         withValue(MenuCommand::FocalDistance, {40.0f, 0, 0})});
    const ViewSettings cliStereo = rendered({"--stereo", "anaglyph", "--anaglyph", "red-cyan",
                                             "--eye-separation", "0.5", "--focal-distance", "40"});
    EXPECT_EQ(stereo.stereo.glasses, cliStereo.stereo.glasses);
    EXPECT_EQ(stereo.stereo.eyeSeparation, cliStereo.stereo.eyeSeparation);
    EXPECT_EQ(stereo.stereo.focalDistance, cliStereo.stereo.focalDistance);
}

TEST(ViewMenus, TheFilesFogHasItsOwnItemAndNoFogTurnsItOff) {
    MenuFrames ui;
    ui.context.fileFog = true;
    ui.click("Environment");
    EXPECT_EQ(ui.click("Environment/no fog"), (std::vector<MenuAction>{{MenuCommand::Fog, -1}}));
    ui.settings.fog.none = true;
    ui.click("Environment");
    EXPECT_EQ(ui.click("Environment/the file's fog"),
              (std::vector<MenuAction>{{MenuCommand::Fog, 0}}));
    MenuFrames plain;
    plain.click("Environment");
    EXPECT_FALSE(findMenuItem(plain.state, "Environment/the file's fog"));
}

// A press on a slider's left end sets its least value (ImGui puts the grab under the cursor).
float pressOnLeftEnd(MenuFrames& ui, const std::string& label) {
    const std::optional<MenuItemRect> item = findMenuItem(ui.state, label);
    EXPECT_TRUE(item) << label;
    if (!item) return NAN;
    const ImVec2 at(item->min.x + 2.0f, (item->min.y + item->max.y) * 0.5f);
    std::vector<MenuAction> actions;
    for (bool down : {false, true, true})
        for (const MenuAction& a : ui.frame(at, down)) actions.push_back(a);
    ui.frame(at, false);
    EXPECT_FALSE(actions.empty()) << label;
    return actions.empty() ? NAN : actions.back().value.x;
}

TEST(ViewMenus, SlidersReachTheEndsOfTheirRanges) {
    MenuFrames ui;
    ui.context.bounds.extend(glm::vec3(0, 0, -4));
    ui.context.bounds.extend(glm::vec3(1, 1, 6));
    ui.settings.cut.planes.push_back(CutPlaneChoice{CutPlaneKind::XY});
    ui.click("Section");
    EXPECT_FLOAT_EQ(pressOnLeftEnd(ui, "Section/offset"), -5.0f) << "half the z extent";
    MenuFrames stereo;
    stereo.context.focalDistance = 20.0f;
    stereo.settings.stereo.mode = StereoMode::Anaglyph;
    stereo.click("Stereo");
    EXPECT_FLOAT_EQ(pressOnLeftEnd(stereo, "Stereo/eye separation"), 0.0f);
    MenuFrames focal;
    focal.context.focalDistance = 20.0f;
    focal.click("Stereo");
    EXPECT_FLOAT_EQ(pressOnLeftEnd(focal, "Stereo/focal distance"), 2.0f) << "F / 10";
    MenuFrames fog;
    fog.context.fog = FogDistances{1.0f, 9.0f, 0.5f};
    fog.settings.fog.mode = FogMode::Exp;
    fog.click("Environment");
    EXPECT_NEAR(pressOnLeftEnd(fog, "Environment/fog density"), 0.05f, 1e-6f);
    MenuFrames noCut;
    noCut.click("Section");
    EXPECT_FALSE(findMenuItem(noCut.state, "Section/offset")) << "no named plane: no slider";
}

TEST(ViewMenus, TheFileBrowserListsFoldersAndModelsAndOpensOne) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(test::testOutputPath("menus_browser/x")).parent_path();
    fs::remove_all(dir);
    fs::create_directories(dir / "parts");
    for (const char* name : {"b.stl", "a.WRL.gz", "notes.txt", ".hidden.stl", "c.wrz", "d.png"})
        std::ofstream(dir / name) << "x";
    MenuFrames ui;
    ui.context.directory = dir.string();
    ui.click("File");
    EXPECT_TRUE(ui.click("File/open...").empty());
    ASSERT_TRUE(ui.state.browser.open);
    EXPECT_EQ(ui.state.browser.folders, (std::vector<std::string>{"..", "parts"}));
    EXPECT_EQ(ui.state.browser.files, (std::vector<std::string>{"a.WRL.gz", "b.stl", "c.wrz"}));
    EXPECT_EQ(ui.click("Browser/b.stl"),
              (std::vector<MenuAction>{withPath(MenuCommand::Open, (dir / "b.stl").string())}));
    EXPECT_FALSE(ui.state.browser.open);
    // Into a folder and back out.
    ui.click("File");
    ui.click("File/open...");
    EXPECT_TRUE(ui.click("Browser/parts/").empty());
    EXPECT_EQ(ui.state.browser.directory, (dir / "parts").lexically_normal().string());
    EXPECT_TRUE(ui.state.browser.files.empty());
    ui.click("Browser/../");
    EXPECT_EQ(ui.state.browser.directory, dir.lexically_normal().string());
    // Texture images list pictures.
    MenuFrames images;
    images.context.directory = dir.string();
    images.click("Display");
    images.click("Display/texture image...");
    ASSERT_TRUE(images.state.browser.open);
    EXPECT_EQ(images.state.browser.files, (std::vector<std::string>{"d.png"}));
    EXPECT_EQ(
        images.click("Browser/d.png"),
        (std::vector<MenuAction>{withPath(MenuCommand::TextureImage, (dir / "d.png").string())}));
    // A folder that cannot be listed says why.
    MenuFrames missing;
    missing.context.directory = (dir / "no such folder").string();
    missing.click("File");
    missing.click("File/open...");
    EXPECT_FALSE(missing.state.browser.error.empty());
}

TEST(ViewMenus, BrowserListsModelsAndImagesByExtension) {
    for (const char* name : {"a.stl", "A.STL", "b.wrl", "c.wrz", "d.vrml", "e.stl.gz", "f.wrl.gz"})
        EXPECT_TRUE(browserListsFile(BrowserPurpose::Model, name)) << name;
    for (const char* name : {"a.stl.txt", "stl", "x.gz", "a.png", "wrl"})
        EXPECT_FALSE(browserListsFile(BrowserPurpose::Model, name)) << name;
    for (const char* name : {"a.png", "b.JPG", "c.jpeg", "d.bmp", "e.tga", "f.gif", "g.ppm"})
        EXPECT_TRUE(browserListsFile(BrowserPurpose::TextureImage, name)) << name;
    EXPECT_FALSE(browserListsFile(BrowserPurpose::TextureImage, "a.stl"));
}

TEST(ViewMenus, RecentFilesAreListedAndOpen) {
    MenuFrames ui;
    ui.context.recent = {"/parts/one.stl", "/parts/two.wrl"};
    ui.click("File");
    ui.click("recent"); // a submenu, named as it is labelled
    ASSERT_TRUE(findMenuItem(ui.state, "recent//parts/two.wrl"));
    EXPECT_EQ(ui.click("recent//parts/two.wrl"),
              (std::vector<MenuAction>{withPath(MenuCommand::Open, "/parts/two.wrl")}));
}

TEST(ViewMenus, CameraAndWindowCommandsLeaveTheSettingsAlone) {
    for (MenuCommand command : {MenuCommand::View, MenuCommand::Reset, MenuCommand::Screenshot,
                                MenuCommand::WindowScreenshot, MenuCommand::Quit, MenuCommand::Fit,
                                MenuCommand::MouseMap, MenuCommand::Open, MenuCommand::Reload, MenuCommand::Walk,
          MenuCommand::PrintCommand}) {
        EXPECT_FALSE(changesSettings(command));
        ViewSettings s;
        applyMenuAction(s, {command, 3});
        EXPECT_FALSE(s.standardView);
        EXPECT_EQ(s.display.style, DisplayStyle::Solid);
        EXPECT_TRUE(s.cut.planes.empty());
    }
}

} // namespace
} // namespace facet
