#include "frontends/window/view_window.h"

#include "formats/io/image_io.h"
#include "frontends/viewer/sheet.h"
#include "frontends/window/view_session.h"
#include "frontends/window/window_surface.h"
#include "frontends/window/window_ui.h"

#include <SDL2/SDL.h>
#include <algorithm>
#include <ostream>

namespace facet {

namespace {

struct LoopState {
    bool running = true;
    bool dirty = true;       // something changed: draw a frame
    bool present = false;    // the window lost its pixels (exposed): show the last frame again
    bool screenshot = false; // write the picture once the next frame is shown
    bool windowShot = false; // write the window as shown once the UI has settled
    int uiFrames = 0;        // UI frames still to build after input (kUiSettleFrames)
    int droppedFiles = 0;    // files of the current drop so far
};

MouseButtons buttonsOf(Uint32 state) {
    return MouseButtons{(state & SDL_BUTTON_LMASK) != 0, (state & SDL_BUTTON_MMASK) != 0,
                        (state & SDL_BUTTON_RMASK) != 0};
}

bool shiftHeld() {
    return (SDL_GetModState() & KMOD_SHIFT) != 0;
}

// `ui` null: --no-ui. Events go to ImGui first; what it wants does not reach the camera.
void handleEvent(const SDL_Event& e, ViewSession& session, LoopState& loop, WindowUi* ui,
                 std::ostream& out, std::ostream& err) {
    if (ui) {
        uiEvent(*ui, e);
        loop.uiFrames = kUiSettleFrames;
    }
    const bool uiMouse = ui && uiWantsMouse(*ui);
    const bool uiKeys = ui && uiWantsKeyboard(*ui);
    switch (e.type) {
    case SDL_QUIT:
        loop.running = false;
        break;
    case SDL_WINDOWEVENT:
        if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) loop.dirty = true;
        if (e.window.event == SDL_WINDOWEVENT_EXPOSED) loop.present = true;
        break;
    case SDL_KEYDOWN: {
        if (uiKeys) break;
        const char* name = SDL_GetKeyName(e.key.keysym.sym);
        if (viewKeySession(session, name, (e.key.keysym.mod & KMOD_SHIFT) != 0,
                           e.key.repeat != 0)) {
            loop.dirty = true;
        } else if (std::optional<KeyAction> action = keyAction(name)) {
            if (action->kind == KeyAction::Kind::Quit) {
                loop.running = false;
            } else if (action->kind == KeyAction::Kind::Screenshot) {
                loop.screenshot = true;
                loop.dirty = true;
            } else if (action->kind == KeyAction::Kind::WindowScreenshot) {
                loop.windowShot = true;
            } else if (action->kind == KeyAction::Kind::Help) {
                if (ui) ui->menus.keysOpen = !ui->menus.keysOpen;
            } else if (action->kind == KeyAction::Kind::PrintCommand) {
                printRenderCommand(session, out, err);
            } else {
                keySession(session, *action);
                loop.dirty = true;
            }
        }
        break;
    }
    case SDL_MOUSEBUTTONDOWN:
        if (!uiMouse && e.button.button == SDL_BUTTON_LEFT && e.button.clicks == 2 &&
            pickSession(session, {e.button.x, e.button.y}))
            loop.dirty = true;
        break;
    case SDL_MOUSEMOTION: {
        const std::string before = session.tiled ? statusText(session) : std::string();
        session.cursor = {e.motion.x, e.motion.y};
        const CameraMotion motion =
            dragMotion(session.request.mouse, buttonsOf(e.motion.state), shiftHeld());
        if (motion != CameraMotion::None && !uiMouse) {
            dragSession(session, motion, glm::vec2(float(e.motion.xrel), float(e.motion.yrel)));
            loop.dirty = true;
        } else if (session.tiled && statusText(session) != before) {
            loop.dirty = true; // the status line names the model under the cursor
        }
        break;
    }
    case SDL_MOUSEWHEEL: {
        if (uiMouse) break;
        float notches = e.wheel.preciseY;
        if (e.wheel.direction == SDL_MOUSEWHEEL_FLIPPED) notches = -notches;
        int x = 0, y = 0;
        SDL_GetMouseState(&x, &y);
        wheelSession(session, notches, {x, y});
        loop.dirty = true;
        break;
    }
    case SDL_DROPBEGIN:
        loop.droppedFiles = 0;
        break;
    case SDL_DROPFILE: {
        const std::string path = e.drop.file;
        SDL_free(e.drop.file);
        openModels(session, {path}, loop.droppedFiles == 0 && !shiftHeld(), err);
        ++loop.droppedFiles;
        loop.dirty = true;
        break;
    }
    case SDL_DROPCOMPLETE:
        loop.droppedFiles = 0;
        break;
    default:
        break;
    }
}

std::string windowTitle(const ViewRequest& request) {
    std::string title = "facet view";
    for (std::size_t i = 0; i < request.start.models.size() && i < 4; ++i)
        title += (i ? ", " : ": ") + captionName(request.start.models[i]);
    if (request.start.models.size() > 4) title += ", ...";
    return title;
}

bool writeScreenshot(const Framebuffer& fb, const std::string& path, std::ostream& out,
                     std::ostream& err) {
    try {
        Image image;
        image.width = fb.width;
        image.height = fb.height;
        image.rgba = topDownRgba(fb);
        writePng(path, image);
    } catch (const std::exception& e) {
        err << e.what() << "\n";
        return false;
    }
    out << "wrote " << path << " (" << fb.width << "x" << fb.height << ")" << std::endl;
    return true;
}

// The window screenshot's file: the screenshot's with "-window" before ".png".
std::string windowShotPath(const std::string& path) {
    const std::string png = ".png";
    if (path.size() > png.size() && path.compare(path.size() - png.size(), png.size(), png) == 0)
        return path.substr(0, path.size() - png.size()) + "-window" + png;
    return path + "-window.png";
}

void applyMenu(const MenuAction& action, ViewSession& session, LoopState& loop) {
    switch (action.command) {
    case MenuCommand::Screenshot:
        loop.screenshot = true;
        break;
    case MenuCommand::WindowScreenshot:
        loop.windowShot = true; // once the menu has closed
        break;
    case MenuCommand::Quit:
        loop.running = false;
        break;
    default:
        menuSession(session, action);
        loop.dirty = true;
        break;
    }
}

} // namespace

