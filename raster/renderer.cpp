// raster/renderer.cpp: front end (vertex stage, clipping, culling, binning) and back end (tiles).
//
// Frame structure (RASTERIZER.md, rules 1-3):
//   drawTriangles: 1. shade every vertex once (parallel over vertex ranges);
//                  2. assemble triangles, clip, cull, bin (parallel over triangle ranges; range
//                     r appends to bins[r][tile], so each bin is in submission order);
//   clear:         recorded, applied by each tile before its primitives (in cache; untouched
//                  tiles with streaming stores);
//   finish:        3. rasterise tiles (parallel over tiles; a tile merges the ranges' bins by
//                     (draw, range), which restores the submission order exactly).
#include "raster/renderer.h"

#include "raster/clipper.h"
#include "raster/lighting.h"
#include "raster/line_raster.h"
#include "raster/point_raster.h"
#include "raster/shaded_vertex.h"
#include "raster/simd.h"
#include "raster/textured_triangle.h"
#include "raster/thread_pool.h"
#include "raster/triangle_raster.h"
#include "raster/varyings.h"

#include <algorithm>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <vector>

namespace facet {

namespace {

constexpr int kTileShift = 6; // 64x64 tiles, as llvmpipe
constexpr int kTileSize = 1 << kTileShift;
// Window coordinates beyond the viewport by more than this many pixels are clipped; inside, the
// 24.8 coordinates stay below 2^24 pixels * 256 and 64-bit edge functions are exact.
constexpr float kGuardBandPixels = 8192.0f;
constexpr std::uint32_t kExtraVertexBit = 0x80000000u; // index into the range's clipped vertices
constexpr std::uint32_t kBackFacingBit = 0x80000000u;
constexpr int kProvokingShift = 29;
constexpr std::uint32_t kDrawIndexMask = (1u << kProvokingShift) - 1;
constexpr std::size_t kVerticesPerTask = 16384;
constexpr std::size_t kMinTrianglesPerRange = 4096;
constexpr int kMaxRanges = 64;
// Lines and points share the bins with triangles: their entries have provoking slot 3, which no
// triangle uses; v[0], v[1] are the segment's ends (v[1] = kPointEntry for a point) and v[2] the
// vertex whose colour is used for the whole primitive (kNoColorVertex: interpolate the ends').
constexpr std::uint32_t kLineSlot = 3;
constexpr std::uint32_t kPointEntry = 0xffffffffu;
constexpr std::uint32_t kNoColorVertex = 0xffffffffu;

struct BinEntry {
    std::uint32_t v[3];
    std::uint32_t flags; // draw index | provoking slot << 29 | back-facing bit
};

enum class PrimitiveKind { Triangles, Lines, Points };

struct DrawRecord {
    FragmentState fragment;
    bool flat = false;
    bool twoSide = false;
    PixelRect scissor{};
    std::size_t vertexBuffer = 0; // index into Impl::vertexBuffers (and varyingBuffers)
    bool mixed = false;           // has line or point entries (lines, points, polygon modes)
    int lineWidth = 1;            // pixels (lineWidthPixels)
    int pointSize = 1;            // pixels (pointSizePixels)
    FragmentPipeline pipeline;    // texturing and fog; active() selects the varyings path
};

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

double nowMilliseconds() {
    return std::chrono::duration<double, std::milli>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// Eight consecutive glm::vec3 (24 floats) into x, y, z lanes: three loads and shuffles instead
// of 24 lane inserts.
static_assert(sizeof(glm::vec3) == 3 * sizeof(float), "vec3 arrays are read as packed floats");
inline void loadLanes3(const float* src, Lanes3& out) {
    VF a, b, c;
    std::memcpy(&a, src, sizeof a);
    std::memcpy(&b, src + 8, sizeof b);
    std::memcpy(&c, src + 16, sizeof c);
    // a = x0 y0 z0 x1 y1 z1 x2 y2 | b = z2 x3 y3 z3 x4 y4 z4 x5 | c = y5 z5 x6 y6 z6 x7 y7 z7
    const VF xab = __builtin_shufflevector(a, b, 0, 3, 6, 9, 12, 15, 0, 0);
    const VF yab = __builtin_shufflevector(a, b, 1, 4, 7, 10, 13, 0, 0, 0);
    const VF zab = __builtin_shufflevector(a, b, 2, 5, 8, 11, 14, 0, 0, 0);
    out.x = __builtin_shufflevector(xab, c, 0, 1, 2, 3, 4, 5, 10, 13);
    out.y = __builtin_shufflevector(yab, c, 0, 1, 2, 3, 4, 8, 11, 14);
    out.z = __builtin_shufflevector(zab, c, 0, 1, 2, 3, 4, 9, 12, 15);
}

// Fills n 32-bit words; with `streaming`, the aligned middle goes through non-temporal stores.
void fillRow(std::uint32_t* p, int n, std::uint32_t value, bool streaming) {
#if defined(__SSE2__)
    if (streaming) {
        int i = 0;
        for (; i < n && (reinterpret_cast<std::uintptr_t>(p + i) & 15) != 0; ++i) p[i] = value;
        const __m128i v = _mm_set1_epi32(static_cast<int>(value));
        for (; i + 4 <= n; i += 4) _mm_stream_si128(reinterpret_cast<__m128i*>(p + i), v);
        for (; i < n; ++i) p[i] = value;
        return;
    }
#endif
    (void)streaming;
    std::fill(p, p + n, value);
}

std::int32_t snap(float windowCoordinate) {
    // One rounding function for every vertex: round to nearest on the 1/256 grid.
    return static_cast<std::int32_t>(std::lrint(windowCoordinate * float(kSubpixelOne)));
}

} // namespace

struct Renderer::Impl {
    // Binning ranges: one per thread, at most kMaxRanges (the tile merge keeps a cursor per range).
    explicit Impl(int threads) : pool(threads), rangeCount(std::min(threads, kMaxRanges)) {}

    ThreadPool pool;
    int rangeCount;
    Framebuffer* target = nullptr;
    int tilesX = 0, tilesY = 0;
    std::vector<std::vector<BinEntry>> bins;              // [range * tileCount + tile]
    std::vector<std::vector<ShadedVertex>> extra;         // [range]: vertices made by clipping
    std::vector<RenderStats> rangeStats;                  // [range]
    std::vector<std::vector<ShadedVertex>> vertexBuffers; // one per draw of the frame, reused
    std::vector<std::uint16_t> outcodes;                  // of the current draw
    std::vector<glm::ivec2> windowXY;                     // of the current draw: what binning reads
    std::vector<DrawRecord> draws;

    // Texture coordinates and fog coordinates, parallel to vertexBuffers / extra, filled only by
    // draws whose FragmentPipeline is active (raster/varyings.h).
    std::vector<std::vector<VertexVaryings>> varyingBuffers;
    std::vector<std::vector<VertexVaryings>> extraVaryings; // [range]
    // Of the draw being binned, or null: read only on the clipping path, so the common path of
    // binRange() carries nothing more for it.
    const VertexVaryings* drawVaryings = nullptr;
    RenderStats last;
    RenderStats pending; // timings of the draws not yet flushed
    struct PendingClear {
        unsigned bits = 0;
        std::uint32_t color = 0;
        float depth = 1;
    } clear;

