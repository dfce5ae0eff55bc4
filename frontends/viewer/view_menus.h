// frontends/viewer/view_menus.h: the menu bar of `facet view` (Dear ImGui widgets, drawn by
// frontends/viewer/ui_draw.h) and what each item does to the shared ViewSettings. No SDL: the
// window feeds ImGui its input and draws the frame; tests build frames headlessly.
//
// Contract
// - viewMenuBar() builds, inside an ImGui frame (between NewFrame and Render), the main menu bar
//   File, View, Display, Section, Environment, Stereo, Help, with a check mark on every item
//   that `shown` (the settings on screen) already has, plus the Help windows that are open
//   (MenuBarState). Each item clicked this frame appends one MenuAction; nothing else changes
//   (Help > Keys / About only open their window, in `state`).
// - MenuAction.choice, by command:
//     View: the ViewName (as an int); Reset, Screenshot, WindowScreenshot, Quit: unused;
//     Orthographic, CutCap, Grid: 0 off, 1 on; DisplayStyle: the DisplayStyle;
//     Material: -1 "default" (GL's default material), else the index in materialPresets();
//     Shading: the ShadeModel; Cut: 0 no cut, else the CutPlaneKind XY / XZ / YZ;
//     Fog: 0 off (as without --fog), else 1 + the FogMode; Stereo: the StereoMode; Pop: the
//     StereoPop.
// - applyMenuAction() makes the ViewSettings change of a settings command (changesSettings()),
//   the change the equal `facet render` option makes, so that the same settings give the same
//   pixels: --camera-orthographic, --mode, --material NAME (it overrides the file's materials),
//   --shading, --cut xy|xz|yz (the only plane; no cut clears them), --cut-cap, --fog KIND (its
//   start / end / density kept), --grid, --stereo anaglyph / side-by-side (off: no --stereo),
//   --pop in|out. View, Reset, Screenshot, WindowScreenshot and Quit are the caller's (camera
//   and window), applyMenuAction() leaves the settings alone for them.
// - menuActionAllowed(): false for a choice `facet render` refuses with the settings shown:
//   stereo (anaglyph, side by side) with the orthographic projection or on a sheet of several
//   models, the orthographic projection with stereo on. viewMenuBar() shows such items
//   disabled (`sheet`: several models are shown); callers skip actions it refuses.
// - MenuBarState.items: the rectangle (ImGui's display coordinates: pixels, y down) of every
//   menu and item drawn in the last viewMenuBar() call, by label, so that tests and scripts can
//   click them.
// - Not thread-safe: ImGui's current context.
#pragma once

#include "frontends/viewer/view_settings.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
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
};

struct MenuAction {
    MenuCommand command = MenuCommand::Reset;
    int choice = 0; // see the contract
    bool operator==(const MenuAction&) const = default;
};

struct MenuItemRect {
    std::string label;
    glm::vec2 min{0.0f};
    glm::vec2 max{0.0f};
};

struct MenuBarState {
    bool keysOpen = false;  // Help > Keys (also F1 / H)
    bool aboutOpen = false; // Help > About
    std::vector<MenuItemRect> items;
};

bool changesSettings(MenuCommand command);
bool menuActionAllowed(const ViewSettings& shown, const MenuAction& action, bool sheet);
void applyMenuAction(ViewSettings& settings, const MenuAction& action);

void viewMenuBar(const ViewSettings& shown, bool sheet, MenuBarState& state,
                 std::vector<MenuAction>& actions);

// The rectangle of the item labelled `label` in the last frame; nullopt when it was not drawn.
std::optional<MenuItemRect> findMenuItem(const MenuBarState& state, const std::string& label);

} // namespace facet
