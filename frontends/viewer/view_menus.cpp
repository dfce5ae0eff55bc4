#include "frontends/viewer/view_menus.h"

#include "formats/io/ascii_case.h"
#include "frontends/viewer/materials.h"
#include "frontends/viewer/view_keys.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <filesystem>
#include <imgui.h>
#include <system_error>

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
    const MenuContext& context;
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
        if (ImGui::MenuItem(label, shortcut, selected,
                            menuActionAllowed(shown, action, context.sheet)))
            actions.push_back(action);
        record(menu + "/" + label);
    }
    // A slider: an action with the new value in every frame that changes it.
    void slider(const char* label, MenuCommand command, float value, float min, float max,
                const char* format, bool logarithmic = false) {
        ImGui::SetNextItemWidth(160.0f);
        const ImGuiSliderFlags flags = logarithmic ? ImGuiSliderFlags_Logarithmic : 0;
        if (ImGui::SliderFloat(label, &value, min, max, format, flags)) {
            MenuAction action{command};
            action.value.x = value;
            actions.push_back(action);
        }
        record(menu + "/" + label);
    }
    // A colour editor (three numbers and a swatch that opens a picker).
    void color(const char* label, MenuCommand command, glm::vec3 value) {
        float rgb[3] = {value.r, value.g, value.b};
        ImGui::SetNextItemWidth(160.0f);
        if (ImGui::ColorEdit3(label, rgb, ImGuiColorEditFlags_Float)) {
            MenuAction action{command};
            action.value = glm::vec3(rgb[0], rgb[1], rgb[2]);
            actions.push_back(action);
        }
        record(menu + "/" + label);
    }
};

constexpr std::array<const char*, 8> kMenuLabels = {"File",        "View", "Display", "Section",
                                                    "Environment", "Walk", "Stereo",  "Help"};

// Whether the menu bar holds the eight labels: each is its text plus ImGui's spacing on both
// sides (ImGui::BeginMenu in a menu bar), after the bar's own padding.
bool menusFit() {
    const ImGuiStyle& style = ImGui::GetStyle();
    float width = style.FramePadding.x;
    for (const char* label : kMenuLabels)
        width += ImGui::CalcTextSize(label).x + 2.0f * style.ItemSpacing.x;
    return width <= ImGui::GetIO().DisplaySize.x;
}

std::optional<CutPlaneKind> singleNamedCut(const CutSettings& cut) {
    if (cut.planes.size() != 1 || cut.planes[0].keepLarger) return std::nullopt;
    return cut.planes[0].kind;
}

void openBrowser(MenuBarState& state, BrowserPurpose purpose, const std::string& directory) {
    FileBrowserState& browser = state.browser;
    browser.open = true;
    if (browser.purpose != purpose || browser.directory.empty()) browser.directory = directory;
    browser.purpose = purpose;
    browser.listed.clear(); // list it again: the folder may have changed
}

