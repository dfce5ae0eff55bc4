#include "frontends/viewer/cut_sections.h"

#include "frontends/viewer/camera.h"
#include "frontends/viewer/luma_colors.h"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace facet {

namespace {

// One finite float filling all of `text` (std::from_chars: no locale, no leading '+').
std::optional<float> parseFloat(std::string_view text) {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    float value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value))
        return std::nullopt;
    return value;
}

// The axis a named plane is perpendicular to: xy -> z (2), xz -> y (1), yz -> x (0).
int namedAxis(CutPlaneKind kind) {
    return kind == CutPlaneKind::XY ? 2 : kind == CutPlaneKind::XZ ? 1 : 0;
}

} // namespace

std::optional<CutPlaneChoice> parseCutPlane(std::string_view text) {
    CutPlaneChoice choice;
    std::string_view name = text;
    if (!name.empty() && name.front() == '-') {
        choice.keepLarger = true;
        name.remove_prefix(1);
    }
    if (name == "xy" || name == "xz" || name == "yz") {
        choice.kind = name == "xy"   ? CutPlaneKind::XY
                      : name == "xz" ? CutPlaneKind::XZ
                                     : CutPlaneKind::YZ;
        return choice;
    }
    choice = CutPlaneChoice{};
    for (int i = 0; i < 4; ++i) {
        const std::size_t comma = i < 3 ? text.find(',') : text.size();
        if (comma == std::string_view::npos) return std::nullopt;
        std::optional<float> value = parseFloat(text.substr(0, comma));
        if (!value) return std::nullopt;
        choice.coefficients[i] = *value;
        text.remove_prefix(i < 3 ? comma + 1 : comma);
    }
    const glm::vec3 normal(choice.coefficients);
    if (glm::dot(normal, normal) == 0) return std::nullopt;
    return choice;
}

glm::vec4 worldCutPlane(const CutPlaneChoice& choice, const Bounds& bounds, float namedOffset) {
    if (choice.kind == CutPlaneKind::Explicit) return choice.coefficients;
    const int axis = namedAxis(choice.kind);
    const float at = bounds.center()[axis] + namedOffset;
    glm::vec4 plane(0.0f);
    // Keep coordinate <= at: -coordinate + at >= 0; keepLarger: coordinate - at >= 0.
    plane[axis] = choice.keepLarger ? 1.0f : -1.0f;
    plane.w = choice.keepLarger ? -at : at;
    return plane;
}

glm::vec3 capColorFor(const Scene& scene, const Material& viewerMaterial,
                      bool overrideFileMaterials) {
    glm::vec4 diffuse = viewerMaterial.diffuse;
    if (!overrideFileMaterials && !scene.shapes.empty()) {
        const Shape& first = scene.shapes.front();
        if (first.material && *first.material < scene.materials.size())
            diffuse = scene.materials[*first.material].diffuse;
    }
    return 0.6f * glm::vec3(diffuse);
}

float hatchSpacing(const Bounds& bounds) {
    if (bounds.empty) return 0.0f;
    const float target = glm::length(bounds.size()) / 20.0f;
    if (!(target > 0) || !std::isfinite(target)) return 0.0f;
    // Powers of ten by IEEE multiplications and divisions, the same on every CPU (libm's pow
    // and log10 may differ between CPUs).
    float decade = 1.0f;
    while (decade * 10.0f <= target) decade *= 10.0f;
    while (decade > target) decade /= 10.0f;
    for (float step : {5.0f, 2.0f})
        if (step * decade <= target) return step * decade;
    return decade;
}

CutSections resolveCutSections(const CutSettings& settings, const Scene& scene,
                               const Bounds& bounds, const Material& viewerMaterial,
                               bool overrideFileMaterials) {
    CutSections cut;
    for (const CutPlaneChoice& choice : settings.planes) {
        if (cut.planeCount == kMaxClipPlanes) break; // the front ends refuse more
        cut.worldPlanes[std::size_t(cut.planeCount++)] =
            worldCutPlane(choice, bounds, settings.namedOffset);
    }
    if (cut.planeCount == 0) return cut;
    cut.cap = settings.cap || settings.hatch;
    cut.hatch = settings.hatch;
    cut.capColor =
        settings.capColor.value_or(capColorFor(scene, viewerMaterial, overrideFileMaterials));
    cut.hatchColor = 0.5f * cut.capColor;
    cut.hatchSpacing = hatchSpacing(bounds);
    cut.bounds = bounds;
    return cut;
}

