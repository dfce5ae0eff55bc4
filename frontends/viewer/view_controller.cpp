#include "frontends/viewer/view_controller.h"

#include "frontends/viewer/floor_grid.h"

#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <utility>

namespace facet {

namespace {

struct CameraAxes {
    glm::vec3 forward; // unit, eye towards focal point
    glm::vec3 up;      // unit, perpendicular to forward
    glm::vec3 right;   // forward x up
};

CameraAxes cameraAxes(const Camera& camera) {
    CameraAxes axes;
    axes.forward = glm::normalize(camera.focalPoint - camera.position);
    glm::vec3 up = camera.viewUp - glm::dot(camera.viewUp, axes.forward) * axes.forward;
    axes.up = glm::normalize(up);
    axes.right = glm::cross(axes.forward, axes.up);
    return axes;
}

// The half height of the picture at the focal plane, in model units.
float focalHalfHeight(const Camera& camera) {
    return camera.orthographic ? camera.orthographicHalfHeight : focalPlaneHalfHeight(camera);
}

Camera turnedAbout(const Camera& camera, glm::vec3 pivot, glm::vec3 axis, float degrees) {
    Camera turned = camera;
    turned.position = pivot + rotateAboutAxis(camera.position - pivot, axis, degrees);
    turned.focalPoint = pivot + rotateAboutAxis(camera.focalPoint - pivot, axis, degrees);
    turned.viewUp = rotateAboutAxis(camera.viewUp, axis, degrees);
    return turned;
}

} // namespace

std::optional<MouseMap> parseMouseMap(std::string_view text) {
    if (text == "modern") return MouseMap::Modern;
    if (text == "thesis") return MouseMap::Thesis;
    return std::nullopt;
}

CameraMotion dragMotion(MouseMap map, MouseButtons buttons, bool shift) {
    if (map == MouseMap::Modern) {
        if (buttons.middle) return CameraMotion::Pan;
        if (buttons.left && !buttons.right) return shift ? CameraMotion::Pan : CameraMotion::Rotate;
        if (buttons.right && !buttons.left) return CameraMotion::Zoom;
        return CameraMotion::None;
    }
    // The thesis' map: both buttons rotate, so that is checked before either alone.
    if (buttons.left && buttons.right) return CameraMotion::Rotate;
    if (buttons.left || buttons.middle) return CameraMotion::Pan;
    if (buttons.right) return CameraMotion::Zoom;
    return CameraMotion::None;
}

Camera orbitCamera(const Camera& camera, glm::vec3 pivot, glm::vec2 deltaPixels, int height) {
    const float perPixel = kOrbitDegreesPerHeight / static_cast<float>(height);
    const CameraAxes axes = cameraAxes(camera);
    Camera turned = camera;
    turned.viewUp = axes.up;
    turned = turnedAbout(turned, pivot, axes.up, -deltaPixels.x * perPixel);
    const CameraAxes after = cameraAxes(turned);
    return turnedAbout(turned, pivot, after.right, -deltaPixels.y * perPixel);
}

Camera panCamera(const Camera& camera, glm::vec2 deltaPixels, int height) {
    const float unitsPerPixel = 2.0f * focalHalfHeight(camera) / static_cast<float>(height);
    const CameraAxes axes = cameraAxes(camera);
    const glm::vec3 move = (axes.up * deltaPixels.y - axes.right * deltaPixels.x) * unitsPerPixel;
    Camera moved = camera;
    moved.position += move;
    moved.focalPoint += move;
    return moved;
}

Camera dollyCamera(const Camera& camera, float factor) {
    Camera moved = camera;
    moved.position = camera.focalPoint + (camera.position - camera.focalPoint) * factor;
    moved.orthographicHalfHeight = camera.orthographicHalfHeight * factor;
    return moved;
}

glm::vec3 focalPlanePoint(const Camera& camera, glm::vec2 cursorPixels, int width, int height) {
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const float ndcX = 2.0f * cursorPixels.x / static_cast<float>(width) - 1.0f;
    const float ndcY = 1.0f - 2.0f * cursorPixels.y / static_cast<float>(height);
    const float halfHeight = focalHalfHeight(camera);
    const CameraAxes axes = cameraAxes(camera);
    return camera.focalPoint + axes.right * (ndcX * halfHeight * aspect) +
           axes.up * (ndcY * halfHeight);
}

Camera zoomTowardCursor(const Camera& camera, float factor, glm::vec2 cursorPixels, int width,
                        int height) {
    const glm::vec3 fixed = focalPlanePoint(camera, cursorPixels, width, height);
    Camera moved = camera;
    moved.position = fixed + (camera.position - fixed) * factor;
    moved.focalPoint = fixed + (camera.focalPoint - fixed) * factor;
    moved.orthographicHalfHeight = camera.orthographicHalfHeight * factor;
    return moved;
}

float dragZoomFactor(float deltaYPixels, int height) {
    return std::exp2(4.0f * deltaYPixels / static_cast<float>(height));
}

float wheelZoomFactor(float notches) {
    return std::pow(kWheelZoomStep, notches);
}

std::optional<glm::vec3> unprojectDepth(const Camera& camera, int windowX, int windowY, float depth,
                                        int width, int height) {
    if (!(depth < 1.0f)) return std::nullopt;
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::mat4 inverse = glm::inverse(projectionMatrix(camera, aspect) * viewMatrix(camera));
    // 2.12 backwards: window -> normalized device coordinates (viewport 0,0,W,H, depth range
    // 0..1) -> clip -> world.
    const glm::vec4 ndc(
        2.0f * (static_cast<float>(windowX) + 0.5f) / static_cast<float>(width) - 1.0f,
        2.0f * (static_cast<float>(windowY) + 0.5f) / static_cast<float>(height) - 1.0f,
        2.0f * depth - 1.0f, 1.0f);
    const glm::vec4 world = inverse * ndc;
    if (!(std::abs(world.w) > 0.0f)) return std::nullopt;
    const glm::vec3 point = glm::vec3(world) / world.w;
    if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z))
        return std::nullopt;
    return point;
}