void fileMenu(MenuBuilder& b) {
    if (!b.begin("File")) return;
    if (ImGui::MenuItem("open..."))
        openBrowser(b.state, BrowserPurpose::Model, b.context.directory);
    b.record("File/open...");
    const std::string menu = b.menu;
    if (b.begin("recent")) {
        if (b.context.recent.empty()) ImGui::TextDisabled("(none yet)");
        for (const std::string& path : b.context.recent) {
            MenuAction open{MenuCommand::Open};
            open.path = path;
            b.item(path.c_str(), nullptr, false, open);
        }
        ImGui::EndMenu();
    }
    b.menu = menu;
    b.item("reload", "F5", false, {MenuCommand::Reload});
    b.item("print as facet render", "P", false, {MenuCommand::PrintCommand});
    ImGui::Separator();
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
    b.item("fit", nullptr, false, {MenuCommand::Fit});
    b.item("reset", "R", false, {MenuCommand::Reset});
    ImGui::Separator();
    ImGui::TextDisabled("mouse");
    b.item("modern", nullptr, b.context.mouse == MouseMap::Modern,
           {MenuCommand::MouseMap, int(MouseMap::Modern)});
    b.item("thesis", nullptr, b.context.mouse == MouseMap::Thesis,
           {MenuCommand::MouseMap, int(MouseMap::Thesis)});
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
    b.color("colour", MenuCommand::Color, glm::vec3(shown.material.diffuse));
    ImGui::Separator();
    ImGui::TextDisabled("lighting");
    b.item("one-sided", nullptr, !shown.twoSidedLighting, {MenuCommand::Lighting, 0});
    b.item("two-sided", nullptr, shown.twoSidedLighting, {MenuCommand::Lighting, 1});
    ImGui::Separator();
    if (ImGui::MenuItem("texture image...")) {
        const std::filesystem::path image(shown.texture.image);
        openBrowser(b.state, BrowserPurpose::TextureImage,
                    image.has_parent_path() ? image.parent_path().string() : b.context.directory);
    }
    b.record(menu + "/texture image...");
    const bool textured = !shown.texture.image.empty();
    if (textured) {
        b.item("no texture", nullptr, false, {MenuCommand::TextureImage});
        if (b.begin("mapping")) {
            b.item("auto", nullptr, !shown.texture.mapping, {MenuCommand::TextureMapping, -1});
            const std::vector<std::string>& names = textureMappingNames();
            for (std::size_t i = 0; i < names.size(); ++i) {
                const std::optional<TextureMapping> mapping = parseTextureMapping(names[i]);
                b.item(names[i].c_str(), nullptr, shown.texture.mapping == mapping,
                       {MenuCommand::TextureMapping, int(*mapping)});
            }
            ImGui::EndMenu();
        }
        b.menu = menu;
    }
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
    b.item("hatch", nullptr, shown.cut.hatch, {MenuCommand::CutHatch, shown.cut.hatch ? 0 : 1});
    if (cut && !b.context.bounds.empty) {
        // The named plane's axis: z for xy, y for xz, x for yz; the plane within the box.
        const int axis = *cut == CutPlaneKind::XY ? 2 : *cut == CutPlaneKind::XZ ? 1 : 0;
        const float half = 0.5f * b.context.bounds.size()[axis];
        b.slider("offset", MenuCommand::CutOffset, shown.cut.namedOffset, -half, half, "%.4g");
    }
    ImGui::EndMenu();
}

void environmentMenu(MenuBuilder& b, const ViewSettings& shown) {
    if (!b.begin("Environment")) return;
    ImGui::TextDisabled("fog");
    const std::optional<FogMode>& fog = shown.fog.mode;
    if (b.context.fileFog) {
        b.item("the file's fog", nullptr, !fog && !shown.fog.none, {MenuCommand::Fog, 0});
        b.item("no fog", nullptr, shown.fog.none, {MenuCommand::Fog, -1});
    } else {
        b.item("no fog", nullptr, !fog, {MenuCommand::Fog, 0});
    }
    b.item("linear", nullptr, fog == FogMode::Linear, {MenuCommand::Fog, 1 + int(FogMode::Linear)});
    b.item("exp", nullptr, fog == FogMode::Exp, {MenuCommand::Fog, 1 + int(FogMode::Exp)});
    b.item("exp2", nullptr, fog == FogMode::Exp2, {MenuCommand::Fog, 1 + int(FogMode::Exp2)});
    const FogDistances& d = b.context.fog;
    if (fog == FogMode::Linear) {
        // start < end always, as --fog-end > --fog-start must be.
        const float top = 2.0f * std::max(d.end, 1e-6f);
        const float start = shown.fog.start.value_or(d.start), end = shown.fog.end.value_or(d.end);
        b.slider("fog start", MenuCommand::FogStart, start, 0.0f, std::nextafter(end, -1.0f),
                 "%.4g");
        b.slider("fog end", MenuCommand::FogEnd, end, std::nextafter(start, top), top, "%.4g");
    } else if (fog) {
        const float density = std::max(d.density, 1e-6f);
        b.slider("fog density", MenuCommand::FogDensity, shown.fog.density.value_or(d.density),
                 density / 10.0f, density * 10.0f, "%.4g", true);
    }
    ImGui::Separator();
    b.color("background", MenuCommand::Background, shown.background.value_or(kDefaultBackground));
    ImGui::Separator();
    const bool grid = shown.grid.enabled;
    b.item("grid", nullptr, grid, {MenuCommand::Grid, grid ? 0 : 1});
    ImGui::EndMenu();
}