    int tileCount() const { return tilesX * tilesY; }
    void bindTarget(Framebuffer& fb);
    void shadeVertices(const VertexSetup& vs, const VertexArrays& va,
                       std::vector<ShadedVertex>& out, std::size_t begin, std::size_t end);
    void binRange(int range, const VertexSetup& vs, const VertexArrays& va,
                  const PipelineState& state, const std::vector<ShadedVertex>& shaded,
                  std::span<const std::uint32_t> indices, std::size_t triBegin, std::size_t triEnd,
                  std::uint32_t drawIndex, const PixelRect& scissor);
    void rasterizeTile(int tile);
    void rasterizeVaryingsTriangle(const DrawRecord& draw, int range, const BinEntry& e,
                                   const ShadedVertex& v0, const ShadedVertex& v1,
                                   const ShadedVertex& v2, const TriangleColors& colors,
                                   const TileTarget& tt, const PixelRect& clip);
    void flush();

    // Lines and points (and triangles in Line / Point polygon mode) into the same bins.
    struct LineBinning;
    void draw(Framebuffer& fb, const PipelineState& state, const VertexArrays& va,
              std::span<const std::uint32_t> indices, PrimitiveKind kind);
    void binLinesRange(const LineBinning& lb, std::span<const std::uint32_t> indices,
                       std::size_t begin, std::size_t end, PrimitiveKind kind);
    bool binUnfilledTriangle(const LineBinning& lb, std::uint32_t i0, std::uint32_t i1,
                             std::uint32_t i2);
    void binLine(const LineBinning& lb, std::uint32_t ia, std::uint32_t ib,
                 std::uint32_t colorVertex, bool back);
    void binPoint(const LineBinning& lb, std::uint32_t index, std::uint32_t colorVertex, bool back);
};

// What binning a line or point needs of its draw and range.
struct Renderer::Impl::LineBinning {
    int range;
    const VertexSetup& vs;
    const VertexArrays& va;
    const PipelineState& state;
    const std::vector<ShadedVertex>& shaded;
    std::uint32_t drawIndex;
    const PixelRect& scissor;
    RenderStats& stats;
    int lineWidth = lineWidthPixels(state.lineWidth); // derived from state once per range
    int pointSize = pointSizePixels(state.pointSize);
};

Renderer::Renderer(int threads) {
    if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    impl_ = std::make_unique<Impl>(threads);
    impl_->extra.resize(threads);
    impl_->extraVaryings.resize(threads);
    impl_->rangeStats.resize(threads);
}

Renderer::~Renderer() = default;

int Renderer::threadCount() const {
    return impl_->pool.size();
}

RenderStats Renderer::lastFrameStats() const {
    return impl_->last;
}

void Renderer::Impl::bindTarget(Framebuffer& fb) {
    if (target == &fb && tilesX == (fb.width + kTileSize - 1) / kTileSize &&
        tilesY == (fb.height + kTileSize - 1) / kTileSize)
        return;
    flush();
    target = &fb;
    tilesX = (fb.width + kTileSize - 1) / kTileSize;
    tilesY = (fb.height + kTileSize - 1) / kTileSize;
    bins.assign(static_cast<std::size_t>(rangeCount) * tileCount(), {});
}

void Renderer::clear(Framebuffer& fb, unsigned bits, glm::vec4 color, float depth) {
    // glClear (4.2.3) is deferred into the tiles, like llvmpipe's: each tile clears itself just
    // before its primitives, while it is in cache, instead of one pass over the whole buffer.
    Impl& im = *impl_;
    im.bindTarget(fb);
    if (!im.draws.empty() || im.clear.bits != 0) im.flush(); // keep the order of clears and draws
    im.clear.bits = bits & (kClearColor | kClearDepth);
    im.clear.color = packRgba8(color);
    im.clear.depth = std::clamp(depth, 0.0f, 1.0f);
}

void Renderer::Impl::shadeVertices(const VertexSetup& vs, const VertexArrays& va,
                                   std::vector<ShadedVertex>& out, std::size_t begin,
                                   std::size_t end) {
    // Eight vertices per step (raster/simd.h), lane k = vertex i + k. A short last step repeats its
    // last vertex in the spare lanes and stores only the real ones.
    const bool haveNormals = !va.normals.empty();
    const bool haveColors = !va.colors.empty();
    const glm::mat4& M = vs.modelview;
    const glm::mat4& P = vs.projection;
    const glm::mat3& N = vs.normalMatrix;
    for (std::size_t i = begin; i < end; i += kLanes) {
        const int count = static_cast<int>(std::min<std::size_t>(kLanes, end - i));
        Lanes3 p, n;
        Lanes4 color;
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
            n = {VF{} + vs.currentNormal.x, VF{} + vs.currentNormal.y, VF{} + vs.currentNormal.z};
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
            color = {VF{} + vs.currentColor.r, VF{} + vs.currentColor.g, VF{} + vs.currentColor.b,
                     VF{} + vs.currentColor.a};
        }
        // eye = M p, clip = P eye, column by column: the lane form of transform() (2.11).
        const VF ex = M[0].x * p.x + M[1].x * p.y + M[2].x * p.z + M[3].x;
        const VF ey = M[0].y * p.x + M[1].y * p.y + M[2].y * p.z + M[3].y;
        const VF ez = M[0].z * p.x + M[1].z * p.y + M[2].z * p.z + M[3].z;
        const VF ew = M[0].w * p.x + M[1].w * p.y + M[2].w * p.z + M[3].w;
        const VF cx = P[0].x * ex + P[1].x * ey + P[2].x * ez + P[3].x * ew;
        const VF cy = P[0].y * ex + P[1].y * ey + P[2].y * ez + P[3].y * ew;
        const VF cz = P[0].z * ex + P[1].z * ey + P[2].z * ez + P[3].z * ew;
        const VF cw = P[0].w * ex + P[1].w * ey + P[2].w * ez + P[3].w * ew;

        Lanes4 front, back;
        if (vs.lighting) {
            // 2.11.3: normals by the inverse transpose of the modelview's upper 3x3.
            Lanes3 ne{N[0].x * n.x + N[1].x * n.y + N[2].x * n.z,
                      N[0].y * n.x + N[1].y * n.y + N[2].y * n.z,
                      N[0].z * n.x + N[1].z * n.y + N[2].z * n.z};
            if (vs.normalize) {
                const VF len = sqrtLanes(ne.x * ne.x + ne.y * ne.y + ne.z * ne.z);
                const VI nonzero = len > 0.0f;
                const VF inv = 1.0f / select(nonzero, len, VF{} + 1.0f);
                ne = {ne.x * inv, ne.y * inv, ne.z * inv};
            }
            litColorsLanes(vs.lightingSetup, {ex, ey, ez}, ne, color, vs.twoSide, front, back);
        } else {
            auto clamp01 = [](VF v) {
                v = v > 0.0f ? v : 0.0f;
                return v < 1.0f ? v : 1.0f;
            };
            front = {clamp01(color.r), clamp01(color.g), clamp01(color.b), clamp01(color.a)};
            back = front;
        }

        // Outcodes against near/far, the guard band and the user planes (2.12).
        VI code = (cz < -cw) | ~(cw > 0.0f);
        code = (code & std::int32_t(kClipNear)) | ((cz > cw) & std::int32_t(kClipFar));
        code |= ((cx < vs.band.xmin * cw) & std::int32_t(kClipLeft)) |
                ((cx > vs.band.xmax * cw) & std::int32_t(kClipRight));
        code |= ((cy < vs.band.ymin * cw) & std::int32_t(kClipBottom)) |
                ((cy > vs.band.ymax * cw) & std::int32_t(kClipTop));
        for (int k = 0; k < kMaxClipPlanes; ++k)
            if (vs.enabledPlanes >> (6 + k) & 1u) {
                const glm::vec4& q = vs.userPlanes[k];
                const VF d = q.x * ex + q.y * ey + q.z * ez + q.w * ew; // = planeDistance()
                code |= (d < 0.0f) & static_cast<std::int32_t>(kClipUser0 << k);
            }

        // 2.11.1: NDC = clip / w, then the viewport transform; snapped once (meaningful only where
        // the outcode is 0, the other lanes are never read).
        const VF invW = 1.0f / cw;
        const VI wx = roundToInt((cx * invW * vs.scaleX + vs.offsetX) * float(kSubpixelOne));
        const VI wy = roundToInt((cy * invW * vs.scaleY + vs.offsetY) * float(kSubpixelOne));
        const VF wz = cz * invW * vs.scaleZ + vs.offsetZ;
        for (int k = 0; k < count; ++k) {
            ShadedVertex& sv = out[i + k];
            outcodes[i + k] = static_cast<std::uint16_t>(code[k]);
            windowXY[i + k] = {wx[k], wy[k]};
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

namespace {

ClipVertex makeClipVertex(const VertexSetup& vs, const VertexArrays& va, const ShadedVertex& sv,
                          std::uint32_t index) {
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

// The varyings of a clipped triangle's vertices, appended to `out` in the order clipTriangle()
// gives its vertices. A second clipTriangle() of the same clip coordinates (so the same planes,
// cuts and t, bit for bit) with the varyings in the colour slot interpolates them exactly as the
// colours; kept out of ClipVertex and out of line, so draws without varyings pay nothing for it.
__attribute__((noinline)) void clipVaryings(const ClipVertex in[3], std::uint32_t planeMask,
                                            const GuardBand& band, const VertexVaryings* varyings,
                                            std::uint32_t i0, std::uint32_t i1, std::uint32_t i2,
                                            std::vector<VertexVaryings>& out) {
    ClipVertex carried[3] = {in[0], in[1], in[2]};
    const std::uint32_t index[3] = {i0, i1, i2};
    for (int k = 0; k < 3; ++k) carried[k].colorFront = toVec4(varyings[index[k]]);
    ClipVertex clipped[kMaxClippedVertices];
    const int n = clipTriangle(carried, planeMask, band, clipped);
    for (int k = 0; k < n; ++k) out.push_back(fromVec4(clipped[k].colorFront));
}

ShadedVertex windowVertex(const VertexSetup& vs, const ClipVertex& cv) {
    ShadedVertex sv;
    const float invW = 1.0f / cv.clip.w;
    sv.x = snap(cv.clip.x * invW * vs.scaleX + vs.offsetX);
    sv.y = snap(cv.clip.y * invW * vs.scaleY + vs.offsetY);
    sv.z = std::clamp(cv.clip.z * invW * vs.scaleZ + vs.offsetZ,
                      std::min(vs.offsetZ - vs.scaleZ, vs.offsetZ + vs.scaleZ),
                      std::max(vs.offsetZ - vs.scaleZ, vs.offsetZ + vs.scaleZ));
    sv.invW = invW;
    sv.front = cv.colorFront;
    sv.back = cv.colorBack;
    return sv;
}

} // namespace

void Renderer::Impl::binRange(int range, const VertexSetup& vs, const VertexArrays& va,
                              const PipelineState& state, const std::vector<ShadedVertex>& shaded,
                              std::span<const std::uint32_t> indices, std::size_t triBegin,
                              std::size_t triEnd, std::uint32_t drawIndex,
                              const PixelRect& scissor) {
    // Counted locally and added once at the end: the ranges' counters share cache lines.
    RenderStats stats;
    std::vector<ShadedVertex>& extraVertices = extra[range];
    std::vector<BinEntry>* rangeBins = bins.data() + static_cast<std::size_t>(range) * tileCount();
    const bool ccwFront = state.frontFace == FrontFace::CCW;
    const CullMode cull = state.cull;
    const bool flat = state.shadeModel == ShadeModel::Flat;
    const int half = kSubpixelOne / 2;
    const glm::ivec2* xy = windowXY.data();
    auto xyOf = [](const ShadedVertex& v) { return glm::ivec2(v.x, v.y); };
    const bool unfilled =
        state.polygonModeFront != PolygonMode::Fill || state.polygonModeBack != PolygonMode::Fill;
    const LineBinning lineBinning{range, vs, va, state, shaded, drawIndex, scissor, stats};

    // Bins one triangle after the culling tests, which the caller has already made: oriented
    // counter-clockwise when `positive` (else b and c swap), covering [px0, px1] x [py0, py1].
    auto push = [&](std::uint32_t ia, std::uint32_t ib, std::uint32_t ic, bool positive, bool front,
                    int provoking, int px0, int px1, int py0, int py1)
        __attribute__((always_inline)) {
        BinEntry entry;
        entry.v[0] = ia;
        entry.v[1] = positive ? ib : ic;
        entry.v[2] = positive ? ic : ib;
        if (!positive && provoking != 0) provoking = 3 - provoking;
        entry.flags = drawIndex | (std::uint32_t(provoking) << kProvokingShift) |
                      (front ? 0u : kBackFacingBit);
        ++stats.trianglesBinned;
        const int tx0 = px0 >> kTileShift, tx1 = px1 >> kTileShift;
        const int ty0 = py0 >> kTileShift, ty1 = py1 >> kTileShift;
        if (tx0 == tx1 && ty0 == ty1) { // the common case: one tile
            rangeBins[ty0 * tilesX + tx0].push_back(entry);
            return;
        }
        for (int ty = ty0; ty <= ty1; ++ty)
            for (int tx = tx0; tx <= tx1; ++tx) rangeBins[ty * tilesX + tx].push_back(entry);
    };

    // Cull, orient counter-clockwise and bin one triangle whose vertices are a, b, c.
    auto emit = [&](std::uint32_t ia, std::uint32_t ib, std::uint32_t ic, glm::ivec2 a,
                    glm::ivec2 b, glm::ivec2 c, int provoking) __attribute__((always_inline)) {
        const std::int64_t area2 = (std::int64_t(b.x) - a.x) * (std::int64_t(c.y) - a.y) -
                                   (std::int64_t(c.x) - a.x) * (std::int64_t(b.y) - a.y);
        if (area2 == 0) {
            ++stats.trianglesCulled;
            return;
        }
        const bool front = (area2 > 0) == ccwFront; // 3.5.1: the sign of the window area
        if (cull == CullMode::FrontAndBack || (cull == CullMode::Back && !front) ||
            (cull == CullMode::Front && front)) {
            ++stats.trianglesCulled;
            return;
        }
        const std::int32_t minX = std::min({a.x, b.x, c.x}), maxX = std::max({a.x, b.x, c.x});
        const std::int32_t minY = std::min({a.y, b.y, c.y}), maxY = std::max({a.y, b.y, c.y});
        const int px0 = std::max(scissor.x0, (minX - half + kSubpixelOne - 1) >> kSubpixelBits);
        const int px1 = std::min(scissor.x1 - 1, (maxX - half) >> kSubpixelBits);
        const int py0 = std::max(scissor.y0, (minY - half + kSubpixelOne - 1) >> kSubpixelBits);
        const int py1 = std::min(scissor.y1 - 1, (maxY - half) >> kSubpixelBits);
        if (px0 > px1 || py0 > py1 ||
            ((px1 - px0 + 1) * (py1 - py0 + 1) <= 4 &&
             !coversPixelCentre(a, area2 > 0 ? b : c, area2 > 0 ? c : b, px0, px1, py0, py1))) {
            ++stats.trianglesCulled; // covers no pixel centre
            return;
        }
        push(ia, ib, ic, area2 > 0, front, provoking, px0, px1, py0, py1);
    };

    auto binTriangle = [&](std::size_t t) {
        const std::uint32_t i0 = indices[3 * t], i1 = indices[3 * t + 1], i2 = indices[3 * t + 2];
        ++stats.trianglesSubmitted;
        // 3.6.4: Line / Point mode (after culling); false: this triangle's facing fills.
        if (unfilled && binUnfilledTriangle(lineBinning, i0, i1, i2)) return;
        const std::uint16_t c0 = outcodes[i0], c1 = outcodes[i1], c2 = outcodes[i2];
        if ((c0 | c1 | c2) == 0) [[likely]] {
            emit(i0, i1, i2, xy[i0], xy[i1], xy[i2], 2);
            return;
        }
        if (c0 & c1 & c2) {
            ++stats.trianglesCulled; // all three outside one plane
            return;
        }
        ++stats.trianglesClipped;
        ClipVertex in[3] = {makeClipVertex(vs, va, shaded[i0], i0),
                            makeClipVertex(vs, va, shaded[i1], i1),
                            makeClipVertex(vs, va, shaded[i2], i2)};
        if (flat) // 2.14.7: the provoking (last) vertex's colour for the whole primitive
            for (auto& cv : in) {
                cv.colorFront = in[2].colorFront;
                cv.colorBack = in[2].colorBack;
            }
        ClipVertex out[kMaxClippedVertices];
        const int n = clipTriangle(in, c0 | c1 | c2, vs.band, out);
        if (n == 0) {
            ++stats.trianglesCulled;
            return;
        }
        const std::uint32_t base = static_cast<std::uint32_t>(extraVertices.size());
        bool ok = true;
        for (int k = 0; k < n; ++k) ok = ok && out[k].clip.w > 0.0f;
        if (!ok) {
            ++stats.trianglesCulled;
            return;
        }
        for (int k = 0; k < n; ++k) extraVertices.push_back(windowVertex(vs, out[k]));
        if (drawVaryings)
            clipVaryings(in, c0 | c1 | c2, vs.band, drawVaryings, i0, i1, i2, extraVaryings[range]);
        for (int k = 1; k + 1 < n; ++k)
            emit(base | kExtraVertexBit, (base + k) | kExtraVertexBit,
                 (base + k + 1) | kExtraVertexBit, xyOf(extraVertices[base]),
                 xyOf(extraVertices[base + k]), xyOf(extraVertices[base + k + 1]), 2);
    };

    // Eight triangles at a time when all their vertices are inside the clip volume and their
    // boxes are below 128 pixels (CAD meshes at screen size): the same tests as emit(), lane by
    // lane in exact 32-bit integers, then the survivors are binned in order.
    std::size_t t = triBegin;
    const VI laneOne = VI{} + 1, allOnes = VI{} - 1;
    for (; t + kLanes <= triEnd; t += kLanes) {
        std::uint32_t ia[kLanes], ib[kLanes], ic[kLanes];
        VI ax, ay, bx, by, cx, cy;
        std::uint16_t codes = 0;
        for (int k = 0; k < kLanes; ++k) {
            const std::size_t base = 3 * (t + k);
            ia[k] = indices[base], ib[k] = indices[base + 1], ic[k] = indices[base + 2];
            codes |= outcodes[ia[k]] | outcodes[ib[k]] | outcodes[ic[k]];
            ax[k] = xy[ia[k]].x, ay[k] = xy[ia[k]].y;
            bx[k] = xy[ib[k]].x, by[k] = xy[ib[k]].y;
            cx[k] = xy[ic[k]].x, cy[k] = xy[ic[k]].y;
        }
        if (codes != 0 || unfilled) { // clipping, or 3.6.4 Line / Point modes
            for (int k = 0; k < kLanes; ++k) binTriangle(t + k);
            continue;
        }
        // Inside the clip volume the window coordinates are within the guard band (< 2^23), so
        // the differences fit 32 bits; below 2^15 their products do too.
        const VI rbx = bx - ax, rby = by - ay, rcx = cx - ax, rcy = cy - ay;
        const VI limit = VI{} + (1 << 15);
        const VI big = (rbx >= limit) | (rbx <= -limit) | (rby >= limit) | (rby <= -limit) |
                       (rcx >= limit) | (rcx <= -limit) | (rcy >= limit) | (rcy <= -limit);
        if (anyLane(big)) {
            for (int k = 0; k < kLanes; ++k) binTriangle(t + k);
            continue;
        }
        stats.trianglesSubmitted += kLanes;
        const VI area2 = rbx * rcy - rcx * rby;
        const VI positive = area2 > 0;
        const VI front = ccwFront ? positive : ~positive; // 3.5.1: the sign of the window area
        VI culled = area2 == 0;
        if (cull == CullMode::FrontAndBack) culled = allOnes;
        if (cull == CullMode::Back) culled |= ~front;
        if (cull == CullMode::Front) culled |= front;
        const VI minX = ax < bx ? (ax < cx ? ax : cx) : (bx < cx ? bx : cx);
        const VI maxX = ax > bx ? (ax > cx ? ax : cx) : (bx > cx ? bx : cx);
        const VI minY = ay < by ? (ay < cy ? ay : cy) : (by < cy ? by : cy);
        const VI maxY = ay > by ? (ay > cy ? ay : cy) : (by > cy ? by : cy);
        VI px0 = (minX - half + kSubpixelOne - 1) >> kSubpixelBits;
        VI px1 = (maxX - half) >> kSubpixelBits;
        VI py0 = (minY - half + kSubpixelOne - 1) >> kSubpixelBits;
        VI py1 = (maxY - half) >> kSubpixelBits;
        px0 = px0 > scissor.x0 ? px0 : scissor.x0;
        px1 = px1 < scissor.x1 - 1 ? px1 : scissor.x1 - 1;
        py0 = py0 > scissor.y0 ? py0 : scissor.y0;
        py1 = py1 < scissor.y1 - 1 ? py1 : scissor.y1 - 1;
        culled |= (px0 > px1) | (py0 > py1);
        // A box of at most 4 candidate pixel centres: coversPixelCentre() lane by lane, on the
        // 8 candidates such a box can have ((0..3, 0), (0, 1..3), (1, 1)).
        const VI columns = px1 - px0 + 1, rows = py1 - py0 + 1;
        const VI micro = ~culled & (columns * rows <= 4);
        if (anyLane(micro)) {
            // Counter-clockwise b, c relative to a; zero in the other lanes (no overflow there).
            const VI ubx = micro & (positive ? rbx : rcx), uby = micro & (positive ? rby : rcy);
            const VI ucx = micro & (positive ? rcx : rbx), ucy = micro & (positive ? rcy : rby);
            const VI A0 = uby - ucy, A1 = ucy, A2 = -uby;
            const VI B0 = ucx - ubx, B1 = -ucx, B2 = ubx;
            // The top-left bias of makeEdge: E - 1 on edges that are neither top nor left.
            auto bias = [&](VI a, VI b) { return ((a > 0) | ((a == 0) & (b < 0))) + laneOne; };
            const VI C0 = -(A0 * ubx + B0 * uby) - bias(A0, B0);
            const VI C1 = -bias(A1, B1), C2 = -bias(A2, B2);
            const VI ox = micro & (px0 * kSubpixelOne + half - ax);
            const VI oy = micro & (py0 * kSubpixelOne + half - ay);
            VI covered{};
            constexpr int kCandidates[8][2] = {{0, 0}, {1, 0}, {2, 0}, {3, 0},
                                               {0, 1}, {0, 2}, {0, 3}, {1, 1}};
            for (const auto& c : kCandidates) {
                const VI x = ox + c[0] * kSubpixelOne, y = oy + c[1] * kSubpixelOne;
                const VI inside =
                    ((A0 * x + B0 * y + C0) | (A1 * x + B1 * y + C1) | (A2 * x + B2 * y + C2)) >= 0;
                covered |= inside & (columns > c[0]) & (rows > c[1]);
            }
            culled |= micro & ~covered;
        }
        for (int k = 0; k < kLanes; ++k) {
            if (culled[k]) {
                ++stats.trianglesCulled; // zero area, face culling, or covers no pixel centre
                continue;
            }
            push(ia[k], ib[k], ic[k], positive[k] != 0, front[k] != 0, 2, px0[k], px1[k], py0[k],
                 py1[k]);
        }
    }
    for (; t < triEnd; ++t) binTriangle(t);

    RenderStats& total = rangeStats[range];
    total.trianglesSubmitted += stats.trianglesSubmitted;
    total.trianglesCulled += stats.trianglesCulled;
    total.trianglesClipped += stats.trianglesClipped;
    total.trianglesBinned += stats.trianglesBinned;
    total.linesSubmitted += stats.linesSubmitted;
    total.linesBinned += stats.linesBinned;
    total.pointsSubmitted += stats.pointsSubmitted;
    total.pointsBinned += stats.pointsBinned;
}

void Renderer::drawTriangles(Framebuffer& fb, const PipelineState& state, const VertexArrays& va,
                             std::span<const std::uint32_t> indices) {
    impl_->draw(fb, state, va, indices, PrimitiveKind::Triangles);
}

void Renderer::drawLines(Framebuffer& fb, const PipelineState& state, const VertexArrays& va,
                         std::span<const std::uint32_t> indices) {
    impl_->draw(fb, state, va, indices, PrimitiveKind::Lines);
}

void Renderer::drawPoints(Framebuffer& fb, const PipelineState& state, const VertexArrays& va,
                          std::span<const std::uint32_t> indices) {
    impl_->draw(fb, state, va, indices, PrimitiveKind::Points);
}

void Renderer::Impl::draw(Framebuffer& fb, const PipelineState& state, const VertexArrays& va,
                          std::span<const std::uint32_t> indices, PrimitiveKind kind) {
    Impl& im = *this;
    const char* name = kind == PrimitiveKind::Triangles ? "drawTriangles"
                       : kind == PrimitiveKind::Lines   ? "drawLines"
                                                        : "drawPoints";
    if (!va.normals.empty() && va.normals.size() != va.positions.size())
        throw std::invalid_argument(std::string(name) +
                                    ": normals must be empty or as many as positions");
    if (!va.colors.empty() && va.colors.size() != va.positions.size())
        throw std::invalid_argument(std::string(name) +
                                    ": colors must be empty or as many as positions");
    if (!va.edgeFlags.empty() && va.edgeFlags.size() != va.positions.size())
        throw std::invalid_argument(std::string(name) +
                                    ": edgeFlags must be empty or as many as positions");
    if (!va.texCoords.empty() && va.texCoords.size() != va.positions.size())
        throw std::invalid_argument(std::string(name) +
                                    ": texCoords must be empty or as many as positions");
    const std::size_t vertexCount = va.positions.size();
    std::uint32_t maxIndex = 0;
    for (std::uint32_t i : indices)
        maxIndex = std::max(maxIndex, i); // vectorises, unlike an early exit
    if (!indices.empty() && maxIndex >= vertexCount)
        throw std::out_of_range(std::string(name) + ": index out of range");
    im.bindTarget(fb);
    if (im.draws.size() >= kDrawIndexMask) im.flush();

    // Viewport and scissor: GL clips to the frustum; we clip only to a guard band and scissor to
    // the viewport, which gives the same pixels.
    const Viewport& vp = state.viewport;
    PixelRect scissor{std::max(0, vp.x), std::max(0, vp.y), std::min(fb.width, vp.x + vp.width),
                      std::min(fb.height, vp.y + vp.height)};
    const std::size_t verticesPerPrimitive = kind == PrimitiveKind::Triangles ? 3
                                             : kind == PrimitiveKind::Lines   ? 2
                                                                              : 1;
    const std::size_t primitiveCount = indices.size() / verticesPerPrimitive;
    if (scissor.x0 >= scissor.x1 || scissor.y0 >= scissor.y1 || primitiveCount == 0 ||
        vp.width <= 0 || vp.height <= 0) {
        // Counted with the frame they belong to: flush() publishes pending.
        (kind == PrimitiveKind::Triangles ? im.pending.trianglesSubmitted
         : kind == PrimitiveKind::Lines   ? im.pending.linesSubmitted
                                          : im.pending.pointsSubmitted) += primitiveCount;
        return;
    }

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

    const std::uint32_t drawIndex = static_cast<std::uint32_t>(im.draws.size());
    if (im.vertexBuffers.size() <= drawIndex) im.vertexBuffers.resize(drawIndex + 1);
    std::vector<ShadedVertex>& shaded = im.vertexBuffers[drawIndex];
    if (shaded.size() < vertexCount) shaded.resize(vertexCount);
    if (im.outcodes.size() < vertexCount) im.outcodes.resize(vertexCount);
    if (im.windowXY.size() < vertexCount) im.windowXY.resize(vertexCount);
    const FragmentPipeline pipeline = prepareFragmentPipeline(state);
    VertexVaryings* varyings = nullptr;
    if (pipeline.active()) {
        if (im.varyingBuffers.size() <= drawIndex) im.varyingBuffers.resize(drawIndex + 1);
        std::vector<VertexVaryings>& buffer = im.varyingBuffers[drawIndex];
        if (buffer.size() < vertexCount) buffer.resize(vertexCount);
        varyings = buffer.data();
    }
    im.drawVaryings = varyings;

    const double t0 = nowMilliseconds();
    // 1. Vertex stage.
    const int vertexTasks =
        static_cast<int>((vertexCount + kVerticesPerTask - 1) / kVerticesPerTask);
    im.pool.run(vertexTasks, [&](int task) {
        std::size_t begin = static_cast<std::size_t>(task) * kVerticesPerTask;
        im.shadeVertices(vs, va, shaded, begin, std::min(vertexCount, begin + kVerticesPerTask));
        if (varyings)
            computeVaryings(state, va, varyings, begin,
                            std::min(vertexCount, begin + kVerticesPerTask));
    });

    const double t1 = nowMilliseconds();
    im.pending.vertexMilliseconds += t1 - t0;
    // 2. Primitive assembly, clipping, culling, binning: contiguous ranges in submission order.
    const int ranges = static_cast<int>(std::clamp<std::size_t>(
        primitiveCount / kMinTrianglesPerRange, 1, static_cast<std::size_t>(im.rangeCount)));
    im.pool.run(ranges, [&](int range) {
        std::size_t begin = primitiveCount * range / ranges;
        std::size_t end = primitiveCount * (range + 1) / ranges;
        if (kind == PrimitiveKind::Triangles) {
            im.binRange(range, vs, va, state, shaded, indices, begin, end, drawIndex, scissor);
            return;
        }
        RenderStats stats;
        const LineBinning lb{range, vs, va, state, shaded, drawIndex, scissor, stats};
        im.binLinesRange(lb, indices, begin, end, kind);
    });

    im.pending.binningMilliseconds += nowMilliseconds() - t1;
    DrawRecord rec;
    rec.fragment.depthTest = state.depthTest;
    rec.fragment.depthFunc = state.depthFunc;
    rec.fragment.depthMask = state.depthMask;
    rec.flat = state.shadeModel == ShadeModel::Flat;
    rec.twoSide = vs.twoSide;
    rec.scissor = scissor;
    rec.vertexBuffer = drawIndex;
    rec.mixed = kind != PrimitiveKind::Triangles || state.polygonModeFront != PolygonMode::Fill ||
                state.polygonModeBack != PolygonMode::Fill;
    rec.lineWidth = lineWidthPixels(state.lineWidth);
    rec.pointSize = pointSizePixels(state.pointSize);
    rec.pipeline = pipeline;
    im.draws.push_back(rec);
}

namespace {

// A line or point entry of a tile's bin (see kLineSlot).
void rasterizeLineEntry(const TileTarget& tt, const PixelRect& clip, const DrawRecord& draw,
                        const BinEntry& e, const ShadedVertex* drawVertices,
                        const ShadedVertex* extraVertices) {
    auto vertex = [&](std::uint32_t ref) -> const ShadedVertex& {
        return (ref & kExtraVertexBit) ? extraVertices[ref & ~kExtraVertexBit] : drawVertices[ref];
    };
    const bool back = draw.twoSide && (e.flags & kBackFacingBit);
    auto color = [&](const ShadedVertex& v) -> const glm::vec4& { return back ? v.back : v.front; };
    const ShadedVertex& a = vertex(e.v[0]);
    if (e.v[1] == kPointEntry) {
        rasterizePoint(tt, clip, draw.fragment, a, color(vertex(e.v[2])), draw.pointSize);
        return;
    }
    const ShadedVertex& b = vertex(e.v[1]);
    if (e.v[2] != kNoColorVertex) {
        const glm::vec4& c = color(vertex(e.v[2]));
        rasterizeLine(tt, clip, draw.fragment, a, b, c, c, draw.lineWidth);
    } else {
        rasterizeLine(tt, clip, draw.fragment, a, b, color(a), color(b), draw.lineWidth);
    }
}

} // namespace

void Renderer::Impl::binLinesRange(const LineBinning& lb, std::span<const std::uint32_t> indices,
                                   std::size_t begin, std::size_t end, PrimitiveKind kind) {
    const bool flat = lb.state.shadeModel == ShadeModel::Flat;
    if (kind == PrimitiveKind::Lines) {
        for (std::size_t k = begin; k < end; ++k) {
            const std::uint32_t ia = indices[2 * k], ib = indices[2 * k + 1];
            // 2.14.7, table 2.12: the provoking vertex of independent segment i is vertex 2i.
            binLine(lb, ia, ib, flat ? ib : kNoColorVertex, false);
        }
    } else {
        for (std::size_t k = begin; k < end; ++k) binPoint(lb, indices[k], indices[k], false);
    }
    RenderStats& total = rangeStats[lb.range];
    total.linesSubmitted += lb.stats.linesSubmitted;
    total.linesBinned += lb.stats.linesBinned;
    total.pointsSubmitted += lb.stats.pointsSubmitted;
    total.pointsBinned += lb.stats.pointsBinned;
}

bool Renderer::Impl::binUnfilledTriangle(const LineBinning& lb, std::uint32_t i0, std::uint32_t i1,
                                         std::uint32_t i2) {
    const std::uint16_t c0 = outcodes[i0], c1 = outcodes[i1], c2 = outcodes[i2];
    if (c0 & c1 & c2) {
        ++lb.stats.trianglesCulled; // all three outside one plane: nothing of it is visible
        return true;
    }
    // 3.5.1: the facing is the sign of the window area of the polygon that clipping leaves.
    std::int64_t area2 = 0;
    auto addArea = [&](glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
        area2 += (std::int64_t(b.x) - a.x) * (std::int64_t(c.y) - a.y) -
                 (std::int64_t(c.x) - a.x) * (std::int64_t(b.y) - a.y);
    };
    if ((c0 | c1 | c2) == 0) {
        addArea(windowXY[i0], windowXY[i1], windowXY[i2]);
    } else {
        const ClipVertex in[3] = {makeClipVertex(lb.vs, lb.va, lb.shaded[i0], i0),
                                  makeClipVertex(lb.vs, lb.va, lb.shaded[i1], i1),
                                  makeClipVertex(lb.vs, lb.va, lb.shaded[i2], i2)};
        ClipVertex out[kMaxClippedVertices];
        const int n = clipTriangle(in, c0 | c1 | c2, lb.vs.band, out);
        bool ok = n > 0;
        for (int k = 0; k < n; ++k) ok = ok && out[k].clip.w > 0.0f;
        if (!ok) {
            ++lb.stats.trianglesCulled;
            return true;
        }
        glm::ivec2 w[kMaxClippedVertices];
        for (int k = 0; k < n; ++k) {
            const ShadedVertex sv = windowVertex(lb.vs, out[k]);
            w[k] = {sv.x, sv.y};
        }
        for (int k = 1; k + 1 < n; ++k) addArea(w[0], w[k], w[k + 1]);
    }
    const bool front = (area2 > 0) == (lb.state.frontFace == FrontFace::CCW);
    const CullMode cull = lb.state.cull;
    if (cull == CullMode::FrontAndBack || (cull == CullMode::Back && !front) ||
        (cull == CullMode::Front && front)) {
        ++lb.stats.trianglesCulled;
        return true;
    }
    const PolygonMode mode = front ? lb.state.polygonModeFront : lb.state.polygonModeBack;
    if (mode == PolygonMode::Fill) return false;
    // 2.14.7: a flat polygon takes the colour of its provoking vertex, the triangle's third.
    const bool flat = lb.state.shadeModel == ShadeModel::Flat;
    // 2.6.2: only boundary edges, those whose first vertex has its edge flag set.
    const std::span<const std::uint8_t> flags = lb.va.edgeFlags;
    auto boundary = [&](std::uint32_t i) { return flags.empty() || flags[i] != 0; };
    if (mode == PolygonMode::Line) {
        const std::uint32_t colorVertex = flat ? i2 : kNoColorVertex;
        if (boundary(i0)) binLine(lb, i0, i1, colorVertex, !front);
        if (boundary(i1)) binLine(lb, i1, i2, colorVertex, !front);
        if (boundary(i2)) binLine(lb, i2, i0, colorVertex, !front);
    } else {
        if (boundary(i0)) binPoint(lb, i0, flat ? i2 : i0, !front);
        if (boundary(i1)) binPoint(lb, i1, flat ? i2 : i1, !front);
        if (boundary(i2)) binPoint(lb, i2, i2, !front);
    }
    return true;
}

void Renderer::Impl::binLine(const LineBinning& lb, std::uint32_t ia, std::uint32_t ib,
                             std::uint32_t colorVertex, bool back) {
    ++lb.stats.linesSubmitted;
    const std::uint16_t ca = outcodes[ia], cb = outcodes[ib];
    if (ca & cb) return; // both ends outside one plane
    BinEntry entry;
    entry.v[0] = ia;
    entry.v[1] = ib;
    entry.v[2] = colorVertex;
    entry.flags = lb.drawIndex | (kLineSlot << kProvokingShift) | (back ? kBackFacingBit : 0u);
    glm::ivec2 a = windowXY[ia], b = windowXY[ib];
    if (ca | cb) {
        ClipVertex clippedA, clippedB;
        if (!clipLine(makeClipVertex(lb.vs, lb.va, lb.shaded[ia], ia),
                      makeClipVertex(lb.vs, lb.va, lb.shaded[ib], ib), ca | cb, lb.vs.band,
                      clippedA, clippedB) ||
            !(clippedA.clip.w > 0.0f && clippedB.clip.w > 0.0f))
            return;
        std::vector<ShadedVertex>& extraVertices = extra[lb.range];
        const auto base = static_cast<std::uint32_t>(extraVertices.size());
        extraVertices.push_back(windowVertex(lb.vs, clippedA));
        extraVertices.push_back(windowVertex(lb.vs, clippedB));
        entry.v[0] = base | kExtraVertexBit;
        entry.v[1] = (base + 1) | kExtraVertexBit;
        a = {extraVertices[base].x, extraVertices[base].y};
        b = {extraVertices[base + 1].x, extraVertices[base + 1].y};
    }
    const PixelRect box = lineBounds(a, b, lb.lineWidth);
    const PixelRect& sc = lb.scissor;
    const int x0 = std::max(box.x0, sc.x0), x1 = std::min(box.x1, sc.x1 - 1);
    const int y0 = std::max(box.y0, sc.y0), y1 = std::min(box.y1, sc.y1 - 1);
    if (x0 > x1 || y0 > y1) return;
    ++lb.stats.linesBinned;
    std::vector<BinEntry>* rangeBins =
        bins.data() + static_cast<std::size_t>(lb.range) * tileCount();
    // Only the tiles along the segment: per strip of tiles across its major axis, the minor
    // range the segment can reach there.
    const bool xMajor = lineIsXMajor(a, b);
    const int majorLo = xMajor ? x0 : y0, majorHi = xMajor ? x1 : y1;
    const int minorLo = xMajor ? y0 : x0, minorHi = xMajor ? y1 : x1;
    for (int strip = majorLo >> kTileShift; strip <= majorHi >> kTileShift; ++strip) {
        const int lo = std::max(majorLo, strip << kTileShift);
        const int hi = std::min(majorHi, ((strip + 1) << kTileShift) - 1);
        int m0, m1;
        lineMinorRange(a, b, lb.lineWidth, lo, hi, m0, m1);
        m0 = std::max(m0, minorLo);
        m1 = std::min(m1, minorHi);
        for (int t = m0 >> kTileShift; m0 <= m1 && t <= m1 >> kTileShift; ++t)
            rangeBins[xMajor ? t * tilesX + strip : strip * tilesX + t].push_back(entry);
    }
}

void Renderer::Impl::binPoint(const LineBinning& lb, std::uint32_t index, std::uint32_t colorVertex,
                              bool back) {
    ++lb.stats.pointsSubmitted;
    // 2.12: a point is kept when its vertex is inside the clip volume (not the guard band).
    if (outcodes[index] != 0) return;
    const ClipVertex cv = makeClipVertex(lb.vs, lb.va, lb.shaded[index], index);
    const glm::vec4& c = cv.clip;
    if (c.x < -c.w || c.x > c.w || c.y < -c.w || c.y > c.w) return;
    const PixelRect square = pointPixels(windowXY[index], lb.pointSize);
    const PixelRect& sc = lb.scissor;
    const int x0 = std::max(square.x0, sc.x0), x1 = std::min(square.x1, sc.x1) - 1;
    const int y0 = std::max(square.y0, sc.y0), y1 = std::min(square.y1, sc.y1) - 1;
    if (x0 > x1 || y0 > y1) return;
    ++lb.stats.pointsBinned;
    BinEntry entry;
    entry.v[0] = index;
    entry.v[1] = kPointEntry;
    entry.v[2] = colorVertex;
    entry.flags = lb.drawIndex | (kLineSlot << kProvokingShift) | (back ? kBackFacingBit : 0u);
    std::vector<BinEntry>* rangeBins =
        bins.data() + static_cast<std::size_t>(lb.range) * tileCount();
    for (int ty = y0 >> kTileShift; ty <= y1 >> kTileShift; ++ty)
        for (int tx = x0 >> kTileShift; tx <= x1 >> kTileShift; ++tx)
            rangeBins[ty * tilesX + tx].push_back(entry);
}

void Renderer::Impl::rasterizeTile(int tile) {
    const int tx = tile % tilesX, ty = tile / tilesX;
    const PixelRect tileRect{tx * kTileSize, ty * kTileSize,
                             std::min(target->width, (tx + 1) * kTileSize),
                             std::min(target->height, (ty + 1) * kTileSize)};
    const TileTarget tt{target->color.data(), target->depth.data(), target->width, target->height};
    if (clear.bits) {
        // A tile no primitive touches is cleared with streaming stores: nothing will read it
        // again this frame, so it need not be fetched into the cache first.
        bool empty = true;
        for (int r = 0; r < rangeCount && empty; ++r)
            empty = bins[static_cast<std::size_t>(r) * tileCount() + tile].empty();
        float depthValue = clear.depth;
        std::uint32_t depthBits;
        std::memcpy(&depthBits, &depthValue, sizeof depthBits);
        for (int y = tileRect.y0; y < tileRect.y1; ++y) {
            const std::size_t row = static_cast<std::size_t>(y) * target->width;
            if (clear.bits & kClearColor)
                fillRow(tt.color + row + tileRect.x0, tileRect.x1 - tileRect.x0, clear.color,
                        empty);
            if (clear.bits & kClearDepth)
                fillRow(reinterpret_cast<std::uint32_t*>(tt.depth + row + tileRect.x0),
                        tileRect.x1 - tileRect.x0, depthBits, empty);
        }
#if defined(__SSE2__)
        if (empty)
            _mm_sfence(); // streaming stores are weakly ordered: publish them before the tile is
                          // done
#endif
    }

    // Merge the ranges' bins of this tile by (draw index, range): submission order.
    std::size_t cursor[kMaxRanges] = {};
    const int ranges = rangeCount;
    for (;;) {
        int best = -1;
        std::uint32_t bestDraw = 0;
        for (int r = 0; r < ranges; ++r) {
            const auto& bin = bins[static_cast<std::size_t>(r) * tileCount() + tile];
            if (cursor[r] >= bin.size()) continue;
            std::uint32_t d = bin[cursor[r]].flags & kDrawIndexMask;
            if (best < 0 || d < bestDraw) {
                best = r;
                bestDraw = d;
            }
        }
        if (best < 0) break;
        const auto& bin = bins[static_cast<std::size_t>(best) * tileCount() + tile];
        const DrawRecord& draw = draws[bestDraw];
        const ShadedVertex* drawVertices = vertexBuffers[draw.vertexBuffer].data();
        const ShadedVertex* extraVertices = extra[best].data();
        PixelRect clip{
            std::max(tileRect.x0, draw.scissor.x0), std::max(tileRect.y0, draw.scissor.y0),
            std::min(tileRect.x1, draw.scissor.x1), std::min(tileRect.y1, draw.scissor.y1)};
        std::size_t i = cursor[best];
        // One loop per path, chosen once per run of one draw's triangles.
        auto run = [&](auto withVaryings) {
            for (; i < bin.size() && (bin[i].flags & kDrawIndexMask) == bestDraw; ++i) {
                const BinEntry& e = bin[i];
                if (draw.mixed && (e.flags >> kProvokingShift & 3u) == kLineSlot) {
                    rasterizeLineEntry(tt, clip, draw, e, drawVertices, extraVertices);
                    continue;
                }
                const ShadedVertex* v[3];
                for (int k = 0; k < 3; ++k)
                    v[k] = (e.v[k] & kExtraVertexBit) ? &extraVertices[e.v[k] & ~kExtraVertexBit]
                                                      : &drawVertices[e.v[k]];
                const bool back = draw.twoSide && (e.flags & kBackFacingBit);
                TriangleColors colors;
                for (int k = 0; k < 3; ++k) colors.c[k] = back ? &v[k]->back : &v[k]->front;
                colors.flat = draw.flat;
                colors.provoking = static_cast<int>((e.flags >> kProvokingShift) & 3u);
                if constexpr (decltype(withVaryings)::value)
                    rasterizeVaryingsTriangle(draw, best, e, *v[0], *v[1], *v[2], colors, tt, clip);
                else
                    rasterizeTriangle(tt, clip, draw.fragment, *v[0], *v[1], *v[2], colors);
            }
        };
        if (draw.pipeline.active())
            run(std::true_type{});
        else
            run(std::false_type{});
        cursor[best] = i;
    }
}

// The textured / fogged path: the same triangle plus its vertices' varyings.
void Renderer::Impl::rasterizeVaryingsTriangle(const DrawRecord& draw, int range, const BinEntry& e,
                                               const ShadedVertex& v0, const ShadedVertex& v1,
                                               const ShadedVertex& v2, const TriangleColors& colors,
                                               const TileTarget& tt, const PixelRect& clip) {
    const VertexVaryings* a[3];
    for (int k = 0; k < 3; ++k)
        a[k] = (e.v[k] & kExtraVertexBit) ? &extraVaryings[range][e.v[k] & ~kExtraVertexBit]
                                          : &varyingBuffers[draw.vertexBuffer][e.v[k]];
    rasterizeTriangleVaryings(tt, clip, draw.fragment, draw.pipeline, v0, v1, v2, colors, *a[0],
                              *a[1], *a[2]);
}

void Renderer::Impl::flush() {
    if (draws.empty() && clear.bits == 0) {
        // Nothing to rasterise, but a frame of draws that were all skipped (empty viewport or
        // scissor) still has its counts.
        if (pending.trianglesSubmitted != 0 || pending.linesSubmitted != 0 ||
            pending.pointsSubmitted != 0) {
            last = pending;
            pending = {};
        }
        return;
    }
    const double t0 = nowMilliseconds();
    pool.run(tileCount(), [&](int tile) { rasterizeTile(tile); });
    last = pending;
    pending = {};
    last.rasterMilliseconds = nowMilliseconds() - t0;
    for (auto& s : rangeStats) {
        last.trianglesSubmitted += s.trianglesSubmitted;
        last.trianglesCulled += s.trianglesCulled;
        last.trianglesClipped += s.trianglesClipped;
        last.trianglesBinned += s.trianglesBinned;
        last.linesSubmitted += s.linesSubmitted;
        last.linesBinned += s.linesBinned;
        last.pointsSubmitted += s.pointsSubmitted;
        last.pointsBinned += s.pointsBinned;
        s = {};
    }
    for (auto& b : bins) b.clear();
    for (auto& e : extra) e.clear();
    for (auto& e : extraVaryings) e.clear();
    draws.clear();
    clear.bits = 0;
}

void Renderer::finish() {
    impl_->flush();
}

} // namespace facet
