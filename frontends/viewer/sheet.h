// frontends/viewer/sheet.h: several models in one picture, one cell each (the layout is
// frontends/viewer/tiling.h): a model's cell, the cell of a model that could not be read, and
// the rules that make the cells of one sheet comparable.
//
// Contract
// - sheetCellSettings(): the ViewSettings every cell draws with: the sheet's own, with the
//   standard view (--view, front when unset) always chosen, so every model is seen from the
//   same direction and fitted to its cell; files' viewpoints are not used.
// - clearSheet(): the whole framebuffer cleared to sheetBackground() (the settings'
//   background, else 0.2 grey) and depth 1; cells no model fills keep it.
// - drawModelCell(): the cell's layout (frontends/viewer/caption.h cellLayout): the model's
//   frame in the picture part (frame.h renderFrameInCell), then the caption strip cleared to
//   the frame's background (drawSettings: the file's Background when the settings have none)
//   and the caption drawn in contrastingColor() of it. `camera` given: the frame drawn from it
//   (renderFrameInCell's), for an interactive window.
// - drawMessageCell(): the cell cleared to `background`, the message wrapped into the picture
//   part and the caption below, both in contrastingColor(background).
// - captionName(): a path's file name (after the last '/'). messageForCell(): the message with
//   every occurrence of `path` replaced by captionName(path), so a cell's text (and a golden
//   picture of it) does not depend on where the file lies.
// - Not thread-safe: one Renderer and Framebuffer per thread. Each draw function finishes the
//   Renderer, so fb holds the cell when it returns.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/tiling.h"
#include "frontends/viewer/view_settings.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

#include <glm/glm.hpp>
#include <string>

namespace facet {

ViewSettings sheetCellSettings(const ViewSettings& settings);

glm::vec3 sheetBackground(const ViewSettings& settings);

void clearSheet(Renderer& renderer, Framebuffer& fb, const ViewSettings& settings);

// `settings` as sheetCellSettings() gives them.
void drawModelCell(Renderer& renderer, const Scene& scene, const ViewSettings& settings,
                   const CellRect& cell, const std::string& caption, FrameResources& resources,
                   Framebuffer& fb, const Camera* camera = nullptr);

void drawMessageCell(Renderer& renderer, Framebuffer& fb, const CellRect& cell,
                     const std::string& caption, const std::string& message, glm::vec3 background);

std::string captionName(const std::string& path);
std::string messageForCell(const std::string& message, const std::string& path);

} // namespace facet
