// raster/detail/vertex_stage.h: the renderer's vertex stage (OpenGL 2.1, 2.10-2.12, 2.14): object
// positions to eye, clip and window coordinates, per-vertex lighting, outcodes. Private to the
// renderer (raster/renderer.h is the public side).
//
// Contract
// - makeVertexSetup() derives a draw's constants once from its PipelineState and framebuffer
//   size; shadeVertices() then shades any range of vertices, kLanes at a time (raster/simd.h),
//   into the caller's arrays. Ranges are independent: threads may shade disjoint ranges at once.
// - Window x, y are snapped to the 24.8 grid (raster/edge_function.h) and meaningful only where
//   the outcode is 0; z is the window depth, invW = 1 / w_clip. Outcodes (ClipPlaneBit) test
//   near/far, the guard band (kGuardBandPixels beyond the viewport) and the enabled user planes.
// - makeClipVertex() and windowVertex() recompute one vertex for the clipper and map a clipped
//   one back: the same operations as the lanes, so a vertex that is not clipped has the same bits
//   on both paths.
// - Pure functions of their arguments; no allocation.
#pragma once

#include "raster/clipper.h"
#include "raster/lighting.h"
#include "raster/renderer.h"
#include "raster/shaded_vertex.h"
#include "raster/state.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace facet {

// Window coordinates beyond the viewport by more than this many pixels are clipped; inside, the
// 24.8 coordinates stay below 2^24 pixels * 256 and 64-bit edge functions are exact.
constexpr float kGuardBandPixels = 8192.0f;

// Per-draw constants of the vertex stage.
struct VertexSetup {
    glm::mat4 modelview, projection;
    glm::mat3 normalMatrix;
    bool lighting, normalize, twoSide;
    LightingSetup lightingSetup;
    glm::vec4 currentColor;
    glm::vec3 currentNormal;
    std::uint32_t enabledPlanes; // ClipPlaneBit mask
    glm::vec4 userPlanes[kMaxClipPlanes];
    GuardBand band;
    float scaleX, offsetX, scaleY, offsetY, scaleZ, offsetZ; // viewport transform (2.11.1)
};

// Matrix products written out, column by column (GLM's are not always inlined in the vertex
// loop). The vertex stage and the clipper both use these, so their results agree bit for bit.
inline glm::vec4 transform(const glm::mat4& m, glm::vec3 p) {
    return m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3];
}
inline glm::vec4 transform(const glm::mat4& m, glm::vec4 p) {
    return m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3] * p.w;
}

VertexSetup makeVertexSetup(const PipelineState& state);

// Where shadeVertices() writes vertex i: shaded[i], outcodes[i], windowXY[i] (= shaded[i].x, .y,
// kept apart because binning reads only them).
struct VertexOutput {
    ShadedVertex* shaded;
    std::uint16_t* outcodes;
    glm::ivec2* windowXY;
};

void shadeVertices(const VertexSetup& vs, const VertexArrays& va, const VertexOutput& out,
                   std::size_t begin, std::size_t end);

// Vertex `index` of the draw in clip space for the clipper, with its shaded colours.
inline ClipVertex makeClipVertex(const VertexSetup& vs, const VertexArrays& va,
                                 const ShadedVertex& sv, std::uint32_t index) {
    // Recomputed from the object position (a pure function, so bit-identical to the vertex stage).
    ClipVertex cv;
    const glm::vec4 eye = transform(vs.modelview, va.positions[index]);
    cv.clip = transform(vs.projection, eye);
    for (int k = 0; k < kMaxClipPlanes; ++k) {
        const glm::vec4& q = vs.userPlanes[k];
        cv.userDistance[k] = q.x * eye.x + q.y * eye.y + q.z * eye.z + q.w * eye.w;
    }
    cv.colorFront = sv.front;
    cv.colorBack = sv.back;
    return cv;
}

// A clipped vertex back to window coordinates (2.11.1), snapped as the vertex stage snaps.
inline ShadedVertex windowVertex(const VertexSetup& vs, const ClipVertex& cv) {
    ShadedVertex sv;
    const float invW = 1.0f / cv.clip.w;
    sv.x = snapToSubpixel(cv.clip.x * invW * vs.scaleX + vs.offsetX);
    sv.y = snapToSubpixel(cv.clip.y * invW * vs.scaleY + vs.offsetY);
    sv.z = std::clamp(cv.clip.z * invW * vs.scaleZ + vs.offsetZ,
                      std::min(vs.offsetZ - vs.scaleZ, vs.offsetZ + vs.scaleZ),
                      std::max(vs.offsetZ - vs.scaleZ, vs.offsetZ + vs.scaleZ));
    sv.invW = invW;
    sv.front = cv.colorFront;
    sv.back = cv.colorBack;
    return sv;
}

} // namespace facet
