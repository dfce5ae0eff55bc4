// raster/lighting.h: the per-vertex lighting equation of OpenGL 2.1, section 2.14.1.
//
//   c = e_m + a_m * a_s + sum_i att_i * spot_i * (a_m * a_i + max(n.L_i, 0) * d_m * d_i
//                                                 + f_i * max(n.H_i, 0)^s_m * s_m * s_i)
//
// Contract
// - Inputs are in eye space; n is already normalised when GL_NORMALIZE is on.
// - prepareLighting() folds per-draw constants (material x light products, normalised spot
//   directions, cos of cutoffs) once per draw; litColorsLanes() is then a pure function of the
//   vertices, with no allocation, safe to call from many threads. There is one implementation,
//   the 8-lane one the vertex stage runs; the tests check it against a double-precision
//   evaluation of the equation.
// - The specular term follows Mesa's LIT evaluation: it is 0 unless n.L > 0 and n.H > 0, and
//   then pow(n.H, s) (so s = 0 gives 1), matching the f_i factor of the equation.
// - Each channel of the result is clamped to [0, 1] (2.14.8); alpha is the diffuse alpha.
#pragma once

#include "raster/simd.h"
#include "raster/state.h"

#include <array>

namespace facet {

struct LitLight {
    glm::vec3 ambient, diffuse, specular; // light colours (x material unless colorMaterial)
    glm::vec3 lightAmbient, lightDiffuse; // raw light colours, for colorMaterial products
    glm::vec3 position;                   // eye space (divided by w for positional lights)
    glm::vec3 direction;                  // unit vector towards a directional light
    glm::vec3 halfVectorInfinite;         // normalize(direction + (0,0,1)) for directional lights
    glm::vec3 spotDirection;              // unit
    float spotExponent, spotCosCutoff;
    float k0, k1, k2;
    bool positional, spot, attenuated;
};

struct LitSide {
    glm::vec3 base;     // e_m + a_m * a_s
    glm::vec3 emission; // e_m, for colorMaterial
    glm::vec3 sceneAmbient;
    float alpha; // d_m alpha
    float shininess;
    std::array<LitLight, kMaxLights> lights;
};

struct LightingSetup {
    int lightCount = 0; // enabled lights, packed at the front of lights[]
    bool localViewer = false;
    bool colorMaterial = false;
    LitSide front, back;
};

LightingSetup prepareLighting(const PipelineState& state);

// Eight vertices at once, lane k being vertex k. eyePosition: eye space (w = 1 after division);
// normal: eye space, facing the front side; vertexColor: the colorMaterial colour (ignored
// otherwise). The exponents go through powLanes (relative error < 2e-6 against pow()). With
// twoSide, `back` gets the back side's colour (lit with -normal and the back material).
struct Vec3Lanes {
    FloatLanes x, y, z;
};
struct Vec4Lanes {
    FloatLanes r, g, b, a;
};
void litColorsLanes(const LightingSetup& setup, const Vec3Lanes& eyePosition,
                    const Vec3Lanes& normal, const Vec4Lanes& vertexColor, bool twoSide,
                    Vec4Lanes& front, Vec4Lanes& back);

} // namespace facet
