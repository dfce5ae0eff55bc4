#include "raster/clipper.h"
#include "raster/detail/binning.h"
#include "raster/edge_function.h"
#include "raster/line_raster.h"
#include "raster/point_raster.h"

#include <algorithm>

namespace facet {

namespace {

// The varyings of a clipped segment's ends, put at index `base` of `out`, where its vertices are
// in the range's clipped vertices: a second clipLine() of the same clip coordinates with the
// varyings in the colour slot, as clipVaryings() does for triangles.
__attribute__((noinline)) void clipLineVaryings(ClipVertex a, ClipVertex b, std::uint32_t planeMask,
                                                const GuardBand& band,
                                                const VertexVaryings& varyingsA,
                                                const VertexVaryings& varyingsB, std::size_t base,
                                                std::vector<VertexVaryings>& out) {
    a.colorFront = toVec4(varyingsA);
    b.colorFront = toVec4(varyingsB);
    ClipVertex clippedA, clippedB;
    clipLine(a, b, planeMask, band, clippedA, clippedB);
    out.resize(base);
    out.push_back(fromVec4(clippedA.colorFront));
    out.push_back(fromVec4(clippedB.colorFront));
}

// A polygon's depth offset for its edges or vertices (3.6.5); `apply` false: none.
struct EdgeOffset {
    bool apply = false;
    float o = 0;
};

void binLine(BinningContext& ctx, std::uint32_t ia, std::uint32_t ib, std::uint32_t colorVertex,
             bool back, EdgeOffset offset = {}) {
    ++ctx.stats.linesSubmitted;
    const std::uint16_t ca = ctx.outcodes[ia], cb = ctx.outcodes[ib];
    if (ca & cb) return; // both ends outside one plane
    BinEntry entry;
    entry.v[0] = ia;
    entry.v[1] = ib;
    entry.v[2] = colorVertex;
    entry.flags = ctx.drawIndex | (kLineSlot << kProvokingShift) | (back ? kBackFacingBit : 0u);
    glm::ivec2 a = ctx.windowXY[ia], b = ctx.windowXY[ib];
    if (ca | cb) {
        const ClipVertex endA = makeClipVertex(ctx, ia);
        const ClipVertex endB = makeClipVertex(ctx, ib);
        ClipVertex clippedA, clippedB;
        if (!clipLine(endA, endB, ca | cb, ctx.vs.band, clippedA, clippedB) ||
            !(clippedA.clip.w > 0.0f && clippedB.clip.w > 0.0f))
            return;
        std::vector<ShadedVertex>& extraVertices = ctx.extraVertices;
        const auto base = static_cast<std::uint32_t>(extraVertices.size());
        extraVertices.push_back(windowVertex(ctx.vs, clippedA));
        extraVertices.push_back(windowVertex(ctx.vs, clippedB));
        entry.v[0] = base | kExtraVertexBit;
        entry.v[1] = (base + 1) | kExtraVertexBit;
        if (ctx.varyings)
            clipLineVaryings(endA, endB, ca | cb, ctx.vs.band, ctx.varyings[ia], ctx.varyings[ib],
                             base, ctx.extraVaryings);
        a = {extraVertices[base].x, extraVertices[base].y};
        b = {extraVertices[base + 1].x, extraVertices[base + 1].y};
        if (offset.apply)
            for (std::uint32_t k = base; k < base + 2; ++k)
                extraVertices[k].z = offsetDepth(extraVertices[k].z, offset.o);
    } else if (offset.apply) {
        entry.v[0] = offsetVertexCopy(ctx, ia, offset.o);
        entry.v[1] = offsetVertexCopy(ctx, ib, offset.o);
    }
    const PixelRect box = lineBounds(a, b, ctx.lineWidth);
    const PixelRect& sc = ctx.scissor;
    const int x0 = std::max(box.x0, sc.x0), x1 = std::min(box.x1, sc.x1 - 1);
    const int y0 = std::max(box.y0, sc.y0), y1 = std::min(box.y1, sc.y1 - 1);
    if (x0 > x1 || y0 > y1) return;
    ++ctx.stats.linesBinned;
    std::vector<BinEntry>* rangeBins = ctx.bins;
    // Only the tiles along the segment: per strip of tiles across its major axis, the minor
    // range the segment can reach there.
    const bool xMajor = lineIsXMajor(a, b);
    const int majorLo = xMajor ? x0 : y0, majorHi = xMajor ? x1 : y1;
    const int minorLo = xMajor ? y0 : x0, minorHi = xMajor ? y1 : x1;
    for (int strip = majorLo >> kTileShift; strip <= majorHi >> kTileShift; ++strip) {
        const int lo = std::max(majorLo, strip << kTileShift);
        const int hi = std::min(majorHi, ((strip + 1) << kTileShift) - 1);
        int m0, m1;
        lineMinorRange(a, b, ctx.lineWidth, lo, hi, m0, m1);
        m0 = std::max(m0, minorLo);
        m1 = std::min(m1, minorHi);
        for (int t = m0 >> kTileShift; m0 <= m1 && t <= m1 >> kTileShift; ++t)
            rangeBins[xMajor ? t * ctx.tilesX + strip : strip * ctx.tilesX + t].push_back(entry);
    }
}

void binPoint(BinningContext& ctx, std::uint32_t index, std::uint32_t colorVertex, bool back,
              EdgeOffset offset = {}) {
    ++ctx.stats.pointsSubmitted;
    // 2.12: a point is kept when its vertex is inside the clip volume (not the guard band).
    if (ctx.outcodes[index] != 0) return;
    const ClipVertex cv = makeClipVertex(ctx, index);
    const glm::vec4& c = cv.clip;
    if (c.x < -c.w || c.x > c.w || c.y < -c.w || c.y > c.w) return;
    const PixelRect square = pointPixels(ctx.windowXY[index], ctx.pointSize);
    const PixelRect& sc = ctx.scissor;
    const int x0 = std::max(square.x0, sc.x0), x1 = std::min(square.x1, sc.x1) - 1;
    const int y0 = std::max(square.y0, sc.y0), y1 = std::min(square.y1, sc.y1) - 1;
    if (x0 > x1 || y0 > y1) return;
    ++ctx.stats.pointsBinned;
    BinEntry entry;
    entry.v[0] = offset.apply ? offsetVertexCopy(ctx, index, offset.o) : index;
    entry.v[1] = kPointEntry;
    entry.v[2] = colorVertex;
    entry.flags = ctx.drawIndex | (kLineSlot << kProvokingShift) | (back ? kBackFacingBit : 0u);
    std::vector<BinEntry>* rangeBins = ctx.bins;
    for (int ty = y0 >> kTileShift; ty <= y1 >> kTileShift; ++ty)
        for (int tx = x0 >> kTileShift; tx <= x1 >> kTileShift; ++tx)
            rangeBins[ty * ctx.tilesX + tx].push_back(entry);
}

} // namespace

void binLines(BinningContext& ctx, std::size_t begin, std::size_t end) {
    const bool flat = ctx.state.shadeModel == ShadeModel::Flat;
    for (std::size_t k = begin; k < end; ++k) {
        const std::uint32_t ia = ctx.indices[2 * k], ib = ctx.indices[2 * k + 1];
        // 2.14.7, table 2.12: the provoking vertex of independent segment i is vertex 2i.
        binLine(ctx, ia, ib, flat ? ib : kNoColorVertex, false);
    }
}

void binPoints(BinningContext& ctx, std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) binPoint(ctx, ctx.indices[k], ctx.indices[k], false);
}

