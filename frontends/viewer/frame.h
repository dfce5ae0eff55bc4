// frontends/viewer/frame.h: one picture of a scene from (scene, view settings, size), the same
// pixels in every front end.
//
// Contract
// - FrameResources is what a front end keeps for one loaded scene while it draws frames of it:
//   the textures prepared once (prepareFrameResources, frontends/viewer/scene_textures.h), its
//   bounds (sceneBounds, once: the camera fit needs them every frame), the draw scratch
//   (frontends/viewer/scene_draw.h DrawScratch), the display modes' edge-flag meshes and
//   feature edges (frontends/viewer/display_geometry.h, computed on the first frame of a mode
//   that needs them) and the --texture image with its mapping
//   (frontends/viewer/texture_mapping.h ModelTextureResources). The caller owns it; it must belong
//   to the scene it was prepared for and outlive the frames drawn with it.
// - frameCamera() is renderCamera(scene, resources.bounds, settings, chooseViewpoint(scene,
//   resources.bounds, settings, width / height).viewpoint, width / height)
//   (frontends/viewer/view_settings.h); renderFrame() resizes `fb` to
//   stereoImageWidth(settings.stereo, width) x height when it has another size (allocation only
//   then) and draws renderScene() with that camera and frameDrawSettings(), or, for stereo and
//   anti-aliasing, renderStereoFrame() (frontends/viewer/stereo.h) with them. The `facet render`
//   command draws with it, so a window that fills the same ViewSettings gets byte-identical
//   pixels.
// - frameDrawSettings() is drawSettings(scene, settings, &resources.textures) with the model
//   texture of settings.texture (frontends/viewer/texture_mapping.h prepareModelTexture():
//   prepared on the first frame that asks for it, reused while settings.texture and settings.up
//   stay the same; a front end that wants to report an unreadable image calls it first) and the
//   display mode's geometry (prepareDisplayGeometry()); cameraDrawSettings() adds what depends
//   on the frame's camera: the fog (frontends/viewer/fog_settings.h resolveFog), the floor grid
//   (frontends/viewer/floor_grid.h prepareFloorGrid) and the cut planes
//   (frontends/viewer/cut_sections.h resolveCutSections). renderFrame() and renderFrameInCell()
//   draw with it.
// - renderFrameInCell(): the frame of cell.width x cell.height drawn into `cell` of fb, a sheet
//   (frontends/viewer/tiling.h): renderScene() with the cell; fb keeps its size (it must
//   contain the cell) and nothing outside the cell changes. At cell (0, 0) of a framebuffer of
//   the cell's size the pixels are renderFrame()'s; elsewhere window coordinates differ by the
//   cell's offset, which can move a vertex's 1/256-pixel snap (a few edge pixels differ).
// - `camera` given (an interactive camera, frontends/viewer/view_controller.h): renderFrame()
//   and renderFrameInCell() draw from it instead of frameCamera(); everything else is the same.
// - width and height are at least 1. Errors: what renderScene() throws (std::out_of_range for
//   a corrupt Scene), what prepareModelTexture() throws (the image cannot be read).
// - Not thread-safe: one Renderer, one FrameResources and one Framebuffer per thread.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/scene_draw.h"
#include "frontends/viewer/scene_textures.h"
#include "frontends/viewer/stereo.h"
#include "frontends/viewer/texture_mapping.h"
#include "frontends/viewer/tiling.h"
#include "frontends/viewer/view_settings.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"

namespace facet {

struct FrameResources {
    SceneTextures textures;
    Bounds bounds;
    DrawScratch scratch;
    DisplayGeometry display;            // what the display mode needs, filled on its first frame
    ModelTextureResources modelTexture; // ViewSettings::texture for this scene
    StereoResources stereo; // the passes' grey copies and eye picture (frontends/viewer/stereo.h)
    FloorGridLines grid;    // --grid's lines, rebuilt per frame in place
};

FrameResources prepareFrameResources(const Scene& scene);

DrawSettings cameraDrawSettings(const Scene& scene, const ViewSettings& settings,
                                const Camera& camera, FrameResources& resources);

DrawSettings frameDrawSettings(const Scene& scene, const ViewSettings& settings,
                               FrameResources& resources);

Camera frameCamera(const Scene& scene, const FrameResources& resources,
                   const ViewSettings& settings, int width, int height);

void renderFrame(Renderer& renderer, const Scene& scene, const ViewSettings& settings, int width,
                 int height, FrameResources& resources, Framebuffer& fb,
                 const Camera* camera = nullptr);

void renderFrameInCell(Renderer& renderer, const Scene& scene, const ViewSettings& settings,
                       const CellRect& cell, FrameResources& resources, Framebuffer& fb,
                       const Camera* camera = nullptr);

} // namespace facet
