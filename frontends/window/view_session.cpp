#include "frontends/window/view_session.h"

#include "formats/texture_file.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/progress.h"
#include "frontends/cli/render_command.h"
#include "frontends/cli/texture_options.h"
#include "frontends/viewer/caption.h"
#include "frontends/viewer/recent_files.h"
#include "frontends/viewer/sheet.h"
#include "frontends/viewer/tiling.h"
#include "frontends/window/view_window.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <ostream>

namespace facet {

namespace {

// The settings a model starts from: a sheet's cells all see the same standard view.
ViewSettings startSettings(const ViewSession& session) {
    return session.tiled ? sheetCellSettings(session.request.start.view)
                         : session.request.start.view;
}

void restartControllers(ViewSession& session) {
    const ViewSettings start = startSettings(session);
    for (auto& model : session.models) {
        model->controller = makeViewController(start, model->resources->bounds);
        model->lastCamera.reset();
    }
}

bool wantsTiles(const ViewSession& session) {
    return session.models.size() > 1 || session.request.start.tile.has_value();
}

TileGrid sheetGrid(const ViewSession& session, int width, int height) {
    const int count = static_cast<int>(session.models.size());
    const std::optional<TileChoice>& tile = session.request.start.tile;
    if (tile && !tile->automatic && tile->grid.columns * tile->grid.rows >= count &&
        tile->grid.columns <= width && tile->grid.rows <= height)
        return tile->grid;
    return autoTileGrid(count, width, height).value_or(TileGrid{1, 1});
}

// The camera a moved model is drawn from; nullopt in the start state.
std::optional<Camera> movedCamera(const ViewModel& model) {
    if (!model.controller.camera) return std::nullopt;
    return drawCamera(model.controller, *model.controller.camera);
}

Camera currentCamera(const ViewModel& model) {
    return model.controller.camera ? *model.controller.camera : *model.lastCamera;
}

void drawStatus(ViewSession& session, Renderer& renderer) {
    const WindowLayout& layout = session.layout;
    if (layout.statusHeight == 0) return;
    if (session.status.width != layout.width || session.status.height != layout.statusHeight)
        session.status.resize(layout.width, layout.statusHeight);
    renderer.clear(session.status, kClearColor | kClearDepth, glm::vec4(kStatusBackground, 1.0f),
                   1.0f);
    const int s = layout.statusScale;
    TextMesh mesh;
    appendText(mesh, fitText(statusText(session), layout.width / s - 2 * kTextMarginUnits),
               kTextMarginUnits * s, layout.statusHeight - kTextMarginUnits * s, s);
    drawText(renderer, session.status, mesh, contrastingColor(kStatusBackground));
    renderer.finish();
}

std::string formatNumber(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", static_cast<double>(v));
    return text;
}

} // namespace

WindowLayout windowLayout(int width, int height, bool statusLine) {
    WindowLayout layout;
    layout.width = std::max(1, width);
    layout.height = std::max(1, height);
    layout.statusScale = std::max(1, layout.height / 300);
    const int strip = kCaptionUnits * layout.statusScale;
    layout.statusHeight = statusLine && layout.height > 2 * strip ? strip : 0;
    layout.pictureHeight = layout.height - layout.statusHeight;
    return layout;
}

ViewSession makeViewSession(const ViewRequest& request) {
    ViewSession session;
    session.request = request;
    return session;
}

std::unique_ptr<ViewModel> loadViewModel(const std::string& path, const RenderRequest& start,
                                         std::ostream& err) {
    auto model = std::make_unique<ViewModel>();
    model->path = path;
    model->loaded = fileStamp(path);
    ProgressLine progress;
    progress.show("loading " + path + " ...", true);
    std::optional<Scene> loaded = loadRenderModel(path, start, progress, err, model->error);
    if (!loaded) return model;
    const Scene& scene = *loaded;
    printWarnings(scene.warnings, start.verbose, err);
    printEmptySceneWarning(scene, path, err);
    printLightingNotes(scene, path, err);
    FrameResources& resources = *model->resources;
    resources = prepareFrameResources(scene);
    const ViewSettings& view = start.view;
    if (view.viewpoint && !findViewpoint(scene, *view.viewpoint))
        err << path << ": warning: --viewpoint " << *view.viewpoint
            << ": no such viewpoint; the camera is fitted\n";
    const float aspect = float(start.width) / float(std::max(1, start.height));
    if (std::optional<std::string> warning =
            chooseViewpoint(scene, resources.bounds, view, aspect).warning)
        err << path << ": warning: " << *warning << "\n";
    if (!prepareTextureImage(scene, start.view, resources, err)) {
        model->error = path + ": error: the --texture image cannot be read";
        return model;
    }
    model->triangles = loaded->triangleCount();
    model->scene = std::make_shared<const Scene>(std::move(*loaded));
    return model;
}

void addModels(ViewSession& session, std::vector<std::unique_ptr<ViewModel>> models, bool replace) {
    if (replace) session.models.clear();
    for (auto& model : models) session.models.push_back(std::move(model));
    session.tiled = wantsTiles(session);
    restartControllers(session);
}

void rememberFile(ViewSession& session, const std::string& path, std::ostream& err) {
    addRecentFile(session.recent, path);
    std::string error;
    if (!writeRecentFiles(session.recentFile, session.recent, error))
        err << "facet view: warning: the recent files are not kept: " << error << "\n";
}

void openModels(ViewSession& session, const std::vector<std::string>& paths, bool replace,
                std::ostream& err) {
    std::vector<std::unique_ptr<ViewModel>> models;
    for (const std::string& path : paths) {
        models.push_back(loadViewModel(path, session.request.start, err));
        if (models.back()->scene) rememberFile(session, path, err);
    }
    addModels(session, std::move(models), replace);
}

FileStamp fileStamp(const std::string& path) {
    std::error_code ec;
    const auto modified = std::filesystem::last_write_time(path, ec);
    if (ec) return {};
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) return {};
    return FileStamp{static_cast<std::int64_t>(modified.time_since_epoch().count()), size};
}