bool binUnfilledTriangle(BinningContext& ctx, std::uint32_t i0, std::uint32_t i1,
                         std::uint32_t i2) {
    const std::uint16_t c0 = ctx.outcodes[i0], c1 = ctx.outcodes[i1], c2 = ctx.outcodes[i2];
    if (c0 & c1 & c2) {
        ++ctx.stats.trianglesCulled; // all three outside one plane: nothing of it is visible
        return true;
    }
    // 3.5.1: the facing is the sign of the window area of the polygon that clipping leaves.
    std::int64_t area2 = 0;
    auto addArea = [&](glm::ivec2 a, glm::ivec2 b, glm::ivec2 c) {
        area2 += twiceSignedArea(a, b, c);
    };
    // 3.6.5: three window vertices of the polygon, for its depth plane.
    ShadedVertex plane[3];
    if ((c0 | c1 | c2) == 0) {
        addArea(ctx.windowXY[i0], ctx.windowXY[i1], ctx.windowXY[i2]);
        plane[0] = ctx.shaded[i0], plane[1] = ctx.shaded[i1], plane[2] = ctx.shaded[i2];
    } else {
        const ClipVertex in[3] = {makeClipVertex(ctx, i0), makeClipVertex(ctx, i1),
                                  makeClipVertex(ctx, i2)};
        ClipVertex out[kMaxClippedVertices];
        const int n = clipTriangle(in, c0 | c1 | c2, ctx.vs.band, out);
        bool ok = n > 0;
        for (int k = 0; k < n; ++k) ok = ok && out[k].clip.w > 0.0f;
        if (!ok) {
            ++ctx.stats.trianglesCulled;
            return true;
        }
        glm::ivec2 w[kMaxClippedVertices];
        for (int k = 0; k < n; ++k) {
            const ShadedVertex sv = windowVertex(ctx.vs, out[k]);
            w[k] = {sv.x, sv.y};
            if (k < 3) plane[k] = sv;
        }
        for (int k = 1; k + 1 < n; ++k) addArea(w[0], w[k], w[k + 1]);
    }
    const bool front = (area2 > 0) == (ctx.state.frontFace == FrontFace::CCW);
    const CullMode cull = ctx.state.cull;
    if (cull == CullMode::FrontAndBack || (cull == CullMode::Back && !front) ||
        (cull == CullMode::Front && front)) {
        ++ctx.stats.trianglesCulled;
        return true;
    }
    const PolygonMode mode = front ? ctx.state.polygonModeFront : ctx.state.polygonModeBack;
    if (mode == PolygonMode::Fill) return false;
    const PolygonOffset& polygonOffset = ctx.state.polygonOffset;
    EdgeOffset offset;
    offset.apply = mode == PolygonMode::Line ? polygonOffset.line : polygonOffset.point;
    if (offset.apply) offset.o = polygonDepthOffset(polygonOffset, plane[0], plane[1], plane[2]);
    // 2.14.7: a flat polygon takes the colour of its provoking vertex, the triangle's third.
    const bool flat = ctx.state.shadeModel == ShadeModel::Flat;
    // 2.6.2: only boundary edges, those whose first vertex has its edge flag set.
    const std::span<const std::uint8_t> flags = ctx.va.edgeFlags;
    auto boundary = [&](std::uint32_t i) { return flags.empty() || flags[i] != 0; };
    if (mode == PolygonMode::Line) {
        const std::uint32_t colorVertex = flat ? i2 : kNoColorVertex;
        if (boundary(i0)) binLine(ctx, i0, i1, colorVertex, !front, offset);
        if (boundary(i1)) binLine(ctx, i1, i2, colorVertex, !front, offset);
        if (boundary(i2)) binLine(ctx, i2, i0, colorVertex, !front, offset);
    } else {
        if (boundary(i0)) binPoint(ctx, i0, flat ? i2 : i0, !front, offset);
        if (boundary(i1)) binPoint(ctx, i1, flat ? i2 : i1, !front, offset);
        if (boundary(i2)) binPoint(ctx, i2, i2, !front, offset);
    }
    return true;
}

} // namespace facet