void applyCutPlanes(PipelineState& base, const CutSections& cut) {
    for (int i = 0; i < cut.planeCount; ++i)
        base.clipPlanes[std::size_t(i)] = {
            true, eyeClipPlane(base.modelview, cut.worldPlanes[std::size_t(i)])};
}

CutPlaneFrame cutPlaneFrame(glm::vec4 worldPlane, const Bounds& bounds) {
    CutPlaneFrame frame;
    const glm::vec3 n(worldPlane);
    const float length = glm::length(n);
    frame.normal = n / length;
    const BoundingSphere sphere = boundingSphere(bounds);
    const float distance = (glm::dot(n, sphere.center) + worldPlane.w) / length;
    frame.origin = sphere.center - distance * frame.normal;
    frame.halfSize = sphere.radius;
    int least = 0;
    for (int axis = 1; axis < 3; ++axis)
        if (std::fabs(frame.normal[axis]) < std::fabs(frame.normal[least])) least = axis;
    glm::vec3 axisVector(0.0f);
    axisVector[least] = 1.0f;
    frame.u = glm::normalize(axisVector - glm::dot(axisVector, frame.normal) * frame.normal);
    frame.v = glm::cross(frame.normal, frame.u);
    return frame;
}

std::array<glm::vec3, 4> capQuad(const CutPlaneFrame& f) {
    const glm::vec3 u = f.halfSize * f.u;
    const glm::vec3 v = f.halfSize * f.v;
    return {f.origin - u - v, f.origin + u - v, f.origin + u + v, f.origin - u + v};
}

int hatchLines(const CutPlaneFrame& frame, float spacing,
               std::span<glm::vec3, 2 * kMaxHatchLines> endpoints) {
    if (!(spacing > 0) || !(frame.halfSize > 0)) return 0;
    const float reach =
        std::sqrt(2.0f) * frame.halfSize; // the quad's corners along either diagonal
    // Lines -k..k: 2k + 1 of them must fit.
    while (std::floor(reach / spacing) > float((kMaxHatchLines - 1) / 2)) spacing *= 2.0f;
    const int k = static_cast<int>(std::floor(reach / spacing));
    const glm::vec3 along = (frame.u + frame.v) / std::sqrt(2.0f);
    const glm::vec3 across = (frame.u - frame.v) / std::sqrt(2.0f);
    int written = 0;
    for (int i = -k; i <= k; ++i) {
        const glm::vec3 middle = frame.origin + (float(i) * spacing) * across;
        endpoints[std::size_t(written++)] = middle - reach * along;
        endpoints[std::size_t(written++)] = middle + reach * along;
    }
    return written;
}

namespace {

// Cut plane `plane` off and the others on (only = false), or only `plane` on (only = true).
void enableCutPlanes(PipelineState& state, const CutSections& cut, int plane, bool only) {
    for (int j = 0; j < cut.planeCount; ++j)
        state.clipPlanes[std::size_t(j)].enabled = (j == plane) == only;
}

// What no cap pass needs: lighting, texturing and texgen, colour material; polygons filled on
// both sides and none culled.
void flatFilled(PipelineState& state) {
    state.lighting = false;
    state.colorMaterial = false;
    state.texture.enabled = false;
    for (TexGen& g : state.texture.texGen) g.enabled = false;
    state.cull = CullMode::None;
    state.polygonModeFront = PolygonMode::Fill;
    state.polygonModeBack = PolygonMode::Fill;
}

constexpr std::array<std::uint32_t, 6> kQuadIndices{0, 1, 2, 0, 2, 3};

} // namespace

