#include "frontends/window/window_surface.h"

#include "raster/framebuffer.h"

#include <SDL2/SDL.h>
#include <algorithm>

namespace facet {

std::optional<AppWindow> openWindow(const std::string& title, int width, int height,
                                    std::string& error) {
    if (SDL_Init(SDL_INIT_VIDEO) != 0) {
        error = SDL_GetError();
        return std::nullopt;
    }
    AppWindow window;
    window.window =
        SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, width,
                         height, SDL_WINDOW_RESIZABLE | SDL_WINDOW_SHOWN);
    if (!window.window) {
        error = SDL_GetError();
        SDL_Quit();
        return std::nullopt;
    }
    SDL_EventState(SDL_DROPFILE, SDL_ENABLE);
    return window;
}

void closeWindow(AppWindow& window) {
    if (window.window) SDL_DestroyWindow(window.window);
    window.window = nullptr;
    SDL_Quit();
}

glm::ivec2 windowSize(const AppWindow& window) {
    SDL_Surface* surface = SDL_GetWindowSurface(window.window);
    if (surface) return {surface->w, surface->h};
    int w = 1, h = 1;
    SDL_GetWindowSize(window.window, &w, &h);
    return {w, h};
}

bool presentFrame(AppWindow& window, const Framebuffer& frame, std::string& error) {
    SDL_Surface* target = SDL_GetWindowSurface(window.window);
    if (!target) {
        error = SDL_GetError();
        return false;
    }
    // The framebuffer's own memory (packed R, G, B, A bytes; SDL only reads it: the const_cast
    // is its API's).
    SDL_Surface* source = SDL_CreateRGBSurfaceWithFormatFrom(
        const_cast<std::uint32_t*>(frame.color.data()), frame.width, frame.height, 32,
        frame.width * 4, SDL_PIXELFORMAT_RGBA32);
    if (!source) {
        error = SDL_GetError();
        return false;
    }
    SDL_SetSurfaceBlendMode(source, SDL_BLENDMODE_NONE); // a copy, whatever the alpha
    bool ok = true;
    const int rows = std::min(frame.height, target->h);
    for (int y = 0; y < rows && ok; ++y) {
        SDL_Rect from{0, frame.height - 1 - y, frame.width, 1}; // GL row, bottom up
        SDL_Rect to{0, y, frame.width, 1};
        ok = SDL_BlitSurface(source, &from, target, &to) == 0;
    }
    ok = ok && SDL_UpdateWindowSurface(window.window) == 0;
    if (!ok) error = SDL_GetError();
    SDL_FreeSurface(source);
    return ok;
}

} // namespace facet
