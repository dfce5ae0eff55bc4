#include "frontends/camera.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <utility>

namespace facet {

namespace {

std::string lowercase(std::string_view text) {
    std::string s(text);
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// Each value with the name upAxisName / viewNameString give it; parsing ignores case.
template <class Enum, std::size_t N>
using NameTable = std::array<std::pair<Enum, std::string_view>, N>;

constexpr NameTable<UpAxis, 6> kUpAxisNames{{{UpAxis::PosX, "+X"},
                                             {UpAxis::NegX, "-X"},
                                             {UpAxis::PosY, "+Y"},
                                             {UpAxis::NegY, "-Y"},
                                             {UpAxis::PosZ, "+Z"},
                                             {UpAxis::NegZ, "-Z"}}};

constexpr NameTable<ViewName, 7> kViewNames{{{ViewName::Front, "front"},
                                             {ViewName::Back, "back"},
                                             {ViewName::Top, "top"},
                                             {ViewName::Bottom, "bottom"},
                                             {ViewName::Left, "left"},
                                             {ViewName::Right, "right"},
                                             {ViewName::Iso, "iso"}}};

template <class Enum, std::size_t N>
std::optional<Enum> valueNamed(const NameTable<Enum, N>& table, const std::string& lowercaseName) {
    for (const auto& [value, name] : table)
        if (lowercase(name) == lowercaseName) return value;
    return std::nullopt;
}

template <class Enum, std::size_t N>
std::string nameOf(const NameTable<Enum, N>& table, Enum value, std::string_view fallback) {
    for (const auto& [v, name] : table)
        if (v == value) return std::string(name);
    return std::string(fallback);
}

constexpr float kClipMargin = 0.01f; // of the radius, on both near and far

// Any unit vector perpendicular to `direction` (which is unit length), preferring `wanted`.
glm::vec3 perpendicularUp(glm::vec3 direction, glm::vec3 wanted, glm::vec3 fallback) {
    auto usable = [&](glm::vec3 v) {
        float len = glm::length(v);
        return len > 0 && glm::length(glm::cross(direction, v / len)) > 1e-3f;
    };
    if (usable(wanted)) return wanted;
    if (usable(fallback)) return fallback;
    for (glm::vec3 axis : {glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, 0, 0)})
        if (usable(axis)) return axis;
    return glm::vec3(0, 1, 0); // unreachable for a unit direction
}

} // namespace

std::optional<UpAxis> parseUpAxis(std::string_view text) {
    std::string s = lowercase(text);
    if (s.size() == 1) s = "+" + s;
    return valueNamed(kUpAxisNames, s);
}

std::string upAxisName(UpAxis up) {
    return nameOf(kUpAxisNames, up, "+Y");
}

std::optional<ViewName> parseViewName(std::string_view text) {
    std::string s = lowercase(text);
    if (s == "isometric") return ViewName::Iso;
    return valueNamed(kViewNames, s);
}

std::string viewNameString(ViewName view) {
    return nameOf(kViewNames, view, "front");
}

ModelFrame modelFrame(UpAxis up) {
    glm::vec3 u, f;
    switch (up) {
    case UpAxis::PosY:
        u = {0, 1, 0}, f = {0, 0, 1};
        break;
    case UpAxis::NegY:
        u = {0, -1, 0}, f = {0, 0, 1};
        break;
    case UpAxis::PosZ:
        u = {0, 0, 1}, f = {0, -1, 0};
        break;
    case UpAxis::NegZ:
        u = {0, 0, -1}, f = {0, -1, 0};
        break;
    case UpAxis::PosX:
        u = {1, 0, 0}, f = {0, 0, 1};
        break;
    case UpAxis::NegX:
        u = {-1, 0, 0}, f = {0, 0, 1};
        break;
    }
    return {glm::cross(u, f), u, f};
}

ViewDirection viewDirection(ViewName view, UpAxis up) {
    ModelFrame m = modelFrame(up);
    switch (view) {
    case ViewName::Front:
        return {m.toward, m.up};
    case ViewName::Back:
        return {-m.toward, m.up};
    case ViewName::Right:
        return {m.right, m.up};
    case ViewName::Left:
        return {-m.right, m.up};
    case ViewName::Top:
        return {m.up, -m.toward};
    case ViewName::Bottom:
        return {-m.up, m.toward};
    case ViewName::Iso:
        return {glm::normalize(m.right + m.up + m.toward), m.up};
    }
    return {m.toward, m.up};
}

BoundingSphere boundingSphere(const Bounds& bounds) {
    if (bounds.empty) return {glm::vec3(0), 1.0f};
    BoundingSphere s{bounds.center(), 0.5f * glm::length(bounds.size())};
    if (!(s.radius > 0)) {
        // A single point: any radius shows it; keep it on the scale of the coordinates so that
        // far/near stay representable.
        float magnitude =
            std::max({std::abs(s.center.x), std::abs(s.center.y), std::abs(s.center.z)});
        s.radius = magnitude > 0 ? magnitude * 1e-3f : 1.0f;
    }
    return s;
}

void fitClippingRange(Camera& camera, const BoundingSphere& sphere) {
    glm::vec3 viewDir = glm::normalize(camera.focalPoint - camera.position);
    float depth = glm::dot(sphere.center - camera.position, viewDir); // of the centre, eye space
    float margin = kClipMargin * sphere.radius;
    float farPlane = depth + sphere.radius + margin;
    if (!(farPlane > 0)) farPlane = sphere.radius; // the model is behind the eye: nothing to see
    float nearPlane = depth - sphere.radius - margin;
    nearPlane = std::max(nearPlane, farPlane * 1e-4f);
    camera.nearPlane = nearPlane;
    camera.farPlane = farPlane;
}

Camera fitCamera(const Bounds& bounds, ViewName view, UpAxis up, float viewAngleDegrees,
                 float aspect) {
    BoundingSphere sphere = boundingSphere(bounds);
    ViewDirection dir = viewDirection(view, up);
    // The sphere fits a cone of half-angle a when radius <= distance * sin(a); the viewport's
    // narrower half-angle decides (horizontal: tan(h) = aspect * tan(fovy / 2)).
    float halfVertical = glm::radians(viewAngleDegrees) * 0.5f;
    float halfHorizontal = std::atan(aspect * std::tan(halfVertical));
    float halfAngle = std::min(halfVertical, halfHorizontal);
    float distance = sphere.radius / std::sin(halfAngle);

    Camera camera;
    camera.focalPoint = sphere.center;
    camera.position = sphere.center + dir.towardEye * distance;
    camera.viewUp = dir.viewUp;
    camera.viewAngle = viewAngleDegrees;
    fitClippingRange(camera, sphere);
    return camera;
}

Camera resolveCamera(const Bounds& bounds, ViewName view, UpAxis up, const CameraOverrides& o,
                     float aspect) {
    float viewAngle = o.viewAngle.value_or(30.0f);
    Camera fitted = fitCamera(bounds, view, up, viewAngle, aspect);
    Camera camera = fitted;
    if (o.position && o.focalPoint) {
        camera.position = *o.position;
        camera.focalPoint = *o.focalPoint;
    } else if (o.focalPoint) {
        camera.focalPoint = *o.focalPoint;
        camera.position = *o.focalPoint + (fitted.position - fitted.focalPoint);
    } else if (o.position) {
        camera.position = *o.position;
    }
    if (camera.position == camera.focalPoint) // a position at the box centre: look along the view
        camera.focalPoint = camera.position - (fitted.position - fitted.focalPoint);

    glm::vec3 viewDir = glm::normalize(camera.focalPoint - camera.position);
    glm::vec3 wantedUp = o.viewUp.value_or(fitted.viewUp);
    ViewDirection fallback = viewDirection(view, up);
    // Looking straight down the view's up axis: the view's own "top" up is the natural choice.
    glm::vec3 alternative = glm::length(glm::cross(viewDir, fallback.viewUp)) > 1e-3f
                                ? fallback.viewUp
                                : viewDirection(ViewName::Top, up).viewUp;
    camera.viewUp = perpendicularUp(viewDir, wantedUp, alternative);

    if (o.clippingRange) {
        camera.nearPlane = o.clippingRange->x;
        camera.farPlane = o.clippingRange->y;
    } else {
        fitClippingRange(camera, boundingSphere(bounds));
    }
    return camera;
}

Camera viewpointCamera(const SceneViewpoint& viewpoint, bool fovIsVertical, const Bounds& bounds,
                       float aspect) {
    const glm::mat4& m = viewpoint.cameraToWorld;
    Camera camera;
    camera.position = glm::vec3(m * glm::vec4(0, 0, 0, 1));
    glm::vec3 forward = glm::vec3(m * glm::vec4(0, 0, -1, 0));
    glm::vec3 up = glm::vec3(m * glm::vec4(0, 1, 0, 0));
    float forwardLength = glm::length(forward);
    forward = forwardLength > 0 ? forward / forwardLength : glm::vec3(0, 0, -1);
    BoundingSphere sphere = boundingSphere(bounds);
    float depth = glm::dot(sphere.center - camera.position, forward);
    if (!(depth > 0)) depth = sphere.radius;
    camera.focalPoint = camera.position + forward * depth;
    camera.viewUp = perpendicularUp(forward, up, glm::vec3(0, 1, 0));
    float fov = std::clamp(viewpoint.fieldOfView, 1e-4f, 3.1f);
    float vertical = fov;
    if (!fovIsVertical && aspect < 1.0f) vertical = 2.0f * std::atan(std::tan(fov * 0.5f) / aspect);
    camera.viewAngle = std::clamp(glm::degrees(vertical), 1e-3f, 179.0f);
    fitClippingRange(camera, sphere);
    return camera;
}

Camera overrideCamera(const Camera& start, const Bounds& bounds, const CameraOverrides& o) {
    Camera camera = start;
    BoundingSphere sphere = boundingSphere(bounds);
    glm::vec3 offset = start.position - start.focalPoint;
    if (o.position && o.focalPoint) {
        camera.position = *o.position;
        camera.focalPoint = *o.focalPoint;
    } else if (o.focalPoint) {
        camera.focalPoint = *o.focalPoint;
        camera.position = *o.focalPoint + offset;
    } else if (o.position) {
        camera.position = *o.position;
        camera.focalPoint = sphere.center;
    }
    if (camera.position == camera.focalPoint) camera.focalPoint = camera.position - offset;
    glm::vec3 viewDir = glm::normalize(camera.focalPoint - camera.position);
    camera.viewUp = perpendicularUp(viewDir, o.viewUp.value_or(start.viewUp), start.viewUp);
    if (o.viewAngle) camera.viewAngle = *o.viewAngle;
    if (o.clippingRange) {
        camera.nearPlane = o.clippingRange->x;
        camera.farPlane = o.clippingRange->y;
    } else {
        fitClippingRange(camera, sphere);
    }
    return camera;
}

glm::mat4 viewMatrix(const Camera& camera) {
    return glm::lookAt(camera.position, camera.focalPoint, camera.viewUp);
}

glm::mat4 projectionMatrix(const Camera& camera, float aspect) {
    return glm::perspective(glm::radians(camera.viewAngle), aspect, camera.nearPlane,
                            camera.farPlane);
}

} // namespace facet
