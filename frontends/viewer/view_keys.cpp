#include "frontends/viewer/view_keys.h"

#include "frontends/viewer/cut_sections.h"
#include "frontends/viewer/materials.h"
#include "frontends/viewer/stereo.h"
#include "frontends/viewer/view_menus.h"
#include "frontends/viewer/walk_motion.h"

#include <cmath>

namespace facet {

namespace {

std::optional<ViewKey> walkKey(std::string_view name) {
    if (name == "Up" || name == "W") return ViewKey::WalkForward;
    if (name == "Down" || name == "S") return ViewKey::WalkBack;
    if (name == "Left" || name == "A") return ViewKey::WalkTurnLeft;
    if (name == "Right" || name == "D") return ViewKey::WalkTurnRight;
    if (name == "PageUp") return ViewKey::WalkLookUp;
    if (name == "PageDown") return ViewKey::WalkLookDown;
    return std::nullopt;
}

// The menu item that makes the key's change in `shown`, for the keys a menu item has.
std::optional<MenuAction> menuActionFor(const ViewSettings& shown, ViewKey key) {
    const int style = int(shown.display.style);
    switch (key) {
    case ViewKey::DisplayModeNext:
        return MenuAction{MenuCommand::DisplayStyle, (style + 1) % kDisplayStyleCount};
    case ViewKey::DisplayModePrevious:
        return MenuAction{MenuCommand::DisplayStyle,
                          (style + kDisplayStyleCount - 1) % kDisplayStyleCount};
    case ViewKey::MaterialNext:
    case ViewKey::MaterialPrevious: {
        const int presets = int(materialPresets().size());
        // The entry shown: -1 "default" (also for the file's materials or a --color), else
        // the preset's index.
        int current = -1;
        if (shown.overrideFileMaterials)
            for (int i = 0; i < presets; ++i)
                if (sameMaterial(shown.material, toMaterial(materialPresets()[std::size_t(i)])))
                    current = i;
        // Positions 0 ("default") .. presets, round.
        const int position = current + 1, count = presets + 1;
        const int next =
            key == ViewKey::MaterialNext ? (position + 1) % count : (position + count - 1) % count;
        return MenuAction{MenuCommand::Material, next - 1};
    }
    case ViewKey::Cut:
        return MenuAction{MenuCommand::Cut, shown.cut.planes.empty() ? int(CutPlaneKind::XY) : 0};
    case ViewKey::CutPlaneNext: {
        CutPlaneKind next = CutPlaneKind::XY;
        const std::vector<CutPlaneChoice>& planes = shown.cut.planes;
        if (planes.size() == 1 && !planes[0].keepLarger) {
            if (planes[0].kind == CutPlaneKind::XY) next = CutPlaneKind::XZ;
            if (planes[0].kind == CutPlaneKind::XZ) next = CutPlaneKind::YZ;
        }
        return MenuAction{MenuCommand::Cut, int(next)};
    }
    case ViewKey::CutCap:
        return MenuAction{MenuCommand::CutCap, shown.cut.cap ? 0 : 1};
    case ViewKey::Fog:
        return MenuAction{MenuCommand::Fog, shown.fog.mode ? 0 : 1 + int(FogMode::Linear)};
    case ViewKey::Grid:
        return MenuAction{MenuCommand::Grid, shown.grid.enabled ? 0 : 1};
    case ViewKey::Anaglyph:
        return MenuAction{MenuCommand::Stereo,
                          int(shown.stereo.mode == StereoMode::Anaglyph ? StereoMode::Off
                                                                        : StereoMode::Anaglyph)};
    case ViewKey::PopIn:
        return MenuAction{MenuCommand::Pop, int(StereoPop::In)};
    case ViewKey::PopOut:
        return MenuAction{MenuCommand::Pop, int(StereoPop::Out)};
    default:
        return std::nullopt;
    }
}

std::optional<WalkMove> walkMove(ViewKey key) {
    switch (key) {
    case ViewKey::WalkForward:
        return WalkMove::Forward;
    case ViewKey::WalkBack:
        return WalkMove::Back;
    case ViewKey::WalkTurnLeft:
        return WalkMove::TurnLeft;
    case ViewKey::WalkTurnRight:
        return WalkMove::TurnRight;
    case ViewKey::WalkLookUp:
        return WalkMove::LookUp;
    case ViewKey::WalkLookDown:
        return WalkMove::LookDown;
    default:
        return std::nullopt;
    }
}

// The box's extent along a unit normal; the diagonal for a box flat across it.
float extentAlong(const Bounds& bounds, glm::vec3 unitNormal) {
    const glm::vec3 size = bounds.empty ? glm::vec3(0.0f) : bounds.size();
    const float extent = std::abs(unitNormal.x) * size.x + std::abs(unitNormal.y) * size.y +
                         std::abs(unitNormal.z) * size.z;
    return extent > 0.0f ? extent : glm::length(size);
}

void moveCut(CutSettings& cut, const Bounds& bounds, float direction) {
    bool namedMoved = false;
    for (CutPlaneChoice& plane : cut.planes) {
        const glm::vec4 world = worldCutPlane(plane, bounds, cut.namedOffset);
        const glm::vec3 normal(world);
        const float length = glm::length(normal);
        const float step = kCutStepFraction * extentAlong(bounds, normal / length) * direction;
        if (plane.kind == CutPlaneKind::Explicit) {
            plane.coefficients.w -= step * length;
        } else if (!namedMoved) { // one --cut-offset moves every named plane
            // Into the kept part: the kept side is -axis (keep smaller) or +axis (keepLarger).
            cut.namedOffset += plane.keepLarger ? step : -step;
            namedMoved = true;
        }
    }
}

void tiltCut(CutSettings& cut, const Bounds& bounds, float degrees) {
    const glm::vec3 centre = bounds.empty ? glm::vec3(0.0f) : bounds.center();
    for (CutPlaneChoice& plane : cut.planes) {
        const glm::vec4 world = worldCutPlane(plane, bounds, cut.namedOffset);
        const glm::vec3 normal(world);
        const glm::vec3 magnitude = glm::abs(normal);
        glm::vec3 axis(1, 0, 0);
        if (magnitude.y < magnitude.x && magnitude.y <= magnitude.z) axis = glm::vec3(0, 1, 0);
        if (magnitude.z < magnitude.x && magnitude.z < magnitude.y) axis = glm::vec3(0, 0, 1);
        // The plane's point on the line through the centre along the normal's largest axis:
        // a tilt and the opposite tilt turn about the same line, so they undo each other.
        const int along = magnitude.x >= magnitude.y && magnitude.x >= magnitude.z ? 0
                          : magnitude.y >= magnitude.z                             ? 1
                                                                                   : 2;
        glm::vec3 pivot = centre;
        pivot[along] -= (glm::dot(normal, centre) + world.w) / normal[along];
        const glm::vec3 turned = rotateAboutAxis(normal, axis, degrees);
        plane.kind = CutPlaneKind::Explicit;
        plane.keepLarger = false;
        plane.coefficients = glm::vec4(turned, -glm::dot(turned, pivot));
    }
}

bool changeFogDensity(FogSettings& fog, const Camera* camera, const Bounds& bounds, bool denser) {
    if (!fog.mode || !camera) return false;
    const FogDistances defaults = defaultFogDistances(*camera, bounds);
    if (*fog.mode == FogMode::Linear) {
        const float start = fog.start.value_or(defaults.start);
        const float end = fog.end.value_or(defaults.end);
        const float range =
            denser ? (end - start) / kFogDensityStep : (end - start) * kFogDensityStep;
        const float newEnd = start + range;
        if (!(newEnd > start) || !std::isfinite(newEnd)) return false;
        fog.start = start;
        fog.end = newEnd;
        return true;
    }
    const float density = fog.density.value_or(defaults.density);
    const float changed = denser ? density * kFogDensityStep : density / kFogDensityStep;
    if (!(changed > 0.0f) || !std::isfinite(changed)) return false;
    fog.density = changed;
    return true;
}

void setWalk(ViewSettings& settings, bool on) {
    settings.camera.walk = on;
    settings.standardView.reset();
    settings.viewpoint.reset();
    CameraOverrides& c = settings.camera;
    c.position.reset();
    c.focalPoint.reset();
    c.viewUp.reset();
    c.azimuthDegrees.reset();
    c.elevationDegrees.reset();
}

// The settings groups the keys change (not the camera's).
void copyKeyGroups(const ViewSettings& from, ViewSettings& to, bool texture) {
    to.display = from.display;
    to.material = from.material;
    to.overrideFileMaterials = from.overrideFileMaterials;
    if (texture) to.texture = from.texture;
    to.stereo = from.stereo;
    to.fog = from.fog;
    to.grid = from.grid;
    to.cut = from.cut;
}

} // namespace

std::optional<ViewKey> viewKey(std::string_view name, bool shift, const ViewSettings& shown) {
    if (shown.camera.walk) {
        if (std::optional<ViewKey> key = walkKey(name)) return key;
    } else if (shown.stereo.mode != StereoMode::Off) {
        if (name == "Left") return ViewKey::EyesNarrower;
        if (name == "Right") return ViewKey::EyesWider;
    }
    if (name == "Tab") return shift ? ViewKey::DisplayModePrevious : ViewKey::DisplayModeNext;
    if (name == "N") return shift ? ViewKey::MaterialPrevious : ViewKey::MaterialNext;
    if (name == "T") return ViewKey::Texture;
    if (name == "C") return ViewKey::Cut;
    if (name == "X") return ViewKey::CutPlaneNext;
    if (name == ".") return ViewKey::CutDeeper;
    if (name == ",") return ViewKey::CutBack;
    if (name == "]") return ViewKey::CutTiltUp;
    if (name == "[") return ViewKey::CutTiltDown;
    if (name == "V") return ViewKey::CutCap;
    if (name == "F") return ViewKey::Fog;
    if (name == "=" || name == "+" || name == "Keypad +") return ViewKey::FogDenser;
    if (name == "-" || name == "Keypad -") return ViewKey::FogThinner;
    if (name == "G") return ViewKey::Grid;
    if (name == "Space") return ViewKey::Walk;
    if (name == "E") return ViewKey::Anaglyph;
    if (name == "I") return ViewKey::PopIn;
    if (name == "O") return ViewKey::PopOut;
    return std::nullopt;
}

bool viewKeyRepeats(ViewKey key) {
    switch (key) {
    case ViewKey::CutDeeper:
    case ViewKey::CutBack:
    case ViewKey::CutTiltUp:
    case ViewKey::CutTiltDown:
    case ViewKey::FogDenser:
    case ViewKey::FogThinner:
    case ViewKey::EyesWider:
    case ViewKey::EyesNarrower:
        return true;
    default:
        return walkMove(key).has_value();
    }
}

bool viewKeyAllowed(const ViewSettings& shown, ViewKey key, bool sheet) {
    const std::optional<MenuAction> action = menuActionFor(shown, key);
    return !action || menuActionAllowed(shown, *action, sheet);
}

void applyViewKey(ViewController& controller, ViewKey key, const ViewKeyContext& context) {
    ViewSettings& settings = controller.settings;
    if (std::optional<MenuAction> action = menuActionFor(settings, key)) {
        applyMenuAction(settings, *action);
        // A plane chosen by key goes through the centre: --cut-offset starts again at 0.
        if (key == ViewKey::Cut || key == ViewKey::CutPlaneNext) settings.cut.namedOffset = 0.0f;
        copyKeyGroups(settings, controller.start, false);
        return;
    }
    if (std::optional<WalkMove> move = walkMove(key)) {
        const Camera* current = controller.camera ? &*controller.camera : context.camera;
        if (!current) return;
        controller.camera = walkMotion(*current, modelFrame(settings.up).up, *move,
                                       walkStepLength(controller.bounds, settings.up));
        return;
    }
    switch (key) {
    case ViewKey::Texture:
        if (!settings.texture.image.empty())
            settings.texture = ModelTexture{};
        else if (context.commandLineTexture)
            settings.texture = *context.commandLineTexture;
        controller.start.texture = settings.texture;
        return;
    case ViewKey::CutDeeper:
    case ViewKey::CutBack:
        moveCut(settings.cut, controller.bounds, key == ViewKey::CutDeeper ? 1.0f : -1.0f);
        break;
    case ViewKey::CutTiltUp:
    case ViewKey::CutTiltDown:
        tiltCut(settings.cut, controller.bounds,
                key == ViewKey::CutTiltUp ? kCutTiltDegrees : -kCutTiltDegrees);
        break;
    case ViewKey::FogDenser:
    case ViewKey::FogThinner:
        changeFogDensity(settings.fog, context.camera, controller.bounds,
                         key == ViewKey::FogDenser);
        break;
    case ViewKey::EyesWider:
    case ViewKey::EyesNarrower: {
        if (settings.stereo.mode == StereoMode::Off || !context.camera) return;
        const float separation = stereoEyeSeparation(*context.camera, settings.stereo);
        settings.stereo.eyeSeparation = key == ViewKey::EyesWider ? separation * kEyeSeparationStep
                                                                  : separation / kEyeSeparationStep;
        break;
    }
    case ViewKey::Walk: {
        const bool on = !settings.camera.walk;
        setWalk(settings, on);
        setWalk(controller.start, on);
        controller.camera.reset();
        controller.pivot = controller.bounds.center();
        return;
    }
    default:
        return;
    }
    copyKeyGroups(settings, controller.start, false);
}

void applyViewKeyToStart(ViewSettings& start, ViewKey key, const ViewSettings& changed) {
    if (walkMove(key)) return;
    if (key == ViewKey::Walk) {
        setWalk(start, changed.camera.walk);
        return;
    }
    copyKeyGroups(changed, start, false);
}

} // namespace facet
