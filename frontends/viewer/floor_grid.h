// frontends/viewer/floor_grid.h: --grid, a floor grid of GL lines under the model.
//
// Contract
// - The floor is the plane through the bounding box's bottom perpendicular to the up axis U
//   (frontends/viewer/camera.h modelFrame): height = min over the box of p . U. Lines run along
//   the model frame's R and F axes (both world axes, so they lie at round world coordinates).
// - Size: L = the larger of the box's extents along R and F (its footprint); when that is 0, its
//   extent along U; when that is 0 too (a point or nothing), 1.
// - Spacing: floorGridSpacing(L), the smallest 1, 2 or 5 x 10^k (k any integer) that is at least
//   L / 10: 10 to 25 cells across the model.
// - Extent: the square of side 5 L centred on the box centre, grown outwards to the next lines:
//   along each of R and F, the lines i * spacing for every integer i from floor((c - 2.5 L) /
//   spacing) to ceil((c + 2.5 L) / spacing), c the box centre's coordinate on that axis; each
//   line spans the whole square. At most 53 lines each way.
// - Drawing (drawFloorGrid): glDrawElements(GL_LINES), width 1, in the grid colour with
//   lighting, colour material and texturing off and every clip plane off (the grid is not cut
//   by --cut); everything else from the scene's base state: the same view, depth test LESS with
//   depth writes (the model hides the grid and the grid hides what is below the floor), fog
//   (the grid fades with the scene) and colour mask. Drawn before the model, so that
//   transparent shapes blend over it.
// - Memory: FloorGridLines is caller-owned scratch; buildFloorGridLines() reuses its capacity.
// - Pure functions except drawFloorGrid (one Renderer call); thread-safe on separate data.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"
#include "raster/state.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace facet {

struct FloorGridSettings {
    bool enabled = false;              // --grid
    glm::vec3 color{0.5f, 0.5f, 0.5f}; // --grid-color: mid grey, visible on the 0.2 grey
};

// The smallest 1, 2 or 5 x 10^k that is >= modelSize / 10; modelSize > 0.
float floorGridSpacing(float modelSize);

struct FloorGridLayout {
    glm::vec3 across{1, 0, 0}; // R
    glm::vec3 depth{0, 0, 1};  // F: towards the viewer of the front view
    glm::vec3 up{0, 1, 0};     // U
    float floorHeight = 0;     // p . up on the floor
    float modelSize = 1;       // L
    float spacing = 0.1f;
    int firstAcross = 0, lastAcross = 0;     // line indices along R: lines at i * spacing
    int firstDepth = 0, lastDepth = 0;       // along F
    float centerAcross = 0, centerDepth = 0; // the box centre along R and F
};
FloorGridLayout floorGridLayout(const Bounds& bounds, UpAxis up);

// The point at (a along R, b along F) on the floor.
glm::vec3 floorPoint(const FloorGridLayout& layout, float across, float depth);

// The grid's square as a flat box (for near/far that enclose it).
Bounds floorGridBounds(const FloorGridLayout& layout);

struct FloorGridLines {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices; // GL_LINES pairs
};
void buildFloorGridLines(const FloorGridLayout& layout, FloorGridLines& lines);

// What renderScene() draws (frontends/viewer/scene_draw.h DrawSettings::grid).
struct FloorGridDraw {
    const FloorGridLines* lines = nullptr; // null: no grid
    glm::vec3 color{0.5f, 0.5f, 0.5f};
};
// For settings.enabled: `scratch` built for the layout of `bounds`, else a draw of nothing.
FloorGridDraw prepareFloorGrid(const FloorGridSettings& settings, const Bounds& bounds, UpAxis up,
                               FloorGridLines& scratch);

PipelineState floorGridState(const PipelineState& base, glm::vec3 color);
void drawFloorGrid(Renderer& renderer, Framebuffer& fb, const PipelineState& base,
                   const FloorGridDraw& grid);

} // namespace facet
