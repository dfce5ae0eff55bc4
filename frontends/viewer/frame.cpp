#include "frontends/viewer/frame.h"

namespace facet {

FrameResources prepareFrameResources(const Scene& scene) {
    FrameResources resources;
    resources.textures = prepareSceneTextures(scene);
    resources.bounds = sceneBounds(scene);
    return resources;
}

Camera frameCamera(const Scene& scene, const FrameResources& resources,
                   const ViewSettings& settings, int width, int height) {
    float aspect = static_cast<float>(width) / static_cast<float>(height);
    return renderCamera(scene, resources.bounds, settings, startViewpoint(scene, settings), aspect);
}

void renderFrame(Renderer& renderer, const Scene& scene, const ViewSettings& settings, int width,
                 int height, FrameResources& resources, Framebuffer& fb) {
    if (fb.width != width || fb.height != height) fb.resize(width, height);
    const Camera camera = frameCamera(scene, resources, settings, width, height);
    const DrawSettings draw = drawSettings(scene, settings, &resources.textures);
    renderScene(renderer, fb, scene, camera, draw, resources.scratch);
}

void renderFrameInCell(Renderer& renderer, const Scene& scene, const ViewSettings& settings,
                       const CellRect& cell, FrameResources& resources, Framebuffer& fb) {
    const Camera camera = frameCamera(scene, resources, settings, cell.width, cell.height);
    const DrawSettings draw = drawSettings(scene, settings, &resources.textures);
    renderScene(renderer, fb, scene, camera, draw, resources.scratch, &cell);
}

} // namespace facet
