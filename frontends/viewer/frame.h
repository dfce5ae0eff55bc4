// frontends/viewer/frame.h: one picture of a scene from (scene, view settings, size), the same
// pixels in every front end.
//
// Contract
// - FrameResources is what a front end keeps for one loaded scene while it draws frames of it:
//   the textures prepared once (prepareFrameResources, frontends/viewer/scene_textures.h), its
//   bounds (sceneBounds, once: the camera fit needs them every frame) and the draw scratch
//   (frontends/viewer/scene_draw.h DrawScratch). The caller owns it; it must belong to the scene it
//   was prepared for and outlive the frames drawn with it.
// - frameCamera() is renderCamera(scene, resources.bounds, settings, startViewpoint(scene,
//   settings), width / height) (frontends/viewer/view_settings.h); renderFrame() resizes `fb` to
//   width x height when it has another size (allocation only then) and draws renderScene() with
//   that camera and drawSettings(scene, settings, &resources.textures). The `facet render` command
//   draws with it, so a window that fills the same ViewSettings gets byte-identical pixels.
// - renderFrameInCell(): the frame of cell.width x cell.height drawn into `cell` of fb, a sheet
//   (frontends/viewer/tiling.h): renderScene() with the cell; fb keeps its size (it must
//   contain the cell) and nothing outside the cell changes. At cell (0, 0) of a framebuffer of
//   the cell's size the pixels are renderFrame()'s; elsewhere window coordinates differ by the
//   cell's offset, which can move a vertex's 1/256-pixel snap (a few edge pixels differ).
// - width and height are at least 1. Errors: what renderScene() throws (std::out_of_range for
//   a corrupt Scene).
// - Not thread-safe: one Renderer, one FrameResources and one Framebuffer per thread.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/scene_draw.h"
#include "frontends/viewer/scene_textures.h"
#include "frontends/viewer/tiling.h"
#include "frontends/viewer/view_settings.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

namespace facet {

struct FrameResources {
    SceneTextures textures;
    Bounds bounds;
    DrawScratch scratch;
};

FrameResources prepareFrameResources(const Scene& scene);

Camera frameCamera(const Scene& scene, const FrameResources& resources,
                   const ViewSettings& settings, int width, int height);

void renderFrame(Renderer& renderer, const Scene& scene, const ViewSettings& settings, int width,
                 int height, FrameResources& resources, Framebuffer& fb);

void renderFrameInCell(Renderer& renderer, const Scene& scene, const ViewSettings& settings,
                       const CellRect& cell, FrameResources& resources, Framebuffer& fb);

} // namespace facet
