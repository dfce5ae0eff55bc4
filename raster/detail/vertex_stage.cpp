#include "raster/detail/vertex_stage.h"

#include "raster/simd.h"

#include <cstring>

namespace facet {

namespace {

// Eight consecutive glm::vec3 (24 floats) into x, y, z lanes: three loads and shuffles instead
// of 24 lane inserts.
static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "vec3 arrays are read as packed floats");
inline void loadLanes3(const float* src, Vec3Lanes& out) {
    FloatLanes a, b, c;
    std::memcpy(&a, src, sizeof a);
    std::memcpy(&b, src + 8, sizeof b);
    std::memcpy(&c, src + 16, sizeof c);
    // a = x0 y0 z0 x1 y1 z1 x2 y2 | b = z2 x3 y3 z3 x4 y4 z4 x5 | c = y5 z5 x6 y6 z6 x7 y7 z7
    const FloatLanes xab = __builtin_shufflevector(a, b, 0, 3, 6, 9, 12, 15, 0, 0);
    const FloatLanes yab = __builtin_shufflevector(a, b, 1, 4, 7, 10, 13, 0, 0, 0);
    const FloatLanes zab = __builtin_shufflevector(a, b, 2, 5, 8, 11, 14, 0, 0, 0);
    out.x = __builtin_shufflevector(xab, c, 0, 1, 2, 3, 4, 5, 10, 13);
    out.y = __builtin_shufflevector(yab, c, 0, 1, 2, 3, 4, 8, 11, 14);
    out.z = __builtin_shufflevector(zab, c, 0, 1, 2, 3, 4, 9, 12, 15);
}

} // namespace

VertexSetup makeVertexSetup(const PipelineState& state) {
    const Viewport& vp = state.viewport;
    VertexSetup vs;
    vs.modelview = state.modelview;
    vs.projection = state.projection;
    vs.normalMatrix = glm::transpose(glm::inverse(glm::mat3(state.modelview)));
    vs.lighting = state.lighting;
    vs.normalize = state.normalize;
    vs.twoSide = state.lighting && state.lightModel.twoSide;
    if (vs.lighting) vs.lightingSetup = prepareLighting(state);
    vs.currentColor = state.currentColor;
    vs.currentNormal = state.currentNormal;
    vs.enabledPlanes = kClipNear | kClipFar | kClipLeft | kClipRight | kClipBottom | kClipTop;
    for (int k = 0; k < kMaxClipPlanes; ++k) {
        vs.userPlanes[k] = state.clipPlanes[k].eyePlane;
        if (state.clipPlanes[k].enabled) vs.enabledPlanes |= kClipUser0 << k;
    }
    vs.scaleX = vp.width * 0.5f;
    vs.offsetX = vp.x + vp.width * 0.5f;
    vs.scaleY = vp.height * 0.5f;
    vs.offsetY = vp.y + vp.height * 0.5f;
    vs.scaleZ = (vp.depthFar - vp.depthNear) * 0.5f;
    vs.offsetZ = (vp.depthFar + vp.depthNear) * 0.5f;
    // Guard band in NDC units: x_w in [vp.x - G, vp.x + width + G].
    vs.band.xmin = -1.0f - kGuardBandPixels / vs.scaleX;
    vs.band.xmax = 1.0f + kGuardBandPixels / vs.scaleX;
    vs.band.ymin = -1.0f - kGuardBandPixels / vs.scaleY;
    vs.band.ymax = 1.0f + kGuardBandPixels / vs.scaleY;
    return vs;
}

