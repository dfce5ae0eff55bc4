// frontends/viewer/frame.h: one picture of a scene from (scene, view settings, size), the same
// pixels in every front end.
//
// Contract
// - FrameResources is what a front end keeps for one loaded scene while it draws frames of it:
//   the textures prepared once (prepareFrameResources, frontends/viewer/scene_textures.h), its
//   bounds (sceneBounds, once: the camera fit needs them every frame) and the draw scratch
//   (frontends/viewer/scene_draw.h DrawScratch). The caller owns it; it must belong to the scene it
//   was prepared for and outlive the frames drawn with it.
// - frameCamera() is renderCamera(scene, resources.bounds, settings, chooseViewpoint(scene,
//   resources.bounds, settings, width / height).viewpoint, width / height)
//   (frontends/viewer/view_settings.h); renderFrame() resizes `fb` to width x height when it has
//   another size (allocation only then) and draws renderScene() with that camera and
//   drawSettings(scene, settings, &resources.textures), plus the fog for that camera
//   (frontends/viewer/fog_settings.h resolveFog) and the floor grid
//   (frontends/viewer/floor_grid.h prepareFloorGrid). The `facet render` command
//   draws with it, so a window that fills the same ViewSettings gets byte-identical pixels.
// - width and height are at least 1. Errors: what renderScene() throws (std::out_of_range for
//   a corrupt Scene).
// - Not thread-safe: one Renderer, one FrameResources and one Framebuffer per thread.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/scene_draw.h"
#include "frontends/viewer/scene_textures.h"
#include "frontends/viewer/view_settings.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

namespace facet {

struct FrameResources {
    SceneTextures textures;
    Bounds bounds;
    DrawScratch scratch;
    FloorGridLines grid; // --grid's lines, rebuilt per frame in place
};

FrameResources prepareFrameResources(const Scene& scene);

Camera frameCamera(const Scene& scene, const FrameResources& resources,
                   const ViewSettings& settings, int width, int height);

void renderFrame(Renderer& renderer, const Scene& scene, const ViewSettings& settings, int width,
                 int height, FrameResources& resources, Framebuffer& fb);

} // namespace facet
