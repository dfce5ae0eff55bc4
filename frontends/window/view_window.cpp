#include "frontends/window/view_window.h"

#include "frontends/viewer/frame_detail.h"
#include "frontends/viewer/framebuffer_image.h"
#include "frontends/viewer/load_progress.h"
#include "frontends/viewer/recent_files.h"
#include "frontends/viewer/sheet.h"
#include "frontends/window/frame_stats.h"
#include "frontends/window/frame_worker.h"
#include "frontends/window/model_loader.h"
#include "frontends/window/view_measure.h"
#include "frontends/window/view_script_player.h"
#include "frontends/window/view_session.h"
#include "frontends/window/window_surface.h"
#include "frontends/window/window_ui.h"

#include <SDL2/SDL.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>

namespace facet {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kWatchMilliseconds = 250; // --watch: how often the files are looked at

// Files for the loader: dropped on the window or chosen in File > open (replace: instead of
// the models shown), or read again (reload: File > reload, --watch).
struct PendingOpen {
    std::string path;
    bool replace = false;
    bool reload = false;
};

struct LoopState {
    bool running = true;
    bool dirty = true;       // something changed: draw a frame
    bool present = false;    // the window lost its pixels (exposed): show the last frame again
    bool screenshot = false; // write the picture once the next frame is shown
    bool windowShot = false; // write the window as shown once the UI has settled
    int uiFrames = 0;        // UI frames still to build after input (kUiSettleFrames)
    int droppedFiles = 0;    // files of the current drop so far
    MeasureClick click;      // measure mode: the left press that may be a click
    std::vector<PendingOpen> opens;
    // The frames drawn on the render thread (frontends/window/frame_worker.h).
    bool compose = false;        // a frame was taken, or the progress bar moved: show the window
    std::uint64_t submitted = 0; // serial of the last frame job
    std::uint64_t shown = 0;     // serial of the frame in the session (0: none yet)
    bool submittedCoarse = false;
    bool shownCoarse = false;
    glm::ivec2 submittedSize{0, 0};
    double lastExactMilliseconds = 0.0; // frontends/viewer/frame_detail.h
    Clock::time_point lastMotion{};     // the last drag or wheel event
    Clock::time_point loadStart{};      // of the batch the progress bar shows
    bool firstBatch = true;             // the command line's files are not in yet
    Clock::time_point lastWatch{};      // --watch: the files were last looked at
    FrameStats stats;                   // --frame-stats
};

void noteMotion(LoopState& loop) {
    loop.lastMotion = Clock::now();
}

double millisecondsSince(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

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
        loop.compose = true; // the overlay and its hint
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
        if (at && !uiMouse && measureClick(session, *at, !shiftHeld(), out)) loop.compose = true;
        return at.has_value();
    }
    default:
        return false;
    }
}

