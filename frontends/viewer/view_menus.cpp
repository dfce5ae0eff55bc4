#include "frontends/viewer/view_menus.h"

#include "frontends/viewer/materials.h"
#include "frontends/viewer/view_keys.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <imgui.h>

namespace facet {

namespace {

constexpr std::array<const char*, 7> kViewLabels = {"front", "back",  "top", "bottom",
                                                    "left",  "right", "iso"};
// The keys of each view (frontends/viewer/view_controller.h keyAction), in ViewName order.
constexpr std::array<const char*, 7> kViewKeys = {"1", "2", "5", "6", "3", "4", "7"};

constexpr std::array<DisplayStyle, 5> kStyles = {DisplayStyle::Solid, DisplayStyle::Wireframe,
                                                 DisplayStyle::Points, DisplayStyle::SolidEdges,
                                                 DisplayStyle::SolidWireframe};

struct MenuBuilder {
    const ViewSettings& shown;
    bool sheet;
    MenuBarState& state;
    std::vector<MenuAction>& actions;
    std::vector<MenuItemRect> previous; // the last frame's rectangles
    std::string menu;                   // the open menu's label: items are "MENU/ITEM"

    void record(const std::string& label) {
        const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
        state.items.push_back(MenuItemRect{label, {min.x, min.y}, {max.x, max.y}});
    }
    bool begin(const char* label) {
        const bool open = ImGui::BeginMenu(label);
        // An open menu's BeginMenu() has begun its popup window, whose rectangle ImGui then
        // reports: keep the label's from the frame that opened it.
        if (!open)
            record(label);
        else if (std::optional<MenuItemRect> before = findIn(previous, label))
            state.items.push_back(*before);
        menu = label;
        return open;
    }
    static std::optional<MenuItemRect> findIn(const std::vector<MenuItemRect>& items,
                                              const std::string& label) {
        for (const MenuItemRect& item : items)
            if (item.label == label) return item;
        return std::nullopt;
    }
    void item(const char* label, const char* shortcut, bool selected, MenuAction action) {
        if (ImGui::MenuItem(label, shortcut, selected, menuActionAllowed(shown, action, sheet)))
            actions.push_back(action);
        record(menu + "/" + label);
    }
};

std::optional<CutPlaneKind> singleNamedCut(const CutSettings& cut) {
    if (cut.planes.size() != 1 || cut.planes[0].keepLarger) return std::nullopt;
    return cut.planes[0].kind;
}

void fileMenu(MenuBuilder& b) {
    if (!b.begin("File")) return;
    b.item("screenshot", "S", false, {MenuCommand::Screenshot});
    b.item("window screenshot", "F12", false, {MenuCommand::WindowScreenshot});
    ImGui::Separator();
    b.item("quit", "Q", false, {MenuCommand::Quit});
    ImGui::EndMenu();
}

void viewMenu(MenuBuilder& b, const ViewSettings& shown) {
    if (!b.begin("View")) return;
    for (int i = 0; i < int(kViewLabels.size()); ++i)
        b.item(kViewLabels[std::size_t(i)], kViewKeys[std::size_t(i)],
               shown.standardView == ViewName(i), {MenuCommand::View, i});
    ImGui::Separator();
    const bool ortho = shown.camera.orthographic;
    b.item("orthographic", nullptr, ortho, {MenuCommand::Orthographic, ortho ? 0 : 1});
    b.item("reset", "R", false, {MenuCommand::Reset});
    ImGui::EndMenu();
}

void displayMenu(MenuBuilder& b, const ViewSettings& shown) {
    if (!b.begin("Display")) return;
    ImGui::TextDisabled("mode");
    for (DisplayStyle style : kStyles)
        b.item(displayStyleName(style), nullptr, shown.display.style == style,
               {MenuCommand::DisplayStyle, int(style)});
    ImGui::Separator();
    ImGui::TextDisabled("shading");
    b.item("flat", nullptr, shown.shading == ShadeModel::Flat,
           {MenuCommand::Shading, int(ShadeModel::Flat)});
    b.item("smooth", nullptr, shown.shading == ShadeModel::Smooth,
           {MenuCommand::Shading, int(ShadeModel::Smooth)});
    ImGui::Separator();
    const std::string menu = b.menu;
    if (b.begin("material")) {
        const ImVec2 swatchSize(ImGui::GetTextLineHeight(), ImGui::GetTextLineHeight());
        ImGui::Dummy(swatchSize); // "default" in line with the names after the swatches
        ImGui::SameLine();
        b.item("default", nullptr, sameMaterial(shown.material, Material{}),
               {MenuCommand::Material, -1});
        const auto presets = materialPresets();
        for (std::size_t i = 0; i < presets.size(); ++i) {
            const Material m = toMaterial(presets[i]);
            // A swatch of the diffuse colour before the name.
            const ImVec4 swatch(m.diffuse.r, m.diffuse.g, m.diffuse.b, 1.0f);
            ImGui::ColorButton(("##swatch" + std::to_string(i)).c_str(), swatch,
                               ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop,
                               swatchSize);
            ImGui::SameLine();
            const std::string name(presets[i].name);
            b.item(name.c_str(), nullptr,
                   shown.overrideFileMaterials && sameMaterial(shown.material, m),
                   {MenuCommand::Material, int(i)});
        }
        ImGui::EndMenu();
    }
    b.menu = menu;
    ImGui::EndMenu();
}

void sectionMenu(MenuBuilder& b, const ViewSettings& shown) {
    if (!b.begin("Section")) return;
    const std::optional<CutPlaneKind> cut = singleNamedCut(shown.cut);
    b.item("no cut", nullptr, shown.cut.planes.empty(), {MenuCommand::Cut, 0});
    b.item("xy", nullptr, cut == CutPlaneKind::XY, {MenuCommand::Cut, int(CutPlaneKind::XY)});
    b.item("xz", nullptr, cut == CutPlaneKind::XZ, {MenuCommand::Cut, int(CutPlaneKind::XZ)});
    b.item("yz", nullptr, cut == CutPlaneKind::YZ, {MenuCommand::Cut, int(CutPlaneKind::YZ)});
    ImGui::Separator();
    b.item("cap", nullptr, shown.cut.cap, {MenuCommand::CutCap, shown.cut.cap ? 0 : 1});
    ImGui::EndMenu();
}

void environmentMenu(MenuBuilder& b, const ViewSettings& shown) {
    if (!b.begin("Environment")) return;
    ImGui::TextDisabled("fog");
    const std::optional<FogMode>& fog = shown.fog.mode;
    b.item("no fog", nullptr, !fog, {MenuCommand::Fog, 0});
    b.item("linear", nullptr, fog == FogMode::Linear, {MenuCommand::Fog, 1 + int(FogMode::Linear)});
    b.item("exp", nullptr, fog == FogMode::Exp, {MenuCommand::Fog, 1 + int(FogMode::Exp)});
    b.item("exp2", nullptr, fog == FogMode::Exp2, {MenuCommand::Fog, 1 + int(FogMode::Exp2)});
    ImGui::Separator();
    const bool grid = shown.grid.enabled;
    b.item("grid", nullptr, grid, {MenuCommand::Grid, grid ? 0 : 1});
    ImGui::EndMenu();
}

void stereoMenu(MenuBuilder& b, const ViewSettings& shown) {
    if (!b.begin("Stereo")) return;
    const StereoMode mode = shown.stereo.mode;
    b.item("off", nullptr, mode == StereoMode::Off, {MenuCommand::Stereo, int(StereoMode::Off)});
    b.item("anaglyph", nullptr, mode == StereoMode::Anaglyph,
           {MenuCommand::Stereo, int(StereoMode::Anaglyph)});
    b.item("side by side", nullptr, mode == StereoMode::SideBySide,
           {MenuCommand::Stereo, int(StereoMode::SideBySide)});
    ImGui::Separator();
    const StereoPop pop = shown.stereo.pop;
    b.item("pop in", nullptr, pop == StereoPop::In, {MenuCommand::Pop, int(StereoPop::In)});
    b.item("pop out", nullptr, pop == StereoPop::Out, {MenuCommand::Pop, int(StereoPop::Out)});
    ImGui::EndMenu();
}

void helpMenu(MenuBuilder& b) {
    if (!b.begin("Help")) return;
    if (ImGui::MenuItem("keys", "F1", b.state.keysOpen)) b.state.keysOpen = !b.state.keysOpen;
    b.record("Help/keys");
    if (ImGui::MenuItem("about", nullptr, b.state.aboutOpen))
        b.state.aboutOpen = !b.state.aboutOpen;
    b.record("Help/about");
    ImGui::EndMenu();
}

void helpWindows(MenuBarState& state) {
    const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse;
    if (state.keysOpen) {
        ImGui::SetNextWindowPos(ImVec2(20, 40), ImGuiCond_Appearing);
        // No taller than the window: the list scrolls in a small one.
        const float height = std::max(100.0f, ImGui::GetIO().DisplaySize.y - 60.0f);
        ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(FLT_MAX, height));
        const float lines = float(kKeyHelp.size() + 3) * ImGui::GetTextLineHeightWithSpacing();
        const ImGuiWindowFlags scroll =
            lines > height ? ImGuiWindowFlags_AlwaysVerticalScrollbar : ImGuiWindowFlags_None;
        if (ImGui::Begin("Keys", &state.keysOpen, flags | scroll)) {
            for (const KeyHelp& key : kKeyHelp) ImGui::Text("%-16s %s", key.keys, key.action);
            ImGui::TextUnformatted("wheel zooms toward the cursor; double-click re-centres");
        }
        ImGui::End();
    }
    if (state.aboutOpen) {
        ImGui::SetNextWindowPos(ImVec2(40, 60), ImGuiCond_Appearing);
        if (ImGui::Begin("About facet view", &state.aboutOpen, flags)) {
            ImGui::TextUnformatted("Facet: the OpenGL 1.x fixed pipeline on the CPU.");
            ImGui::TextUnformatted("Every pixel of this window, menus included, comes from");
            ImGui::TextUnformatted("Facet's rasterizer; SDL2 only opens the window.");
            ImGui::Text("Dear ImGui %s", IMGUI_VERSION);
        }
        ImGui::End();
    }
}

} // namespace

