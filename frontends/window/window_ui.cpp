#include "frontends/window/window_ui.h"

#include <SDL2/SDL.h>
#include <backends/imgui_impl_sdl.h>
#include <cfloat>
#include <imgui.h>

namespace facet {

void openWindowUi(WindowUi& ui, SDL_Window* window) {
    ui.context = ImGui::CreateContext();
    ImGui::SetCurrentContext(ui.context);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    // No renderer back end: Facet's rasterizer draws the frame (frontends/viewer/ui_draw.h).
    ImGui_ImplSDL2_InitForSDLRenderer(window);
    uiFontTexture(*io.Fonts, ui.font);
}

void closeWindowUi(WindowUi& ui) {
    if (!ui.context) return;
    ImGui::SetCurrentContext(ui.context);
    ImGui_ImplSDL2_Shutdown();
    ImGui::DestroyContext(ui.context);
    ui.context = nullptr;
}

void uiEvent(WindowUi& ui, const SDL_Event& event) {
    ImGui::SetCurrentContext(ui.context);
    ImGui_ImplSDL2_ProcessEvent(&event);
    if (event.type == SDL_MOUSEMOTION) {
        ui.mouse = {event.motion.x, event.motion.y};
        ui.mouseInside = true;
    } else if (event.type == SDL_MOUSEBUTTONDOWN || event.type == SDL_MOUSEBUTTONUP) {
        ui.mouse = {event.button.x, event.button.y};
        ui.mouseInside = true;
    } else if (event.type == SDL_WINDOWEVENT && event.window.event == SDL_WINDOWEVENT_LEAVE) {
        ui.mouseInside = false;
    }
}

bool uiWantsMouse(const WindowUi& ui) {
    ImGui::SetCurrentContext(ui.context);
    return ImGui::GetIO().WantCaptureMouse;
}

bool uiWantsKeyboard(const WindowUi& ui) {
    ImGui::SetCurrentContext(ui.context);
    return ImGui::GetIO().WantCaptureKeyboard;
}

std::vector<MenuAction> buildUiFrame(WindowUi& ui, const ViewSettings& shown,
                                     const MenuContext& context, int width, int height) {
    ImGui::SetCurrentContext(ui.context);
    ImGui_ImplSDL2_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width), float(height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    std::vector<MenuAction> actions;
    // The cursor of the window's own events: the back end's query of the global pointer (X11:
    // cached by SDL until XInput2 reports raw motion) lags an event behind under Xvfb.
    io.MousePos =
        ui.mouseInside ? ImVec2(float(ui.mouse.x), float(ui.mouse.y)) : ImVec2(-FLT_MAX, -FLT_MAX);
    ImGui::NewFrame();
    viewMenuBar(shown, context, ui.menus, actions);
    ImGui::Render();
    return actions;
}

void drawUiFrame(WindowUi& ui, Renderer& renderer, Framebuffer& window) {
    ImGui::SetCurrentContext(ui.context);
    drawUi(renderer, window, *ImGui::GetDrawData(), ui.buffers);
    renderer.finish();
}

} // namespace facet
