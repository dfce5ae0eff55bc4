#include "frontends/viewer/view_settings.h"

#include "frontends/viewer/walk.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

namespace facet {

std::optional<std::size_t> findViewpoint(const Scene& scene, const std::string& which) {
    bool digits = !which.empty() && std::all_of(which.begin(), which.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
    });
    if (digits && which.size() < 10) {
        std::size_t n = std::stoul(which);
        if (n >= 1 && n <= scene.viewpoints.size()) return n - 1;
    }
    for (std::size_t i = 0; i < scene.viewpoints.size(); ++i)
        if (scene.viewpoints[i].description == which) return i;
    return std::nullopt;
}

std::optional<std::size_t> startViewpoint(const Scene& scene, const ViewSettings& settings) {
    if (settings.viewpoint) return findViewpoint(scene, *settings.viewpoint);
    if (!settings.standardView && !scene.viewpoints.empty()) return 0;
    return std::nullopt;
}

ViewpointChoice chooseViewpoint(const Scene& scene, const Bounds& bounds,
                                const ViewSettings& settings, float aspect) {
    ViewpointChoice choice;
    if (settings.camera.walk) return choice;
    choice.viewpoint = startViewpoint(scene, settings);
    if (!choice.viewpoint || *choice.viewpoint >= scene.viewpoints.size()) return choice;
    const SceneViewpoint& vp = scene.viewpoints[*choice.viewpoint];
    const Camera camera = viewpointCamera(vp, scene.format == "vrml1", bounds, aspect);
    const float coverage = boxCoverage(camera, bounds, aspect);
    if (coverage >= kMinViewpointCoverage) return choice;
    char percent[64];
    std::snprintf(percent, sizeof percent, "%.3g %%", double(coverage) * 100.0);
    std::string text = "viewpoint " + std::to_string(*choice.viewpoint + 1) + " \"" +
                       vp.description + "\" shows the model's bounding box on " + percent +
                       " of the picture (" + (coverage > 0 ? "too small" : "outside the view") +
                       "; a viewpoint in other units?): ";
    if (settings.viewpoint) {
        text += "drawn as --viewpoint asks";
    } else {
        text += "the fitted camera is used instead (--viewpoint " +
                std::to_string(*choice.viewpoint + 1) + " uses it anyway)";
        choice.viewpoint.reset();
    }
    choice.warning = text;
    return choice;
}

Camera renderCamera(const Scene& scene, const ViewSettings& settings,
                    std::optional<std::size_t> viewpoint, float aspect) {
    return renderCamera(scene, sceneBounds(scene), settings, viewpoint, aspect);
}

Camera renderCamera(const Scene& scene, const Bounds& bounds, const ViewSettings& settings,
                    std::optional<std::size_t> viewpoint, float aspect) {
    Camera camera;
    if (settings.camera.walk) {
        const Camera start = walkCamera(bounds, settings.up, scene.avatarHeight,
                                        settings.camera.viewAngle.value_or(30.0f));
        camera = overrideCamera(start, bounds, settings.camera);
    } else if (viewpoint && *viewpoint < scene.viewpoints.size()) {
        Camera start =
            viewpointCamera(scene.viewpoints[*viewpoint], scene.format == "vrml1", bounds, aspect);
        camera = overrideCamera(start, bounds, settings.camera);
    } else {
        camera = resolveCamera(bounds, settings.standardView.value_or(ViewName::Front), settings.up,
                               settings.camera, aspect);
    }
    if (settings.grid.enabled && !settings.camera.clippingRange) {
        Bounds drawn = floorGridBounds(floorGridLayout(bounds, settings.up));
        drawn.extend(bounds);
        fitClippingRange(camera, drawn);
    }
    return camera;
}

DrawSettings drawSettings(const Scene& scene, const ViewSettings& settings,
                          const SceneTextures* textures) {
    DrawSettings draw;
    draw.material = settings.material;
    draw.overrideFileMaterials = settings.overrideFileMaterials;
    draw.shading = settings.shading;
    draw.twoSidedLighting = settings.twoSidedLighting;
    draw.cull = settings.cull;
    glm::vec3 background =
        settings.background.value_or(scene.background.value_or(kDefaultBackground));
    draw.background = glm::vec4(background, 1.0f);
    draw.textures = textures;
    draw.display.mode = settings.display; // its geometry: frontends/viewer/frame.h
    return draw;
}

} // namespace facet
