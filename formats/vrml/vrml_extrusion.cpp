#include "formats/vrml/vrml_extrusion.h"

#include "formats/vrml/vrml_build.h"

#include <algorithm>
#include <cmath>
#include <optional>

// How the spine-aligned cross-section planes (SCP, ISO/IEC 14772-1 6.18.1) are made, one per
// spine point, in this order; where the spec is silent the choice is marked.
// - Coincident consecutive spine points are merged first: they share one SCP ("if two points
//   are coincident, they both have the same SCP"); the rules below run on the distinct ones.
// - The spine is closed when its first and last points are equal (exactly).
// - Y: interior point i: spine[i+1] - spine[i-1]; first/last point of an open spine: the
//   first/last segment; first and last of a closed spine: spine[1] - spine[n-2]. A zero Y
//   (the spine turns back on itself) takes the segment to the next point.
// - Z: interior point i: (spine[i+1] - spine[i]) x (spine[i-1] - spine[i]); first/last of an
//   open spine: the Z of the second / second-to-last point; first and last of a closed spine:
//   (spine[1] - spine[0]) x (spine[n-2] - spine[0]). A zero Z (collinear points) takes the
//   previous point's Z, or for the leading collinear points the first defined one. When the Z
//   of a point points against the previous one's (dot < 0) it is negated, so the SCP does not
//   flip at an inflection.
// - Entirely collinear spine: every SCP is the rotation taking +Y to the spine direction
//   applied to the identity frame (so Z = that rotation of +Z; for a spine along -Y, the half
//   turn about X). A spine of one distinct point has the identity frame.
// - X = Y x Z; Z is then re-made perpendicular (Z = X x Y), all unit length.
// - scale and orientation: one value for all points, or one per spine point; a list of another
//   length uses its last value for the points it lacks (warned by the reader: the spec leaves
//   it undefined). Scaled, then rotated by orientation relative to the SCP, then placed.
// - Caps: the crossSection polygon with its closing point (when equal to the first) left out.
//
// Texture coordinates (6.18.1: "Textures are mapped so that the coordinates range in the U
// direction from 0 to 1 along the crossSection curve (with 0 corresponding to the first point
// in crossSection and 1 to the last) and in the V direction from 0 to 1 along the spine
// curve"):
// - Side point (j, k): s = the crossSection's length (of the field's 2D points, unscaled) up to
//   point k over its whole length, t = the spine's length up to point j over its whole length
//   (coincident points add nothing; a total length of 0 gives k / (m - 1), j / (n - 1)).
// - Caps: "the crossSection curve is uniformly scaled and translated so that the larger
//   dimension of the cross-section (X or Z) produces texture coordinates that range from 0.0
//   to 1.0", S and T along X and Z: s = (x - minX) / d, t = (z - minZ) / d with d the larger
//   side of the cap points' bounding box (0 when d is 0); both caps alike, as the spec says
//   (Coin flips T on the end cap and scales the axes separately: not followed).
// - Per corner: a side corner and a cap corner at one position are split wherever their
//   coordinates differ (one vertex only where position, normal and coordinate all agree), and
//   a closed crossSection or spine gets seam vertices (s or t 0 and 1 at one position) while
//   smoothing still runs across the seam.

namespace facet::vrml {

namespace {

bool isZero(const glm::dvec3& v) {
    return v.x == 0 && v.y == 0 && v.z == 0;
}

// v rotated by the rotation taking unit `from` to unit `to` (Rodrigues, with cos and sin
// taken from the vectors themselves so that right angles come out exact).
glm::dvec3 rotateFromTo(glm::dvec3 from, glm::dvec3 to, glm::dvec3 v) {
    double c = glm::dot(from, to);
    glm::dvec3 axis = glm::cross(from, to);
    double s = glm::length(axis);
    if (s == 0) {
        if (c > 0) return v;
        // Opposite: the half turn about X (about Z when `from` is along X).
        glm::dvec3 k = std::abs(from.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1);
        k = glm::normalize(k - from * glm::dot(from, k));
        return -v + 2.0 * k * glm::dot(k, v);
    }
    glm::dvec3 k = axis / s;
    return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1 - c);
}

// The accumulated length at each point over the whole length: 0 at the first point, exactly 1
// at the last; the index fraction when the whole length is 0. segmentLengths[i] is the length
// from point i to point i + 1 (in double: float coordinates near the limit give lengths past
// the float range).
std::vector<float> lengthFractions(const std::vector<double>& segmentLengths) {
    const std::size_t count = segmentLengths.size() + 1;
    std::vector<double> accumulated(count, 0.0);
    for (std::size_t i = 1; i < count; ++i)
        accumulated[i] = accumulated[i - 1] + segmentLengths[i - 1];
    const double total = accumulated.back();
    std::vector<float> out(count);
    for (std::size_t i = 0; i < count; ++i)
        out[i] = float(total > 0 ? accumulated[i] / total : double(i) / double(count - 1));
    return out;
}

glm::mat3 frameOf(glm::dvec3 y, glm::dvec3 z) {
    y = glm::normalize(y);
    glm::dvec3 x = glm::normalize(glm::cross(y, z));
    z = glm::cross(x, y);
    return glm::mat3(glm::vec3(x), glm::vec3(y), glm::vec3(z));
}

} // namespace

