// frontends/viewer/camera.h: the viewer's camera: standard views, the up axis, fitting a bounding
// box, and the gluLookAt / gluPerspective matrices (f3d's --camera-* options mean the same things).
//
// Contract
// - A Camera is gluLookAt(position, focalPoint, viewUp) * gluPerspective(viewAngle, aspect,
//   nearPlane, farPlane); viewAngle is the VERTICAL field of view in degrees. The matrices are
//   glm::lookAt / glm::perspective, which equal the GLU formulas (GLU 1.3 spec, 4.1 and 4.2;
//   the tests check that against the formulas written out).
// - Model frame for an up axis. Each --up value names the model axis that points up on the
//   screen (U) and fixes the axis pointing from the model towards the viewer of the front
//   view (F); right (R) = U x F, so (R, U, F) is right-handed like GL's eye (x, y, z):
//       up   U    F (front viewer)   R
//       +Y   +Y   +Z                 +X   (GL: the front view looks along -Z, from +Z)
//       -Y   -Y   +Z                 -X
//       +Z   +Z   -Y                 +X   (CAD: the front view looks along +Y, from -Y)
//       -Z   -Z   -Y                 -X
//       +X   +X   +Z                 -Y
//       -X   -X   +Z                 +Y
//   A negative axis is the positive one turned 180 degrees about the view direction.
// - Views: the direction from the focal point towards the eye, and the screen-up vector:
//       front  F, up U       back   -F, up U
//       right  R, up U       left   -R, up U
//       top    U, up -F      bottom -U, up F   (top: the front edge at the bottom of the screen)
//       iso    normalize(R + U + F), up U      (front-right-top corner towards the viewer)
// - Fitting (fitCamera, below) frames the bounding BOX as the view shows it, with a 4 % margin;
//   near/far always enclose the box, so nothing of the model is cut by them.
// - Turning (f3d's --camera-azimuth-angle / --camera-elevation-angle, turnCamera) and the
//   orthographic projection (--camera-orthographic) come after every other camera choice; see
//   CameraOverrides.
// - Free functions, no state: thread-safe.
#pragma once

