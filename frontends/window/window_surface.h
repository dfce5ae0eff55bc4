// frontends/window/window_surface.h: the SDL window of `facet view` and showing a finished
// frame in it; SDL does nothing else with the pixels.
//
// Contract
// - openWindow(): SDL's video subsystem initialised and a resizable window of width x height
//   opened (titled `title`), with file drops enabled; nullopt and SDL's message in `error` when
//   there is no display. closeWindow() destroys it and quits SDL.
// - windowSize(): the size of the window's surface in pixels (what a frame must fill).
// - presentFrame(): the framebuffer's colour (GL rows, row 0 at the bottom, R, G, B, A bytes,
//   as frontends/window/view_session.h composeWindow() makes it) copied to the window surface
//   row by row, flipped to SDL's top-down rows and converted to its format by SDL's blitter,
//   without blending, and shown (SDL_UpdateWindowSurface; no GPU, no SDL renderer). No copy of
//   the frame is made and nothing is allocated but SDL's surface header. A size that is not
//   the surface's is drawn at the top left, clipped. Returns false with SDL's message
//   when the surface is gone (then the caller redraws at the new size).
// - Not thread-safe: SDL video calls belong to the thread that opened the window.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

struct SDL_Window;

namespace facet {

struct Framebuffer;

struct AppWindow {
    SDL_Window* window = nullptr;
};

std::optional<AppWindow> openWindow(const std::string& title, int width, int height,
                                    std::string& error);
void closeWindow(AppWindow& window);
glm::ivec2 windowSize(const AppWindow& window);
bool presentFrame(AppWindow& window, const Framebuffer& frame, std::string& error);

} // namespace facet
