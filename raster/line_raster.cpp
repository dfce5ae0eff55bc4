#include "raster/line_raster.h"

#include "raster/compare_func.h"
#include "raster/fragment_ops.h"
#include "raster/framebuffer.h"

#include <algorithm>
#include <cmath>

namespace facet {

namespace {

constexpr std::int64_t kHalf = kSubpixelOne / 2; // half a pixel on the 24.8 grid

std::int64_t floorDiv(std::int64_t num, std::int64_t den) { // den > 0
    std::int64_t q = num / den;
    if (num % den != 0 && num < 0) --q;
    return q;
}
std::int64_t absValue(std::int64_t v) {
    return v < 0 ? -v : v;
}
std::int64_t pixelCentre(std::int64_t pixel) {
    return pixel * kSubpixelOne + kHalf;
}

// The segment in major/minor coordinates: P along the major axis, Q along the minor one, with the
// minor offset of wide lines (3.4.2) already applied.
struct Segment {
    bool xMajor;
    std::int64_t pa, qa, pb, qb; // endpoints
    std::int64_t dp, dq;         // pb - pa, qb - qa
    std::int64_t ax, ay, bx, by; // the same endpoints in x, y
};

Segment makeSegment(glm::ivec2 a, glm::ivec2 b, int width) {
    Segment s;
    s.xMajor = lineIsXMajor(a, b);
    const std::int64_t shift = std::int64_t(width - 1) * kHalf; // (w - 1) / 2 pixels
    s.ax = a.x;
    s.ay = a.y;
    s.bx = b.x;
    s.by = b.y;
    if (s.xMajor) {
        s.ay -= shift;
        s.by -= shift;
        s.pa = s.ax, s.qa = s.ay, s.pb = s.bx, s.qb = s.by;
    } else {
        s.ax -= shift;
        s.bx -= shift;
        s.pa = s.ay, s.qa = s.ax, s.pb = s.by, s.qb = s.bx;
    }
    s.dp = s.pb - s.pa;
    s.dq = s.qb - s.qa;
    return s;
}

// The pixel whose square holds the perturbed point (x - e, y - e^2): floor((x - e) / 256).
glm::ivec2 perturbedPixel(std::int64_t x, std::int64_t y) {
    return {static_cast<int>((x - 1) >> kSubpixelBits), static_cast<int>((y - 1) >> kSubpixelBits)};
}

// Whether the perturbed point (x - e, y - e^2) lies in the open diamond of pixel (i, j) (3.4.1).
// On the boundary (|u| + |v| = 1/2) the -e in x decides: inside exactly where u > 0.
bool inPerturbedDiamond(std::int64_t x, std::int64_t y, glm::ivec2 pixel) {
    const std::int64_t u = x - pixelCentre(pixel.x), v = y - pixelCentre(pixel.y);
    const std::int64_t l1 = absValue(u) + absValue(v);
    return l1 < kHalf || (l1 == kHalf && u > 0);
}

// Whether the perturbed segment crosses the major-axis diagonal of the diamond of major pixel i,
// minor pixel j strictly inside it (which, for |slope| <= 1 relative to the major axis, is when
// the segment meets the diamond without an endpoint in it).
bool crossesDiamond(const Segment& s, std::int64_t i, std::int64_t j) {
    const std::int64_t cp = pixelCentre(i), cq = pixelCentre(j);
    // The perturbation moves both ends back along P by e (x-major) or e^2 (y-major): the segment
    // spans cp when min <= cp < max.
    if (!(std::min(s.pa, s.pb) <= cp && cp < std::max(s.pa, s.pb))) return false;
    // n = (Q(cp) - cq) * |dp|, exactly.
    std::int64_t n = (s.qa - cq) * s.dp + s.dq * (cp - s.pa);
    std::int64_t sdq = s.dq;
    if (s.dp < 0) {
        n = -n;
        sdq = -sdq;
    }
    const std::int64_t limit = kHalf * absValue(s.dp);
    if (-limit < n && n < limit) return true;
    if (s.xMajor) {
        // Q = y is moved by slope * e - e^2: the top corner is inside when the slope is <= 0,
        // the bottom corner when it is > 0.
        if (n == limit) return sdq <= 0;
        if (n == -limit) return sdq > 0;
        return false;
    }
    // Q = x is moved by -e (dominant): the right corner is inside, the left one is not.
    return n == limit;
}

// t of 3.4.1 at the centre of pixel (x, y); inverseLength2 = 1 / |b - a|^2 of the segment.
float lineParameter(const Segment& s, double inverseLength2, int x, int y) {
    const std::int64_t dx = s.bx - s.ax, dy = s.by - s.ay;
    const std::int64_t dot = (pixelCentre(x) - s.ax) * dx + (pixelCentre(y) - s.ay) * dy;
    const double t = static_cast<double>(dot) * inverseLength2;
    return static_cast<float>(std::clamp(t, 0.0, 1.0));
}

struct LineShading {
    const TileTarget& target;
    const PixelRect& clip;
    const FragmentState& fragment;
    const Segment& segment;
    const ShadedVertex& a;
    const ShadedVertex& b;
    const glm::vec4& colorA;
    const glm::vec4& colorB;
    bool uniform;
    std::uint32_t uniformColor;
    int width;
    double inverseLength2;
    // Texturing and fog (rasterizeLineVaryings), or null.
    const FragmentPipeline* pipeline = nullptr;
    const VertexVaryings* varyingsA = nullptr;
    const VertexVaryings* varyingsB = nullptr;
    float inverseLengthPixels = 0; // 1 / |b - a| in window pixels, for the level of detail

