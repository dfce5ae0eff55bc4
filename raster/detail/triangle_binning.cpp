#include "raster/clipper.h"
#include "raster/detail/binning.h"
#include "raster/edge_function.h"
#include "raster/simd.h"

#include <algorithm>

namespace facet {

namespace {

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

} // namespace

void binTriangles(BinningContext& ctx, std::size_t begin, std::size_t end) {
    RenderStats& stats = ctx.stats;
    const VertexSetup& vs = ctx.vs;
    const PipelineState& state = ctx.state;
    const std::span<const std::uint32_t> indices = ctx.indices;
    const std::uint16_t* outcodes = ctx.outcodes;
    const std::uint32_t drawIndex = ctx.drawIndex;
    const PixelRect scissor = ctx.scissor;
    const int tilesX = ctx.tilesX;
    std::vector<ShadedVertex>& extraVertices = ctx.extraVertices;
    std::vector<BinEntry>* rangeBins = ctx.bins;
    const bool ccwFront = state.frontFace == FrontFace::CCW;
    const CullMode cull = state.cull;
    const bool flat = state.shadeModel == ShadeModel::Flat;
    const glm::ivec2* xy = ctx.windowXY;
    const bool unfilled =
        state.polygonModeFront != PolygonMode::Fill || state.polygonModeBack != PolygonMode::Fill;
    // 3.6.5: filled polygons move their depth; such a draw bins one triangle at a time, with
    // offset copies of its vertices, and the draws without offset keep the eight-lane path.
    const bool offsetFill = state.polygonOffset.fill;
    const bool oneByOne = unfilled || offsetFill;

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
        const std::int64_t area2 = twiceSignedArea(a, b, c);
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
        const int px0 = std::max(scissor.x0, firstPixelCentre(minX));
        const int px1 = std::min(scissor.x1 - 1, lastPixelCentre(maxX));
        const int py0 = std::max(scissor.y0, firstPixelCentre(minY));
        const int py1 = std::min(scissor.y1 - 1, lastPixelCentre(maxY));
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
        if (unfilled && binUnfilledTriangle(ctx, i0, i1, i2)) return;
        const std::uint16_t c0 = outcodes[i0], c1 = outcodes[i1], c2 = outcodes[i2];
        if ((c0 | c1 | c2) == 0) [[likely]] {
            if (offsetFill) {
                const ShadedVertex &a = ctx.shaded[i0], &b = ctx.shaded[i1], &c = ctx.shaded[i2];
                const float o = polygonDepthOffset(state.polygonOffset, a, b, c);
                const std::uint32_t r0 = offsetVertexCopy(ctx, i0, o);
                const std::uint32_t r1 = offsetVertexCopy(ctx, i1, o);
                const std::uint32_t r2 = offsetVertexCopy(ctx, i2, o);
                emit(r0, r1, r2, xy[i0], xy[i1], xy[i2], 2);
                return;
            }
            emit(i0, i1, i2, xy[i0], xy[i1], xy[i2], 2);
            return;
        }
        if (c0 & c1 & c2) {
            ++stats.trianglesCulled; // all three outside one plane
            return;
        }
        ++stats.trianglesClipped;
        ClipVertex in[3] = {makeClipVertex(ctx, i0), makeClipVertex(ctx, i1),
                            makeClipVertex(ctx, i2)};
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
        if (offsetFill) { // one o for the whole clipped polygon, from its first three vertices
            const float o = polygonDepthOffset(state.polygonOffset, extraVertices[base],
                                               extraVertices[base + 1], extraVertices[base + 2]);
            for (int k = 0; k < n; ++k)
                extraVertices[base + k].z = offsetDepth(extraVertices[base + k].z, o);
        }
        if (ctx.varyings) {
            // At the index of their vertices: earlier draws of the frame without varyings added
            // vertices to `extra` only.
            ctx.extraVaryings.resize(base);
            clipVaryings(in, c0 | c1 | c2, vs.band, ctx.varyings, i0, i1, i2, ctx.extraVaryings);
        }
        for (int k = 1; k + 1 < n; ++k)
            emit(base | kExtraVertexBit, (base + k) | kExtraVertexBit,
                 (base + k + 1) | kExtraVertexBit, windowPosition(extraVertices[base]),
                 windowPosition(extraVertices[base + k]),
                 windowPosition(extraVertices[base + k + 1]), 2);
    };

