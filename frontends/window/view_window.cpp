#include "frontends/window/view_window.h"

#include "formats/io/image_io.h"
#include "frontends/viewer/recent_files.h"
#include "frontends/viewer/sheet.h"
#include "frontends/window/view_measure.h"
#include "frontends/window/view_script_player.h"
#include "frontends/window/view_session.h"
#include "frontends/window/window_surface.h"
#include "frontends/window/window_ui.h"

#include <SDL2/SDL.h>
#include <algorithm>
#include <ostream>

namespace facet {

namespace {

constexpr Uint64 kWatchMilliseconds = 250; // --watch: how often the files are looked at

struct LoopState {
    bool running = true;
    bool dirty = true;       // something changed: draw a frame
    bool present = false;    // the window lost its pixels (exposed): show the last frame again
    bool screenshot = false; // write the picture once the next frame is shown
    bool windowShot = false; // write the window as shown once the UI has settled
    int uiFrames = 0;        // UI frames still to build after input (kUiSettleFrames)
    int droppedFiles = 0;    // files of the current drop so far
    MeasureClick click;      // measure mode: the left press that may be a click
};

MouseButtons buttonsOf(Uint32 state) {
    return MouseButtons{(state & SDL_BUTTON_LMASK) != 0, (state & SDL_BUTTON_MMASK) != 0,
                        (state & SDL_BUTTON_RMASK) != 0};
}

bool shiftHeld() {
    return (SDL_GetModState() & KMOD_SHIFT) != 0;
}

// Measure mode (frontends/window/view_measure.h): M toggles it; Escape while measuring leaves
// it instead of quitting; a left click measures, and a left press no longer starts the
// double-click re-centring (drags still move the camera). True: the event was the mode's.
bool measureEvent(const SDL_Event& e, ViewSession& session, LoopState& loop, bool uiMouse,
                  bool uiKeys, std::ostream& out) {
    switch (e.type) {
    case SDL_KEYDOWN: {
        if (uiKeys) return false;
        const std::string_view name = SDL_GetKeyName(e.key.keysym.sym);
        if (name != kMeasureKey && !(name == "Escape" && session.measuring)) return false;
        setMeasureMode(session, name == kMeasureKey && !session.measuring);
        loop.dirty = true;
        return true;
    }
    case SDL_MOUSEBUTTONDOWN:
        if (!session.measuring || uiMouse || e.button.button != SDL_BUTTON_LEFT) return false;
        measurePress(loop.click, {e.button.x, e.button.y});
        return true;
    case SDL_MOUSEMOTION:
        measureMotion(loop.click, {e.motion.x, e.motion.y});
        return false;
    case SDL_MOUSEBUTTONUP: {
        if (e.button.button != SDL_BUTTON_LEFT) return false;
        const std::optional<glm::ivec2> at = measureRelease(loop.click, {e.button.x, e.button.y});
        if (at && !uiMouse && measureClick(session, *at, !shiftHeld(), out)) loop.dirty = true;
        return at.has_value();
    }
    default:
        return false;
    }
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
    if (measureEvent(e, session, loop, uiMouse, uiKeys, out)) return;
    switch (e.type) {
    case SDL_QUIT:
        loop.running = false;
        break;
    case SDL_WINDOWEVENT:
        if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) loop.dirty = true;
        if (e.window.event == SDL_WINDOWEVENT_EXPOSED) loop.present = true;
        break;
    case SDL_KEYDOWN:
        if (uiKeys) break;
        if (std::optional<KeyAction> action = keyAction(SDL_GetKeyName(e.key.keysym.sym))) {
            if (action->kind == KeyAction::Kind::Quit) {
                loop.running = false;
            } else if (action->kind == KeyAction::Kind::Screenshot) {
                loop.screenshot = true;
                loop.dirty = true;
            } else if (action->kind == KeyAction::Kind::WindowScreenshot) {
                loop.windowShot = true;
            } else if (action->kind == KeyAction::Kind::Help) {
                if (ui) ui->menus.keysOpen = !ui->menus.keysOpen;
            } else {
                keySession(session, *action);
                loop.dirty = true;
            }
        }
        break;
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
        wheelSession(session, notches, {e.wheel.mouseX, e.wheel.mouseY}); // the cursor then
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

void applyMenu(const MenuAction& action, ViewSession& session, LoopState& loop, std::ostream& err) {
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
        menuSession(session, action, err);
        loop.dirty = true;
        break;
    }
}

// The next event to handle: a queued one, else (--script) the script's next lines pushed
// until one is queued; false at a barrier, at the script's end or without a script.
bool nextEvent(SDL_Event& event, ScriptPlayer* player, SDL_Window* window) {
    while (!SDL_PollEvent(&event))
        if (!player || feedScript(*player, window) != ScriptStep::Pushed) return false;
    return true;
}

// --script, where the loop would sleep (every event handled, its frame shown): the barriers
// passed (screenshots written of what is shown) and the next lines pushed, until an event is
// queued (true) or the script has ended (false: sleep).
bool scriptedEvent(SDL_Event& event, ScriptPlayer& player, SDL_Window* window,
                   const ViewSession& session, std::ostream& out, std::ostream& err, int& code) {
    while (!SDL_PollEvent(&event)) {
        if (const ScriptEvent* barrier = scriptBarrier(player)) {
            if (barrier->kind == ScriptEvent::Kind::Screenshot &&
                !writeScreenshot(session.picture, barrier->text, out, err))
                code = 1;
            if (barrier->kind == ScriptEvent::Kind::WindowScreenshot &&
                !writeScreenshot(session.window, barrier->text, out, err))
                code = 1;
            passBarrier(player);
        } else if (feedScript(player, window) == ScriptStep::Done) {
            return false;
        }
    }
    return true;
}

} // namespace

int runView(const ViewRequest& request, std::ostream& out, std::ostream& err) {
    std::optional<ScriptPlayer> player;
    if (!request.script.empty()) {
        std::string problem;
        std::optional<ViewScript> script = readViewScript(request.script, problem);
        if (!script) {
            err << "--script: " << problem << "\n";
            return 2;
        }
        player = ScriptPlayer{std::move(*script)};
    }
    ViewSession session = makeViewSession(request);
    session.recentFile = recentFilesPath();
    session.recent = readRecentFiles(session.recentFile);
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
    Uint64 lastWatch = SDL_GetTicks64();
    while (loop.running) {
        if (loop.dirty || loop.uiFrames > 0 || loop.windowShot) {
            loop.present = false; // this frame is shown anyway
            const glm::ivec2 size = windowSize(*window);
            if (ui) {
                loop.uiFrames = std::max(0, loop.uiFrames - 1);
                for (const MenuAction& action : buildUiFrame(*ui, shownSettings(session),
                                                             menuContext(session), size.x, size.y))
                    applyMenu(action, session, loop, err);
            }
            if (loop.dirty || size.x != session.layout.width || size.y != session.layout.height) {
                loop.dirty = false;
                drawSession(session, renderer, size.x, size.y);
            }
            composeWindow(session);
            drawMeasure(session, renderer);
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
        const bool scripted =
            player && scriptedEvent(event, *player, window->window, session, out, err, code);
        if (!scripted && request.watch) {
            // Wake at least every kWatchMilliseconds to look at the files.
            const Uint64 now = SDL_GetTicks64();
            if (now - lastWatch >= kWatchMilliseconds) {
                lastWatch = now;
                if (reloadChangedModels(session, err)) loop.dirty = true;
                continue;
            }
            if (!SDL_WaitEventTimeout(&event, int(kWatchMilliseconds - (now - lastWatch))))
                continue; // the time is up (SDL 2 reports errors the same way)
        } else if (!scripted && !SDL_WaitEvent(&event)) {
            err << "facet view: error: " << SDL_GetError() << "\n";
            code = 1;
            break;
        }
        ScriptPlayer* script = player ? &*player : nullptr;
        do handleEvent(event, session, loop, ui, out, err);
        while (loop.running && nextEvent(event, script, window->window));
    }
    if (ui) closeWindowUi(*ui);
    closeWindow(*window);
    return code;
}

} // namespace facet
