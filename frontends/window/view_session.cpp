#include "frontends/window/view_session.h"

#include "frontends/cli/cli.h"
#include "frontends/cli/progress.h"
#include "frontends/cli/render_command.h"
#include "frontends/cli/texture_options.h"
#include "frontends/viewer/caption.h"
#include "frontends/viewer/sheet.h"
#include "frontends/viewer/tiling.h"
#include "frontends/window/view_window.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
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
        model->controller = makeViewController(start, model->resources.bounds);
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

void openModels(ViewSession& session, const std::vector<std::string>& paths, bool replace,
                std::ostream& err) {
    if (replace) session.models.clear();
    ProgressLine progress;
    const RenderRequest& start = session.request.start;
    for (const std::string& path : paths) {
        auto model = std::make_unique<ViewModel>();
        model->path = path;
        progress.show("loading " + path + " ...", true);
        model->scene = loadRenderModel(path, start, progress, err, model->error);
        if (model->scene) {
            const Scene& scene = *model->scene;
            printWarnings(scene.warnings, start.verbose, err);
            printEmptySceneWarning(scene, path, err);
            printLightingNotes(scene, path, err);
            model->resources = prepareFrameResources(scene);
            const ViewSettings& view = start.view;
            if (view.viewpoint && !findViewpoint(scene, *view.viewpoint))
                err << path << ": warning: --viewpoint " << *view.viewpoint
                    << ": no such viewpoint; the camera is fitted\n";
            const float aspect = float(start.width) / float(std::max(1, start.height));
            if (std::optional<std::string> warning =
                    chooseViewpoint(scene, model->resources.bounds, view, aspect).warning)
                err << path << ": warning: " << *warning << "\n";
            if (!prepareTextureImage(scene, start.view, model->resources, err)) {
                model->error = path + ": error: the --texture image cannot be read";
                model->scene.reset();
            }
        }
        session.models.push_back(std::move(model));
    }
    session.tiled = wantsTiles(session);
    restartControllers(session);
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
                moved ? *moved : frameCamera(*m.scene, m.resources, settings, eyeWidth, h);
            m.picture = CellRect{0, 0, eyeWidth, h};
            renderFrame(renderer, *m.scene, settings, eyeWidth, h, m.resources, fb,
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
                                 : frameCamera(*m.scene, m.resources, m.controller.settings,
                                               cell.picture.width, cell.picture.height);
            m.picture = cell.picture;
            drawModelCell(renderer, *m.scene, m.controller.settings, cells[i], name, m.resources,
                          fb, moved ? &*moved : nullptr);
        }
    }
    const auto t1 = std::chrono::steady_clock::now();
    session.frameMilliseconds = std::chrono::duration<double, std::milli>(t1 - t0).count();
    drawStatus(session, renderer);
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

void menuSession(ViewSession& session, const MenuAction& action) {
    if (!menuActionAllowed(shownSettings(session), action, session.tiled)) return;
    for (auto& m : session.models) {
        ViewController& c = m->controller;
        if (action.command == MenuCommand::View) chooseView(c, ViewName(action.choice));
        if (action.command == MenuCommand::Reset) resetView(c);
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
    if (session.models.empty()) return "no model: drop a file on the window";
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
        shown->resources.bounds.empty ? glm::vec3(0) : shown->resources.bounds.size();
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.1f ms", session.frameMilliseconds);
    return text + "   size " + formatNumber(size.x) + " x " + formatNumber(size.y) + " x " +
           formatNumber(size.z) + "   " + std::to_string(shown->scene->triangleCount()) +
           " triangles   " + displayStyleName(shown->controller.settings.display.style) + "   " +
           ms;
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
    if (repeat && !viewKeyRepeats(*key)) return true;
    if (!viewKeyAllowed(shownSettings(session), *key, session.tiled)) return true;
    for (auto& m : session.models) {
        const ViewKeyContext context{m->lastCamera ? &*m->lastCamera : nullptr,
                                     &session.request.start.view.texture};
        applyViewKey(m->controller, *key, context);
    }
    if (!session.models.empty())
        applyViewKeyToStart(session.request.start.view, *key,
                            session.models.front()->controller.settings);
    return true;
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