void walkMenu(MenuBuilder& b, const ViewSettings& shown) {
    if (!b.begin("Walk")) return;
    b.item("walkthrough", "Space", shown.camera.walk, {MenuCommand::Walk});
    ImGui::Separator();
    ImGui::TextDisabled("Up Down, W S    walk 1/20 of the floor");
    ImGui::TextDisabled("Left Right, A D turn 5 degrees");
    ImGui::TextDisabled("PageUp PageDown look up / down");
    ImGui::TextDisabled("through walls: nothing collides");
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
    ImGui::Separator();
    ImGui::TextDisabled("glasses (left, right)");
    const AnaglyphGlasses glasses = shown.stereo.glasses;
    b.item("red/blue", nullptr, glasses == AnaglyphGlasses::RedBlue,
           {MenuCommand::Glasses, int(AnaglyphGlasses::RedBlue)});
    b.item("red/cyan", nullptr, glasses == AnaglyphGlasses::RedCyan,
           {MenuCommand::Glasses, int(AnaglyphGlasses::RedCyan)});
    b.item("green/magenta", nullptr, glasses == AnaglyphGlasses::GreenMagenta,
           {MenuCommand::Glasses, int(AnaglyphGlasses::GreenMagenta)});
    ImGui::Separator();
    // The camera's distance sets the ranges; F and S as frontends/viewer/stereo.h resolves them.
    const float camera = std::max(b.context.focalDistance, 1e-6f);
    const float f = shown.stereo.focalDistance.value_or(camera);
    b.slider("eye separation", MenuCommand::EyeSeparation,
             shown.stereo.eyeSeparation.value_or(f / 20.0f), 0.0f, f / 5.0f, "%.4g");
    b.slider("focal distance", MenuCommand::FocalDistance, f, camera / 10.0f, camera * 4.0f, "%.4g",
             true);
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

// The browser's lists of `browser.directory`, read again only when it changed.
void listDirectory(FileBrowserState& browser) {
    if (browser.listed == browser.directory) return;
    browser.listed = browser.directory;
    browser.folders.assign(1, "..");
    browser.files.clear();
    browser.error.clear();
    std::error_code ec;
    std::filesystem::directory_iterator it(browser.directory, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue; // hidden
        std::error_code typeError;
        if (it->is_directory(typeError))
            browser.folders.push_back(name);
        else if (browserListsFile(browser.purpose, name))
            browser.files.push_back(name);
    }
    if (ec) browser.error = ec.message();
    std::sort(browser.folders.begin() + 1, browser.folders.end());
    std::sort(browser.files.begin(), browser.files.end());
}

void fileBrowser(MenuBarState& state, std::vector<MenuAction>& actions) {
    FileBrowserState& browser = state.browser;
    if (!browser.open) return;
    listDirectory(browser);
    const bool model = browser.purpose == BrowserPurpose::Model;
    ImGui::SetNextWindowPos(ImVec2(30, 30), ImGuiCond_Appearing);
    ImGui::SetNextWindowSize(ImVec2(360, 300), ImGuiCond_Appearing);
    if (ImGui::Begin(model ? "Open a model" : "Texture image", &browser.open,
                     ImGuiWindowFlags_NoCollapse)) {
        const std::filesystem::path here = std::filesystem::absolute(browser.directory);
        ImGui::TextUnformatted(here.lexically_normal().string().c_str());
        if (model) ImGui::Checkbox("add beside the open models", &browser.addAsTile);
        if (!browser.error.empty()) ImGui::TextUnformatted(browser.error.c_str());
        ImGui::Separator();
        std::optional<std::string> into;
        if (ImGui::BeginChild("entries")) {
            for (const std::string& folder : browser.folders) {
                const std::string label = folder + "/";
                if (ImGui::Selectable(label.c_str())) into = folder;
                state.items.push_back(
                    MenuItemRect{"Browser/" + label,
                                 {ImGui::GetItemRectMin().x, ImGui::GetItemRectMin().y},
                                 {ImGui::GetItemRectMax().x, ImGui::GetItemRectMax().y}});
            }
            for (const std::string& file : browser.files) {
                if (ImGui::Selectable(file.c_str())) {
                    MenuAction action{model ? MenuCommand::Open : MenuCommand::TextureImage};
                    action.path = (std::filesystem::path(browser.directory) / file).string();
                    action.choice = model && browser.addAsTile ? 1 : 0;
                    actions.push_back(action);
                    browser.open = false;
                }
                state.items.push_back(
                    MenuItemRect{"Browser/" + file,
                                 {ImGui::GetItemRectMin().x, ImGui::GetItemRectMin().y},
                                 {ImGui::GetItemRectMax().x, ImGui::GetItemRectMax().y}});
            }
        }
        ImGui::EndChild();
        if (into) {
            std::filesystem::path next =
                (std::filesystem::path(browser.directory) / *into).lexically_normal();
            if (!next.has_filename() && next.has_relative_path()) next = next.parent_path(); // "a/"
            browser.directory = next.empty() ? "." : next.string();
        }
    }
    ImGui::End();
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
    case MenuCommand::Fit:
    case MenuCommand::MouseMap:
    case MenuCommand::Open:
    case MenuCommand::Reload:
    case MenuCommand::Walk:
    case MenuCommand::PrintCommand:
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
    const glm::vec3 v = action.value;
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
        settings.fog.mode = c <= 0 ? std::nullopt : std::optional<FogMode>(FogMode(c - 1));
        settings.fog.none = c < 0;
        break;
    case MenuCommand::FogStart:
        settings.fog.start = v.x;
        break;
    case MenuCommand::FogEnd:
        settings.fog.end = v.x;
        break;
    case MenuCommand::FogDensity:
        settings.fog.density = v.x;
        break;
    case MenuCommand::Color:
        settings.material.ambient = glm::vec4(v, 1.0f);
        settings.material.diffuse = glm::vec4(v, 1.0f);
        settings.overrideFileMaterials = true;
        break;
    case MenuCommand::Lighting:
        settings.twoSidedLighting = c != 0;
        break;
    case MenuCommand::TextureImage:
        settings.texture.image = action.path;
        break;
    case MenuCommand::TextureMapping:
        settings.texture.mapping =
            c < 0 ? std::nullopt : std::optional<TextureMapping>(TextureMapping(c));
        break;
    case MenuCommand::CutOffset:
        settings.cut.namedOffset = v.x;
        break;
    case MenuCommand::CutHatch:
        settings.cut.hatch = c != 0;
        break;
    case MenuCommand::Background:
        settings.background = v;
        break;
    case MenuCommand::Glasses:
        settings.stereo.glasses = AnaglyphGlasses(c);
        break;
    case MenuCommand::EyeSeparation:
        settings.stereo.eyeSeparation = v.x;
        break;
    case MenuCommand::FocalDistance:
        settings.stereo.focalDistance = v.x;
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

bool browserListsFile(BrowserPurpose purpose, std::string_view name) {
    const std::string folded = asciiLowercase(name);
    std::string_view lower = folded;
    if (purpose == BrowserPurpose::Model) {
        if (lower.ends_with(".gz")) lower.remove_suffix(3);
        for (std::string_view end : {".stl", ".wrl", ".wrz", ".vrml"})
            if (lower.ends_with(end)) return true;
        return false;
    }
    for (std::string_view end :
         {".png", ".jpg", ".jpeg", ".bmp", ".tga", ".gif", ".pnm", ".ppm", ".pgm"})
        if (lower.ends_with(end)) return true;
    return false;
}

void viewMenuBar(const ViewSettings& shown, const MenuContext& context, MenuBarState& state,
                 std::vector<MenuAction>& actions) {
    MenuBuilder b{shown, context, state, actions, std::move(state.items), {}};
    state.items.clear();
    if (ImGui::BeginMainMenuBar()) {
        // A window too narrow for the eight menus gets them in one "Menu" (else the last ones
        // would be cut off the bar, out of reach).
        const bool compact = !menusFit();
        const bool open = !compact || b.begin("Menu");
        if (open) {
            fileMenu(b);
            viewMenu(b, shown);
            displayMenu(b, shown);
            sectionMenu(b, shown);
            environmentMenu(b, shown);
            walkMenu(b, shown);
            stereoMenu(b, shown);
            helpMenu(b);
        }
        if (compact && open) ImGui::EndMenu();
        ImGui::EndMainMenuBar();
    }
    helpWindows(state);
    fileBrowser(state, actions);
}

std::optional<MenuItemRect> findMenuItem(const MenuBarState& state, const std::string& label) {
    return MenuBuilder::findIn(state.items, label);
}

} // namespace facet