std::vector<glm::mat3> extrusionFrames(std::span<const glm::vec3> spine) {
    const std::size_t n = spine.size();
    std::vector<glm::mat3> frames(n, glm::mat3(1.0f));
    if (n == 0) return frames;
    // Distinct consecutive points; which distinct point each spine point is.
    std::vector<glm::dvec3> u;
    std::vector<std::size_t> distinct(n);
    for (std::size_t j = 0; j < n; ++j) {
        glm::dvec3 p(spine[j]);
        if (u.empty() || u.back() != p) u.push_back(p);
        distinct[j] = u.size() - 1;
    }
    const std::size_t d = u.size();
    if (d < 2) return frames;
    const bool closed = d >= 3 && u.front() == u.back();

    std::vector<glm::dvec3> y(d);
    for (std::size_t i = 0; i < d; ++i) {
        if (closed && (i == 0 || i == d - 1))
            y[i] = u[1] - u[d - 2];
        else if (i == 0)
            y[i] = u[1] - u[0];
        else if (i == d - 1)
            y[i] = u[d - 1] - u[d - 2];
        else
            y[i] = u[i + 1] - u[i - 1];
        if (isZero(y[i])) y[i] = i + 1 < d ? u[i + 1] - u[i] : u[i] - u[i - 1];
    }

    // Z in sequence: the closed spine's first point, then the interior points.
    std::vector<std::optional<glm::dvec3>> z(d);
    std::vector<std::size_t> order;
    if (closed) order.push_back(0);
    for (std::size_t i = 1; i + 1 < d; ++i) order.push_back(i);
    std::optional<glm::dvec3> previous;
    std::vector<std::size_t> leading; // undefined before the first defined Z
    for (std::size_t i : order) {
        glm::dvec3 raw = closed && i == 0 ? glm::cross(u[1] - u[0], u[d - 2] - u[0])
                                          : glm::cross(u[i + 1] - u[i], u[i - 1] - u[i]);
        if (!isZero(raw)) {
            raw = glm::normalize(raw);
            if (previous && glm::dot(raw, *previous) < 0) raw = -raw;
            z[i] = raw;
            previous = raw;
        } else if (previous) {
            z[i] = previous;
        } else {
            leading.push_back(i);
        }
    }
    if (!previous) {
        // Entirely collinear: one SCP, +Y rotated onto the spine direction.
        glm::dvec3 dir = glm::normalize(u[1] - u[0]);
        glm::dvec3 x = rotateFromTo({0, 1, 0}, dir, {1, 0, 0});
        glm::dvec3 zz = rotateFromTo({0, 1, 0}, dir, {0, 0, 1});
        const glm::mat3 frame{glm::vec3(x), glm::vec3(dir), glm::vec3(zz)};
        for (glm::mat3& f : frames) f = frame;
        return frames;
    }
    for (std::size_t i : order)
        if (z[i]) {
            for (std::size_t l : leading) z[l] = z[i];
            break;
        }
    if (closed) {
        z[d - 1] = z[0];
    } else {
        z[0] = z[1];
        z[d - 1] = z[d - 2];
    }
    for (std::size_t j = 0; j < n; ++j) frames[j] = frameOf(y[distinct[j]], *z[distinct[j]]);
    return frames;
}

