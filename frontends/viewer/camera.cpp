#include "frontends/viewer/camera.h"

#include "formats/io/ascii_case.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <utility>

namespace facet {

namespace {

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
        if (asciiLowercase(name) == lowercaseName) return value;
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

// --camera-clipping-range when given, else near and far fitted to the box corners.
void applyClippingRange(Camera& camera, const CameraOverrides& o, const Bounds& bounds) {
    if (o.clippingRange) {
        camera.nearPlane = o.clippingRange->x;
        camera.farPlane = o.clippingRange->y;
    } else {
        fitClippingRange(camera, bounds);
    }
}

// The turn, then the projection (CameraOverrides): the last camera choices, before near/far.
void turnAndProject(Camera& camera, const CameraOverrides& o, const Bounds& bounds, float aspect,
                    bool explicitCamera) {
    if (o.azimuthDegrees || o.elevationDegrees)
        camera =
            turnCamera(camera, o.azimuthDegrees.value_or(0.0f), o.elevationDegrees.value_or(0.0f));
    if (!o.orthographic) return;
    camera.orthographic = true;
    if (explicitCamera)
        camera.orthographicHalfHeight = focalPlaneHalfHeight(camera);
    else
        fitOrthographic(camera, bounds, aspect);
    if (o.orthographicHalfHeight) camera.orthographicHalfHeight = *o.orthographicHalfHeight;
}

// sin and cos of an angle in degrees; exact for multiples of 90 degrees, so that a quarter turn
// of a standard view gives exactly another standard view.
void sinCosDegrees(double degrees, double& sine, double& cosine) {
    double reduced = std::fmod(degrees, 360.0); // exact
    if (reduced < 0) reduced += 360.0;
    if (reduced == 0.0 || reduced == 90.0 || reduced == 180.0 || reduced == 270.0) {
        const int quarter = static_cast<int>(reduced / 90.0);
        constexpr double kSine[4] = {0, 1, 0, -1};
        sine = kSine[quarter];
        cosine = kSine[(quarter + 1) % 4];
        return;
    }
    const double radians = reduced * (3.14159265358979323846 / 180.0);
    sine = std::sin(radians);
    cosine = std::cos(radians);
}

// v / |v|: exact for axis-aligned vectors, which glm::normalize's inverse square root is not.
glm::vec3 unit(glm::vec3 v) {
    return v / glm::length(v);
}

} // namespace

std::optional<UpAxis> parseUpAxis(std::string_view text) {
    std::string s = asciiLowercase(text);
    if (s.size() == 1) s = "+" + s;
    return valueNamed(kUpAxisNames, s);
}

std::string upAxisName(UpAxis up) {
    return nameOf(kUpAxisNames, up, "+Y");
}

std::optional<ViewName> parseViewName(std::string_view text) {
    std::string s = asciiLowercase(text);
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

void fitClippingRange(Camera& camera, const Bounds& bounds) {
    const glm::vec3 viewDir = glm::normalize(camera.focalPoint - camera.position);
    const glm::vec3 lo = bounds.empty ? glm::vec3(0) : bounds.min;
    const glm::vec3 hi = bounds.empty ? glm::vec3(0) : bounds.max;
    float nearest = 0, farthest = 0;
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 corner(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
        const float depth = glm::dot(corner - camera.position, viewDir); // eye space, forwards
        nearest = k == 0 ? depth : std::min(nearest, depth);
        farthest = k == 0 ? depth : std::max(farthest, depth);
    }
    // The margin is 1 % of the half diagonal or of the plane's own depth, whichever is larger:
    // window depth resolution near a plane falls with its depth, and a corner must stay clear of
    // the plane after rounding.
    const float radius = boundingSphere(bounds).radius;
    const float margin = kClipMargin * radius;
    float farPlane = farthest + std::max(margin, kClipMargin * std::fabs(farthest));
    if (!(farPlane > 0)) farPlane = radius; // the model is behind the eye: nothing to see
    camera.farPlane = farPlane;
    camera.nearPlane =
        std::max(nearest - std::max(margin, kClipMargin * std::fabs(nearest)), farPlane * 1e-4f);
}

Camera fitSphereCamera(const Bounds& bounds, ViewName view, UpAxis up, float viewAngleDegrees,
                       float aspect) {
    return fitSphereCamera(bounds, viewDirection(view, up), viewAngleDegrees, aspect);
}

Camera fitSphereCamera(const Bounds& bounds, const ViewDirection& dir, float viewAngleDegrees,
                       float aspect) {
    BoundingSphere sphere = boundingSphere(bounds);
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
    fitClippingRange(camera, bounds);
    return camera;
}

Camera fitCamera(const Bounds& bounds, ViewName view, UpAxis up, float viewAngleDegrees,
                 float aspect) {
    return fitCamera(bounds, viewDirection(view, up), viewAngleDegrees, aspect);
}

Camera fitCamera(const Bounds& bounds, const ViewDirection& dir, float viewAngleDegrees,
                 float aspect) {
    Camera camera = fitSphereCamera(bounds, dir, viewAngleDegrees, aspect);
    if (bounds.empty || bounds.min == bounds.max) return camera; // nothing or a point: no box
    const glm::vec3 back = dir.towardEye;
    const glm::vec3 right = glm::normalize(glm::cross(dir.viewUp, back));
    const glm::vec3 screenUp = glm::cross(back, right);
    const float tanVertical = std::tan(glm::radians(viewAngleDegrees) * 0.5f);
    const float tanHorizontal = aspect * tanVertical;
    constexpr float kMargin = 1.04f;
    const glm::vec3 center = bounds.center(), half = bounds.size() * 0.5f;
    glm::vec3 corners[8];
    for (int k = 0; k < 8; ++k)
        corners[k] =
            glm::vec3(k & 1 ? half.x : -half.x, k & 2 ? half.y : -half.y, k & 4 ? half.z : -half.z);
    // The eye at center + a * right + b * screenUp + d * back. A corner at (x, y) across the view
    // and z towards the eye is inside the frustum when |x| <= (d - z) tan(h) and
    // |y| <= (d - z) tan(v): d is the least distance meeting that for all corners. Perspective
    // makes the picture of the box lopsided (the near corners look larger), so the eye then moves
    // across the view to centre it, and d is found again; a few rounds settle it.
    const float radius = boundingSphere(bounds).radius;
    float a = 0.0f, b = 0.0f, distance = 0.0f;
    for (int round = 0; round < 4; ++round) {
        distance = 0.0f;
        for (const glm::vec3& c : corners) {
            const float x = std::fabs(glm::dot(c, right) - a) * kMargin;
            const float y = std::fabs(glm::dot(c, screenUp) - b) * kMargin;
            const float z = glm::dot(c, back);
            // At least a tenth of the half diagonal in front of every corner: a thin part seen
            // end-on under a wide angle would otherwise put the eye almost on it, and near/far
            // (fitClippingRange) so far apart that depth resolution is lost.
            distance =
                std::max({distance, z + x / tanHorizontal, z + y / tanVertical, z + 0.1f * radius});
        }
        if (!(distance > 0.0f)) return camera; // a point: the sphere fit's distance
        if (round == 3) break;                 // d fits the final (a, b)
        float minX = 1e30f, maxX = -1e30f, minY = 1e30f, maxY = -1e30f;
        for (const glm::vec3& c : corners) {
            const float depth = distance - glm::dot(c, back);
            const float sx = (glm::dot(c, right) - a) / depth,
                        sy = (glm::dot(c, screenUp) - b) / depth;
            minX = std::min(minX, sx), maxX = std::max(maxX, sx);
            minY = std::min(minY, sy), maxY = std::max(maxY, sy);
        }
        a += 0.5f * (minX + maxX) * distance;
        b += 0.5f * (minY + maxY) * distance;
    }
    camera.focalPoint = center + right * a + screenUp * b;
    camera.position = camera.focalPoint + back * distance;
    fitClippingRange(camera, bounds);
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

    turnAndProject(camera, o, bounds, aspect, o.position || o.focalPoint || o.viewAngle);
    applyClippingRange(camera, o, bounds);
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
    fitClippingRange(camera, bounds);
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
    turnAndProject(camera, o, bounds, 1.0f, true);
    applyClippingRange(camera, o, bounds);
    return camera;
}

glm::vec3 rotateAboutAxis(glm::vec3 v, glm::vec3 axis, float degrees) {
    double s = 0, c = 1;
    sinCosDegrees(double(degrees), s, c);
    const glm::dvec3 k(axis), w(v);
    // Rodrigues: v cos + (k x v) sin + k (k . v)(1 - cos), in double, rounded once.
    return glm::vec3(w * c + glm::cross(k, w) * s + k * (glm::dot(k, w) * (1.0 - c)));
}

Camera turnCamera(const Camera& camera, float azimuthDegrees, float elevationDegrees) {
    Camera out = camera;
    const glm::vec3 up = unit(camera.viewUp);
    glm::vec3 offset = rotateAboutAxis(camera.position - camera.focalPoint, up, azimuthDegrees);
    // vtkCamera::Elevation turns about -right; the eye rises towards viewUp for positive angles.
    const glm::vec3 left = unit(glm::cross(up, -offset));
    offset = rotateAboutAxis(offset, left, elevationDegrees);
    out.position = camera.focalPoint + offset;
    out.viewUp = rotateAboutAxis(up, left, elevationDegrees);
    return out;
}

float focalPlaneHalfHeight(const Camera& camera) {
    return glm::length(camera.focalPoint - camera.position) *
           std::tan(glm::radians(camera.viewAngle) * 0.5f);
}

void fitOrthographic(Camera& camera, const Bounds& bounds, float aspect) {
    const glm::vec3 back = unit(camera.position - camera.focalPoint);
    const glm::vec3 right = unit(glm::cross(camera.viewUp, back));
    const glm::vec3 screenUp = glm::cross(back, right);
    const glm::vec3 lo = bounds.empty ? glm::vec3(0) : bounds.min;
    const glm::vec3 hi = bounds.empty ? glm::vec3(0) : bounds.max;
    float minX = 0, maxX = 0, minY = 0, maxY = 0;
    for (int k = 0; k < 8; ++k) {
        const glm::vec3 corner(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
        const float x = glm::dot(corner - camera.focalPoint, right);
        const float y = glm::dot(corner - camera.focalPoint, screenUp);
        minX = k == 0 ? x : std::min(minX, x), maxX = k == 0 ? x : std::max(maxX, x);
        minY = k == 0 ? y : std::min(minY, y), maxY = k == 0 ? y : std::max(maxY, y);
    }
    const glm::vec3 shift = right * (0.5f * (minX + maxX)) + screenUp * (0.5f * (minY + maxY));
    camera.focalPoint += shift;
    camera.position += shift;
    constexpr float kMargin = 1.04f; // fitCamera's
    float half = std::max(0.5f * (maxY - minY), 0.5f * (maxX - minX) / aspect) * kMargin;
    if (!(half > 0)) half = boundingSphere(bounds).radius * kMargin; // a point or nothing
    camera.orthographic = true;
    camera.orthographicHalfHeight = half;
}

float boxCoverage(const Camera& camera, const Bounds& bounds, float aspect) {
    const glm::mat4 view = viewMatrix(camera);
    const glm::mat4 mvp = projectionMatrix(camera, aspect) * view;
    const glm::vec3 lo = bounds.empty ? glm::vec3(0) : bounds.min;
    const glm::vec3 hi = bounds.empty ? glm::vec3(0) : bounds.max;
    int behind = 0;
    for (int k = 0; k < 8; ++k) {
        const glm::vec4 corner(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z, 1);
        if (!((view * corner).z < 0)) ++behind;
    }
    if (behind == 8) return 0.0f; // all behind the eye
    if (behind > 0) return 1.0f;  // the box reaches the eye's plane: the eye is at the model
    float minX = 0, maxX = 0, minY = 0, maxY = 0;
    for (int k = 0; k < 8; ++k) {
        const glm::vec4 corner(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z, 1);
        const glm::vec4 clip = mvp * corner;
        const float x = clip.x / clip.w, y = clip.y / clip.w;
        minX = k == 0 ? x : std::min(minX, x), maxX = k == 0 ? x : std::max(maxX, x);
        minY = k == 0 ? y : std::min(minY, y), maxY = k == 0 ? y : std::max(maxY, y);
    }
    const float width = std::max(0.0f, std::min(maxX, 1.0f) - std::max(minX, -1.0f));
    const float height = std::max(0.0f, std::min(maxY, 1.0f) - std::max(minY, -1.0f));
    return width * height * 0.25f; // the picture is 2 x 2 in NDC
}

glm::mat4 viewMatrix(const Camera& camera) {
    return glm::lookAt(camera.position, camera.focalPoint, camera.viewUp);
}

glm::mat4 projectionMatrix(const Camera& camera, float aspect) {
    if (camera.orthographic) {
        const float h = camera.orthographicHalfHeight;
        // frustumShift is in near-plane units of the perspective frustum (t = near tan(fov / 2));
        // the orthographic box moves by the same fraction of the view (the anti-aliasing jitter).
        glm::vec2 k(0.0f);
        if (camera.frustumShift != glm::vec2(0.0f))
            k = camera.frustumShift *
                (h / (camera.nearPlane * std::tan(glm::radians(camera.viewAngle) * 0.5f)));
        return glm::ortho(-h * aspect + k.x, h * aspect + k.x, -h + k.y, h + k.y, camera.nearPlane,
                          camera.farPlane);
    }
    if (camera.frustumShift != glm::vec2(0.0f)) {
        const float t = camera.nearPlane * std::tan(glm::radians(camera.viewAngle) * 0.5f);
        const float r = t * aspect;
        const glm::vec2 k = camera.frustumShift;
        return glm::frustum(-r + k.x, r + k.x, -t + k.y, t + k.y, camera.nearPlane,
                            camera.farPlane);
    }
    // Unshifted: glm::perspective, bit for bit the projection of every picture before.
    return glm::perspective(glm::radians(camera.viewAngle), aspect, camera.nearPlane,
                            camera.farPlane);
}

} // namespace facet
