// frontends/viewer/view_menus.h: the menu bar, built in headless ImGui frames and clicked with
// a simulated mouse, and each item's change against the `facet render` option it stands for.
#include "frontends/viewer/materials.h"
#include "frontends/viewer/ui_draw.h"
#include "frontends/viewer/view_menus.h"
#include "tests/support/parse_args.h"

#include <algorithm>
#include <cfloat>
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
        viewMenuBar(settings, sheet, state, actions);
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
    bool sheet = false;
    MenuBarState state;

private:
    ImGuiContext* context_ = nullptr;
    UiFontTexture font_;
};

TEST(ViewMenus, TheBarHasTheSevenMenusInOrderAtTheTop) {
    MenuFrames ui;
    float x = -1.0f;
    for (const char* menu :
         {"File", "View", "Display", "Section", "Environment", "Stereo", "Help"}) {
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
    EXPECT_EQ(wireframe->max, glm::vec2(231, 76));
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
    sheet.sheet = true;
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

TEST(ViewMenus, CameraAndWindowCommandsLeaveTheSettingsAlone) {
    for (MenuCommand command : {MenuCommand::View, MenuCommand::Reset, MenuCommand::Screenshot,
                                MenuCommand::WindowScreenshot, MenuCommand::Quit}) {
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