#include "formats/scene.h"

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace facet {

enum class UpAxis { PosX, NegX, PosY, NegY, PosZ, NegZ };
enum class ViewName { Front, Back, Top, Bottom, Left, Right, Iso };

// "+Z", "Z", "z", "-y", ...; nullopt when it is not one of the six axes.
std::optional<UpAxis> parseUpAxis(std::string_view text);
std::string upAxisName(UpAxis up); // "+Z"
std::optional<ViewName> parseViewName(std::string_view text);
std::string viewNameString(ViewName view);

struct ModelFrame {
    glm::vec3 right;  // R
    glm::vec3 up;     // U
    glm::vec3 toward; // F: from the model towards the viewer of the front view
};
ModelFrame modelFrame(UpAxis up);

struct ViewDirection {
    glm::vec3 towardEye; // unit vector from the focal point to the eye
    glm::vec3 viewUp;
};
ViewDirection viewDirection(ViewName view, UpAxis up);

struct Camera {
    glm::vec3 position{0, 0, 1};
    glm::vec3 focalPoint{0, 0, 0};
    glm::vec3 viewUp{0, 1, 0};
    float viewAngle = 30.0f; // vertical field of view, degrees, in (0, 180)
    float nearPlane = 0.1f;
    float farPlane = 100.0f;
    // Off-axis frustum (stereo eyes, anti-aliasing jitter: frontends/viewer/stereo.h), in
    // near-plane units: (0, 0) is gluPerspective; otherwise the projection is glFrustum(-r + x,
    // r + x, -t + y, t + y, near, far) with t = near * tan(viewAngle / 2), r = t * aspect.
    glm::vec2 frustumShift{0.0f, 0.0f};
    // glOrtho(-h aspect, h aspect, -h, h, near, far) (2.11.1) instead of gluPerspective, with
    // h = orthographicHalfHeight, the half height of the picture in model units.
    bool orthographic = false;
    float orthographicHalfHeight = 1.0f;
};

struct BoundingSphere {
    glm::vec3 center{0};
    float radius = 1.0f;
};
// The sphere around the box (half its diagonal); an empty or zero-size box gives radius 1
// (or a small multiple of the coordinates' magnitude), so that a camera can still be placed.
BoundingSphere boundingSphere(const Bounds& bounds);

// fitCamera(): the focal point is the bounding-box centre, the eye on the view direction at the
// nearest distance where all 8 box corners, seen in perspective from the eye, lie inside both
// the vertical and the horizontal field of view with a 4 % margin (the picture is filled as
// the view shows the box, not as a rotating viewer would need: fitSphereCamera() gives that
// distance, where the bounding sphere fits whatever the orientation). Near/far enclose the
// box (fitClippingRange) either way. aspect = width / height.
Camera fitCamera(const Bounds& bounds, ViewName view, UpAxis up, float viewAngleDegrees,
                 float aspect);
Camera fitSphereCamera(const Bounds& bounds, ViewName view, UpAxis up, float viewAngleDegrees,
                       float aspect);
// The same along any direction (towardEye a unit vector, viewUp a unit vector across it).
Camera fitCamera(const Bounds& bounds, const ViewDirection& dir, float viewAngleDegrees,
                 float aspect);
Camera fitSphereCamera(const Bounds& bounds, const ViewDirection& dir, float viewAngleDegrees,
                       float aspect);

// near/far enclosing the box's 8 corners as seen along the camera's view direction, with a
// margin of 1 % of the half diagonal: as tight as the box allows (depth precision), and nothing
// of the model is cut. When corners are behind the eye, near is far * 1e-4 (what is in front
// of it is clipped; that is unavoidable).
void fitClippingRange(Camera& camera, const Bounds& bounds);

// What the user chose (ViewSettings::camera, frontends/viewer/view_settings.h); unset fields
// come from the fitted or viewpoint camera.
struct CameraOverrides {
    std::optional<glm::vec3> position;
    std::optional<glm::vec3> focalPoint;
    std::optional<glm::vec3> viewUp;
    std::optional<float> viewAngle;
    std::optional<glm::vec2> clippingRange; // near, far
    // After the five above, as f3d: the camera turned about its view-up by azimuthDegrees, then
    // about its right axis by elevationDegrees (turnCamera).
    std::optional<float> azimuthDegrees;
    std::optional<float> elevationDegrees;
    // Last: the projection made orthographic. With an explicit camera (position, focal point or
    // view angle given, or a file viewpoint or --walk as the start) h = |focal point -
    // position| tan(viewAngle / 2), so the focal plane shows what the perspective shows there;
    // a fitted camera instead gets the h (and the focal point moved across the view) that
    // frames the box as seen along the final view direction, with the fit's 4 % margin.
    // orthographicHalfHeight (--camera-parallel-scale) then replaces h in either case.
    bool orthographic = false;
    std::optional<float> orthographicHalfHeight;
    bool walk = false; // --walk: the start is frontends/viewer/walk.h walkCamera()
};
// Fitted camera, then the overrides. A focal point alone moves the fitted eye with it (same
// direction and distance); a position alone looks at the box centre (or, placed at the centre,
// along the view's direction). A view-up parallel to
// the view direction is replaced by the view's own up (or another axis perpendicular to the
// view direction). Without a clipping range, near/far are fitted to the box as seen from
// the final camera (fitClippingRange).
Camera resolveCamera(const Bounds& bounds, ViewName view, UpAxis up, const CameraOverrides& o,
                     float aspect);

// A file's viewpoint (VRML97 Viewpoint, VRML 1.0 PerspectiveCamera) as a Camera: the eye at
// the viewpoint's origin looking down its -Z with its +Y up (VRML97 6.53); the focal point on
// that axis at the depth of the bounding-sphere centre (the sphere radius in front of the eye
// when the centre is behind it). VRML97 fieldOfView is the SMALLER of the two view angles
// (6.53): for aspect >= 1 it is the vertical one, for aspect < 1 the horizontal one, so then
// viewAngle = 2 atan(tan(fov / 2) / aspect). fovIsVertical (VRML 1.0 heightAngle, "the total
// vertical angle") takes it as the vertical angle always. Near/far fitted as fitClippingRange().
Camera viewpointCamera(const SceneViewpoint& viewpoint, bool fovIsVertical, const Bounds& bounds,
                       float aspect);

// `start` (e.g. a viewpoint camera), then the overrides with resolveCamera()'s rules relative to
// it: position and focal point together replace both; a focal point alone moves the eye with
// it; a position alone looks at the box centre (at the centre: along start's direction);
// view-up replaced as in resolveCamera() when parallel to the view direction; viewAngle when
// given; near/far from clippingRange or fitted to the box from the final camera
// (fitClippingRange).
Camera overrideCamera(const Camera& start, const Bounds& bounds, const CameraOverrides& o);

// f3d's azimuth and elevation (vtkCamera::Azimuth, Elevation, OrthogonalizeViewUp): the
// position turned about the axis through the focal point along viewUp by azimuthDegrees
// (right-handed: positive moves the eye to its right, so the model seems to turn to the left),
// then about the axis through the focal point along the camera's right vector, normalize(
// (focal point - position) x viewUp), by elevationDegrees (positive raises the eye towards
// viewUp); viewUp is turned by the elevation too, so it stays perpendicular. For the
// front/back/left/right/iso views viewUp is the --up axis, so azimuth turns the eye about the
// model's vertical; for top/bottom it is -F/+F (as f3d). Multiples of 90 degrees are exact.
Camera turnCamera(const Camera& camera, float azimuthDegrees, float elevationDegrees);

// `v` turned by `degrees` about the unit axis `axis` (right-handed, Rodrigues' formula); sine
// and cosine of multiples of 90 degrees are exactly 0 and +-1.
glm::vec3 rotateAboutAxis(glm::vec3 v, glm::vec3 axis, float degrees);

// |focal point - position| tan(viewAngle / 2): the half height the perspective shows at the
// focal plane.
float focalPlaneHalfHeight(const Camera& camera);

// The orthographic fit: the focal point and position moved together across the view so that the
// box's 8 corners, projected along the view direction, are centred; h = the larger of their
// half extent up the screen and across it / aspect, times 1.04.
void fitOrthographic(Camera& camera, const Bounds& bounds, float aspect);

// The fraction of the picture covered by the rectangle around the box's 8 projected corners,
// clipped to the picture: 0 when the box is outside the view or wholly behind the eye; 1 when
// some corners are in front of the eye and some not (the eye is inside or beside the model, as
// in a walkthrough viewpoint: it is taken to fill the view).
float boxCoverage(const Camera& camera, const Bounds& bounds, float aspect);

glm::mat4 viewMatrix(const Camera& camera); // gluLookAt
// gluPerspective; glFrustum (2.11.2) when the camera's frustumShift is not zero; the camera's
// glOrtho when camera.orthographic (moved by frustumShift as the same fraction of the view).
glm::mat4 projectionMatrix(const Camera& camera, float aspect);

} // namespace facet