    // kOps: the stencil and blending path (raster/fragment_ops.h), chosen per draw.
    template <bool kOps>
    void fragmentAt(int x, int y, std::uint32_t color, float z) const {
        if (x < clip.x0 || x >= clip.x1 || y < clip.y0 || y >= clip.y1) return;
        const std::size_t offset = std::size_t(y) * std::size_t(target.stride) + std::size_t(x);
        if constexpr (kOps) {
            if (!fragmentTestPixel(fragment, z, target.depth[offset], target.stencil + offset))
                return;
            std::uint32_t& stored = target.color[offset];
            stored = fragmentColorPixel(fragment, color, stored);
            return;
        }
        if (fragment.depthTest) {
            float& stored = target.depth[offset];
            if (!depthPasses(fragment.depthFunc, z, stored)) return;
            if (fragment.depthMask) stored = z;
        }
        std::uint32_t& stored = target.color[offset];
        stored = fragment.colorBits == kAllChannels
                     ? color
                     : maskedColor(color, stored, fragment.colorBits);
    }

    // The colour of the fragment at parameter t after texturing and fog (3.8, 3.10).
    std::uint32_t shadedColor(float t) const {
        // 3.4.1 eq. 3.5 with the 1/w weights, for the colour and the varyings alike.
        const float wa = (1.0f - t) * a.invW, wb = t * b.invW;
        const float inverse = 1.0f / (wa + wb);
        const float ka = wa * inverse, kb = wb * inverse;
        const glm::vec4 color = uniform ? colorA : ka * colorA + kb * colorB;
        const VertexVaryings& va = *varyingsA;
        const VertexVaryings& vb = *varyingsB;
        const float fogCoordinate = ka * va.fog + kb * vb.fog;
        glm::vec2 st{0.0f, 0.0f};
        float lambda = 0.0f;
        if (pipeline->texturing) {
            const float q = ka * va.q + kb * vb.q;
            st = {(ka * va.s + kb * vb.s) / q, (ka * va.t + kb * vb.t) / q};
            // 3.8.8 for a line: rho = |d(u, v)/dl|, the derivative along the segment per pixel of
            // its length l. s/q = ((1 - t) s_a / w_a + t s_b / w_b) / Q with the same weights in
            // Q = (1 - t) q_a / w_a + t q_b / w_b, so d(s/q)/dt = (s_b q_a - s_a q_b) / (w_a w_b
            // Q^2), likewise t/q; and dt/dl = 1 / |b - a|.
            const float qWeighted = wa * va.q + wb * vb.q;
            const float scale = (a.invW * b.invW) / (qWeighted * qWeighted) * inverseLengthPixels;
            const glm::vec2 alongLine{(vb.s * va.q - va.s * vb.q) * scale,
                                      (vb.t * va.q - va.t * vb.q) * scale};
            lambda = textureLambda(pipeline->texture->levels[0], alongLine, {0.0f, 0.0f});
        }
        return packRgba8(shadeFragment(*pipeline, color, st, lambda, fogCoordinate));
    }

