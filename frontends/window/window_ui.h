// frontends/window/window_ui.h: Dear ImGui in `facet view`'s window: its input from SDL through
// ImGui's SDL2 platform back end (imgui_impl_sdl, in libimgui-dev), the menu bar of
// frontends/viewer/view_menus.h, and the frame drawn by Facet's rasterizer
// (frontends/viewer/ui_draw.h; there is no ImGui renderer back end).
//
// Contract
// - openWindowUi(): an ImGui context of its own (no imgui.ini, no log file), the SDL2 platform
//   back end on `window`, and the font atlas made a facet::Texture. closeWindowUi() undoes it.
//   One WindowUi per window; it must not move while open (the atlas's TexID is its address).
// - uiEvent(): every SDL event goes to ImGui first (ImGui_ImplSDL2_ProcessEvent); then
//   uiWantsMouse() / uiWantsKeyboard() (io.WantCaptureMouse / WantCaptureKeyboard of the last
//   frame) say whether the event is ImGui's and must not reach the camera. The cursor ImGui
//   sees is the one of the last mouse event (none after the cursor left the window), not the
//   back end's query of the pointer, so that a frame sees the events before it.
// - buildUiFrame(): one ImGui frame at width x height window pixels (framebuffer scale 1: the
//   window surface is in those pixels) with the menu bar against `shown` (MenuContext: what else
//   the menus show); the items clicked. drawUiFrame() draws that frame's draw data into `window`
//   (over what it holds).
// - kUiSettleFrames: frames to build after an input event, so that ImGui's state (a menu opened
//   by a click appears one frame later, auto-sized windows one more) is on screen before the
//   event loop sleeps again.
// - Not thread-safe: the thread of the window (SDL video and ImGui's current context).
#pragma once

#include "frontends/viewer/ui_draw.h"
#include "frontends/viewer/view_menus.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

#include <glm/glm.hpp>
#include <vector>

struct ImGuiContext;
struct SDL_Window;
union SDL_Event;

namespace facet {

inline constexpr int kUiSettleFrames = 3;

struct WindowUi {
    ImGuiContext* context = nullptr;
    UiFontTexture font;
    UiDrawBuffers buffers;
    MenuBarState menus;
    glm::ivec2 mouse{0, 0};   // the cursor of the last mouse event, window pixels
    bool mouseInside = false; // since then the cursor has not left the window
};

void openWindowUi(WindowUi& ui, SDL_Window* window);
void closeWindowUi(WindowUi& ui);

void uiEvent(WindowUi& ui, const SDL_Event& event);
bool uiWantsMouse(const WindowUi& ui);
bool uiWantsKeyboard(const WindowUi& ui);

std::vector<MenuAction> buildUiFrame(WindowUi& ui, const ViewSettings& shown,
                                     const MenuContext& context, int width, int height);
void drawUiFrame(WindowUi& ui, Renderer& renderer, Framebuffer& window);

} // namespace facet