void reloadedModels(ViewSession& session, std::vector<std::unique_ptr<ViewModel>> models) {
    std::vector<bool> taken(session.models.size(), false);
    for (auto& fresh : models) {
        for (std::size_t i = 0; i < session.models.size(); ++i) {
            std::unique_ptr<ViewModel>& old = session.models[i];
            if (taken[i] || old->path != fresh->path) continue;
            fresh->controller = old->controller;
            fresh->controller.bounds = fresh->resources->bounds;
            fresh->lastCamera = old->lastCamera;
            fresh->picture = old->picture;
            fresh->measured = old->measured;
            fresh->changed = fresh->loaded;
            old = std::move(fresh);
            taken[i] = true;
            break;
        }
    }
}

void reloadModels(ViewSession& session, std::ostream& err) {
    std::vector<std::unique_ptr<ViewModel>> models;
    for (const auto& m : session.models)
        models.push_back(loadViewModel(m->path, session.request.start, err));
    reloadedModels(session, std::move(models));
}

std::vector<std::string> changedModelFiles(ViewSession& session) {
    std::vector<std::string> paths;
    for (auto& model : session.models) {
        const FileStamp now = fileStamp(model->path);
        if (now == model->loaded) {
            model->changed = now;
            continue;
        }
        if (now != model->changed) {
            model->changed = now; // changing: look again next time
            continue;
        }
        model->changed = FileStamp{-1, 0}; // asked for once; the reload sets it
        if (std::find(paths.begin(), paths.end(), model->path) == paths.end())
            paths.push_back(model->path);
    }
    return paths;
}

bool reloadChangedModels(ViewSession& session, std::ostream& err) {
    const std::vector<std::string> paths = changedModelFiles(session);
    std::vector<std::unique_ptr<ViewModel>> models;
    for (const std::string& path : paths) {
        err << path << ": changed on disk, reading it again\n";
        for (const auto& m : session.models)
            if (m->path == path) models.push_back(loadViewModel(path, session.request.start, err));
    }
    reloadedModels(session, std::move(models));
    return !paths.empty();
}

