// raster/renderer.cpp: the orchestration of a frame: draws run the vertex stage and binning
// (raster/detail/vertex_stage.h, raster/detail/binning.h) at once; clears are recorded; finish()
// rasterises the tiles (docs/ARCHITECTURE.md, "Data path" and "Tiles and threads"):
//   drawTriangles: 1. shade every vertex once (parallel over vertex ranges);
//                  2. assemble triangles, clip, cull, bin (parallel over triangle ranges; range
//                     r appends to bins[r][tile], so each bin is in submission order);
//   clear:         recorded, applied by each tile before its primitives (in cache; untouched
//                  tiles with streaming stores);
//   finish:        3. rasterise tiles (parallel over tiles; a tile merges the ranges' bins by
//                     (draw, range), which restores the submission order exactly).
#include "raster/renderer.h"

#include "raster/detail/binning.h"
#include "raster/detail/vertex_stage.h"
#include "raster/line_raster.h"
#include "raster/point_raster.h"
#include "raster/shaded_vertex.h"
#include "raster/stencil.h"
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

constexpr std::size_t kVerticesPerTask = 16384;
constexpr std::size_t kMinTrianglesPerRange = 4096;
constexpr int kMaxRanges = 64;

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

double nowMilliseconds() {
    return std::chrono::duration<double, std::milli>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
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

PixelRect intersect(const PixelRect& a, const PixelRect& b) {
    return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// The pixels the scissor box lets through (4.1.2), within the framebuffer; may be empty. 64-bit
// sums: x + width may exceed INT_MAX.
PixelRect scissorRect(const Scissor& s, const Framebuffer& fb) {
    const auto clampTo = [](std::int64_t v, int hi) {
        return static_cast<int>(std::clamp<std::int64_t>(v, 0, hi));
    };
    return {clampTo(s.x, fb.width), clampTo(s.y, fb.height),
            clampTo(std::int64_t(s.x) + std::max(0, s.width), fb.width),
            clampTo(std::int64_t(s.y) + std::max(0, s.height), fb.height)};
}

bool isEmpty(const PixelRect& r) {
    return r.x0 >= r.x1 || r.y0 >= r.y1;
}

// The counters of `part` added to `total` (timings are not counters).
void addCounts(RenderStats& total, const RenderStats& part) {
    total.trianglesSubmitted += part.trianglesSubmitted;
    total.trianglesCulled += part.trianglesCulled;
    total.trianglesClipped += part.trianglesClipped;
    total.trianglesBinned += part.trianglesBinned;
    total.linesSubmitted += part.linesSubmitted;
    total.linesBinned += part.linesBinned;
    total.pointsSubmitted += part.pointsSubmitted;
    total.pointsBinned += part.pointsBinned;
}

} // namespace

struct Renderer::Impl {
    // Binning ranges: one per thread, at most kMaxRanges (the tile merge keeps a cursor per range).
    explicit Impl(int threads) : pool(threads), rangeCount(std::min(threads, kMaxRanges)) {}

    ThreadPool pool;
    int rangeCount;
    Framebuffer* target = nullptr;
    int tilesX = 0, tilesY = 0;
    std::vector<std::vector<BinEntry>> bins;             // [range * tileCount + tile]
    std::vector<std::vector<ShadedVertex>> extra;        // [range]: vertices made by clipping
    std::vector<RenderStats> rangeStats;                 // [range]
    std::vector<FrameArray<ShadedVertex>> vertexBuffers; // one per draw of the frame, reused
    FrameArray<std::uint16_t> outcodes;                  // of the current draw
    FrameArray<glm::ivec2> windowXY;                     // of the current draw: what binning reads
    std::vector<DrawRecord> draws;

    // Texture coordinates and fog coordinates, parallel to vertexBuffers / extra, filled only by
    // draws whose FragmentPipeline is active (raster/varyings.h).
    std::vector<FrameArray<VertexVaryings>> varyingBuffers;
    std::vector<std::vector<VertexVaryings>> extraVaryings; // [range]
    RenderStats last;
    RenderStats pending; // of the draws not yet flushed: timings, and the counts of skipped ones
    struct PendingClear {
        unsigned bits = 0;
        std::uint32_t color = 0;
        std::uint32_t colorBits = kAllChannels; // colorWriteBits(mask): which bytes it writes
        float depth = 1;
        PixelRect rect{}; // the pixels it writes: the framebuffer, or its scissored part (4.1.2)
        std::uint8_t stencil = 0;
        std::uint8_t stencilWriteMask = 0xff; // glStencilMask
    } clear;

    int tileCount() const { return tilesX * tilesY; }
    void bindTarget(Framebuffer& fb);
    void rasterizeTile(int tile);
    void rasterizeVaryingsTriangle(const DrawRecord& draw, int range, const BinEntry& e,
                                   const ShadedVertex& v0, const ShadedVertex& v1,
                                   const ShadedVertex& v2, const TriangleColors& colors,
                                   const TileTarget& tt, const PixelRect& clip);
    void flush();

    void draw(Framebuffer& fb, const PipelineState& state, const VertexArrays& va,
              std::span<const std::uint32_t> indices, PrimitiveKind kind);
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

namespace {

// Rows per accumulation task: a few dozen tasks for a full-HD frame, each long enough to stream.
constexpr int kAccumulationRows = 32;

} // namespace

void Renderer::clear(Framebuffer& fb, unsigned bits, glm::vec4 color, float depth,
                     ColorMask colorMask) {
    PipelineState state;
    state.colorMask = colorMask;
    clear(fb, bits, ClearValues{color, depth}, state);
}

void Renderer::clear(Framebuffer& fb, unsigned bits, const ClearValues& values,
                     const PipelineState& state) {
    // glClear (4.2.3) is deferred into the tiles, like llvmpipe's: each tile clears itself just
    // before its primitives, while it is in cache, instead of one pass over the whole buffer.
    Impl& im = *impl_;
    im.bindTarget(fb);
    if (!im.draws.empty() || im.clear.bits != 0) im.flush(); // keep the order of clears and draws
    if (bits & kClearAccum) {
        ensureAccumulation(fb.accumulation, fb.width, fb.height);
        const int tasks = (fb.height + kAccumulationRows - 1) / kAccumulationRows;
        im.pool.run(tasks, [&](int task) {
            clearAccumulationRows(fb.accumulation, values.accum, task * kAccumulationRows,
                                  std::min(fb.height, (task + 1) * kAccumulationRows));
        });
    }
    im.clear.rect = PixelRect{0, 0, fb.width, fb.height};
    if (state.scissor.enabled) im.clear.rect = scissorRect(state.scissor, fb);
    if (isEmpty(im.clear.rect)) return; // 4.1.2: nothing inside the box
    im.clear.colorBits = colorWriteBits(state.colorMask);
    if (im.clear.colorBits == 0) bits &= ~kClearColor; // 4.2.3: every channel masked
    if ((bits & kClearStencil) && state.stencil.writeMask == 0) bits &= ~kClearStencil;
    if (bits & kClearStencil) fb.ensureStencil();
    im.clear.bits = bits & (kClearColor | kClearDepth | kClearStencil);
    im.clear.stencil = static_cast<std::uint8_t>(values.stencil & 0xff);
    im.clear.stencilWriteMask = state.stencil.writeMask;
    im.clear.color = packRgba8(values.color);
    im.clear.depth = std::clamp(values.depth, 0.0f, 1.0f);
}

void Renderer::accumulate(Framebuffer& fb, AccumOp op, float value, ColorMask colorMask) {
    Impl& im = *impl_;
    im.bindTarget(fb);
    im.flush(); // the colour buffer as the queued draws and clears leave it
    ensureAccumulation(fb.accumulation, fb.width, fb.height);
    const std::uint32_t colorBits = colorWriteBits(colorMask);
    const int tasks = (fb.height + kAccumulationRows - 1) / kAccumulationRows;
    im.pool.run(tasks, [&](int task) {
        applyAccumulation(fb.accumulation, fb.color.data(), op, value, colorBits,
                          task * kAccumulationRows,
                          std::min(fb.height, (task + 1) * kAccumulationRows));
    });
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
    // the viewport, which gives the same pixels. The scissor test (4.1.2) narrows that rectangle.
    const Viewport& vp = state.viewport;
    PixelRect scissor{std::max(0, vp.x), std::max(0, vp.y), std::min(fb.width, vp.x + vp.width),
                      std::min(fb.height, vp.y + vp.height)};
    if (state.scissor.enabled) scissor = intersect(scissor, scissorRect(state.scissor, fb));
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

    const VertexSetup vs = makeVertexSetup(state);
    if (state.stencil.enabled) fb.ensureStencil(); // 4.1.5: the plane exists from its first use

    const std::uint32_t drawIndex = static_cast<std::uint32_t>(im.draws.size());
    if (im.vertexBuffers.size() <= drawIndex) im.vertexBuffers.resize(drawIndex + 1);
    FrameArray<ShadedVertex>& shaded = im.vertexBuffers[drawIndex];
    if (shaded.size() < vertexCount) shaded.resize(vertexCount);
    if (im.outcodes.size() < vertexCount) im.outcodes.resize(vertexCount);
    if (im.windowXY.size() < vertexCount) im.windowXY.resize(vertexCount);
    const FragmentPipeline pipeline = prepareFragmentPipeline(state);
    VertexVaryings* varyings = nullptr;
    if (pipeline.active()) {
        if (im.varyingBuffers.size() <= drawIndex) im.varyingBuffers.resize(drawIndex + 1);
        FrameArray<VertexVaryings>& buffer = im.varyingBuffers[drawIndex];
        if (buffer.size() < vertexCount) buffer.resize(vertexCount);
        varyings = buffer.data();
    }

    const double t0 = nowMilliseconds();
    // 1. Vertex stage.
    const int vertexTasks =
        static_cast<int>((vertexCount + kVerticesPerTask - 1) / kVerticesPerTask);
    im.pool.run(vertexTasks, [&](int task) {
        std::size_t begin = static_cast<std::size_t>(task) * kVerticesPerTask;
        shadeVertices(vs, va, {shaded.data(), im.outcodes.data(), im.windowXY.data()}, begin,
                      std::min(vertexCount, begin + kVerticesPerTask));
        if (varyings)
            computeVaryings(state, va, varyings, begin,
                            std::min(vertexCount, begin + kVerticesPerTask));
    });

    const double t1 = nowMilliseconds();
    im.pending.vertexMilliseconds += t1 - t0;
    // 2. Primitive assembly, clipping, culling, binning: contiguous ranges in submission order.
    const int ranges = static_cast<int>(std::clamp<std::size_t>(
        primitiveCount / kMinTrianglesPerRange, 1, static_cast<std::size_t>(im.rangeCount)));
    const int lineWidth = lineWidthPixels(state.lineWidth);
    const int pointSize = pointSizePixels(state.pointSize);
    im.pool.run(ranges, [&](int range) {
        const std::size_t begin = primitiveCount * range / ranges;
        const std::size_t end = primitiveCount * (range + 1) / ranges;
        BinningContext ctx{vs,
                           va,
                           state,
                           indices,
                           shaded.data(),
                           im.outcodes.data(),
                           im.windowXY.data(),
                           varyings,
                           drawIndex,
                           scissor,
                           lineWidth,
                           pointSize,
                           im.tilesX,
                           im.bins.data() + static_cast<std::size_t>(range) * im.tileCount(),
                           im.extra[range],
                           im.extraVaryings[range]};
        if (kind == PrimitiveKind::Triangles)
            binTriangles(ctx, begin, end);
        else if (kind == PrimitiveKind::Lines)
            binLines(ctx, begin, end);
        else
            binPoints(ctx, begin, end);
        addCounts(im.rangeStats[range], ctx.stats);
    });

    im.pending.binningMilliseconds += nowMilliseconds() - t1;
    DrawRecord rec;
    rec.fragment.depthTest = state.depthTest;
    rec.fragment.depthFunc = state.depthFunc;
    rec.fragment.depthMask = state.depthMask;
    rec.fragment.colorBits = colorWriteBits(state.colorMask);
    rec.fragment.stencil = clampedStencil(state.stencil);
    rec.fragment.blend = prepareBlend(state.blend);
    rec.fragment.fragmentOps = state.stencil.enabled || state.blend.enabled;
    rec.flat = state.shadeModel == ShadeModel::Flat;
    rec.twoSide = vs.twoSide;
    rec.scissor = scissor;
    rec.vertexBuffer = drawIndex;
    rec.mixed = kind != PrimitiveKind::Triangles || state.polygonModeFront != PolygonMode::Fill ||
                state.polygonModeBack != PolygonMode::Fill;
    rec.lineWidth = lineWidth;
    rec.pointSize = pointSize;
    rec.pipeline = pipeline;
    im.draws.push_back(rec);
}

namespace {

// A line or point entry of a tile's bin (see kLineSlot). drawVaryings / extraVaryings: the
// varyings parallel to drawVertices / extraVertices when draw.pipeline is active, else null.
void rasterizeLineEntry(const TileTarget& tt, const PixelRect& clip, const DrawRecord& draw,
                        const BinEntry& e, const ShadedVertex* drawVertices,
                        const ShadedVertex* extraVertices, const VertexVaryings* drawVaryings,
                        const VertexVaryings* extraVaryings) {
    auto vertex = [&](std::uint32_t ref) -> const ShadedVertex& {
        return (ref & kExtraVertexBit) ? extraVertices[ref & ~kExtraVertexBit] : drawVertices[ref];
    };
    auto varyings = [&](std::uint32_t ref) -> const VertexVaryings& {
        return (ref & kExtraVertexBit) ? extraVaryings[ref & ~kExtraVertexBit] : drawVaryings[ref];
    };
    const bool back = draw.twoSide && (e.flags & kBackFacingBit);
    auto color = [&](const ShadedVertex& v) -> const glm::vec4& { return back ? v.back : v.front; };
    const bool shaded = drawVaryings != nullptr; // 3.8, 3.10: textured and fogged fragments
    const ShadedVertex& a = vertex(e.v[0]);
    if (e.v[1] == kPointEntry) {
        // The colour may be the provoking vertex's (flat); texture and fog coordinates are always
        // the point's own.
        const glm::vec4& c = color(vertex(e.v[2]));
        if (shaded)
            rasterizePointVaryings(tt, clip, draw.fragment, draw.pipeline, a, c, draw.pointSize,
                                   varyings(e.v[0]));
        else
            rasterizePoint(tt, clip, draw.fragment, a, c, draw.pointSize);
        return;
    }
    const ShadedVertex& b = vertex(e.v[1]);
    const bool flatColor = e.v[2] != kNoColorVertex;
    const glm::vec4& colorA = flatColor ? color(vertex(e.v[2])) : color(a);
    const glm::vec4& colorB = flatColor ? colorA : color(b);
    if (shaded)
        rasterizeLineVaryings(tt, clip, draw.fragment, draw.pipeline, a, b, colorA, colorB,
                              draw.lineWidth, varyings(e.v[0]), varyings(e.v[1]));
    else
        rasterizeLine(tt, clip, draw.fragment, a, b, colorA, colorB, draw.lineWidth);
}

} // namespace

// How many bin entries ahead rasterizeTile() prefetches vertices (a few triangles' work covers a
// memory latency).
constexpr std::size_t kPrefetchAhead = 8;

void Renderer::Impl::rasterizeTile(int tile) {
    const int tx = tile % tilesX, ty = tile / tilesX;
    const PixelRect tileRect{tx * kTileSize, ty * kTileSize,
                             std::min(target->width, (tx + 1) * kTileSize),
                             std::min(target->height, (ty + 1) * kTileSize)};
    const TileTarget tt{target->color.data(), target->depth.data(), target->width, target->height,
                        target->stencil.empty() ? nullptr : target->stencil.data()};
    // The scissored part of a clear (4.1.2): the whole tile unless the box cuts it.
    const PixelRect clearRect = intersect(tileRect, clear.rect);
    if (clear.bits && !isEmpty(clearRect)) {
        // A tile no primitive touches is cleared with streaming stores: nothing will read it
        // again this frame, so it need not be fetched into the cache first.
        bool empty = true;
        for (int r = 0; r < rangeCount && empty; ++r)
            empty = bins[static_cast<std::size_t>(r) * tileCount() + tile].empty();
        float depthValue = clear.depth;
        std::uint32_t depthBits;
        std::memcpy(&depthBits, &depthValue, sizeof depthBits);
        // Some colour channels masked (4.2.2): the colour is read, merged and written in a pass
        // of its own, so the all-on clear keeps its rows of streaming fills.
        const bool maskedColorClear = (clear.bits & kClearColor) && clear.colorBits != kAllChannels;
        const unsigned fillBits = maskedColorClear ? clear.bits & ~kClearColor : clear.bits;
        for (int y = clearRect.y0; y < clearRect.y1; ++y) {
            const std::size_t row = static_cast<std::size_t>(y) * target->width;
            if (fillBits & kClearColor)
                fillRow(tt.color + row + clearRect.x0, clearRect.x1 - clearRect.x0, clear.color,
                        empty);
            if (fillBits & kClearDepth)
                fillRow(reinterpret_cast<std::uint32_t*>(tt.depth + row + clearRect.x0),
                        clearRect.x1 - clearRect.x0, depthBits, empty);
        }
        if (maskedColorClear)
            for (int y = clearRect.y0; y < clearRect.y1; ++y) {
                std::uint32_t* colorRow =
                    tt.color + static_cast<std::size_t>(y) * target->width + clearRect.x0;
                for (int x = 0; x < clearRect.x1 - clearRect.x0; ++x)
                    colorRow[x] = maskedColor(clear.color, colorRow[x], clear.colorBits);
            }
        if (clear.bits & kClearStencil)
            for (int y = clearRect.y0; y < clearRect.y1; ++y) {
                std::uint8_t* stencilRow =
                    tt.stencil + static_cast<std::size_t>(y) * target->width + clearRect.x0;
                const int n = clearRect.x1 - clearRect.x0;
                if (clear.stencilWriteMask == 0xff)
                    std::memset(stencilRow, clear.stencil, static_cast<std::size_t>(n));
                else
                    for (int x = 0; x < n; ++x)
                        stencilRow[x] =
                            stencilWrite(clear.stencil, stencilRow[x], clear.stencilWriteMask);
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
                    rasterizeLineEntry(tt, clip, draw, e, drawVertices, extraVertices,
                                       withVaryings ? varyingBuffers[draw.vertexBuffer].data()
                                                    : nullptr,
                                       withVaryings ? extraVaryings[best].data() : nullptr);
                    continue;
                }
                // The vertices of a triangle a few entries ahead: a 1M-triangle frame misses the
                // cache on most vertex reads otherwise (the vertex stage wrote them long before).
                if (i + kPrefetchAhead < bin.size()) {
                    const BinEntry& ahead = bin[i + kPrefetchAhead];
                    for (int k = 0; k < 3; ++k)
                        if (!(ahead.v[k] & kExtraVertexBit))
                            __builtin_prefetch(&drawVertices[ahead.v[k]]);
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
        addCounts(last, s);
        s = {};
    }
    for (auto& b : bins) b.clear();
    for (auto& e : extra) e.clear();
    for (auto& e : extraVaryings) e.clear();
    draws.clear();
    clear.bits = 0;
    clear.colorBits = kAllChannels;
}

void Renderer::finish() {
    impl_->flush();
}

} // namespace facet
