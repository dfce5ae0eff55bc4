// frontends/viewer/measure_overlay.h: a measurement drawn over a picture by the rasterizer: the
// picked points as markers, the line between them and the distance label (measure.h), and the
// hint that says the measure mode is on.
//
// Contract
// - drawMeasureOverlay(): into `cell` of fb (GL window coordinates: the viewport the camera's
//   frame was drawn in, scissored to it), with the depth test off so the line is never hidden,
//   s = labelScale() of the cell: each point a square marker (GL points, 3.3: kMarkerPixels s
//   wide in kLabelBackground under one 4 pixels narrower in kMeasureColor), and with two points
//   the segment between them as GL lines (3.4: width s + 3 dark under width s + 1
//   kMeasureColor; clipped at the near plane like any line), and measurementLabel() in a box
//   beside the segment's midpoint (above and right of it, moved inside the cell when it would
//   leave it): white text (frontends/viewer/caption.h) on kLabelBackground, one font unit = s
//   pixels, with 2 units of margin.
// - drawMeasureHint(): `text` (cut to fit) in the same kind of box at the bottom left of
//   `area`, one font unit = `scale` pixels.
// - labelScale(): max(1, min(width, height) / 200), at most 4.
// - Both draw over what fb holds and finish (Renderer::finish()) before they return (the
//   draws' arrays are theirs); nothing else of fb changes. Not thread-safe (one Renderer per
//   thread).
#pragma once

#include "frontends/viewer/camera.h"
#include "frontends/viewer/tiling.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

#include <glm/glm.hpp>
#include <span>
#include <string_view>

namespace facet {

// Cyan: apart from the usual model colours (greys, metals, the default blue-grey).
inline constexpr glm::vec3 kMeasureColor{0.1f, 0.9f, 1.0f};
inline constexpr glm::vec3 kLabelBackground{0.1f, 0.1f, 0.1f};
inline constexpr int kMarkerPixels = 9;

int labelScale(int width, int height);

void drawMeasureOverlay(Renderer& renderer, Framebuffer& fb, const CellRect& cell,
                        const Camera& camera, std::span<const glm::vec3> points);

void drawMeasureHint(Renderer& renderer, Framebuffer& fb, const CellRect& area,
                     std::string_view text, int scale);

} // namespace facet