    // The width-1 fragment at pixel (x, y) and its replicas in the minor direction (3.4.2).
    // kVaryings: texturing and fog (pipeline set); a template so that the plain path has no
    // per-fragment test of it (wireframe frames are line-bound).
    template <bool kVaryings, bool kOps>
    void emit(int x, int y) const {
        const float t = lineParameter(segment, inverseLength2, x, y);
        const float z = (1.0f - t) * a.z + t * b.z;
        std::uint32_t color = uniformColor;
        if constexpr (kVaryings) {
            color = shadedColor(t);
        } else if (!uniform) {
            // 3.4.1 eq. 3.5 with the 1/w weights: perspective-correct.
            const float wa = (1.0f - t) * a.invW, wb = t * b.invW;
            const float inverse = 1.0f / (wa + wb);
            color = packRgba8((wa * inverse) * colorA + (wb * inverse) * colorB);
        }
        for (int k = 0; k < width; ++k) {
            if (segment.xMajor)
                fragmentAt<kOps>(x, y + k, color, z);
            else
                fragmentAt<kOps>(x + k, y, color, z);
        }
    }
};

} // namespace

int lineWidthPixels(float width) {
    if (!(width >= 1.5f)) return 1; // NaN, 0 and anything that rounds to 0 or 1
    return static_cast<int>(std::min(std::lround(width), long(kMaxLineWidth)));
}

PixelRect lineBounds(glm::ivec2 a, glm::ivec2 b, int width) {
    if (a == b) return {0, 0, -1, -1};
    const Segment s = makeSegment(a, b, width);
    PixelRect r;
    r.x0 = static_cast<int>((std::min(s.ax, s.bx) >> kSubpixelBits) - 1);
    r.x1 = static_cast<int>((std::max(s.ax, s.bx) >> kSubpixelBits) + 1);
    r.y0 = static_cast<int>((std::min(s.ay, s.by) >> kSubpixelBits) - 1);
    r.y1 = static_cast<int>((std::max(s.ay, s.by) >> kSubpixelBits) + 1);
    if (s.xMajor)
        r.y1 += width - 1;
    else
        r.x1 += width - 1;
    return r;
}

void lineMinorRange(glm::ivec2 a, glm::ivec2 b, int width, int majorLo, int majorHi, int& minorLo,
                    int& minorHi) {
    const Segment s = makeSegment(a, b, width);
    if (s.dp == 0) { // zero length: writes nothing
        minorLo = 0;
        minorHi = -1;
        return;
    }
    const std::int64_t pmin = std::min(s.pa, s.pb), pmax = std::max(s.pa, s.pb);
    auto minorAt = [&](std::int64_t majorPixel) {
        const std::int64_t p = std::clamp(pixelCentre(majorPixel), pmin, pmax);
        std::int64_t num = s.qa * s.dp + s.dq * (p - s.pa), den = s.dp;
        if (den < 0) {
            num = -num;
            den = -den;
        }
        return floorDiv(num, den * kSubpixelOne);
    };
    // One pixel more on each side of the major range and of the minor values: the endpoint
    // diamonds and the corner cases lie within a pixel of the centre line.
    const std::int64_t q0 = minorAt(majorLo - 1), q1 = minorAt(majorHi + 1);
    minorLo = static_cast<int>(std::min(q0, q1) - 1);
    minorHi = static_cast<int>(std::max(q0, q1) + 1 + (width - 1));
}

namespace {

template <bool kVaryings, bool kOps>
void scanLine(const TileTarget& target, const PixelRect& clip, const FragmentState& fragment,
              const FragmentPipeline* pipeline, const ShadedVertex& a, const ShadedVertex& b,
              const glm::vec4& colorA, const glm::vec4& colorB, int width,
              const VertexVaryings* varyingsA, const VertexVaryings* varyingsB) {
    if (a.x == b.x && a.y == b.y) return; // zero length: a' and b' share every diamond
    if (clip.x0 >= clip.x1 || clip.y0 >= clip.y1) return;
    const Segment s = makeSegment({a.x, a.y}, {b.x, b.y}, width);
    const bool uniform = colorA == colorB;
    const std::int64_t dx = s.bx - s.ax, dy = s.by - s.ay;
    const double length2 = static_cast<double>(dx * dx + dy * dy);
    const double inverseLength2 = 1.0 / length2;
    const std::uint32_t uniformColor = uniform && !pipeline ? packRgba8(colorA) : 0u;
    LineShading shade{target,       clip,  fragment,      s, a, b, colorA, colorB, uniform,
                      uniformColor, width, inverseLength2};
    if (pipeline) {
        shade.pipeline = pipeline;
        shade.varyingsA = varyingsA;
        shade.varyingsB = varyingsB;
        shade.inverseLengthPixels = static_cast<float>(double(kSubpixelOne) / std::sqrt(length2));
    }

    const glm::ivec2 pixelA = perturbedPixel(s.ax, s.ay), pixelB = perturbedPixel(s.bx, s.by);
    const bool inA = inPerturbedDiamond(s.ax, s.ay, pixelA);
    const bool inB = inPerturbedDiamond(s.bx, s.by, pixelB);
    auto toXY = [&](std::int64_t i, std::int64_t j) {
        return s.xMajor ? glm::ivec2(int(i), int(j)) : glm::ivec2(int(j), int(i));
    };
    auto produce = [&](glm::ivec2 pixel) {
        if (!(inB && pixel == pixelB))
            shade.template emit<kVaryings, kOps>(pixel.x, pixel.y); // b' must not be inside
    };

    // Major pixels whose centre the perturbed segment spans: min <= centre < max.
    const std::int64_t pmin = std::min(s.pa, s.pb), pmax = std::max(s.pa, s.pb);
    std::int64_t first = (pmin - kHalf + kSubpixelOne - 1) >> kSubpixelBits;
    std::int64_t last = (pmax - 1 - kHalf) >> kSubpixelBits;
    // Only the columns (rows) of this tile: the fragments of a major pixel stay in it.
    first = std::max<std::int64_t>(first, s.xMajor ? clip.x0 : clip.y0);
    last = std::min<std::int64_t>(last, (s.xMajor ? clip.x1 : clip.y1) - 1);
    std::int64_t num0 = s.qa * s.dp, den = s.dp;
    std::int64_t slope = s.dq;
    if (den < 0) {
        num0 = -num0;
        slope = -slope;
        den = -den;
    }
    // The minor pixel j whose square holds the crossing Q(centre of i): floor(num / rowSize).
    // Divided once, then stepped exactly: per major pixel num changes by slope * 256, at most
    // one row since |slope| <= den.
    const std::int64_t rowSize = den * kSubpixelOne;
    std::int64_t num = num0 + slope * (pixelCentre(first) - s.pa);
    std::int64_t j = floorDiv(num, rowSize);
    std::int64_t rowStart = j * rowSize; // num - rowStart in [0, rowSize)
    for (std::int64_t i = first; i <= last; ++i) {
        // On a row boundary the crossing is a corner of this diamond or of the one below, and
        // crossesDiamond decides.
        if (crossesDiamond(s, i, j))
            produce(toXY(i, j));
        else if (num == rowStart && crossesDiamond(s, i, j - 1))
            produce(toXY(i, j - 1));
        num += slope * kSubpixelOne;
        if (num >= rowStart + rowSize) {
            ++j;
            rowStart += rowSize;
        } else if (num < rowStart) {
            --j;
            rowStart -= rowSize;
        }
    }
    // The first endpoint's own diamond, when the segment leaves it without crossing its diagonal.
    if (inA) {
        const std::int64_t majorA = s.xMajor ? pixelA.x : pixelA.y;
        const std::int64_t minorA = s.xMajor ? pixelA.y : pixelA.x;
        if (!crossesDiamond(s, majorA, minorA)) produce(pixelA);
    }
}

} // namespace

void rasterizeLine(const TileTarget& target, const PixelRect& clip, const FragmentState& fragment,
                   const ShadedVertex& a, const ShadedVertex& b, const glm::vec4& colorA,
                   const glm::vec4& colorB, int width) {
    if (fragment.fragmentOps)
        scanLine<false, true>(target, clip, fragment, nullptr, a, b, colorA, colorB, width, nullptr,
                              nullptr);
    else
        scanLine<false, false>(target, clip, fragment, nullptr, a, b, colorA, colorB, width,
                               nullptr, nullptr);
}

void rasterizeLineVaryings(const TileTarget& target, const PixelRect& clip,
                           const FragmentState& fragment, const FragmentPipeline& pipeline,
                           const ShadedVertex& a, const ShadedVertex& b, const glm::vec4& colorA,
                           const glm::vec4& colorB, int width, const VertexVaryings& varyingsA,
                           const VertexVaryings& varyingsB) {
    if (fragment.fragmentOps)
        scanLine<true, true>(target, clip, fragment, &pipeline, a, b, colorA, colorB, width,
                             &varyingsA, &varyingsB);
    else
        scanLine<true, false>(target, clip, fragment, &pipeline, a, b, colorA, colorB, width,
                              &varyingsA, &varyingsB);
}

} // namespace facet
