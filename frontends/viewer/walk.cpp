#include "frontends/viewer/walk.h"

#include "frontends/viewer/floor_grid.h"

#include <algorithm>

namespace facet {

float walkEyeHeight(const Bounds& bounds, UpAxis up, std::optional<float> avatarHeight) {
    if (avatarHeight && *avatarHeight > 0) return *avatarHeight;
    const FloorGridLayout grid = floorGridLayout(bounds, up);
    float height = 0;
    if (!bounds.empty) {
        const float a = glm::dot(bounds.min, grid.up), b = glm::dot(bounds.max, grid.up);
        height = std::max(a, b) - std::min(a, b);
    }
    if (!(height > 0)) height = grid.modelSize;
    return height / 3.0f;
}

Camera walkCamera(const Bounds& bounds, UpAxis up, std::optional<float> avatarHeight,
                  float viewAngleDegrees) {
    const FloorGridLayout grid = floorGridLayout(bounds, up);
    const glm::vec3 eyeLift = grid.up * walkEyeHeight(bounds, up, avatarHeight);
    const float frontEdge = float(grid.lastDepth) * grid.spacing;
    Camera camera;
    camera.position = floorPoint(grid, grid.centerAcross, frontEdge) + eyeLift;
    camera.focalPoint = floorPoint(grid, grid.centerAcross, grid.centerDepth) + eyeLift;
    camera.viewUp = grid.up;
    camera.viewAngle = viewAngleDegrees;
    fitClippingRange(camera, bounds);
    return camera;
}

} // namespace facet