void drawSession(ViewSession& session, Renderer& renderer, int width, int height) {
    const auto t0 = std::chrono::steady_clock::now();
    session.layout = windowLayout(width, height, session.request.statusLine);
    const int w = session.layout.width, h = session.layout.pictureHeight;
    const glm::vec3 sheetColor = sheetBackground(session.request.start.view);
    Framebuffer& fb = session.picture;
    if (!session.tiled && !session.models.empty()) {
        ViewModel& m = *session.models.front();
        if (m.scene) {
            const ViewSettings& settings = m.controller.settings;
            const int eyeWidth =
                settings.stereo.mode == StereoMode::SideBySide ? std::max(1, w / 2) : w;
            const std::optional<Camera> moved = movedCamera(m);
            m.lastCamera =
                moved ? *moved : frameCamera(*m.scene, *m.resources, settings, eyeWidth, h);
            m.picture = CellRect{0, 0, eyeWidth, h};
            renderFrame(renderer, *m.scene, settings, eyeWidth, h, *m.resources, fb,
                        moved ? &*moved : nullptr);
        } else {
            if (fb.width != w || fb.height != h) fb.resize(w, h);
            drawMessageCell(renderer, fb, CellRect{0, 0, w, h}, captionName(m.path),
                            messageForCell(m.error, m.path), sheetColor);
        }
    } else {
        if (fb.width != w || fb.height != h) fb.resize(w, h);
        clearSheet(renderer, fb, startSettings(session));
        const std::vector<CellRect> cells = tileCells(sheetGrid(session, w, h), w, h);
        for (std::size_t i = 0; i < session.models.size() && i < cells.size(); ++i) {
            ViewModel& m = *session.models[i];
            const std::string name = captionName(m.path);
            if (!m.scene) {
                m.picture = CellRect{};
                drawMessageCell(renderer, fb, cells[i], name, messageForCell(m.error, m.path),
                                sheetColor);
                continue;
            }
            const CellLayout cell = cellLayout(cells[i]);
            const std::optional<Camera> moved = movedCamera(m);
            m.lastCamera = moved ? *moved
                                 : frameCamera(*m.scene, *m.resources, m.controller.settings,
                                               cell.picture.width, cell.picture.height);
            m.picture = cell.picture;
            drawModelCell(renderer, *m.scene, m.controller.settings, cells[i], name, *m.resources,
                          fb, moved ? &*moved : nullptr);
        }
    }
    const auto t1 = std::chrono::steady_clock::now();
    session.frameMilliseconds = std::chrono::duration<double, std::milli>(t1 - t0).count();
    drawStatus(session, renderer);
}

ViewSession frameSnapshot(const ViewSession& session, bool coarse) {
    ViewSession snapshot;
    snapshot.request = session.request;
    snapshot.tiled = session.tiled;
    snapshot.layout = session.layout;
    snapshot.frameMilliseconds = session.frameMilliseconds;
    snapshot.cursor = session.cursor;
    snapshot.loading = session.loading;
    snapshot.models.reserve(session.models.size());
    for (const auto& m : session.models) {
        auto copy = std::make_unique<ViewModel>(*m);
        if (coarse && m->scene && m->coarseScene) {
            copy->scene = m->coarseScene;
            copy->resources = m->coarseResources;
        }
        snapshot.models.push_back(std::move(copy));
    }
    return snapshot;
}

bool adoptFrame(ViewSession& session, ViewSession& drawn) {
    if (drawn.models.size() != session.models.size()) return false;
    for (std::size_t i = 0; i < drawn.models.size(); ++i) {
        const ViewModel& d = *drawn.models[i];
        const ViewModel& m = *session.models[i];
        if (d.path != m.path || (d.resources != m.resources && d.resources != m.coarseResources))
            return false;
    }
    for (std::size_t i = 0; i < drawn.models.size(); ++i) {
        session.models[i]->lastCamera = drawn.models[i]->lastCamera;
        session.models[i]->picture = drawn.models[i]->picture;
    }
    session.layout = drawn.layout;
    session.frameMilliseconds = drawn.frameMilliseconds;
    std::swap(session.picture, drawn.picture);
    std::swap(session.status, drawn.status);
    return true;
}

void composeWindow(ViewSession& session) {
    const WindowLayout& layout = session.layout;
    Framebuffer& window = session.window;
    if (window.width != layout.width || window.height != layout.height)
        window.resize(layout.width, layout.height);
    // GL rows (row 0 at the bottom): the status line's are the lowest, the picture's above.
    auto copy = [&](const Framebuffer& fb, int bottomRow, int rows) {
        const int columns = std::min(fb.width, layout.width);
        for (int row = 0; row < std::min(rows, fb.height); ++row)
            std::memcpy(&window.color[std::size_t(bottomRow + row) * std::size_t(layout.width)],
                        &fb.color[std::size_t(fb.height - std::min(rows, fb.height) + row) *
                                  std::size_t(fb.width)],
                        std::size_t(columns) * sizeof(window.color[0]));
    };
    copy(session.picture, layout.statusHeight, layout.pictureHeight);
    if (layout.statusHeight > 0) copy(session.status, 0, layout.statusHeight);
}

