#include "frontends/viewer/fog_settings.h"

#include <algorithm>

namespace facet {

FogDistances defaultFogDistances(const Camera& camera, const Bounds& bounds) {
    const BoundingSphere sphere = boundingSphere(bounds);
    const glm::vec3 forward = camera.focalPoint - camera.position;
    const float length = glm::length(forward);
    const glm::vec3 view = length > 0 ? forward / length : glm::vec3(0, 0, -1);
    const float centreDepth = glm::dot(sphere.center - camera.position, view);
    FogDistances d;
    d.start = std::max(0.0f, centreDepth - sphere.radius);
    d.end = centreDepth + sphere.radius;
    if (!(d.end > 0.0f)) d.end = sphere.radius;
    d.density = 1.0f / d.end;
    return d;
}

std::optional<Fog> resolveFog(const FogSettings& settings, const Camera& camera,
                              const Bounds& bounds, glm::vec3 background) {
    if (settings.none) return Fog{}; // disabled: not even the file's
    if (!settings.mode) return std::nullopt;
    const FogDistances defaults = defaultFogDistances(camera, bounds);
    Fog fog;
    fog.enabled = true;
    fog.mode = *settings.mode;
    fog.start = settings.start.value_or(defaults.start);
    fog.end = settings.end.value_or(defaults.end);
    fog.density = settings.density.value_or(defaults.density);
    fog.color = glm::vec4(settings.color.value_or(background), 1.0f);
    return fog;
}

} // namespace facet
