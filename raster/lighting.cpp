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

float clamp01(float v) { return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v); }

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

glm::vec4 litColor(const LightingSetup& setup, const LitSide& side, glm::vec3 V, glm::vec3 n, glm::vec4 vertexColor) {
    // GL_COLOR_MATERIAL(GL_AMBIENT_AND_DIFFUSE): the colour stands for a_m and d_m (2.14.3).
    const bool cm = setup.colorMaterial;
    const glm::vec3 cmColor(vertexColor);
    glm::vec3 c = cm ? side.emission + cmColor * side.sceneAmbient : side.base;
    glm::vec3 toEye{0, 0, 1};
    if (setup.localViewer) toEye = glm::normalize(-V);
    for (int k = 0; k < setup.lightCount; ++k) {
        const LitLight& l = side.lights[k];
        glm::vec3 L;
        float factor = 1.0f;
        if (l.positional) {
            glm::vec3 d = l.position - V;
            float dist = glm::length(d);
            L = d / dist;
            if (l.attenuated) factor = 1.0f / (l.k0 + l.k1 * dist + l.k2 * dist * dist);
            if (l.spot) {
                float cosAngle = glm::dot(-L, l.spotDirection);
                if (cosAngle < l.spotCosCutoff) continue; // outside the cone: spot_i = 0
                factor *= l.spotExponent == 0.0f ? 1.0f : std::pow(cosAngle > 0 ? cosAngle : 0.0f, l.spotExponent);
            }
        } else {
            L = l.direction;
        }
        glm::vec3 ambient = cm ? cmColor * l.lightAmbient : l.ambient;
        glm::vec3 term = ambient;
        float nl = glm::dot(n, L);
        if (nl > 0.0f) {
            glm::vec3 diffuse = cm ? cmColor * l.lightDiffuse : l.diffuse;
            term += nl * diffuse;
            glm::vec3 H = (l.positional || setup.localViewer) ? glm::normalize(L + toEye) : l.halfVectorInfinite;
            float nh = glm::dot(n, H);
            if (nh > 0.0f) term += std::pow(nh, side.shininess) * l.specular;
        }
        c += factor * term;
    }
    float alpha = cm ? vertexColor.a : side.alpha;
    return {clamp01(c.r), clamp01(c.g), clamp01(c.b), clamp01(alpha)};
}

} // namespace facet
