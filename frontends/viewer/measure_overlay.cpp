#include "frontends/viewer/measure_overlay.h"

#include "frontends/viewer/caption.h"
#include "frontends/viewer/measure.h"
#include "raster/state.h"

#include <algorithm>
#include <array>
#include <glm/gtc/matrix_transform.hpp>
#include <string>

namespace facet {

namespace {

// glOrtho over the whole framebuffer, one pixel per unit (as caption.h drawText).
PipelineState pixelState(const Framebuffer& fb, glm::vec3 color) {
    PipelineState state;
    state.viewport = Viewport{0, 0, fb.width, fb.height, 0.0f, 1.0f};
    state.projection = glm::ortho(0.0f, static_cast<float>(fb.width), 0.0f,
                                  static_cast<float>(fb.height), -1.0f, 1.0f);
    state.currentColor = glm::vec4(color, 1.0f);
    return state;
}

// `text` in a box whose bottom left corner is near `at` (fb pixels), kept inside `area`; the
// draws finished here, while their arrays live.
void drawLabel(Renderer& renderer, Framebuffer& fb, const CellRect& area, std::string_view text,
               glm::ivec2 at, int s) {
    const int width = (textWidth(text) + 2 * kTextMarginUnits) * s;
    const int height = kCaptionUnits * s;
    const float left = float(std::max(area.x, std::min(at.x, area.x + area.width - width)));
    const float bottom = float(std::max(area.y, std::min(at.y, area.y + area.height - height)));
    const std::array<glm::vec3, 4> box{glm::vec3(left, bottom, 0),
                                       glm::vec3(left + float(width), bottom, 0),
                                       glm::vec3(left + float(width), bottom + float(height), 0),
                                       glm::vec3(left, bottom + float(height), 0)};
    static constexpr std::array<std::uint32_t, 6> kBox{0, 1, 2, 0, 2, 3};
    VertexArrays arrays;
    arrays.positions = box;
    renderer.drawTriangles(fb, pixelState(fb, kLabelBackground), arrays, kBox);
    TextMesh mesh;
    appendText(mesh, text, int(left) + kTextMarginUnits * s,
               int(bottom) + height - kTextMarginUnits * s, s);
    drawText(renderer, fb, mesh, contrastingColor(kLabelBackground));
    renderer.finish();
}

} // namespace

int labelScale(int width, int height) {
    return std::clamp(std::min(width, height) / 200, 1, 4);
}

void drawMeasureOverlay(Renderer& renderer, Framebuffer& fb, const CellRect& cell,
                        const Camera& camera, std::span<const glm::vec3> points) {
    if (points.empty() || cell.width <= 0 || cell.height <= 0) return;
    PipelineState state;
    state.viewport = Viewport{cell.x, cell.y, cell.width, cell.height, 0.0f, 1.0f};
    state.scissor = Scissor{true, cell.x, cell.y, cell.width, cell.height};
    state.projection =
        projectionMatrix(camera, static_cast<float>(cell.width) / static_cast<float>(cell.height));
    state.modelview = viewMatrix(camera);
    VertexArrays arrays;
    arrays.positions = points;
    const std::size_t n = std::min<std::size_t>(points.size(), 2);
    static constexpr std::array<std::uint32_t, 2> kSegment{0, 1};
    const auto pass = [&](float width, float size, glm::vec3 color) {
        state.currentColor = glm::vec4(color, 1.0f);
        state.lineWidth = width;
        state.pointSize = size;
        if (n == 2) renderer.drawLines(fb, state, arrays, kSegment);
        renderer.drawPoints(fb, state, arrays, std::span(kSegment).first(n));
    };
    const int s = labelScale(cell.width, cell.height);
    pass(float(s + 3), float(kMarkerPixels * s), kLabelBackground);
    pass(float(s + 1), float(kMarkerPixels * s - 4), kMeasureColor);
    if (n < 2) {
        renderer.finish();
        return;
    }
    const std::optional<CellPoint> a = projectToCell(camera, cell.width, cell.height, points[0]);
    const std::optional<CellPoint> b = projectToCell(camera, cell.width, cell.height, points[1]);
    glm::ivec2 at(cell.x, cell.y + cell.height); // a point behind the eye: the top left
    if (a && b) {
        const glm::vec2 middle = (a->window + b->window) * 0.5f;
        at = glm::ivec2(cell.x + int(middle.x) + 6, cell.y + int(middle.y) + 6);
    }
    drawLabel(renderer, fb, cell, measurementLabel(points[0], points[1]), at, s);
}

void drawMeasureHint(Renderer& renderer, Framebuffer& fb, const CellRect& area,
                     std::string_view text, int scale) {
    const std::string line = fitText(text, area.width / scale - 2 * kTextMarginUnits);
    drawLabel(renderer, fb, area, line, glm::ivec2(area.x, area.y), scale);
}

} // namespace facet