int runView(const ViewRequest& request, std::ostream& out, std::ostream& err) {
    ViewSession session = makeViewSession(request);
    openModels(session, request.start.models, true, err);
    const bool anyFailed = std::any_of(session.models.begin(), session.models.end(),
                                       [](const auto& m) { return !m->scene; });
    std::string error;
    std::optional<AppWindow> window =
        openWindow(windowTitle(request), request.start.width, request.start.height, error);
    if (!window) {
        err << "facet view: error: cannot open a window: " << error << "\n";
        return 1;
    }
    Renderer renderer(request.start.threads);
    WindowUi uiState;
    WindowUi* ui = nullptr;
    if (request.ui) {
        openWindowUi(uiState, window->window);
        ui = &uiState;
    }
    std::vector<std::uint8_t> pixels;
    LoopState loop;
    loop.screenshot = !request.screenshot.empty();
    const bool exitAfterScreenshot = request.exitAfterScreenshot;
    const std::string screenshotPath =
        request.screenshot.empty() ? std::string(kDefaultScreenshot) : request.screenshot;
    int code = anyFailed ? 1 : 0;
    while (loop.running) {
        if (loop.dirty || loop.uiFrames > 0 || loop.windowShot) {
            loop.present = false; // this frame is shown anyway
            const glm::ivec2 size = windowSize(*window);
            if (ui) {
                loop.uiFrames = std::max(0, loop.uiFrames - 1);
                for (const MenuAction& action :
                     buildUiFrame(*ui, shownSettings(session), session.tiled, size.x, size.y))
                    applyMenu(action, session, loop);
            }
            if (loop.dirty || size.x != session.layout.width || size.y != session.layout.height) {
                loop.dirty = false;
                drawSession(session, renderer, size.x, size.y);
            }
            composeWindow(session);
            if (ui) drawUiFrame(*ui, renderer, session.window);
            pixels = topDownRgba(session.window);
            // The surface goes away when the window is resized meanwhile: draw again at the
            // new size (only then, so a failing surface cannot spin the loop).
            if (!presentFrame(*window, pixels, session.layout.width, session.layout.height, error))
                loop.dirty = windowSize(*window) != size;
            if (loop.screenshot && !loop.dirty) {
                loop.screenshot = false;
                if (!writeScreenshot(session.picture, screenshotPath, out, err)) code = 1;
                if (exitAfterScreenshot) break;
            }
            if (loop.windowShot && !loop.dirty && loop.uiFrames == 0) {
                loop.windowShot = false;
                if (!writeScreenshot(session.window, windowShotPath(screenshotPath), out, err))
                    code = 1;
            }
            if (!loop.running) break;
            continue; // presentFrame's failure or nothing: check the queue before sleeping
        }
        if (loop.present) {
            loop.present = false;
            const glm::ivec2 size = windowSize(*window);
            if (size.x != session.layout.width || size.y != session.layout.height)
                loop.dirty = true;
            else
                presentFrame(*window, pixels, size.x, size.y, error);
            continue;
        }
        SDL_Event event;
        if (!SDL_WaitEvent(&event)) {
            err << "facet view: error: " << SDL_GetError() << "\n";
            code = 1;
            break;
        }
        do handleEvent(event, session, loop, ui, out, err);
        while (loop.running && SDL_PollEvent(&event));
    }
    if (ui) closeWindowUi(*ui);
    closeWindow(*window);
    return code;
}

} // namespace facet
