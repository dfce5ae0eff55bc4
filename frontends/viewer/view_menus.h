// frontends/viewer/view_menus.h: the menu bar of `facet view` (Dear ImGui widgets, drawn by
// frontends/viewer/ui_draw.h) and what each item does to the shared ViewSettings. No SDL: the
// window feeds ImGui its input and draws the frame; tests build frames headlessly.
//
// Contract
// - viewMenuBar() builds, inside an ImGui frame (between NewFrame and Render), the main menu bar
//   File, View, Display, Section, Environment, Walk, Stereo, Help, with a check mark on every item
//   that `shown` (the settings on screen) already has (a window too narrow for the eight gets
//   them as submenus of one "Menu"), plus the windows that are open
//   (MenuBarState: Help > Keys, Help > About, the file browser). Each item clicked (or slider
//   or colour changed) this frame appends one MenuAction; nothing else changes (Help items and
//   File > open... / Display > texture image... only open their window, in `state`).
//   MenuContext gives what the settings do not: the slider ranges (the model's box, the fog
//   defaults and the stereo F of the camera shown: ranges stay put while a slider moves), the
//   mouse map, the browser's first directory, the recent files.
// - MenuAction.choice and value, by command:
//     View: the ViewName (as an int); Reset, Fit, Reload, Walk, PrintCommand, Screenshot,
//     WindowScreenshot, Quit: unused; Orthographic, CutCap, CutHatch, Grid: 0 off, 1 on;
//     DisplayStyle: the DisplayStyle; Material: -1 "default" (GL's default material), else the
//     index in materialPresets(); Shading: the ShadeModel; Lighting: 0 one-sided, 1 two-sided; Cut:
//     0 no cut, else the CutPlaneKind XY / XZ / YZ; Fog: -1 none (no fog, not even the file's), 0
//     unset (the file's fog if any), else 1 + the FogMode; Stereo: the StereoMode; Pop: the
//     StereoPop; Glasses: the AnaglyphGlasses; TextureMapping: -1 automatic, else the
//     TextureMapping; MouseMap: the MouseMap; Open: 1 add as a tile, 0 replace.
//     value.x: CutOffset, FogStart, FogEnd, FogDensity, EyeSeparation, FocalDistance (model
//     units; density per unit); value as R, G, B: Color, Background. path: Open (the model
//     file), TextureImage (the image; empty: no texture).
// - applyMenuAction() makes the ViewSettings change of a settings command (changesSettings()),
//   the change the equal `facet render` option makes, so that the same settings give the same
//   pixels: --camera-orthographic, --mode, --material NAME and --color R,G,B (they override the
//   file's materials), --shading, --lighting, --texture FILE / --texture-mapping, --cut
//   xy|xz|yz (the only plane; no cut clears them), --cut-offset, --cut-cap, --cut-hatch, --fog
//   KIND (its start / end / density kept) or none, --fog-start / -end / -density,
//   --background-color, --grid, --stereo anaglyph / side-by-side (off: no --stereo), --pop
//   in|out, --anaglyph KIND, --eye-separation, --focal-distance. View, Reset, Fit, MouseMap,
//   Open, Reload, Walk (view_keys.h applyViewKey, as Space), PrintCommand, Screenshot,
//   WindowScreenshot and Quit are the caller's (camera, window, files);
//   applyMenuAction() leaves the settings alone for them.
// - menuActionAllowed(): false for a choice `facet render` refuses with the settings shown:
//   stereo (anaglyph, side by side) with the orthographic projection or on a sheet of several
//   models, the orthographic projection with stereo on. viewMenuBar() shows such items
//   disabled; callers skip actions it refuses.
// - The file browser lists one directory: its folders (".." first) and the files
//   browserListsFile() accepts for its purpose, hidden names left out, each list sorted; a
//   click on a folder goes into it, one on a file appends Open (or TextureImage) with the path
//   (the directory joined with the name) and closes the browser.
// - MenuBarState.items: the rectangle (ImGui's display coordinates: pixels, y down) of every
//   menu and item drawn in the last viewMenuBar() call, by label ("MENU/ITEM", the browser's
//   entries "Browser/NAME", folders with a trailing '/'), so that tests and scripts can click
//   them.
// - Not thread-safe: ImGui's current context.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/fog_settings.h"
#include "frontends/viewer/view_controller.h"
#include "frontends/viewer/view_settings.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facet {