ExtrusionPolygons extrusionPolygons(const ExtrusionFields& f, bool withTexCoords) {
    ExtrusionPolygons out;
    const std::size_t n = f.spine.size(), m = f.crossSection.size();
    if (n < 2 || m < 2) return out;
    std::vector<glm::mat3> frames = extrusionFrames(f.spine);
    out.points.reserve(n * m);
    for (std::size_t j = 0; j < n; ++j) {
        glm::vec2 s = f.scale.empty() ? glm::vec2(1) : f.scale[std::min(j, f.scale.size() - 1)];
        glm::vec4 o = f.orientation.empty() ? glm::vec4(0, 0, 1, 0)
                                            : f.orientation[std::min(j, f.orientation.size() - 1)];
        glm::mat3 rotation(rotationMatrix(o));
        for (std::size_t k = 0; k < m; ++k) {
            glm::vec3 local(f.crossSection[k].x * s.x, 0.0f, f.crossSection[k].y * s.y);
            glm::vec3 p = f.spine[j] + frames[j] * (rotation * local);
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                out = {};
                return out;
            }
            out.points.push_back(p);
        }
    }
    // The cap polygon leaves out a closing point equal to the first.
    const std::size_t capCount =
        m > 2 && f.crossSection.front() == f.crossSection.back() ? m - 1 : m;

    // 6.18.1 texture coordinates (see the header): side s and t by accumulated length, the caps
    // the cap points' bounding box scaled uniformly into the unit square.
    std::vector<float> sideS, sideT;
    std::vector<glm::vec2> capTexCoords;
    if (withTexCoords) {
        std::vector<double> lengths(m - 1);
        for (std::size_t k = 0; k + 1 < m; ++k)
            lengths[k] =
                glm::length(glm::dvec2(f.crossSection[k + 1]) - glm::dvec2(f.crossSection[k]));
        sideS = lengthFractions(lengths);
        lengths.assign(n - 1, 0.0);
        for (std::size_t j = 0; j + 1 < n; ++j)
            lengths[j] = glm::length(glm::dvec3(f.spine[j + 1]) - glm::dvec3(f.spine[j]));
        sideT = lengthFractions(lengths);
        glm::dvec2 lo(f.crossSection[0]), hi(f.crossSection[0]);
        for (std::size_t k = 0; k < capCount; ++k) {
            lo = glm::min(lo, glm::dvec2(f.crossSection[k]));
            hi = glm::max(hi, glm::dvec2(f.crossSection[k]));
        }
        const double side = std::max(hi.x - lo.x, hi.y - lo.y);
        capTexCoords.reserve(capCount);
        for (std::size_t k = 0; k < capCount; ++k)
            capTexCoords.push_back(side > 0 ? glm::vec2((glm::dvec2(f.crossSection[k]) - lo) / side)
                                            : glm::vec2(0));
    }

    auto at = [&](std::size_t j, std::size_t k) { return double(j * m + k); };
    auto sideCorner = [&](std::size_t j, std::size_t k) {
        out.coordIndex.push_back(at(j, k));
        if (withTexCoords) out.texCoords.emplace_back(sideS[k], sideT[j]);
    };
    auto capCorner = [&](std::size_t j, std::size_t k) {
        out.coordIndex.push_back(at(j, k));
        if (withTexCoords) out.texCoords.push_back(capTexCoords[k]);
    };
    auto endFace = [&] {
        out.coordIndex.push_back(-1.0);
        if (withTexCoords) out.texCoords.emplace_back(0.0f, 0.0f);
    };
    const std::size_t capEntries = capCount >= 3 ? 2 * (capCount + 1) : 0;
    out.coordIndex.reserve((n - 1) * (m - 1) * 5 + capEntries);
    if (withTexCoords) out.texCoords.reserve(out.coordIndex.capacity());
    for (std::size_t j = 0; j + 1 < n; ++j)
        for (std::size_t k = 0; k + 1 < m; ++k) {
            sideCorner(j, k);
            sideCorner(j, k + 1);
            sideCorner(j + 1, k + 1);
            sideCorner(j + 1, k);
            endFace();
        }
    if (capCount >= 3) {
        if (f.beginCap) {
            for (std::size_t k = capCount; k-- > 0;) capCorner(0, k);
            endFace();
        }
        if (f.endCap) {
            for (std::size_t k = 0; k < capCount; ++k) capCorner(n - 1, k);
            endFace();
        }
    }
    return out;
}

Mesh extrusionMesh(const ExtrusionFields& f, bool textured) {
    ExtrusionPolygons polygons = extrusionPolygons(f, textured);
    if (polygons.points.empty()) return {};
    Triangulation tri = triangulateFaces(polygons.points, polygons.coordIndex, f.ccw, f.convex);
    std::vector<glm::vec2> cornerTexCoords;
    if (textured) {
        cornerTexCoords.reserve(tri.corners.size());
        for (std::uint32_t corner : tri.corners)
            cornerTexCoords.push_back(polygons.texCoords[corner]);
    }
    return faceSetMesh(polygons.points, polygons.coordIndex, tri, {}, {},
                       std::max(0.0f, f.creaseAngleRadians) * float(180.0 / 3.14159265358979),
                       cornerTexCoords);
}

} // namespace facet::vrml