    // Eight triangles at a time when all their vertices are inside the clip volume and their
    // boxes are below 128 pixels (CAD meshes at screen size): the same tests as emit(), lane by
    // lane in exact 32-bit integers, then the survivors are binned in order.
    std::size_t t = begin;
    const IntLanes allOnes = IntLanes{} - 1;
    for (; t + kLanes <= end; t += kLanes) {
        std::uint32_t ia[kLanes], ib[kLanes], ic[kLanes];
        IntLanes ax, ay, bx, by, cx, cy;
        std::uint16_t codes = 0;
        for (int k = 0; k < kLanes; ++k) {
            const std::size_t base = 3 * (t + k);
            ia[k] = indices[base], ib[k] = indices[base + 1], ic[k] = indices[base + 2];
            codes |= outcodes[ia[k]] | outcodes[ib[k]] | outcodes[ic[k]];
            ax[k] = xy[ia[k]].x, ay[k] = xy[ia[k]].y;
            bx[k] = xy[ib[k]].x, by[k] = xy[ib[k]].y;
            cx[k] = xy[ic[k]].x, cy[k] = xy[ic[k]].y;
        }
        if (codes != 0 || oneByOne) { // clipping, 3.6.4 Line / Point modes, or 3.6.5 offset
            for (int k = 0; k < kLanes; ++k) binTriangle(t + k);
            continue;
        }
        // Inside the clip volume the window coordinates are within the guard band (< 2^23), so
        // the differences fit 32 bits; below 2^15 their products do too.
        const IntLanes rbx = bx - ax, rby = by - ay, rcx = cx - ax, rcy = cy - ay;
        const IntLanes limit = IntLanes{} + (1 << 15);
        const IntLanes big = (rbx >= limit) | (rbx <= -limit) | (rby >= limit) | (rby <= -limit) |
                             (rcx >= limit) | (rcx <= -limit) | (rcy >= limit) | (rcy <= -limit);
        if (anyLane(big)) {
            for (int k = 0; k < kLanes; ++k) binTriangle(t + k);
            continue;
        }
        stats.trianglesSubmitted += kLanes;
        const IntLanes area2 = rbx * rcy - rcx * rby;
        const IntLanes positive = area2 > 0;
        const IntLanes front =
            ccwFront ? positive : ~positive; // 3.5.1: the sign of the window area
        IntLanes culled = area2 == 0;
        if (cull == CullMode::FrontAndBack) culled = allOnes;
        if (cull == CullMode::Back) culled |= ~front;
        if (cull == CullMode::Front) culled |= front;
        const IntLanes minX = ax < bx ? (ax < cx ? ax : cx) : (bx < cx ? bx : cx);
        const IntLanes maxX = ax > bx ? (ax > cx ? ax : cx) : (bx > cx ? bx : cx);
        const IntLanes minY = ay < by ? (ay < cy ? ay : cy) : (by < cy ? by : cy);
        const IntLanes maxY = ay > by ? (ay > cy ? ay : cy) : (by > cy ? by : cy);
        IntLanes px0 = firstPixelCentre(minX), px1 = lastPixelCentre(maxX);
        IntLanes py0 = firstPixelCentre(minY), py1 = lastPixelCentre(maxY);
        px0 = px0 > scissor.x0 ? px0 : scissor.x0;
        px1 = px1 < scissor.x1 - 1 ? px1 : scissor.x1 - 1;
        py0 = py0 > scissor.y0 ? py0 : scissor.y0;
        py1 = py1 < scissor.y1 - 1 ? py1 : scissor.y1 - 1;
        culled |= (px0 > px1) | (py0 > py1);
        // A box of at most 4 candidate pixel centres: coversPixelCentre() lane by lane, on the
        // 8 candidates such a box can have ((0..3, 0), (0, 1..3), (1, 1)).
        const IntLanes columns = px1 - px0 + 1, rows = py1 - py0 + 1;
        const IntLanes micro = ~culled & (columns * rows <= 4);
        if (anyLane(micro)) {
            // Counter-clockwise b, c relative to a; zero in the other lanes (no overflow there).
            const IntLanes ubx = micro & (positive ? rbx : rcx),
                           uby = micro & (positive ? rby : rcy);
            const IntLanes ucx = micro & (positive ? rcx : rbx),
                           ucy = micro & (positive ? rcy : rby);
            const IntLanes A0 = uby - ucy, A1 = ucy, A2 = -uby;
            const IntLanes B0 = ucx - ubx, B1 = -ucx, B2 = ubx;
            const IntLanes C0 = -(A0 * ubx + B0 * uby) - fillRuleBias(A0, B0);
            const IntLanes C1 = -fillRuleBias(A1, B1), C2 = -fillRuleBias(A2, B2);
            const IntLanes ox = micro & (px0 * kSubpixelOne + kPixelCentre - ax);
            const IntLanes oy = micro & (py0 * kSubpixelOne + kPixelCentre - ay);
            IntLanes covered{};
            constexpr int kCandidates[8][2] = {{0, 0}, {1, 0}, {2, 0}, {3, 0},
                                               {0, 1}, {0, 2}, {0, 3}, {1, 1}};
            for (const auto& c : kCandidates) {
                const IntLanes x = ox + c[0] * kSubpixelOne, y = oy + c[1] * kSubpixelOne;
                const IntLanes inside =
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
    for (; t < end; ++t) binTriangle(t);
}

} // namespace facet
