#include "frontends/viewer/display_draw.h"

namespace facet {

namespace {

// The edge-flag copy of `mesh` (empty entry: none) in place of its arrays, keeping which
// optional attributes shapeDraw() chose to use.
const EdgeFlagMesh* withEdgeFlags(const DisplayDraw& display, std::uint32_t mesh,
                                  VertexArrays& arrays) {
    if (!display.geometry || mesh >= display.geometry->edgeFlagMeshes.size()) return nullptr;
    const EdgeFlagMesh& flagged = display.geometry->edgeFlagMeshes[mesh];
    if (flagged.positions.empty()) return nullptr;
    arrays.positions = flagged.positions;
    arrays.normals = flagged.normals;
    if (!arrays.colors.empty()) arrays.colors = flagged.colors;
    if (!arrays.texCoords.empty()) arrays.texCoords = flagged.texcoords;
    arrays.edgeFlags = flagged.edgeFlags;
    return &flagged;
}

void drawPolygons(Renderer& renderer, Framebuffer& fb, std::uint32_t mesh,
                  const PipelineState& state, VertexArrays& arrays,
                  std::span<const std::uint32_t> indices, const DisplayDraw& display) {
    const EdgeFlagMesh* flagged = withEdgeFlags(display, mesh, arrays);
    renderer.drawTriangles(fb, state, arrays,
                           flagged ? std::span<const std::uint32_t>(flagged->indices) : indices);
}

} // namespace

void drawShapeInMode(Renderer& renderer, Framebuffer& fb, const Scene& scene, std::size_t shape,
                     PipelineState& state, VertexArrays& arrays,
                     std::span<const std::uint32_t> indices, const DisplayDraw& display) {
    const std::uint32_t mesh = scene.shapes[shape].mesh;
    const DisplayMode& mode = display.mode;
    switch (mode.style) {
    case DisplayStyle::Solid:
        break;
    case DisplayStyle::Wireframe:
        state.polygonModeFront = state.polygonModeBack = PolygonMode::Line;
        state.lineWidth = mode.lineWidth;
        drawPolygons(renderer, fb, mesh, state, arrays, indices, display);
        return;
    case DisplayStyle::Points:
        state.polygonModeFront = state.polygonModeBack = PolygonMode::Point;
        state.pointSize = mode.pointSize;
        drawPolygons(renderer, fb, mesh, state, arrays, indices, display);
        return;
    case DisplayStyle::SolidEdges:
    case DisplayStyle::SolidWireframe:
        state.polygonOffset = {kEdgeOffsetFactor, kEdgeOffsetUnits, true, false, false};
        break;
    }
    renderer.drawTriangles(fb, state, arrays, indices);
}

void drawDisplayEdges(Renderer& renderer, Framebuffer& fb, const Scene& scene,
                      const PipelineState& base, const DrawSettings& settings,
                      std::span<const ShapeView> views) {
    const DisplayDraw& display = settings.display;
    const DisplayStyle style = display.mode.style;
    if (style != DisplayStyle::SolidEdges && style != DisplayStyle::SolidWireframe) return;
    PipelineState state;
    VertexArrays arrays;
    std::span<const std::uint32_t> indices;
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        if (!shapeDraw(scene, i, base, settings, views, state, arrays, indices)) continue;
        state.lighting = false;
        state.colorMaterial = false;
        state.currentColor = glm::vec4(display.mode.edgeColor, 1.0f);
        if (settings.luma) state.currentColor = lumaColor(state.currentColor); // anaglyph grey
        state.texture.enabled = false;
        state.depthTest = true;
        state.depthFunc = CompareFunc::Less;
        state.depthMask = true;
        state.polygonOffset = {};
        state.lineWidth = display.mode.lineWidth;
        arrays.colors = {};
        arrays.texCoords = {};
        const std::uint32_t mesh = scene.shapes[i].mesh;
        if (style == DisplayStyle::SolidWireframe) {
            state.polygonModeFront = state.polygonModeBack = PolygonMode::Line;
            drawPolygons(renderer, fb, mesh, state, arrays, indices, display);
            continue;
        }
        if (!display.geometry || mesh >= display.geometry->featureEdges.size()) continue;
        const FeatureEdges& edges = display.geometry->featureEdges[mesh];
        if (edges.segments.empty()) continue;
        renderer.drawLines(fb, state, VertexArrays{edges.positions, {}, {}}, edges.segments);
    }
}

} // namespace facet