ViewController makeViewController(const ViewSettings& start, const Bounds& bounds) {
    ViewController controller;
    controller.start = start;
    controller.settings = start;
    controller.bounds = bounds;
    controller.pivot = bounds.center();
    return controller;
}

Camera drawCamera(const ViewController& controller, const Camera& camera) {
    Camera drawn = camera;
    const ViewSettings& settings = controller.settings;
    if (settings.camera.clippingRange) {
        drawn.nearPlane = settings.camera.clippingRange->x;
        drawn.farPlane = settings.camera.clippingRange->y;
        return drawn;
    }
    Bounds enclosed = controller.bounds;
    if (settings.grid.enabled)
        enclosed.extend(floorGridBounds(floorGridLayout(controller.bounds, settings.up)));
    fitClippingRange(drawn, enclosed);
    return drawn;
}

void applyDrag(ViewController& controller, const Camera& current, CameraMotion motion,
               glm::vec2 deltaPixels, int width, int height) {
    (void)width;
    switch (motion) {
    case CameraMotion::None:
        return;
    case CameraMotion::Rotate:
        controller.camera = orbitCamera(current, controller.pivot, deltaPixels, height);
        return;
    case CameraMotion::Pan:
        controller.camera = panCamera(current, deltaPixels, height);
        return;
    case CameraMotion::Zoom:
        controller.camera = dollyCamera(current, dragZoomFactor(deltaPixels.y, height));
        return;
    }
}

void applyWheel(ViewController& controller, const Camera& current, float notches,
                glm::vec2 cursorPixels, int width, int height) {
    if (notches == 0.0f) return;
    controller.camera =
        zoomTowardCursor(current, wheelZoomFactor(notches), cursorPixels, width, height);
}

void recentre(ViewController& controller, const Camera& current, glm::vec3 point) {
    const CameraAxes axes = cameraAxes(current);
    const glm::vec3 offset = point - current.focalPoint;
    const glm::vec3 across = offset - glm::dot(offset, axes.forward) * axes.forward;
    Camera moved = current;
    moved.position += across;
    moved.focalPoint += across;
    controller.camera = moved;
    controller.pivot = point;
}

void fitView(ViewController& controller, const Camera& current, float aspect) {
    const CameraAxes axes = cameraAxes(current);
    Camera fitted = fitCamera(controller.bounds, ViewDirection{-axes.forward, axes.up},
                              current.viewAngle, aspect);
    fitted.orthographic = current.orthographic;
    if (fitted.orthographic) fitOrthographic(fitted, controller.bounds, aspect);
    controller.camera = fitted;
    controller.pivot = controller.bounds.center();
}

void chooseView(ViewController& controller, ViewName view) {
    ViewSettings settings = controller.start;
    settings.standardView = view;
    settings.viewpoint.reset();
    settings.camera.position.reset();
    settings.camera.focalPoint.reset();
    settings.camera.viewUp.reset();
    settings.camera.azimuthDegrees.reset();
    settings.camera.elevationDegrees.reset();
    settings.camera.walk = false;
    controller.settings = settings;
    controller.camera.reset();
    controller.pivot = controller.bounds.center();
}

void resetView(ViewController& controller) {
    controller.settings = controller.start;
    controller.camera.reset();
    controller.pivot = controller.bounds.center();
}

std::optional<KeyAction> keyAction(std::string_view keyName) {
    static constexpr std::array<ViewName, 7> kViews = {
        ViewName::Front, ViewName::Back,   ViewName::Left, ViewName::Right,
        ViewName::Top,   ViewName::Bottom, ViewName::Iso};
    std::string_view digit = keyName;
    if (digit.substr(0, 7) == "Keypad ") digit.remove_prefix(7);
    if (digit.size() == 1 && digit[0] >= '1' && digit[0] <= '7')
        return KeyAction{KeyAction::Kind::View, kViews[std::size_t(digit[0] - '1')]};
    if (keyName == "R" || keyName == "Home") return KeyAction{KeyAction::Kind::Reset};
    if (keyName == "S" || keyName == "F2") return KeyAction{KeyAction::Kind::Screenshot};
    if (keyName == "P") return KeyAction{KeyAction::Kind::PrintCommand};
    if (keyName == "F5") return KeyAction{KeyAction::Kind::Reload};
    if (keyName == "F12") return KeyAction{KeyAction::Kind::WindowScreenshot};
    if (keyName == "F1" || keyName == "H") return KeyAction{KeyAction::Kind::Help};
    if (keyName == "Escape" || keyName == "Q") return KeyAction{KeyAction::Kind::Quit};
    return std::nullopt;
}

} // namespace facet