enum class MenuCommand : std::uint8_t {
    View,
    Reset,
    Orthographic,
    DisplayStyle,
    Material,
    Shading,
    Cut,
    CutCap,
    Fog,
    Grid,
    Stereo,
    Pop,
    Screenshot,
    WindowScreenshot,
    Quit,
    // Added with the sliders, colours and the file browser (see the contract).
    Fit,
    MouseMap,
    Color,
    Lighting,
    TextureImage,
    TextureMapping,
    CutOffset,
    CutHatch,
    FogStart,
    FogEnd,
    FogDensity,
    Background,
    Glasses,
    EyeSeparation,
    FocalDistance,
    Open,
    Reload,
    Walk,         // walkthrough on / off (the Space key: frontends/viewer/view_keys.h)
    PrintCommand, // the view as a `facet render` command line (the P key)
};

struct MenuAction {
    MenuCommand command = MenuCommand::Reset;
    int choice = 0;        // see the contract
    glm::vec3 value{0.0f}; // sliders: value.x; colours: R, G, B in [0, 1]
    std::string path;      // Open, TextureImage

    MenuAction() = default;
    MenuAction(MenuCommand command_, int choice_ = 0) : command(command_), choice(choice_) {}
    bool operator==(const MenuAction&) const = default;
};

// What the menus show beside the settings: where sliders end, what the window knows.
struct MenuContext {
    bool sheet = false;         // several models are shown
    Bounds bounds;              // the first model's box (empty: no model)
    FogDistances fog;           // the fog defaults for the camera shown (fog_settings.h)
    float focalDistance = 1.0f; // |focal point - eye| of the camera shown: the stereo ranges
    bool fileFog = false;       // the first model has a VRML Fog
    MouseMap mouse = MouseMap::Modern;
    std::string directory = ".";     // where File > open starts
    std::vector<std::string> recent; // File > recent, newest first
};

struct MenuItemRect {
    std::string label;
    glm::vec2 min{0.0f};
    glm::vec2 max{0.0f};
};

// The File > open window: a list of one directory's folders and the files of one kind.
enum class BrowserPurpose : std::uint8_t { Model, TextureImage };
struct FileBrowserState {
    bool open = false;
    BrowserPurpose purpose = BrowserPurpose::Model;
    std::string directory;            // shown; empty: MenuContext::directory on opening
    std::vector<std::string> folders; // names, sorted, ".." first
    std::vector<std::string> files;   // names with the purpose's extensions, sorted
    std::string listed;               // the directory the lists are of
    std::string error;                // why it could not be listed
    bool addAsTile = false;           // models: add beside the open ones (Shift on a drop)
};

struct MenuBarState {
    bool keysOpen = false;  // Help > Keys (also F1 / H)
    bool aboutOpen = false; // Help > About
    FileBrowserState browser;
    std::vector<MenuItemRect> items;
};

// A file name the browser lists for `purpose`: models .stl .wrl .wrz .vrml (any case, also
// followed by .gz); images .png .jpg .jpeg .bmp .tga .gif .pnm .ppm .pgm.
bool browserListsFile(BrowserPurpose purpose, std::string_view name);

bool changesSettings(MenuCommand command);
bool menuActionAllowed(const ViewSettings& shown, const MenuAction& action, bool sheet);
void applyMenuAction(ViewSettings& settings, const MenuAction& action);

void viewMenuBar(const ViewSettings& shown, const MenuContext& context, MenuBarState& state,
                 std::vector<MenuAction>& actions);

// The rectangle of the item labelled `label` in the last frame; nullopt when it was not drawn.
std::optional<MenuItemRect> findMenuItem(const MenuBarState& state, const std::string& label);

} // namespace facet
