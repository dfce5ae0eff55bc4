#include "frontends/viewer/floor_grid.h"

#include <algorithm>
#include <cmath>

namespace facet {

namespace {

// The extent of the box along a signed unit axis: [lo, hi] of p . axis.
void extentAlong(const Bounds& bounds, glm::vec3 axis, float& lo, float& hi) {
    const float a = glm::dot(bounds.min, axis), b = glm::dot(bounds.max, axis);
    lo = std::min(a, b);
    hi = std::max(a, b);
}

} // namespace

float floorGridSpacing(float modelSize) {
    const double wanted = double(modelSize) / 10.0;
    double power = std::pow(10.0, std::floor(std::log10(wanted)));
    // log10 may be off by one near powers of ten: settle on power <= wanted < 10 power.
    while (power > wanted) power /= 10.0;
    while (power * 10.0 <= wanted) power *= 10.0;
    for (double step : {1.0, 2.0, 5.0})
        if (step * power >= wanted) return static_cast<float>(step * power);
    return static_cast<float>(10.0 * power);
}

FloorGridLayout floorGridLayout(const Bounds& bounds, UpAxis up) {
    const ModelFrame frame = modelFrame(up);
    FloorGridLayout g;
    g.across = frame.right;
    g.depth = frame.toward;
    g.up = frame.up;
    Bounds box = bounds;
    if (box.empty) box.extend(glm::vec3(0));
    float loA, hiA, loB, hiB, loU, hiU;
    extentAlong(box, g.across, loA, hiA);
    extentAlong(box, g.depth, loB, hiB);
    extentAlong(box, g.up, loU, hiU);
    g.floorHeight = loU;
    g.modelSize = std::max(hiA - loA, hiB - loB);
    if (!(g.modelSize > 0)) g.modelSize = hiU - loU;
    if (!(g.modelSize > 0)) g.modelSize = 1.0f;
    g.spacing = floorGridSpacing(g.modelSize);
    g.centerAcross = 0.5f * (loA + hiA);
    g.centerDepth = 0.5f * (loB + hiB);
    const float half = 2.5f * g.modelSize;
    g.firstAcross = static_cast<int>(std::floor((g.centerAcross - half) / g.spacing));
    g.lastAcross = static_cast<int>(std::ceil((g.centerAcross + half) / g.spacing));
    g.firstDepth = static_cast<int>(std::floor((g.centerDepth - half) / g.spacing));
    g.lastDepth = static_cast<int>(std::ceil((g.centerDepth + half) / g.spacing));
    return g;
}

glm::vec3 floorPoint(const FloorGridLayout& layout, float across, float depth) {
    return layout.across * across + layout.depth * depth + layout.up * layout.floorHeight;
}

Bounds floorGridBounds(const FloorGridLayout& g) {
    Bounds b;
    b.extend(floorPoint(g, float(g.firstAcross) * g.spacing, float(g.firstDepth) * g.spacing));
    b.extend(floorPoint(g, float(g.lastAcross) * g.spacing, float(g.lastDepth) * g.spacing));
    return b;
}

void buildFloorGridLines(const FloorGridLayout& g, FloorGridLines& lines) {
    lines.positions.clear();
    lines.indices.clear();
    const float a0 = float(g.firstAcross) * g.spacing, a1 = float(g.lastAcross) * g.spacing;
    const float b0 = float(g.firstDepth) * g.spacing, b1 = float(g.lastDepth) * g.spacing;
    auto segment = [&](glm::vec3 p, glm::vec3 q) {
        lines.indices.push_back(static_cast<std::uint32_t>(lines.positions.size()));
        lines.positions.push_back(p);
        lines.indices.push_back(static_cast<std::uint32_t>(lines.positions.size()));
        lines.positions.push_back(q);
    };
    for (int i = g.firstAcross; i <= g.lastAcross; ++i) {
        const float a = float(i) * g.spacing;
        segment(floorPoint(g, a, b0), floorPoint(g, a, b1));
    }
    for (int i = g.firstDepth; i <= g.lastDepth; ++i) {
        const float b = float(i) * g.spacing;
        segment(floorPoint(g, a0, b), floorPoint(g, a1, b));
    }
}

FloorGridDraw prepareFloorGrid(const FloorGridSettings& settings, const Bounds& bounds, UpAxis up,
                               FloorGridLines& scratch) {
    if (!settings.enabled) return {};
    buildFloorGridLines(floorGridLayout(bounds, up), scratch);
    return {&scratch, settings.color};
}

PipelineState floorGridState(const PipelineState& base, glm::vec3 color) {
    PipelineState state = base;
    state.lighting = false;
    state.colorMaterial = false;
    state.texture.enabled = false;
    state.texture.texture = nullptr;
    for (ClipPlane& plane : state.clipPlanes) plane.enabled = false;
    state.lineWidth = 1;
    state.currentColor = glm::vec4(color, 1.0f);
    return state;
}

void drawFloorGrid(Renderer& renderer, Framebuffer& fb, const PipelineState& base,
                   const FloorGridDraw& grid) {
    if (!grid.lines || grid.lines->indices.empty()) return;
    VertexArrays arrays;
    arrays.positions = grid.lines->positions;
    renderer.drawLines(fb, floorGridState(base, grid.color), arrays, grid.lines->indices);
}

} // namespace facet
