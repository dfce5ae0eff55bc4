#include "frontends/cli/render_arguments.h"

#include "frontends/viewer/materials.h"

#include <charconv>
#include <cstdio>
#include <cstdlib>

namespace facet {

namespace {

struct Words {
    std::vector<std::string> list;

    void flag(const char* name) { list.emplace_back(name); }
    // "--name VALUE", or "--name=VALUE" when the value would read as an option.
    void option(const char* name, const std::string& value) {
        if (!value.empty() && value[0] == '-') {
            list.push_back(std::string(name) + "=" + value);
        } else {
            list.emplace_back(name);
            list.push_back(value);
        }
    }
};

std::string joinedFloats(std::initializer_list<float> values) {
    std::string text;
    for (float v : values) {
        if (!text.empty()) text += ',';
        text += floatText(v);
    }
    return text;
}

std::string vecText(glm::vec3 v) {
    return joinedFloats({v.x, v.y, v.z});
}

// A path as a word that no parser takes for an option.
std::string pathWord(const std::string& path) {
    return !path.empty() && path[0] == '-' ? "./" + path : path;
}

const char* fogName(FogMode mode) {
    switch (mode) {
    case FogMode::Exp:
        return "exp";
    case FogMode::Exp2:
        return "exp2";
    default:
        return "linear";
    }
}

const char* glassesName(AnaglyphGlasses glasses) {
    switch (glasses) {
    case AnaglyphGlasses::RedCyan:
        return "red-cyan";
    case AnaglyphGlasses::GreenMagenta:
        return "green-magenta";
    default:
        return "red-blue";
    }
}

const char* stlColorName(StlColorMode mode) {
    switch (mode) {
    case StlColorMode::VisCam:
        return "viscam";
    case StlColorMode::Magics:
        return "magics";
    case StlColorMode::Off:
        return "off";
    default:
        return "auto";
    }
}

std::string cutPlaneText(const CutPlaneChoice& plane) {
    const char* sign = plane.keepLarger ? "-" : "";
    switch (plane.kind) {
    case CutPlaneKind::XY:
        return std::string(sign) + "xy";
    case CutPlaneKind::XZ:
        return std::string(sign) + "xz";
    case CutPlaneKind::YZ:
        return std::string(sign) + "yz";
    default: {
        const glm::vec4 c = plane.coefficients;
        return joinedFloats({c.x, c.y, c.z, c.w});
    }
    }
}

void materialWords(const ViewSettings& v, Words& w, std::vector<std::string>& notes) {
    if (!v.overrideFileMaterials) return;
    std::vector<std::pair<std::string, Material>> named{
        {std::string(kDefaultMaterialName), Material{}}};
    for (const MaterialPreset& preset : materialPresets())
        named.emplace_back(std::string(preset.name), toMaterial(preset));
    for (const auto& [name, material] : named)
        if (sameMaterial(material, v.material)) return w.option("--material", name);
    // --color: ambient and diffuse both the colour (alpha 1), over a preset's other colours.
    const Material& m = v.material;
    const glm::vec4 color = m.diffuse;
    for (const auto& [name, material] : named) {
        Material coloured = material;
        coloured.ambient = coloured.diffuse = glm::vec4(glm::vec3(color), 1.0f);
        if (!sameMaterial(coloured, m)) continue;
        if (name != kDefaultMaterialName) w.option("--material", name);
        return w.option("--color", vecText(glm::vec3(color)));
    }
    notes.push_back("the material is not a preset with --color: --color " +
                    vecText(glm::vec3(color)) + " is its diffuse colour");
    w.option("--color", vecText(glm::vec3(color)));
}

void cameraWords(const ViewSettings& v, const Camera* camera, Words& w) {
    const CameraOverrides& c = v.camera;
    if (camera) {
        w.option("--camera-position", vecText(camera->position));
        w.option("--camera-focal-point", vecText(camera->focalPoint));
        w.option("--camera-view-up", vecText(camera->viewUp));
        w.option("--camera-view-angle", floatText(camera->viewAngle));
        if (c.clippingRange)
            w.option("--camera-clipping-range",
                     joinedFloats({c.clippingRange->x, c.clippingRange->y}));
        if (camera->orthographic) {
            w.flag("--camera-orthographic");
            w.option("--camera-parallel-scale", floatText(camera->orthographicHalfHeight));
        }
        return;
    }
    if (c.walk) {
        w.flag("--walk"); // --view and --viewpoint are refused with it; it wins over both
    } else {
        if (v.standardView) w.option("--view", viewNameString(*v.standardView));
        if (v.viewpoint) w.option("--viewpoint", *v.viewpoint);
    }
    if (c.position) w.option("--camera-position", vecText(*c.position));
    if (c.focalPoint) w.option("--camera-focal-point", vecText(*c.focalPoint));
    if (c.viewUp) w.option("--camera-view-up", vecText(*c.viewUp));
    if (c.viewAngle) w.option("--camera-view-angle", floatText(*c.viewAngle));
    if (c.clippingRange)
        w.option("--camera-clipping-range", joinedFloats({c.clippingRange->x, c.clippingRange->y}));
    if (c.azimuthDegrees) w.option("--camera-azimuth-angle", floatText(*c.azimuthDegrees));
    if (c.elevationDegrees) w.option("--camera-elevation-angle", floatText(*c.elevationDegrees));
    if (c.orthographic) {
        w.flag("--camera-orthographic");
        if (c.orthographicHalfHeight)
            w.option("--camera-parallel-scale", floatText(*c.orthographicHalfHeight));
    }
}

void displayWords(const DisplayMode& d, Words& w) {
    const DisplayMode defaults;
    if (d.style != defaults.style) w.option("--mode", displayStyleName(d.style));
    if (d.lineWidth != defaults.lineWidth) w.option("--line-width", floatText(d.lineWidth));
    if (d.pointSize != defaults.pointSize) w.option("--point-size", floatText(d.pointSize));
    if (d.edgeColor != defaults.edgeColor) w.option("--edge-color", vecText(d.edgeColor));
    if (d.featureAngleDegrees != defaults.featureAngleDegrees)
        w.option("--feature-angle", floatText(d.featureAngleDegrees));
}

void stereoWords(const StereoSettings& s, Words& w) {
    if (s.mode == StereoMode::Anaglyph) {
        w.option("--stereo", "anaglyph");
        if (s.glasses != AnaglyphGlasses::RedBlue) w.option("--anaglyph", glassesName(s.glasses));
        if (s.pop == StereoPop::Out) w.option("--pop", "out");
        if (s.keepColors) w.flag("--anaglyph-colors");
        if (s.method == StereoMethod::Accumulation) w.option("--stereo-method", "accumulation");
    } else if (s.mode == StereoMode::SideBySide) {
        w.option("--stereo", "side-by-side");
        if (s.crossEyed) w.flag("--cross-eyed");
    }
    if (s.mode != StereoMode::Off) {
        if (s.eyeSeparation) w.option("--eye-separation", floatText(*s.eyeSeparation));
        if (s.focalDistance) w.option("--focal-distance", floatText(*s.focalDistance));
    }
    if (s.antiAliasing != 1) w.option("--anti-aliasing", std::to_string(s.antiAliasing));
}

void fogWords(const FogSettings& f, Words& w) {
    if (f.none) {
        w.option("--fog", "none");
        return;
    }
    if (!f.mode) return;
    w.option("--fog", fogName(*f.mode));
    if (*f.mode == FogMode::Linear) {
        if (f.start) w.option("--fog-start", floatText(*f.start));
        if (f.end) w.option("--fog-end", floatText(*f.end));
    } else if (f.density) {
        w.option("--fog-density", floatText(*f.density));
    }
    if (f.color) w.option("--fog-color", vecText(*f.color));
}

void cutWords(const CutSettings& cut, Words& w) {
    if (cut.planes.empty()) return;
    bool named = false;
    for (const CutPlaneChoice& plane : cut.planes) {
        w.option("--cut", cutPlaneText(plane));
        named |= plane.kind != CutPlaneKind::Explicit;
    }
    if (named && cut.namedOffset != 0.0f) w.option("--cut-offset", floatText(cut.namedOffset));
    if (cut.cap) w.flag("--cut-cap");
    if (cut.capColor) w.option("--cut-cap-color", vecText(*cut.capColor));
    if (cut.hatch) w.flag("--cut-hatch");
}

} // namespace

std::string floatText(float value) {
    char text[64];
    const std::to_chars_result shortest = std::to_chars(text, text + sizeof text - 1, value);
    *shortest.ptr = '\0';
    // CLI11 2.1 reads floats with strtold and then rounds to float: check that this gives the
    // same float back (%.9g always does: its decimal is far closer to the float than a half ulp).
    if (static_cast<float>(std::strtold(text, nullptr)) != value)
        std::snprintf(text, sizeof text, "%.9g", static_cast<double>(value));
    return text;
}

std::string shellQuoted(std::string_view word) {
    auto plain = [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               std::string_view("_@%+=:,./-").find(c) != std::string_view::npos;
    };
    bool quote = word.empty();
    for (char c : word) quote |= !plain(c);
    if (!quote) return std::string(word);
    std::string quoted = "'";
    for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

std::string shellCommand(const std::vector<std::string>& words) {
    std::string text = "facet";
    for (const std::string& word : words) {
        text += ' ';
        text += shellQuoted(word);
    }
    return text;
}

RenderArguments renderArguments(const RenderRequest& request, const Camera* camera) {
    RenderArguments result;
    Words w;
    w.flag("render");
    for (const std::string& model : request.models) w.list.push_back(pathWord(model));
    w.option("-o", pathWord(request.output));
    w.option("--resolution", std::to_string(request.width) + "," + std::to_string(request.height));
    const ViewSettings& v = request.view;
    if (v.up != UpAxis::PosY) w.option("--up", upAxisName(v.up));
    cameraWords(v, camera, w);
    materialWords(v, w, result.notes);
    if (v.shading == ShadeModel::Flat) w.option("--shading", "flat");
    if (!v.twoSidedLighting) w.option("--lighting", "one-sided");
    if (v.cull == CullMode::Back) w.option("--cull", "back");
    if (v.cull == CullMode::Front) w.option("--cull", "front");
    if (v.background) w.option("--background-color", vecText(*v.background));
    displayWords(v.display, w);
    if (!v.texture.image.empty()) {
        w.option("--texture", v.texture.image);
        if (v.texture.mapping)
            w.option("--texture-mapping", textureMappingName(*v.texture.mapping));
        if (v.texture.repeat != ModelTexture{}.repeat)
            w.option("--texture-repeat", floatText(v.texture.repeat));
    }
    stereoWords(v.stereo, w);
    fogWords(v.fog, w);
    if (v.grid.enabled) {
        w.flag("--grid");
        if (v.grid.color != FloorGridSettings{}.color)
            w.option("--grid-color", vecText(v.grid.color));
    }
    cutWords(v.cut, w);
    const StlOptions stl;
    if (request.stl.creaseAngleDegrees != stl.creaseAngleDegrees)
        w.option("--crease-angle", floatText(request.stl.creaseAngleDegrees));
    if (request.stl.colorMode != stl.colorMode)
        w.option("--stl-color", stlColorName(request.stl.colorMode));
    if (!request.allowInline) w.flag("--no-inline");
    if (request.tile) {
        if (!request.tile->automatic)
            w.option("--tile", std::to_string(request.tile->grid.columns) + "x" +
                                   std::to_string(request.tile->grid.rows));
        else if (request.models.size() < 2)
            w.option("--tile", "auto");
    }
    result.words = std::move(w.list);
    return result;
}

} // namespace facet