const ViewSettings& shownSettings(const ViewSession& session) {
    return session.models.empty() ? session.request.start.view
                                  : session.models.front()->controller.settings;
}

MenuContext menuContext(const ViewSession& session) {
    MenuContext context;
    context.sheet = session.tiled;
    context.mouse = session.request.mouse;
    context.recent = session.recent;
    if (session.models.empty()) return context;
    const ViewModel& first = *session.models.front();
    const std::filesystem::path directory = std::filesystem::path(first.path).parent_path();
    if (!directory.empty()) context.directory = directory.string();
    if (!first.scene) return context;
    context.bounds = first.resources->bounds;
    context.fileFog = first.scene->fog.has_value();
    if (first.lastCamera) {
        const Camera& camera = currentCamera(first);
        context.fog = defaultFogDistances(camera, context.bounds);
        context.focalDistance = glm::length(camera.focalPoint - camera.position);
    }
    return context;
}

namespace {

// The image of a TextureImage action can be read (the frames read it again when they
// prepare it: the resources are the render thread's).
bool textureReadable(const MenuAction& action, std::ostream& err) {
    if (action.path.empty()) return true; // no texture
    try {
        readTextureImageFile(action.path);
    } catch (const std::exception& e) {
        err << e.what() << "\n";
        return false;
    }
    return true;
}

} // namespace

void menuSession(ViewSession& session, const MenuAction& action, std::ostream& err) {
    if (!menuActionAllowed(shownSettings(session), action, session.tiled)) return;
    switch (action.command) {
    case MenuCommand::MouseMap:
        session.request.mouse = MouseMap(action.choice);
        return;
    case MenuCommand::Open:
        openModels(session, {action.path}, action.choice == 0, err);
        return;
    case MenuCommand::Reload:
        reloadModels(session, err);
        return;
    case MenuCommand::Walk:
        viewKeySession(session, ViewKey::Walk);
        return;
    case MenuCommand::PrintCommand: // needs the window's stdout: the loop's
        return;
    case MenuCommand::TextureImage:
        if (!textureReadable(action, err)) return;
        break;
    default:
        break;
    }
    for (auto& m : session.models) {
        ViewController& c = m->controller;
        if (action.command == MenuCommand::View) chooseView(c, ViewName(action.choice));
        if (action.command == MenuCommand::Reset) resetView(c);
        if (action.command == MenuCommand::Fit && m->scene && m->lastCamera)
            fitView(c, currentCamera(*m),
                    float(m->picture.width) / float(std::max(1, m->picture.height)));
        if (!changesSettings(action.command)) continue;
        applyMenuAction(c.settings, action);
        applyMenuAction(c.start, action);
        if (action.command == MenuCommand::Orthographic && c.camera) {
            Camera& camera = *c.camera;
            camera.orthographic = action.choice != 0;
            camera.orthographicHalfHeight = glm::length(camera.focalPoint - camera.position) *
                                            std::tan(glm::radians(camera.viewAngle) * 0.5f);
        }
    }
    if (changesSettings(action.command)) applyMenuAction(session.request.start.view, action);
}

std::string statusText(const ViewSession& session) {
    if (session.models.empty())
        return session.loading ? "loading ..." : "no model: drop a file on the window";
    const ViewModel* shown = session.models.front().get();
    for (const auto& m : session.models) {
        const CellRect& p = m->picture;
        const int y = session.layout.pictureHeight - 1 - session.cursor.y; // GL row
        if (p.width > 0 && session.cursor.x >= p.x && session.cursor.x < p.x + p.width &&
            y >= p.y && y < p.y + p.height)
            shown = m.get();
    }
    std::string text = captionName(shown->path);
    if (!shown->scene) return text + "   error: could not be read";
    const glm::vec3 size =
        shown->resources->bounds.empty ? glm::vec3(0) : shown->resources->bounds.size();
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.1f ms", session.frameMilliseconds);
    return text + "   size " + formatNumber(size.x) + " x " + formatNumber(size.y) + " x " +
           formatNumber(size.z) + "   " + std::to_string(shown->triangles) + " triangles   " +
           displayStyleName(shown->controller.settings.display.style) + "   " + ms;
}

ViewModel* modelAt(ViewSession& session, glm::ivec2 window, glm::vec2& cellCursor) {
    const int glRow = session.layout.pictureHeight - 1 - window.y;
    for (auto& m : session.models) {
        const CellRect& p = m->picture;
        if (!m->scene || !m->lastCamera || p.width == 0) continue;
        if (window.x >= p.x && window.x < p.x + p.width && glRow >= p.y && glRow < p.y + p.height) {
            // Pixel centres, y down from the cell's top.
            cellCursor =
                glm::vec2(float(window.x - p.x) + 0.5f, float(p.y + p.height - 1 - glRow) + 0.5f);
            return m.get();
        }
    }
    return nullptr;
}