void shadeVertices(const VertexSetup& vs, const VertexArrays& va, const VertexOutput& out,
                   std::size_t begin, std::size_t end) {
    // Eight vertices per step (raster/simd.h), lane k = vertex i + k. A short last step repeats its
    // last vertex in the spare lanes and stores only the real ones.
    const bool haveNormals = !va.normals.empty();
    const bool haveColors = !va.colors.empty();
    const glm::mat4& M = vs.modelview;
    const glm::mat4& P = vs.projection;
    const glm::mat3& N = vs.normalMatrix;
    for (std::size_t i = begin; i < end; i += kLanes) {
        const int count = static_cast<int>(std::min<std::size_t>(kLanes, end - i));
        Vec3Lanes p, n;
        Vec4Lanes color;
        if (count == kLanes) {
            loadLanes3(&va.positions[i].x, p);
            if (haveNormals) loadLanes3(&va.normals[i].x, n);
        } else {
            for (int k = 0; k < kLanes; ++k) {
                const glm::vec3 pos = va.positions[i + std::min(k, count - 1)];
                p.x[k] = pos.x;
                p.y[k] = pos.y;
                p.z[k] = pos.z;
                if (haveNormals) {
                    const glm::vec3 nor = va.normals[i + std::min(k, count - 1)];
                    n.x[k] = nor.x;
                    n.y[k] = nor.y;
                    n.z[k] = nor.z;
                }
            }
        }
        if (!haveNormals)
            n = {FloatLanes{} + vs.currentNormal.x, FloatLanes{} + vs.currentNormal.y,
                 FloatLanes{} + vs.currentNormal.z};
        if (haveColors) {
            for (int k = 0; k < kLanes; ++k) {
                const glm::u8vec4 c = va.colors[i + std::min(k, count - 1)];
                color.r[k] = c.r;
                color.g[k] = c.g;
                color.b[k] = c.b;
                color.a[k] = c.a;
            }
            const float s = 1.0f / 255.0f;
            color = {color.r * s, color.g * s, color.b * s, color.a * s};
        } else {
            color = {FloatLanes{} + vs.currentColor.r, FloatLanes{} + vs.currentColor.g,
                     FloatLanes{} + vs.currentColor.b, FloatLanes{} + vs.currentColor.a};
        }
        // eye = M p, clip = P eye, column by column: the lane form of transform() (2.11).
        const FloatLanes ex = M[0].x * p.x + M[1].x * p.y + M[2].x * p.z + M[3].x;
        const FloatLanes ey = M[0].y * p.x + M[1].y * p.y + M[2].y * p.z + M[3].y;
        const FloatLanes ez = M[0].z * p.x + M[1].z * p.y + M[2].z * p.z + M[3].z;
        const FloatLanes ew = M[0].w * p.x + M[1].w * p.y + M[2].w * p.z + M[3].w;
        const FloatLanes cx = P[0].x * ex + P[1].x * ey + P[2].x * ez + P[3].x * ew;
        const FloatLanes cy = P[0].y * ex + P[1].y * ey + P[2].y * ez + P[3].y * ew;
        const FloatLanes cz = P[0].z * ex + P[1].z * ey + P[2].z * ez + P[3].z * ew;
        const FloatLanes cw = P[0].w * ex + P[1].w * ey + P[2].w * ez + P[3].w * ew;

        Vec4Lanes front, back;
        if (vs.lighting) {
            // 2.11.3: normals by the inverse transpose of the modelview's upper 3x3.
            Vec3Lanes ne{N[0].x * n.x + N[1].x * n.y + N[2].x * n.z,
                         N[0].y * n.x + N[1].y * n.y + N[2].y * n.z,
                         N[0].z * n.x + N[1].z * n.y + N[2].z * n.z};
            if (vs.normalize) {
                const FloatLanes len = sqrtLanes(ne.x * ne.x + ne.y * ne.y + ne.z * ne.z);
                const IntLanes nonzero = len > 0.0f;
                const FloatLanes inv = 1.0f / select(nonzero, len, FloatLanes{} + 1.0f);
                ne = {ne.x * inv, ne.y * inv, ne.z * inv};
            }
            litColorsLanes(vs.lightingSetup, {ex, ey, ez}, ne, color, vs.twoSide, front, back);
        } else {
            auto clamp01 = [](FloatLanes v) {
                v = v > 0.0f ? v : 0.0f;
                return v < 1.0f ? v : 1.0f;
            };
            front = {clamp01(color.r), clamp01(color.g), clamp01(color.b), clamp01(color.a)};
            back = front;
        }

        // Outcodes against near/far, the guard band and the user planes (2.12).
        IntLanes code = (cz < -cw) | ~(cw > 0.0f);
        code = (code & std::int32_t(kClipNear)) | ((cz > cw) & std::int32_t(kClipFar));
        code |= ((cx < vs.band.xmin * cw) & std::int32_t(kClipLeft)) |
                ((cx > vs.band.xmax * cw) & std::int32_t(kClipRight));
        code |= ((cy < vs.band.ymin * cw) & std::int32_t(kClipBottom)) |
                ((cy > vs.band.ymax * cw) & std::int32_t(kClipTop));
        for (int k = 0; k < kMaxClipPlanes; ++k)
            if (vs.enabledPlanes >> (6 + k) & 1u) {
                const glm::vec4& q = vs.userPlanes[k];
                const FloatLanes d =
                    q.x * ex + q.y * ey + q.z * ez + q.w * ew; // as makeClipVertex()
                code |= (d < 0.0f) & static_cast<std::int32_t>(kClipUser0 << k);
            }

        // 2.11.1: NDC = clip / w, then the viewport transform; snapped once (meaningful only where
        // the outcode is 0, the other lanes are never read).
        const FloatLanes invW = 1.0f / cw;
        const IntLanes wx = roundToInt((cx * invW * vs.scaleX + vs.offsetX) * float(kSubpixelOne));
        const IntLanes wy = roundToInt((cy * invW * vs.scaleY + vs.offsetY) * float(kSubpixelOne));
        const FloatLanes wz = cz * invW * vs.scaleZ + vs.offsetZ;
        for (int k = 0; k < count; ++k) {
            ShadedVertex& sv = out.shaded[i + k];
            out.outcodes[i + k] = static_cast<std::uint16_t>(code[k]);
            out.windowXY[i + k] = {wx[k], wy[k]};
            sv.x = wx[k];
            sv.y = wy[k];
            sv.z = wz[k];
            sv.invW = invW[k];
            sv.front = {front.r[k], front.g[k], front.b[k], front.a[k]};
            if (vs.twoSide)
                sv.back = {back.r[k], back.g[k], back.b[k], back.a[k]}; // read only then
        }
    }
}

} // namespace facet
