// frontends/viewer/measure.h: measuring in `facet view`: the point a click picks (read back from
// the frame's depth buffer, snapped to the nearest mesh vertex on screen) and the distance
// between two such points, in model units.
//
// Contract
// - Points are world (model) coordinates, the file's units. A cell is the viewport one camera
//   drew (frontends/viewer/tiling.h CellRect inside `fb`); cell pixels are GL window
//   coordinates of the cell: x right, y UP, pixel (x, y) covers [x, x+1) x [y, y+1), its centre
//   at (x + 1/2, y + 1/2) (as view_controller.h unprojectDepth).
// - projectToCell(): the window position and depth of a world point, 2.11 / 2.12: clip =
//   P V p (camera.h projectionMatrix with the cell's aspect, viewMatrix), ndc = clip / w,
//   window = ((ndc.x + 1) W / 2, (ndc.y + 1) H / 2, (ndc.z + 1) / 2); nullopt when w <= 0.
// - nearestVertexOnScreen(): the vertex of a drawn shape (every instance, through its
//   object -> world matrix: Shape::transform, or formats/scene_view.h resolveView for the
//   camera when the scene has Billboards or LODs) whose window position is nearest to `point`,
//   at most `radiusPixels` away, and which the frame shows: between the near and far planes,
//   inside the cell, kept by every clip plane (dot(plane, (p, 1)) >= 0, 2.12, world planes as
//   cut_settings.h), and not hidden: its window depth at most the depth of its own pixel plus
//   the depth range of the 3x3 pixels around it plus kSnapDepthTolerance (the surface's slope
//   over a pixel; a vertex on a silhouette is seen). Ties: the smaller window depth, then the
//   first (shapes, then vertices, in order). One pass over the vertices, rejected on x and w
//   before y and z are computed: 2.5 ms of CPU time for 1,000,000 vertices (bench_measure).
// - pickMeasurePoint(): the point a click on pixel `pixel` measures: with `snap` the nearest
//   vertex within kSnapRadiusPixels of the pixel's centre, else (or when there is none) the
//   surface point drawn at that pixel (unprojectDepth of its depth); nullopt on the background.
// - MeasuredDistance: to - from per axis in double (two floats' difference is exact there) and
//   its length. measurementText(): "distance D (dx, dy, dz) from (x, y, z) to (x, y, z)", every
//   number printf %.6g; measurementLabel(): "D (dx, dy, dz)" for the picture.
// - Pure functions of their arguments: thread-safe.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/tiling.h"
#include "raster/framebuffer.h"

#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>

namespace facet {

inline constexpr float kSnapRadiusPixels = 8.0f;
inline constexpr float kSnapDepthTolerance = 1.0f / 16384.0f; // window depth

struct CellPoint {
    glm::vec2 window{0.0f}; // cell pixels, GL window coordinates
    float depth = 0.0f;     // window depth, 0 near .. 1 far
};

std::optional<CellPoint> projectToCell(const Camera& camera, int width, int height,
                                       glm::vec3 world);

std::optional<glm::vec3> nearestVertexOnScreen(const Scene& scene, const Camera& camera,
                                               const Framebuffer& fb, const CellRect& cell,
                                               glm::vec2 point, float radiusPixels,
                                               std::span<const glm::vec4> clipPlanes = {});

std::optional<glm::vec3> pickMeasurePoint(const Scene& scene, const Camera& camera,
                                          const Framebuffer& fb, const CellRect& cell,
                                          glm::ivec2 pixel, bool snap,
                                          std::span<const glm::vec4> clipPlanes = {});

struct MeasuredDistance {
    glm::dvec3 delta{0.0};
    double distance = 0.0;
};
MeasuredDistance measureDistance(glm::vec3 from, glm::vec3 to);

std::string measurementText(glm::vec3 from, glm::vec3 to);
std::string measurementLabel(glm::vec3 from, glm::vec3 to);

} // namespace facet
