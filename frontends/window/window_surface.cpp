#include "frontends/window/window_surface.h"

#include <SDL2/SDL.h>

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

bool presentFrame(AppWindow& window, const std::vector<std::uint8_t>& rgba, int width, int height,
                  std::string& error) {
    SDL_Surface* target = SDL_GetWindowSurface(window.window);
    if (!target) {
        error = SDL_GetError();
        return false;
    }
    // SDL only reads this memory: the const_cast is its API's.
    SDL_Surface* frame =
        SDL_CreateRGBSurfaceWithFormatFrom(const_cast<std::uint8_t*>(rgba.data()), width, height,
                                           32, width * 4, SDL_PIXELFORMAT_RGBA32);
    if (!frame) {
        error = SDL_GetError();
        return false;
    }
    SDL_SetSurfaceBlendMode(frame, SDL_BLENDMODE_NONE); // a copy, whatever the alpha
    const bool ok = SDL_BlitSurface(frame, nullptr, target, nullptr) == 0 &&
                    SDL_UpdateWindowSurface(window.window) == 0;
    if (!ok) error = SDL_GetError();
    SDL_FreeSurface(frame);
    return ok;
}

} // namespace facet
