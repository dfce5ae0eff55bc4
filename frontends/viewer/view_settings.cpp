#include "frontends/viewer/view_settings.h"

#include <algorithm>
#include <cctype>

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

Camera renderCamera(const Scene& scene, const ViewSettings& settings,
                    std::optional<std::size_t> viewpoint, float aspect) {
    return renderCamera(scene, sceneBounds(scene), settings, viewpoint, aspect);
}

Camera renderCamera(const Scene& scene, const Bounds& bounds, const ViewSettings& settings,
                    std::optional<std::size_t> viewpoint, float aspect) {
    if (viewpoint && *viewpoint < scene.viewpoints.size()) {
        Camera start =
            viewpointCamera(scene.viewpoints[*viewpoint], scene.format == "vrml1", bounds, aspect);
        return overrideCamera(start, bounds, settings.camera);
    }
    return resolveCamera(bounds, settings.standardView.value_or(ViewName::Front), settings.up,
                         settings.camera, aspect);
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