void dragSession(ViewSession& session, CameraMotion motion, glm::vec2 deltaPixels) {
    for (auto& m : session.models) {
        if (!m->scene || !m->lastCamera) continue;
        applyDrag(m->controller, currentCamera(*m), motion, deltaPixels, m->picture.width,
                  m->picture.height);
    }
}

void wheelSession(ViewSession& session, float notches, glm::ivec2 window) {
    glm::vec2 cursor;
    const ViewModel* hovered = modelAt(session, window, cursor);
    for (auto& m : session.models) {
        if (!m->scene || !m->lastCamera) continue;
        // Outside every cell: toward the centre; elsewhere the same place in every cell.
        const glm::vec2 at =
            hovered ? cursor
                    : glm::vec2(float(m->picture.width) * 0.5f, float(m->picture.height) * 0.5f);
        applyWheel(m->controller, currentCamera(*m), notches, at, m->picture.width,
                   m->picture.height);
    }
}

bool pickSession(ViewSession& session, glm::ivec2 window) {
    glm::vec2 cursor;
    ViewModel* m = modelAt(session, window, cursor);
    if (!m) return false;
    const int x = window.x, y = session.layout.pictureHeight - 1 - window.y;
    if (x >= session.picture.width || y < 0 || y >= session.picture.height) return false;
    const std::optional<glm::vec3> point =
        unprojectDepth(*m->lastCamera, x - m->picture.x, y - m->picture.y,
                       session.picture.depthAt(x, y), m->picture.width, m->picture.height);
    if (!point) return false;
    recentre(m->controller, currentCamera(*m), *point);
    return true;
}

void keySession(ViewSession& session, const KeyAction& action) {
    for (auto& m : session.models) {
        if (action.kind == KeyAction::Kind::View) chooseView(m->controller, action.view);
        if (action.kind == KeyAction::Kind::Reset) resetView(m->controller);
    }
}

bool viewKeySession(ViewSession& session, std::string_view keyName, bool shift, bool repeat) {
    const std::optional<ViewKey> key = viewKey(keyName, shift, shownSettings(session));
    if (!key) return false;
    if (!(repeat && !viewKeyRepeats(*key))) viewKeySession(session, *key);
    return true;
}

void viewKeySession(ViewSession& session, ViewKey key) {
    if (!viewKeyAllowed(shownSettings(session), key, session.tiled)) return;
    for (auto& m : session.models) {
        const ViewKeyContext context{m->lastCamera ? &*m->lastCamera : nullptr,
                                     &session.request.start.view.texture};
        applyViewKey(m->controller, key, context);
    }
    if (!session.models.empty())
        applyViewKeyToStart(session.request.start.view, key,
                            session.models.front()->controller.settings);
}

RenderArguments sessionRenderArguments(const ViewSession& session) {
    RenderRequest request = session.request.start;
    request.models.clear();
    for (const auto& m : session.models) request.models.push_back(m->path);
    request.output =
        session.request.screenshot.empty() ? kDefaultScreenshot : session.request.screenshot;
    request.width = session.layout.width;
    request.height = session.layout.pictureHeight;
    std::optional<Camera> camera;
    bool sheetMoved = false;
    if (!session.models.empty()) {
        const ViewModel& first = *session.models.front();
        request.view = first.controller.settings;
        if (!session.tiled && request.view.stereo.mode == StereoMode::SideBySide)
            request.width = std::max(1, request.width / 2);
        if (!session.tiled) camera = movedCamera(first);
        for (const auto& m : session.models) sheetMoved |= session.tiled && m->controller.camera;
    }
    RenderArguments arguments = renderArguments(request, camera ? &*camera : nullptr);
    if (sheetMoved)
        arguments.notes.push_back("the moved cameras of a sheet are not printed: 'facet render' "
                                  "fits every cell's camera");
    return arguments;
}

void printRenderCommand(const ViewSession& session, std::ostream& out, std::ostream& err) {
    const RenderArguments arguments = sessionRenderArguments(session);
    for (const std::string& note : arguments.notes) err << "facet view: note: " << note << "\n";
    out << shellCommand(arguments.words) << std::endl;
}

} // namespace facet
