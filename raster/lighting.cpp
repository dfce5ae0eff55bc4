#include "raster/lighting.h"

#include <cmath>

namespace facet {

namespace {

LitSide prepareSide(const PipelineState& state, const Material& m, const int* enabled, int count) {
    LitSide side{};
    glm::vec3 sceneAmbient(state.lightModel.ambient);
    side.sceneAmbient = sceneAmbient;
    side.emission = glm::vec3(m.emission);
    side.base = glm::vec3(m.emission) + glm::vec3(m.ambient) * sceneAmbient;
    side.alpha = m.diffuse.a;
    side.shininess = m.shininess;
    for (int k = 0; k < count; ++k) {
        const Light& l = state.lights[enabled[k]];
        LitLight& o = side.lights[k];
        o.ambient = glm::vec3(m.ambient) * glm::vec3(l.ambient);
        o.diffuse = glm::vec3(m.diffuse) * glm::vec3(l.diffuse);
        o.specular = glm::vec3(m.specular) * glm::vec3(l.specular);
        o.lightAmbient = glm::vec3(l.ambient);
        o.lightDiffuse = glm::vec3(l.diffuse);
        o.positional = l.position.w != 0.0f;
        if (o.positional) {
            o.position = glm::vec3(l.position) / l.position.w;
        } else {
            o.direction = glm::normalize(glm::vec3(l.position));
            o.halfVectorInfinite = glm::normalize(o.direction + glm::vec3(0, 0, 1));
        }
        o.spot = o.positional && l.spotCutoff != 180.0f;
        o.spotDirection = glm::normalize(l.spotDirection);
        o.spotExponent = l.spotExponent;
        o.spotCosCutoff = std::cos(glm::radians(l.spotCutoff));
        o.k0 = l.constantAttenuation;
        o.k1 = l.linearAttenuation;
        o.k2 = l.quadraticAttenuation;
        o.attenuated = o.positional && !(o.k0 == 1.0f && o.k1 == 0.0f && o.k2 == 0.0f);
    }
    return side;
}

} // namespace

LightingSetup prepareLighting(const PipelineState& state) {
    LightingSetup setup;
    int enabled[kMaxLights];
    for (int i = 0; i < kMaxLights; ++i)
        if (state.lights[i].enabled) enabled[setup.lightCount++] = i;
    setup.localViewer = state.lightModel.localViewer;
    setup.colorMaterial = state.colorMaterial;
    setup.front = prepareSide(state, state.frontMaterial, enabled, setup.lightCount);
    setup.back = prepareSide(state, state.backMaterial, enabled, setup.lightCount);
    return setup;
}

namespace {

inline FloatLanes dot3(const Vec3Lanes& a, const Vec3Lanes& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline FloatLanes dot3(const Vec3Lanes& a, glm::vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3Lanes normalize3(const Vec3Lanes& v) {
    const FloatLanes inv = 1.0f / sqrtLanes(dot3(v, v));
    return {v.x * inv, v.y * inv, v.z * inv};
}
inline FloatLanes clampLanes(FloatLanes v) {
    v = v > 0.0f ? v : 0.0f;
    return v < 1.0f ? v : 1.0f;
}

// Adds one side's term of one light: ambient, and where n.L > 0 diffuse and (n.H > 0) specular.
inline void addLightTerm(const LitSide& side, const LitLight& l, bool cm, const Vec4Lanes& vc,
                         FloatLanes factor, FloatLanes nl, FloatLanes nh, Vec3Lanes& c) {
    const IntLanes lit = nl > 0.0f;
    const FloatLanes diffuseScale = select(lit, nl, FloatLanes{});
    Vec3Lanes term;
    if (cm) {
        term.x = vc.r * l.lightAmbient.r + diffuseScale * (vc.r * l.lightDiffuse.r);
        term.y = vc.g * l.lightAmbient.g + diffuseScale * (vc.g * l.lightDiffuse.g);
        term.z = vc.b * l.lightAmbient.b + diffuseScale * (vc.b * l.lightDiffuse.b);
    } else {
        term.x = l.ambient.r + diffuseScale * l.diffuse.r;
        term.y = l.ambient.g + diffuseScale * l.diffuse.g;
        term.z = l.ambient.b + diffuseScale * l.diffuse.b;
    }
    if (l.specular != glm::vec3(0.0f)) {
        const IntLanes shiny = lit & (nh > 0.0f);
        if (anyLane(shiny)) {
            const FloatLanes s = select(
                shiny, powLanes(select(shiny, nh, FloatLanes{}), FloatLanes{} + side.shininess),
                FloatLanes{});
            term.x += s * l.specular.r;
            term.y += s * l.specular.g;
            term.z += s * l.specular.b;
        }
    }
    c.x += factor * term.x;
    c.y += factor * term.y;
    c.z += factor * term.z;
}

inline Vec3Lanes sideBase(const LitSide& side, bool cm, const Vec4Lanes& vc) {
    if (!cm)
        return {FloatLanes{} + side.base.r, FloatLanes{} + side.base.g, FloatLanes{} + side.base.b};
    return {side.emission.r + vc.r * side.sceneAmbient.r,
            side.emission.g + vc.g * side.sceneAmbient.g,
            side.emission.b + vc.b * side.sceneAmbient.b};
}

inline Vec4Lanes finishLanes(const LitSide& side, bool cm, const Vec4Lanes& vc,
                             const Vec3Lanes& c) {
    return {clampLanes(c.x), clampLanes(c.y), clampLanes(c.z),
            clampLanes(cm ? vc.a : FloatLanes{} + side.alpha)};
}

} // namespace

void litColorsLanes(const LightingSetup& setup, const Vec3Lanes& V, const Vec3Lanes& n,
                    const Vec4Lanes& vc, bool twoSide, Vec4Lanes& front, Vec4Lanes& back) {
    const bool cm = setup.colorMaterial;
    Vec3Lanes cf = sideBase(setup.front, cm, vc);
    Vec3Lanes cb = twoSide ? sideBase(setup.back, cm, vc) : cf;
    Vec3Lanes toEye{FloatLanes{}, FloatLanes{}, FloatLanes{} + 1.0f};
    if (setup.localViewer) toEye = normalize3({-V.x, -V.y, -V.z});
    for (int k = 0; k < setup.lightCount; ++k) {
        const LitLight& l = setup.front.lights[k];
        Vec3Lanes L, H;
        FloatLanes factor = FloatLanes{} + 1.0f;
        if (l.positional) {
            const Vec3Lanes d{l.position.x - V.x, l.position.y - V.y, l.position.z - V.z};
            const FloatLanes dist = sqrtLanes(dot3(d, d));
            L = {d.x / dist, d.y / dist, d.z / dist};
            if (l.attenuated) factor = 1.0f / (l.k0 + l.k1 * dist + l.k2 * dist * dist);
            if (l.spot) {
                const FloatLanes cosAngle = -dot3(L, l.spotDirection);
                const IntLanes inside = cosAngle >= l.spotCosCutoff;
                if (!anyLane(inside)) continue;
                if (l.spotExponent != 0.0f)
                    factor *= powLanes(select(cosAngle > 0.0f, cosAngle, FloatLanes{}),
                                       FloatLanes{} + l.spotExponent);
                factor = select(inside, factor, FloatLanes{});
            }
            H = normalize3({L.x + toEye.x, L.y + toEye.y, L.z + toEye.z});
        } else {
            L = {FloatLanes{} + l.direction.x, FloatLanes{} + l.direction.y,
                 FloatLanes{} + l.direction.z};
            if (setup.localViewer)
                H = normalize3({L.x + toEye.x, L.y + toEye.y, L.z + toEye.z});
            else
                H = {FloatLanes{} + l.halfVectorInfinite.x, FloatLanes{} + l.halfVectorInfinite.y,
                     FloatLanes{} + l.halfVectorInfinite.z};
        }
        const FloatLanes nl = dot3(n, L), nh = dot3(n, H);
        addLightTerm(setup.front, l, cm, vc, factor, nl, nh, cf);
        if (twoSide) addLightTerm(setup.back, setup.back.lights[k], cm, vc, factor, -nl, -nh, cb);
    }
    front = finishLanes(setup.front, cm, vc, cf);
    back = twoSide ? finishLanes(setup.back, cm, vc, cb) : front;
}

} // namespace facet
