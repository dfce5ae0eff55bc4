// frontends/viewer/display_draw.h: the draw calls of the display modes
// (frontends/viewer/display_mode.h says what each mode draws; this is how).
//
// Contract
// - drawShapeInMode() is the surface pass of one shape: `state` and `arrays` as shapeDraw()
//   (frontends/viewer/scene_draw.h) made them, with its `indices`. Solid: exactly
//   drawTriangles(state, arrays, indices), as the viewer always drew. Wireframe / Points: polygon
//   mode Line / Point for both faces, width / size from the mode, the edge-flag copy of the mesh
//   where it has diagonals. SolidWireframe / SolidEdges: filled with polygon offset FILL
//   (kEdgeOffsetFactor, kEdgeOffsetUnits).
// - drawDisplayEdges() is the second pass of SolidWireframe / SolidEdges, after every shape's
//   surface (nothing in the other modes): per drawn shape, its modelview, cull and fog, lighting
//   and colour material off, currentColor = edgeColor, texture off, depth test LESS with writes,
//   no offset, line width from the mode; SolidWireframe draws the shape's triangles again in
//   Line mode (with edge flags), SolidEdges its mesh's feature edges with drawLines.
// - settings.display.geometry must have been prepared for the mode (prepareDisplayGeometry).
//   Not thread-safe (one Renderer per thread); the Scene is only read.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/display_geometry.h"
#include "frontends/viewer/scene_draw.h"

#include <span>

namespace facet {

void drawShapeInMode(Renderer& renderer, Framebuffer& fb, const Scene& scene, std::size_t shape,
                     PipelineState& state, VertexArrays& arrays,
                     std::span<const std::uint32_t> indices, const DisplayDraw& display);

void drawDisplayEdges(Renderer& renderer, Framebuffer& fb, const Scene& scene,
                      const PipelineState& base, const DrawSettings& settings,
                      std::span<const ShapeView> views);

} // namespace facet