// `ui` null: --no-ui. Events go to ImGui first; what it wants does not reach the camera.
void handleEvent(const SDL_Event& e, ViewSession& session, LoopState& loop, WindowUi* ui,
                 std::ostream& out, std::ostream& err) {
    // The render and loader threads' wake-up: the loop takes their results; nothing to handle
    // (and no UI frames to build for it).
    if (e.type >= SDL_USEREVENT) return;
    // The camera motion a mouse motion makes by the buttons held (the mouse map's).
    const CameraMotion motion =
        e.type == SDL_MOUSEMOTION
            ? dragMotion(session.request.mouse, buttonsOf(e.motion.state), shiftHeld())
            : CameraMotion::None;
    if (ui) {
        uiEvent(*ui, e);
        // A drag of the camera changes nothing in the menus: its frames build the UI when
        // they are shown; any other event gets the UI frames that let ImGui settle.
        if (motion == CameraMotion::None || uiWantsMouse(*ui)) loop.uiFrames = kUiSettleFrames;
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
            } else if (action->kind == KeyAction::Kind::Reload) {
                for (const auto& m : session.models) loop.opens.push_back({m->path, false, true});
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
        if (motion != CameraMotion::None && !uiMouse) {
            dragSession(session, motion, glm::vec2(float(e.motion.xrel), float(e.motion.yrel)));
            noteMotion(loop);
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
        noteMotion(loop);
        loop.dirty = true;
        break;
    }
    case SDL_DROPBEGIN:
        loop.droppedFiles = 0;
        break;
    case SDL_DROPFILE: {
        const std::string path = e.drop.file;
        SDL_free(e.drop.file);
        loop.opens.push_back(
            {path, loop.droppedFiles == 0 && !shiftHeld()}); // loaded in the background
        ++loop.droppedFiles;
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
        writePng(path, framebufferRows(fb));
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

void applyMenu(const MenuAction& action, ViewSession& session, LoopState& loop, std::ostream& out,
               std::ostream& err) {
    switch (action.command) {
    case MenuCommand::PrintCommand:
        printRenderCommand(session, out, err);
        break;
    case MenuCommand::Open: // in the background, as a drop
        loop.opens.push_back({action.path, action.choice == 0});
        break;
    case MenuCommand::Reload:
        for (const auto& m : session.models) loop.opens.push_back({m->path, false, true});
        break;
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

// The window's own work beside the events: frames on the render thread, files on the loader's.
struct Loop {
    const ViewRequest& request;
    AppWindow& window;
    WindowUi* ui;
    ViewSession& session;
    FrameWorker& worker;
    ModelLoader& loader;
    Renderer& uiRenderer; // the menus and the progress bar, on this thread
    LoopState state;
    ScriptPlayer* script; // --script; null: none
    std::string screenshotPath;
    int code = 0;
};

// The picture in the session is the latest state drawn exactly (what a screenshot may write).
bool showsCurrentState(const Loop& l) {
    return l.state.shown == l.state.submitted && !l.state.dirty && !l.loader.loading();
}

// --script, where the loop would sleep, once the exact frame of the current state is shown
// (every event handled, the files loaded): the barriers passed (screenshots written of what is
// shown) and the next line pushed, until an event is queued (true) or the script has ended or
// must wait for a frame (false: sleep; the render thread's wake-up comes back here).
bool scriptedEvent(SDL_Event& event, Loop& l, std::ostream& out, std::ostream& err);

// A frame job of the session's current state; coarse meshes while the camera moves and the
// exact frame is slow (frontends/viewer/frame_detail.h).
void submitFrame(Loop& l, glm::ivec2 size) {
    LoopState& loop = l.state;
    DetailInput in;
    in.sinceMotionMilliseconds = millisecondsSince(loop.lastMotion);
    in.coarseAvailable = std::any_of(l.session.models.begin(), l.session.models.end(),
                                     [](const auto& m) { return m->coarseScene != nullptr; });
    in.exactRequired = loop.screenshot || loop.windowShot;
    in.lastExactMilliseconds = loop.lastExactMilliseconds;
    const bool coarse = chooseDetail(in) == FrameDetail::Coarse;
    l.session.loading = l.loader.loading();
    l.worker.submit(
        FrameJob{frameSnapshot(l.session, coarse), size.x, size.y, ++loop.submitted, coarse});
    loop.submittedCoarse = coarse;
    loop.submittedSize = size;
    loop.dirty = false;
}

// The latest finished frame into the session (a frame of models replaced meanwhile is dropped:
// their own frame is on its way).
void takeFrame(Loop& l, std::ostream& err) {
    std::optional<FinishedFrame> frame = l.worker.takeFinished();
    if (!frame) return;
    if (!frame->error.empty()) {
        err << "facet view: error: " << frame->error << "\n";
    } else if (adoptFrame(l.session, frame->session)) {
        l.state.shown = frame->serial;
        l.state.stats.shown(
            std::chrono::duration<double, std::milli>(Clock::now().time_since_epoch()).count());
        l.state.shownCoarse = frame->coarse;
        l.state.compose = true;
        if (!frame->coarse) l.state.lastExactMilliseconds = frame->milliseconds;
    }
    l.worker.recycle(std::move(*frame));
}

// Files loaded in the background into the session, and drops handed to the loader.
void takeLoads(Loop& l, std::ostream& err) {
    LoopState& loop = l.state;
    for (PendingOpen& open : loop.opens) {
        if (!l.loader.loading()) loop.loadStart = Clock::now();
        l.loader.open({open.path}, open.replace, l.session.request.start, open.reload);
        loop.compose = true; // the progress bar
    }
    loop.opens.clear();
    while (std::optional<LoadedBatch> batch = l.loader.takeLoaded()) {
        err << batch->messages << std::flush;
        const bool failed = std::any_of(batch->models.begin(), batch->models.end(),
                                        [](const auto& m) { return !m->scene; });
        if (loop.firstBatch && failed) l.code = 1;
        loop.firstBatch = false;
        for (const auto& m : batch->models)
            if (m->scene && !batch->reload) rememberFile(l.session, m->path, err);
        if (batch->reload)
            reloadedModels(l.session, std::move(batch->models));
        else
            addModels(l.session, std::move(batch->models), batch->replace);
        loop.dirty = true;
    }
    attachCoarse(l.session, l.loader.takeCoarse());
}

// Menus, the window composed (picture, status line, progress bar, menus) and shown; the
// screenshots written once the shown picture is the exact current state. false: stop.
bool showWindow(Loop& l, std::ostream& out, std::ostream& err) {
    LoopState& loop = l.state;
    ViewSession& session = l.session;
    loop.compose = false;
    loop.present = false; // this frame is shown anyway
    const int width = session.layout.width, height = session.layout.height;
    if (l.ui) {
        loop.uiFrames = std::max(0, loop.uiFrames - 1);
        for (const MenuAction& action :
             buildUiFrame(*l.ui, shownSettings(session), menuContext(session), width, height))
            applyMenu(action, session, loop, out, err);
    }
    composeWindow(session);
    drawMeasure(session, l.uiRenderer);
    if (l.loader.loading())
        drawLoadProgress(l.uiRenderer, session.window, l.loader.progress(),
                         millisecondsSince(loop.loadStart) / 1000.0);
    if (l.ui) drawUiFrame(*l.ui, l.uiRenderer, session.window);
    std::string error;
    // The surface goes away when the window is resized meanwhile: a frame of the new size is
    // on its way (submitFrame), so a failing surface cannot spin the loop.
    presentFrame(l.window, session.window, error);
    const bool current = showsCurrentState(l);
    if (loop.screenshot && current && !loop.shownCoarse) {
        loop.screenshot = false;
        if (!writeScreenshot(session.picture, l.screenshotPath, out, err)) l.code = 1;
        if (l.request.exitAfterScreenshot) return false;
    }
    if (loop.windowShot && current && !loop.shownCoarse && loop.uiFrames == 0) {
        loop.windowShot = false;
        if (!writeScreenshot(session.window, windowShotPath(l.screenshotPath), out, err))
            l.code = 1;
    }
    return loop.running;
}

// How long the loop may sleep in SDL_WaitEventTimeout: -1 for ever (SDL_WaitEvent); 0 when
// there is something to do now.
int sleepMilliseconds(Loop& l) {
    LoopState& loop = l.state;
    int timeout = -1;
    if (loop.submittedCoarse && !loop.dirty) {
        // The motion stopped: the exact frame (frontends/viewer/frame_detail.h).
        const double since = millisecondsSince(loop.lastMotion);
        if (motionStopped(since)) {
            loop.dirty = true;
            return 0;
        }
        timeout = static_cast<int>(std::ceil(kMotionQuietMilliseconds - since));
    }
    if (l.loader.loading()) timeout = timeout < 0 ? 100 : std::min(timeout, 100);
    if (l.request.watch) {
        const int watch = static_cast<int>(
            std::ceil(std::max(0.0, kWatchMilliseconds - millisecondsSince(loop.lastWatch))));
        timeout = timeout < 0 ? watch : std::min(timeout, watch);
    }
    return timeout;
}

// --watch: the files changed on disk (and then still) queued to be read again.
void watchFiles(Loop& l, std::ostream& err) {
    LoopState& loop = l.state;
    if (!l.request.watch || millisecondsSince(loop.lastWatch) < kWatchMilliseconds) return;
    loop.lastWatch = Clock::now();
    if (l.loader.loading()) return; // look again once it is done
    for (const std::string& path : changedModelFiles(l.session)) {
        err << path << ": changed on disk, reading it again\n";
        loop.opens.push_back({path, false, true});
    }
}

bool scriptedEvent(SDL_Event& event, Loop& l, std::ostream& out, std::ostream& err) {
    ScriptPlayer& player = *l.script;
    while (!SDL_PollEvent(&event)) {
        // Every line waits for the exact frame of the state the lines before it made (the
        // files loaded included), so that a script does the same on any machine.
        if (!showsCurrentState(l) || l.state.shownCoarse || l.state.shown == 0 ||
            l.state.uiFrames > 0 || l.state.compose)
            return false;
        if (const ScriptEvent* barrier = scriptBarrier(player)) {
            if (barrier->kind == ScriptEvent::Kind::Screenshot &&
                !writeScreenshot(l.session.picture, barrier->text, out, err))
                l.code = 1;
            if (barrier->kind == ScriptEvent::Kind::WindowScreenshot &&
                !writeScreenshot(l.session.window, barrier->text, out, err))
                l.code = 1;
            passBarrier(player);
        } else if (feedScript(player, l.window.window) == ScriptStep::Done) {
            return false;
        }
    }
    return true;
}

int runLoop(const ViewRequest& request, AppWindow& window, WindowUi* ui, ScriptPlayer* script,
            std::ostream& out, std::ostream& err) {
    // The render and loader threads wake the loop with an event of their own.
    const Uint32 wakeEvent = SDL_RegisterEvents(1);
    auto wake = [wakeEvent] {
        SDL_Event e{};
        e.type = wakeEvent;
        SDL_PushEvent(&e);
    };
    ViewSession session = makeViewSession(request);
    session.recentFile = recentFilesPath();
    session.recent = readRecentFiles(session.recentFile);
    FrameWorker worker(request.start.threads, wake);
    ModelLoader loader(wake);
    Renderer uiRenderer(1);
    Loop l{request, window, ui, session, worker, loader, uiRenderer, {}, script, {}, 0};
    LoopState& loop = l.state;
    loop.screenshot = !request.screenshot.empty();
    l.screenshotPath =
        request.screenshot.empty() ? std::string(kDefaultScreenshot) : request.screenshot;
    loop.loadStart = loop.lastWatch = Clock::now();
    loader.open(request.start.models, true, request.start);
    while (loop.running) {
        takeFrame(l, err);
        // The input that came during the last frame first, so that the render thread has the
        // next frame's job while this one is shown (showing takes the X server's copy, a few
        // milliseconds under Xvfb: drawing and showing then overlap instead of taking turns).
        SDL_Event pending;
        while (loop.running && SDL_PollEvent(&pending))
            handleEvent(pending, session, loop, ui, out, err);
        if (!loop.running) break;
        watchFiles(l, err);
        takeLoads(l, err);
        const glm::ivec2 size = windowSize(window);
        if (size != loop.submittedSize) loop.dirty = true; // resized
        if (loop.dirty) submitFrame(l, size);
        if (loop.shown > 0 && (loop.compose || loop.uiFrames > 0 ||
                               (loop.windowShot && !loop.shownCoarse && showsCurrentState(l)))) {
            if (!showWindow(l, out, err)) break;
            continue; // check the queue before sleeping
        }
        if (loop.present) {
            loop.present = false;
            std::string error;
            if (loop.shown > 0) presentFrame(window, session.window, error);
            continue;
        }
        const int timeout = sleepMilliseconds(l);
        if (timeout == 0) continue;
        SDL_Event event;
        const bool scripted = script && scriptedEvent(event, l, out, err);
        if (!scripted &&
            (timeout < 0 ? !SDL_WaitEvent(&event) : !SDL_WaitEventTimeout(&event, timeout))) {
            if (timeout >= 0) {
                loop.compose = loader.loading(); // the progress bar's sweep
                continue;                        // (or --watch's time to look)
            }
            err << "facet view: error: " << SDL_GetError() << "\n";
            l.code = 1;
            break;
        }
        do handleEvent(event, session, loop, ui, out, err);
        while (loop.running && SDL_PollEvent(&event));
    }
    if (request.frameStats) err << "facet view: " << loop.stats.summary() << std::endl;
    return l.code;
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
    std::string error;
    std::optional<AppWindow> window =
        openWindow(windowTitle(request), request.start.width, request.start.height, error);
    if (!window) {
        err << "facet view: error: cannot open a window: " << error << "\n";
        return 1;
    }
    WindowUi uiState;
    WindowUi* ui = nullptr;
    if (request.ui) {
        openWindowUi(uiState, window->window);
        ui = &uiState;
    }
    // The render and loader threads are joined before the window (and SDL) go away.
    const int code = runLoop(request, *window, ui, player ? &*player : nullptr, out, err);
    if (ui) closeWindowUi(*ui);
    closeWindow(*window);
    return code;
}

} // namespace facet
