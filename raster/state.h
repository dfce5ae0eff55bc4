// raster/state.h: the OpenGL 1.x fixed-function state that a draw call reads.
//
// Contract
// - Plain structs with GL's defaults (OpenGL 2.1 spec, tables 6.5-6.46). Nothing here owns
//   memory or threads; a PipelineState is copied into each draw call, so the caller may change
//   it right after drawTriangles() returns.
// - Coordinates are GL's: right-handed eye space looking down -z, window y grows upwards,
//   depth range [0, 1]. Matrices are glm::mat4 (column-major, as glLoadMatrixf takes them).
// - Light positions, spot directions and clip planes are stored in EYE space, exactly as GL
//   stores them after glLight/glClipPlane transformed them by the modelview of that moment.
//   eyeLightPosition() and eyeClipPlane() do that transformation for callers.
// - Texturing (3.8) and fog (3.10): `texture` points at a Texture the caller keeps alive until
//   Renderer::finish(); see raster/texture.h and raster/fog.h.
#pragma once

#include "raster/color_mask.h"
#include "raster/fog.h"
#include "raster/texture.h"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>

namespace facet {

enum class CompareFunc : std::uint8_t {
    Never,
    Less,
    Equal,
    LessEqual,
    Greater,
    NotEqual,
    GreaterEqual,
    Always
};
// glEnable(GL_CULL_FACE) + glCullFace: None means culling disabled.
enum class CullMode : std::uint8_t { None, Back, Front, FrontAndBack };
enum class FrontFace : std::uint8_t { CCW, CW };
enum class ShadeModel : std::uint8_t { Flat, Smooth };
// glPolygonMode (3.6.4): how a polygon that survived culling is rasterised: its vertices as
// points, its edges as line segments, or its interior.
enum class PolygonMode : std::uint8_t { Point, Line, Fill };

// One GL light (2.14.1, table 2.10). Defaults are those of lights 1..7; defaultLight(0) gives
// light 0 with white diffuse and specular.
struct Light {
    bool enabled = false;
    glm::vec4 ambient{0, 0, 0, 1};
    glm::vec4 diffuse{0, 0, 0, 1};
    glm::vec4 specular{0, 0, 0, 1};
    glm::vec4 position{0, 0, 1, 0}; // eye space; w = 0: directional (direction towards the light)
    glm::vec3 spotDirection{0, 0, -1}; // eye space
    float spotExponent = 0;
    float spotCutoff = 180; // degrees; 180 = not a spotlight
    float constantAttenuation = 1;
    float linearAttenuation = 0;
    float quadraticAttenuation = 0;
};

Light defaultLight(int index);

// glMaterial (2.14.2, table 2.11).
struct Material {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
    glm::vec4 specular{0, 0, 0, 1};
    glm::vec4 emission{0, 0, 0, 1};
    float shininess = 0; // GL exponent 0..128
};

// glLightModel (2.14.1, table 2.12).
struct LightModel {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
    bool localViewer = false;
    bool twoSide = false;
};

// glViewport + glDepthRange (2.11.1). Window x_w = (x_ndc + 1) * width/2 + x.
struct Viewport {
    int x = 0, y = 0, width = 0, height = 0;
    float depthNear = 0, depthFar = 1;
};

// glScissor + glEnable(GL_SCISSOR_TEST) (4.1.2): with `enabled`, only fragments with
// x <= x_w < x + width and y <= y_w < y + height survive (window pixels, y up), for draws and for
// glClear (4.2.3). GL's initial box is the whole window; here it is empty, so a caller that enables
// the test sets the box. A negative width or height is GL's INVALID_VALUE: treated as 0 (nothing
// passes).
struct Scissor {
    bool enabled = false;
    int x = 0, y = 0, width = 0, height = 0;
};

// glStencilOp's actions (4.1.5, with GL 1.4's INCR_WRAP / DECR_WRAP) on the 8-bit stored value s:
// KEEP s, ZERO 0, REPLACE the reference, INCR min(s + 1, 255), DECR max(s - 1, 0), INVERT ~s,
// INCR_WRAP (s + 1) mod 256, DECR_WRAP (s - 1) mod 256.
enum class StencilOp : std::uint8_t { Keep, Zero, Replace, Incr, Decr, Invert, IncrWrap, DecrWrap };

// The stencil test (4.1.5; tables 6.21-6.22 defaults) on the framebuffer's 8-bit stencil plane.
// A fragment passes when (ref & valueMask) func (stored & valueMask), e.g. Less: ref < stored; ref
// is clamped to [0, 255]. Its stored value then changes by `fail` (stencil test failed),
// `depthFail` (passed, depth test failed) or `depthPass` (both passed, or the depth test is
// disabled), written through writeMask (glStencilMask, which glClear honours too, 4.2.3).
struct StencilState {
    bool enabled = false;                   // glEnable(GL_STENCIL_TEST)
    CompareFunc func = CompareFunc::Always; // glStencilFunc(func, ref, valueMask)
    int ref = 0;
    std::uint8_t valueMask = 0xff;
    StencilOp fail = StencilOp::Keep; // glStencilOp(sfail, dpfail, dppass)
    StencilOp depthFail = StencilOp::Keep;
    StencilOp depthPass = StencilOp::Keep;
    std::uint8_t writeMask = 0xff; // glStencilMask
};

// glBlendFunc factors (4.1.8, table 4.1/4.2 with GL 1.4's constant colour ones).
enum class BlendFactor : std::uint8_t {
    Zero,
    One,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    SrcAlphaSaturate,
    ConstantColor,
    OneMinusConstantColor,
    ConstantAlpha,
    OneMinusConstantAlpha
};
// glBlendEquation (GL 1.4 imaging subset, 4.1.8): Add s*Sf + d*Df, Subtract s*Sf - d*Df,
// ReverseSubtract d*Df - s*Sf, Min min(s, d), Max max(s, d) (factors unused), clamped to [0, 1].
enum class BlendEquation : std::uint8_t { Add, Subtract, ReverseSubtract, Min, Max };

// Blending (4.1.8): with `enabled`, a fragment's colour (after texturing and fog, quantised to
// RGBA8) is combined with the framebuffer's by `equation` with the factors src and dst (the same
// for RGB and alpha, glBlendFunc), then written through the colour mask. `color` is
// glBlendColor, quantised to RGBA8 like the framebuffer. Arithmetic: raster/blend.h.
struct Blend {
    bool enabled = false;
    BlendFactor src = BlendFactor::One;
    BlendFactor dst = BlendFactor::Zero;
    BlendEquation equation = BlendEquation::Add;
    glm::vec4 color{0, 0, 0, 0};
};

// glClipPlane (2.12): a point is kept where dot(eyePlane, eyePosition) >= 0.
struct ClipPlane {
    bool enabled = false;
    glm::vec4 eyePlane{0, 0, 0, 0};
};

constexpr int kMaxLights = 8;
constexpr int kMaxClipPlanes = 6;
// GL_ALIASED_POINT_SIZE_RANGE / GL_ALIASED_LINE_WIDTH_RANGE upper ends (llvmpipe's values).
constexpr int kMaxPointSize = 255;
constexpr int kMaxLineWidth = 255;

struct PipelineState {
    glm::mat4 modelview{1.0f};
    glm::mat4 projection{1.0f};
    Viewport viewport;