PipelineState parityPassState(const PipelineState& shapeState, const CutSections& cut, int plane) {
    PipelineState s = shapeState;
    enableCutPlanes(s, cut, plane, true);
    flatFilled(s);
    s.fog.enabled = false;
    s.colorMask = ColorMask{false, false, false, false};
    s.depthMask = false;
    s.depthTest = false;
    s.stencil = StencilState{};
    s.stencil.enabled = true;
    s.stencil.func = CompareFunc::Always;
    // The depth test is off, so every fragment takes the depth-pass action (4.1.5).
    s.stencil.depthPass = StencilOp::Invert;
    return s;
}

PipelineState capPassState(const PipelineState& base, const CutSections& cut, int plane) {
    PipelineState s = base;
    enableCutPlanes(s, cut, plane, false);
    flatFilled(s);
    s.currentColor = glm::vec4(cut.capColor, 1.0f);
    s.depthMask = true;
    s.depthTest = true;
    s.depthFunc = CompareFunc::Less;
    s.stencil = StencilState{};
    s.stencil.enabled = true;
    s.stencil.func = CompareFunc::NotEqual;
    s.stencil.ref = 0;
    // Marks the visible cap for the hatch: 0xff -> 0xfe where the cap won the depth test.
    if (cut.hatch) s.stencil.depthPass = StencilOp::Decr;
    return s;
}

PipelineState hatchPassState(const PipelineState& base, const CutSections& cut, int plane) {
    PipelineState s = capPassState(base, cut, plane);
    s.currentColor = glm::vec4(cut.hatchColor, 1.0f);
    s.depthTest = false; // the stencil says where the cap is visible; no depth fight with it
    s.depthMask = false;
    s.lineWidth = 1.0f;
    s.stencil.func = CompareFunc::Equal;
    s.stencil.ref = kStencilCapDrawn;
    s.stencil.depthPass = StencilOp::Keep;
    return s;
}

void drawCutCaps(Renderer& renderer, Framebuffer& fb, const Scene& scene, const PipelineState& base,
                 const DrawSettings& settings, std::span<const ShapeView> views) {
    if (!settings.cut.cap || settings.cut.planeCount == 0 || settings.cut.bounds.empty) return;
    // An anaglyph greys every colour (DrawSettings::luma), the caps' too.
    CutSections cut = settings.cut;
    if (settings.luma) {
        cut.capColor = glm::vec3(rec601Luma(cut.capColor));
        cut.hatchColor = glm::vec3(rec601Luma(cut.hatchColor));
    }
    // Fixed-size arrays: the caps allocate nothing (the Renderer reads arrays during the call).
    std::array<glm::vec3, 2 * kMaxHatchLines> hatch{};
    std::array<std::uint32_t, 2 * kMaxHatchLines> hatchIndices{};
    for (std::size_t k = 0; k < hatchIndices.size(); ++k) hatchIndices[k] = std::uint32_t(k);
    ClearValues zero;
    zero.stencil = 0;
    PipelineState state;
    VertexArrays arrays;
    std::span<const std::uint32_t> indices;
    for (int plane = 0; plane < cut.planeCount; ++plane) {
        renderer.clear(fb, kClearStencil, zero, base);
        for (std::size_t i = 0; i < scene.shapes.size(); ++i)
            if (shapeDraw(scene, i, base, settings, views, state, arrays, indices))
                renderer.drawTriangles(fb, parityPassState(state, cut, plane), arrays, indices);
        const CutPlaneFrame frame = cutPlaneFrame(cut.worldPlanes[std::size_t(plane)], cut.bounds);
        const std::array<glm::vec3, 4> quad = capQuad(frame);
        VertexArrays quadArrays;
        quadArrays.positions = quad;
        renderer.drawTriangles(fb, capPassState(base, cut, plane), quadArrays, kQuadIndices);
        if (!cut.hatch) continue;
        const int endpoints = hatchLines(frame, cut.hatchSpacing, hatch);
        VertexArrays lineArrays;
        lineArrays.positions = std::span(hatch).first(std::size_t(endpoints));
        renderer.drawLines(fb, hatchPassState(base, cut, plane), lineArrays,
                           std::span(hatchIndices).first(std::size_t(endpoints)));
    }
}

} // namespace facet
