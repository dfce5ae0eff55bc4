#include "frontends/viewer/frame.h"

#include "frontends/viewer/cut_sections.h"

namespace facet {

FrameResources prepareFrameResources(const Scene& scene) {
    FrameResources resources;
    resources.textures = prepareSceneTextures(scene);
    resources.bounds = sceneBounds(scene);
    return resources;
}

DrawSettings frameDrawSettings(const Scene& scene, const ViewSettings& settings,
                               FrameResources& resources) {
    DrawSettings draw = drawSettings(scene, settings, &resources.textures);
    prepareModelTexture(resources.modelTexture, scene, resources.bounds, settings.texture,
                        settings.up);
    if (modelTextureActive(resources.modelTexture)) draw.modelTexture = &resources.modelTexture;
    prepareDisplayGeometry(resources.display, scene, settings.display);
    draw.display.geometry = &resources.display;
    return draw;
}

Camera frameCamera(const Scene& scene, const FrameResources& resources,
                   const ViewSettings& settings, int width, int height) {
    float aspect = static_cast<float>(width) / static_cast<float>(height);
    const ViewpointChoice start = chooseViewpoint(scene, resources.bounds, settings, aspect);
    return renderCamera(scene, resources.bounds, settings, start.viewpoint, aspect);
}

DrawSettings cameraDrawSettings(const Scene& scene, const ViewSettings& settings,
                                const Camera& camera, FrameResources& resources) {
    DrawSettings draw = frameDrawSettings(scene, settings, resources);
    draw.fog = resolveFog(settings.fog, camera, resources.bounds, glm::vec3(draw.background));
    draw.grid = prepareFloorGrid(settings.grid, resources.bounds, settings.up, resources.grid);
    draw.cut = resolveCutSections(settings.cut, scene, resources.bounds, draw.material,
                                  draw.overrideFileMaterials);
    return draw;
}

void renderFrame(Renderer& renderer, const Scene& scene, const ViewSettings& settings, int width,
                 int height, FrameResources& resources, Framebuffer& fb, const Camera* given) {
    const int imageWidth = stereoImageWidth(settings.stereo, width);
    if (fb.width != imageWidth || fb.height != height) fb.resize(imageWidth, height);
    const Camera camera = given ? *given : frameCamera(scene, resources, settings, width, height);
    const DrawSettings draw = cameraDrawSettings(scene, settings, camera, resources);
    if (needsFramePasses(settings.stereo))
        renderStereoFrame(renderer, scene, camera, draw, settings.stereo, resources.stereo,
                          resources.scratch, width, height, fb);
    else
        renderScene(renderer, fb, scene, camera, draw, resources.scratch);
}

void renderFrameInCell(Renderer& renderer, const Scene& scene, const ViewSettings& settings,
                       const CellRect& cell, FrameResources& resources, Framebuffer& fb,
                       const Camera* given) {
    const Camera camera =
        given ? *given : frameCamera(scene, resources, settings, cell.width, cell.height);
    const DrawSettings draw = cameraDrawSettings(scene, settings, camera, resources);
    renderScene(renderer, fb, scene, camera, draw, resources.scratch, &cell);
}

} // namespace facet