    // Per-fragment operations (4.1).
    bool depthTest = false;
    CompareFunc depthFunc = CompareFunc::Less;
    bool depthMask = true;
    ColorMask colorMask;  // glColorMask (4.2.2): channels a fragment or a clear may write
    Scissor scissor;      // 4.1.2, also read by Renderer::clear(fb, bits, values, state)
    StencilState stencil; // 4.1.5; its writeMask is read by clears too
    Blend blend;          // 4.1.8

    // Primitive assembly (3.5.1).
    CullMode cull = CullMode::None;
    FrontFace frontFace = FrontFace::CCW;
    ShadeModel shadeModel = ShadeModel::Smooth;

    // Rasterisation of points (3.3), lines (3.4) and polygons (3.6.4), non-antialiased. Sizes
    // are in pixels, rounded to the nearest integer and clamped to [1, kMaxPointSize] /
    // [1, kMaxLineWidth] at rasterisation (3.3, 3.4.2: a width that rounds to 0 acts as 1).
    float pointSize = 1;
    float lineWidth = 1;
    PolygonMode polygonModeFront = PolygonMode::Fill;
    PolygonMode polygonModeBack = PolygonMode::Fill;

    // Lighting (2.14). With lighting off the vertex colour is the per-vertex colour array, or
    // currentColor where the draw has none.
    bool lighting = false;
    bool normalize = false; // GL_NORMALIZE
    // GL_COLOR_MATERIAL with glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE): the
    // per-vertex colour (or currentColor) replaces the materials' ambient and diffuse.
    bool colorMaterial = false;
    std::array<Light, kMaxLights> lights{defaultLight(0), defaultLight(1), defaultLight(2),
                                         defaultLight(3), defaultLight(4), defaultLight(5),
                                         defaultLight(6), defaultLight(7)};
    Material frontMaterial;
    Material backMaterial;
    LightModel lightModel;
    glm::vec4 currentColor{1, 1, 1, 1};
    glm::vec3 currentNormal{0, 0, 1}; // used when the draw has no normal array

    std::array<ClipPlane, kMaxClipPlanes> clipPlanes{};

    // Texture unit 0 (3.8.13-3.8.16) and its texture matrix (2.11.2), applied to (s, t, 0, 1);
    // currentTexCoord is used when the draw has no texture coordinate array.
    TextureUnit texture;
    glm::mat4 textureMatrix{1.0f};
    glm::vec4 currentTexCoord{0, 0, 0, 1};
    Fog fog; // 3.10
};

// What glLightfv(GL_POSITION, p) stores when the modelview is `modelview` (2.14.1).
inline glm::vec4 eyeLightPosition(const glm::mat4& modelview, glm::vec4 objectPosition) {
    return modelview * objectPosition;
}
// What glLightfv(GL_SPOT_DIRECTION, d) stores: d transformed by the upper 3x3 of the modelview.
inline glm::vec3 eyeSpotDirection(const glm::mat4& modelview, glm::vec3 objectDirection) {
    return glm::mat3(modelview) * objectDirection;
}
// What glClipPlane(p) stores: p_eye = p * inverse(M) (2.12).
inline glm::vec4 eyeClipPlane(const glm::mat4& modelview, glm::vec4 objectPlane) {
    return objectPlane * glm::inverse(modelview);
}

} // namespace facet