bool changesSettings(MenuCommand command) {
    switch (command) {
    case MenuCommand::View:
    case MenuCommand::Reset:
    case MenuCommand::Screenshot:
    case MenuCommand::WindowScreenshot:
    case MenuCommand::Quit:
        return false;
    default:
        return true;
    }
}

bool menuActionAllowed(const ViewSettings& shown, const MenuAction& action, bool sheet) {
    if (action.command == MenuCommand::Stereo && StereoMode(action.choice) != StereoMode::Off)
        return !sheet && !shown.camera.orthographic;
    if (action.command == MenuCommand::Orthographic && action.choice != 0)
        return shown.stereo.mode == StereoMode::Off;
    return true;
}

void applyMenuAction(ViewSettings& settings, const MenuAction& action) {
    const int c = action.choice;
    switch (action.command) {
    case MenuCommand::Orthographic:
        settings.camera.orthographic = c != 0;
        break;
    case MenuCommand::DisplayStyle:
        settings.display.style = DisplayStyle(c);
        break;
    case MenuCommand::Material: {
        const auto presets = materialPresets();
        settings.material = c >= 0 && std::size_t(c) < presets.size()
                                ? toMaterial(presets[std::size_t(c)])
                                : Material{};
        settings.overrideFileMaterials = true;
        break;
    }
    case MenuCommand::Shading:
        settings.shading = ShadeModel(c);
        break;
    case MenuCommand::Cut:
        settings.cut.planes.clear();
        if (c != 0) settings.cut.planes.push_back(CutPlaneChoice{CutPlaneKind(c)});
        break;
    case MenuCommand::CutCap:
        settings.cut.cap = c != 0;
        break;
    case MenuCommand::Fog:
        settings.fog.mode = c == 0 ? std::nullopt : std::optional<FogMode>(FogMode(c - 1));
        break;
    case MenuCommand::Grid:
        settings.grid.enabled = c != 0;
        break;
    case MenuCommand::Stereo:
        settings.stereo.mode = StereoMode(c);
        break;
    case MenuCommand::Pop:
        settings.stereo.pop = StereoPop(c);
        break;
    default: // the camera's and the window's
        break;
    }
}

void viewMenuBar(const ViewSettings& shown, bool sheet, MenuBarState& state,
                 std::vector<MenuAction>& actions) {
    MenuBuilder b{shown, sheet, state, actions, std::move(state.items), {}};
    state.items.clear();
    if (ImGui::BeginMainMenuBar()) {
        fileMenu(b);
        viewMenu(b, shown);
        displayMenu(b, shown);
        sectionMenu(b, shown);
        environmentMenu(b, shown);
        stereoMenu(b, shown);
        helpMenu(b);
        ImGui::EndMainMenuBar();
    }
    helpWindows(state);
}

std::optional<MenuItemRect> findMenuItem(const MenuBarState& state, const std::string& label) {
    return MenuBuilder::findIn(state.items, label);
}

} // namespace facet
