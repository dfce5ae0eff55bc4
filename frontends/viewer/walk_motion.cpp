#include "frontends/viewer/walk_motion.h"

#include "frontends/viewer/floor_grid.h"

#include <cmath>

namespace facet {

namespace {

Camera turnedAboutEye(const Camera& camera, glm::vec3 axis, float degrees) {
    Camera turned = camera;
    turned.focalPoint =
        camera.position + rotateAboutAxis(camera.focalPoint - camera.position, axis, degrees);
    turned.viewUp = rotateAboutAxis(camera.viewUp, axis, degrees);
    return turned;
}

// The part of v across U (on the floor), unit length; zero when v is vertical.
glm::vec3 floorDirection(glm::vec3 v, glm::vec3 up) {
    const glm::vec3 across = v - glm::dot(v, up) * up;
    const float length = glm::length(across);
    return length > 1e-6f * glm::length(v) ? across / length : glm::vec3(0.0f);
}

} // namespace

float walkStepLength(const Bounds& bounds, UpAxis up) {
    return floorGridLayout(bounds, up).modelSize * kWalkStepFraction;
}

Camera walkMotion(const Camera& camera, glm::vec3 up, WalkMove move, float stepLength) {
    const glm::vec3 forward = glm::normalize(camera.focalPoint - camera.position);
    switch (move) {
    case WalkMove::Forward:
    case WalkMove::Back: {
        glm::vec3 along = floorDirection(forward, up);
        if (along == glm::vec3(0.0f)) along = floorDirection(camera.viewUp, up);
        const glm::vec3 step = along * (move == WalkMove::Forward ? stepLength : -stepLength);
        Camera moved = camera;
        moved.position += step;
        moved.focalPoint += step;
        return moved;
    }
    case WalkMove::TurnLeft:
        return turnedAboutEye(camera, up, kWalkTurnDegrees);
    case WalkMove::TurnRight:
        return turnedAboutEye(camera, up, -kWalkTurnDegrees);
    case WalkMove::LookUp:
    case WalkMove::LookDown: {
        const glm::vec3 right = glm::cross(forward, up);
        const float length = glm::length(right);
        if (!(length > 1e-6f)) return camera;
        const Camera turned =
            turnedAboutEye(camera, right / length,
                           move == WalkMove::LookUp ? kWalkLookDegrees : -kWalkLookDegrees);
        const glm::vec3 after = glm::normalize(turned.focalPoint - turned.position);
        const float limit = std::sin(glm::radians(kWalkMaxLookDegrees + 0.5f * kWalkLookDegrees));
        return std::abs(glm::dot(after, up)) > limit ? camera : turned;
    }
    }
    return camera;
}

} // namespace facet
