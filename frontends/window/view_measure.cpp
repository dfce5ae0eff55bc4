#include "frontends/window/view_measure.h"

#include "frontends/viewer/cut_sections.h"
#include "frontends/viewer/measure.h"
#include "frontends/viewer/measure_overlay.h"

#include <cstdlib>
#include <ostream>
#include <span>

namespace facet {

namespace {

bool withinSlop(glm::ivec2 a, glm::ivec2 b) {
    return std::abs(a.x - b.x) <= kClickSlopPixels && std::abs(a.y - b.y) <= kClickSlopPixels;
}

} // namespace

void setMeasureMode(ViewSession& session, bool on) {
    session.measuring = on;
    if (!on)
        for (auto& m : session.models) m->measured.clear();
}

void toggleMeasureMode(ViewSession& session) {
    setMeasureMode(session, !session.measuring);
}

bool measureClick(ViewSession& session, glm::ivec2 window, bool snap, std::ostream& out) {
    if (!session.measuring) return false;
    glm::vec2 cellCursor;
    ViewModel* m = modelAt(session, window, cellCursor);
    if (!m) return false;
    const int glRow = session.layout.pictureHeight - 1 - window.y;
    const glm::ivec2 pixel(window.x - m->picture.x, glRow - m->picture.y);
    const ViewSettings& settings = m->controller.settings;
    const CutSections cut = resolveCutSections(settings.cut, *m->scene, m->resources->bounds,
                                               settings.material, settings.overrideFileMaterials);
    const std::optional<glm::vec3> point =
        pickMeasurePoint(*m->scene, *m->lastCamera, session.picture, m->picture, pixel, snap,
                         std::span(cut.worldPlanes).first(std::size_t(cut.planeCount)));
    if (!point) return false;
    if (m->measured.size() == 1) {
        m->measured.push_back(*point);
        out << measurementText(m->measured[0], m->measured[1]) << std::endl;
        return true;
    }
    for (auto& other : session.models) other->measured.clear();
    m->measured.push_back(*point);
    return true;
}

void measurePress(MeasureClick& click, glm::ivec2 window) {
    click.press = window;
}

void measureMotion(MeasureClick& click, glm::ivec2 window) {
    if (click.press && !withinSlop(*click.press, window)) click.press.reset();
}

std::optional<glm::ivec2> measureRelease(MeasureClick& click, glm::ivec2 window) {
    measureMotion(click, window);
    const std::optional<glm::ivec2> at = click.press;
    click.press.reset();
    return at;
}

void drawMeasure(ViewSession& session, Renderer& renderer) {
    const WindowLayout& layout = session.layout;
    for (const auto& m : session.models) {
        if (m->measured.empty() || !m->lastCamera) continue;
        const CellRect cell{m->picture.x, m->picture.y + layout.statusHeight, m->picture.width,
                            m->picture.height};
        drawMeasureOverlay(renderer, session.window, cell, *m->lastCamera, m->measured);
    }
    if (session.measuring)
        drawMeasureHint(renderer, session.window,
                        CellRect{0, layout.statusHeight, layout.width, layout.pictureHeight},
                        kMeasureHint, layout.statusScale);
}

} // namespace facet
