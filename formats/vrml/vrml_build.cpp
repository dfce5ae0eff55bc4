#include "formats/vrml/vrml_build.h"

#include "formats/io/file_io.h"
#include "formats/load_error.h"
#include "formats/position_welder.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

namespace facet::vrml {

void Builder::warn(std::uint32_t line, std::uint32_t column, const std::string& message) {
    // A pathological file could warn once per polygon; keep the list readable.
    constexpr std::size_t kMaxWarnings = 200;
    if (scene.warnings.size() < kMaxWarnings)
        scene.warnings.push_back(formatWarning(name, line, column, message));
    else if (scene.warnings.size() == kMaxWarnings)
        scene.warnings.push_back(
            formatSourceMessage(name, SourcePlace{}, "warning", "more warnings not shown"));
}

std::uint32_t Builder::addMaterial(const SceneMaterial& m) {
    std::vector<float> key;
    for (const glm::vec4* v : {&m.ambient, &m.diffuse, &m.specular, &m.emission})
        for (int i = 0; i < 4; ++i) key.push_back((*v)[i]);
    key.push_back(m.shininess);
    key.push_back(m.lit ? 1.0f : 0.0f);
    key.push_back(m.ambientIntensity.value_or(-1.0f));
    auto it = materialIndex.find(key);
    if (it != materialIndex.end()) return it->second;
    auto index = static_cast<std::uint32_t>(scene.materials.size());
    scene.materials.push_back(m);
    materialIndex.emplace(std::move(key), index);
    return index;
}

std::optional<std::uint32_t> Builder::addMesh(Mesh mesh) {
    if (mesh.indices.empty()) return std::nullopt;
    scene.meshes.push_back(std::move(mesh));
    return static_cast<std::uint32_t>(scene.meshes.size() - 1);
}

bool Builder::takeShape(const Node& at) {
    if (shapesLeft > 0) {
        --shapesLeft;
        return true;
    }
    if (!shapeLimitWarned) {
        shapeLimitWarned = true;
        warn(at, "more than " + std::to_string(options.maxShapes) +
                     " drawn instances: the rest are not drawn");
    }
    return false;
}

void Builder::placeShape(Shape& shape, const glm::mat4& m,
                         const std::vector<std::uint32_t>& lights) {
    shape.transform = toWorld(m);
    if (viewNode) {
        shape.viewNode = viewNode;
        shape.viewLevel = viewLevel;
        shape.nodeTransform = m;
    }
    shape.scopedLights = lights;
}

std::uint32_t Builder::addViewNode(SceneViewNode node, const glm::mat4& m) {
    node.parent = viewNode;
    node.parentLevel = viewLevel;
    node.transform = m;
    scene.viewNodes.push_back(std::move(node));
    return static_cast<std::uint32_t>(scene.viewNodes.size() - 1);
}

Builder::ViewSaved Builder::enterView(std::uint32_t node, std::uint32_t level) {
    ViewSaved saved{viewNode, viewLevel, viewWorld};
    viewWorld = toWorld(scene.viewNodes[node].transform);
    viewNode = node;
    viewLevel = level;
    return saved;
}

void Builder::leaveView(const ViewSaved& saved) {
    viewNode = saved.node;
    viewLevel = saved.level;
    viewWorld = saved.world;
}

// --- values ---------------------------------------------------------------------------------

namespace {

const Value* numbersOf(Builder& b, const Node& node, const char* field, std::size_t count) {
    const Value* v = node.find(field);
    if (!v) return nullptr;
    if (v->numbers.size() < count) {
        b.warn(v->line, v->column,
               std::string(field) + " of " + node.type + " needs " + std::to_string(count) +
                   " number(s), has " + std::to_string(v->numbers.size()) + ": default used");
        return nullptr;
    }
    return v;
}

float finiteOr(double d, float fallback) {
    auto f = static_cast<float>(d);
    return std::isfinite(f) ? f : fallback;
}

} // namespace

float getFloat(Builder& b, const Node& node, const char* field, float fallback) {
    const Value* v = numbersOf(b, node, field, 1);
    return v ? finiteOr(v->numbers[0], fallback) : fallback;
}

float getClamped(Builder& b, const Node& node, const char* field, float fallback, float lo,
                 float hi) {
    const Value* v = numbersOf(b, node, field, 1);
    if (!v) return fallback;
    float f = finiteOr(v->numbers[0], fallback);
    if (f < lo || f > hi) {
        float c = std::clamp(f, lo, hi);
        char text[160];
        std::snprintf(text, sizeof text, "%s %g of %s out of range [%g, %g]: clamped to %g", field,
                      double(f), node.type.c_str(), double(lo), double(hi), double(c));
        b.warn(v->line, v->column, text);
        return c;
    }
    return f;
}

glm::vec3 getVec3(Builder& b, const Node& node, const char* field, glm::vec3 fallback) {
    const Value* v = numbersOf(b, node, field, 3);
    if (!v) return fallback;
    return {finiteOr(v->numbers[0], fallback.x), finiteOr(v->numbers[1], fallback.y),
            finiteOr(v->numbers[2], fallback.z)};
}

glm::vec3 getColor(Builder& b, const Node& node, const char* field, glm::vec3 fallback) {
    const Value* v = numbersOf(b, node, field, 3);
    if (!v) return fallback;
    glm::vec3 c;
    bool clamped = false;
    for (int i = 0; i < 3; ++i) {
        float f = finiteOr(v->numbers[std::size_t(i)], fallback[i]);
        c[i] = std::clamp(f, 0.0f, 1.0f);
        clamped |= c[i] != f;
    }
    if (clamped)
        b.warn(v->line, v->column,
               std::string(field) + " of " + node.type + " out of range [0, 1]: clamped");
    return c;
}

glm::vec4 getRotation(Builder& b, const Node& node, const char* field, glm::vec4 fallback) {
    const Value* v = numbersOf(b, node, field, 4);
    if (!v) return fallback;
    glm::vec4 r;
    for (int i = 0; i < 4; ++i) r[i] = finiteOr(v->numbers[std::size_t(i)], fallback[i]);
    return r;
}

bool getBool(Builder& b, const Node& node, const char* field, bool fallback) {
    const Value* v = node.find(field);
    if (!v) return fallback;
    if (v->words.size() == 1 && v->words[0] == "TRUE") return true;
    if (v->words.size() == 1 && v->words[0] == "FALSE") return false;
    b.warn(v->line, v->column,
           std::string(field) + " of " + node.type + " is not TRUE or FALSE: default used");
    return fallback;
}

std::string getWord(const Node& node, const char* field, const std::string& fallback) {
    const Value* v = node.find(field);
    if (v && !v->words.empty()) return v->words[0];
    if (v && !v->strings.empty()) return v->strings[0];
    return fallback;
}

int getInt(const Node& node, const char* field, int fallback) {
    const Value* v = node.find(field);
    if (!v || v->numbers.empty()) return fallback;
    double d = v->numbers[0];
    if (!(d >= -2147483648.0 && d <= 2147483647.0)) return fallback;
    return static_cast<int>(d);
}

const Node* getNode(const Node& node, const char* field) {
    const Value* v = node.find(field);
    return v && !v->nodes.empty() ? v->nodes[0].get() : nullptr;
}

std::vector<NodePtr> getNodes(const Node& node, const char* field) {
    const Value* v = node.find(field);
    return v ? v->nodes : std::vector<NodePtr>{};
}

namespace {

// MFVec2f / MFVec3f: N numbers per vector; a count that is not a multiple of N is warned and
// the incomplete last vector ignored.
template <int N>
std::vector<glm::vec<N, float>> getVectorList(Builder& b, const Node& node, const char* field) {
    std::vector<glm::vec<N, float>> out;
    const Value* v = node.find(field);
    if (!v) return out;
    if (v->numbers.size() % N != 0)
        b.warn(v->line, v->column,
               std::string(field) + " of " + node.type + " has " +
                   std::to_string(v->numbers.size()) + " numbers, not a multiple of " +
                   std::to_string(N) + ": the last incomplete one ignored");
    reserveHuge(out, v->numbers.size() / N);
    out.resize(v->numbers.size() / N);
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int k = 0; k < N; ++k) out[i][k] = float(v->numbers[N * i + std::size_t(k)]);
    return out;
}

} // namespace

std::vector<glm::vec3> getVec3List(Builder& b, const Node& node, const char* field) {
    return getVectorList<3>(b, node, field);
}

std::vector<glm::vec2> getVec2List(Builder& b, const Node& node, const char* field) {
    std::vector<glm::vec2> out = getVectorList<2>(b, node, field);
    for (glm::vec2& p : out)
        for (int k = 0; k < 2; ++k)
            if (!std::isfinite(p[k])) p[k] = 0.0f;
    return out;
}

std::span<const double> getNumbers(const Node& node, const char* field) {
    const Value* v = node.find(field);
    return v ? std::span<const double>(v->numbers) : std::span<const double>{};
}

// --- math -----------------------------------------------------------------------------------

glm::mat4 rotationMatrix(glm::vec4 r) {
    glm::vec3 axis(r);
    float len = glm::length(axis);
    if (!(len > 0.0f) || !std::isfinite(len) || !std::isfinite(r.w)) return glm::mat4(1.0f);
    return glm::rotate(glm::mat4(1.0f), r.w, axis / len);
}

glm::vec3 transformPoint(const glm::mat4& m, glm::vec3 p) {
    glm::vec4 q = m * glm::vec4(p, 1.0f);
    return glm::vec3(q) / q.w;
}

glm::vec3 transformDirection(const glm::mat4& m, glm::vec3 d) {
    glm::vec3 t = glm::mat3(m) * d;
    float len = glm::length(t);
    return len > 0.0f ? t / len : d;
}

glm::u8vec4 toColor8(glm::vec3 c, float alpha) {
    auto q = [](float f) {
        return static_cast<std::uint8_t>(std::lround(std::clamp(f, 0.0f, 1.0f) * 255.0f));
    };
    return {q(c.r), q(c.g), q(c.b), q(alpha)};
}

// --- triangulation --------------------------------------------------------------------------

namespace {

// 2D ear clipping of one simple polygon (counter-clockwise after orientation fix). Appends
// triangles as local vertex numbers; falls back to clipping any convex vertex, then to a fan,
// when the outline self-intersects (no ear found).
void earClip(const std::vector<glm::dvec2>& p, std::vector<std::uint32_t>& out) {
    const std::size_t n = p.size();
    std::vector<std::uint32_t> v(n);
    double area = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec2& a = p[i];
        const glm::dvec2& b = p[(i + 1) % n];
        area += a.x * b.y - b.x * a.y;
    }
    for (std::size_t i = 0; i < n; ++i)
        v[i] = static_cast<std::uint32_t>(area >= 0 ? i : n - 1 - i);
    auto cross = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        return (p[b].x - p[a].x) * (p[c].y - p[a].y) - (p[b].y - p[a].y) * (p[c].x - p[a].x);
    };
    auto inside = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t q) {
        return cross(a, b, q) >= 0 && cross(b, c, q) >= 0 && cross(c, a, q) >= 0;
    };
    std::size_t guard = 0;
    while (v.size() > 3 && guard++ < 4 * n * n + 16) {
        const std::size_t m = v.size();
        bool clipped = false;
        for (std::size_t i = 0; i < m && !clipped; ++i) {
            std::uint32_t a = v[(i + m - 1) % m], b = v[i], c = v[(i + 1) % m];
            if (cross(a, b, c) <= 0) continue; // reflex or flat
            bool empty = true;
            for (std::size_t j = 0; j < m && empty; ++j) {
                std::uint32_t q = v[j];
                if (q == a || q == b || q == c) continue;
                if (p[q] == p[a] || p[q] == p[b] || p[q] == p[c]) continue;
                if (inside(a, b, c, q)) empty = false;
            }
            if (!empty) continue;
            out.insert(out.end(), {a, b, c});
            v.erase(v.begin() + std::ptrdiff_t(i));
            clipped = true;
        }
        if (!clipped) {
            // No proper ear (self-intersection or collinear run): cut the first vertex off.
            out.insert(out.end(), {v[m - 1], v[0], v[1]});
            v.erase(v.begin());
        }
    }
    if (v.size() == 3) out.insert(out.end(), {v[0], v[1], v[2]});
    // The output keeps the polygon's own orientation: triangles were formed in CCW order of
    // the projected outline; reverse them back when the outline was clockwise.
    if (area < 0)
        for (std::size_t t = 0; t + 2 < out.size(); t += 3) std::swap(out[t + 1], out[t + 2]);
}

} // namespace

Triangulation triangulateFaces(std::span<const glm::vec3> points,
                               std::span<const double> coordIndex, bool ccw, bool convexHint) {
    Triangulation tri;
    (void)convexHint; // convexity is tested, not trusted: CAD exporters leave convex TRUE
    // Sized once (a face of n corners gives at most n - 2 triangles), in huge pages: growing
    // big vectors by doubling copies them and faults their pages in 4 KiB at a time.
    std::size_t maxTriangles = 0, corners = 0;
    for (double d : coordIndex) {
        if (d == -1.0) {
            maxTriangles += corners > 2 ? corners - 2 : 0;
            corners = 0;
        } else {
            ++corners;
        }
    }
    maxTriangles += corners > 2 ? corners - 2 : 0;
    reserveHuge(tri.corners, 3 * maxTriangles);
    reserveHuge(tri.faces, maxTriangles);
    std::vector<std::uint32_t> face; // corner numbers of the current face
    std::vector<glm::dvec2> projected;
    std::vector<std::uint32_t> local;
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t f) {
        if (ccw)
            tri.corners.insert(tri.corners.end(), {a, b, c});
        else
            tri.corners.insert(tri.corners.end(), {a, c, b});
        tri.faces.push_back(f);
    };
    auto finish = [&](bool bad) {
        const auto f = static_cast<std::uint32_t>(tri.faceCount);
        if (!face.empty() || bad) ++tri.faceCount;
        if (bad) {
            ++tri.badFaces;
        } else if (face.size() == 3) {
            emit(face[0], face[1], face[2], f);
        } else if (face.size() > 3) {
            const std::size_t n = face.size();
            auto at = [&](std::size_t i) { return points[std::size_t(coordIndex[face[i]])]; };
            // Newell normal (double), then the dominant axis gives the projection plane.
            glm::dvec3 normal(0.0);
            for (std::size_t i = 0; i < n; ++i) {
                glm::dvec3 a(at(i)), b(at((i + 1) % n));
                normal.x += (a.y - b.y) * (a.z + b.z);
                normal.y += (a.z - b.z) * (a.x + b.x);
                normal.z += (a.x - b.x) * (a.y + b.y);
            }
            int axis = 2;
            glm::dvec3 an = glm::abs(normal);
            if (an.x >= an.y && an.x >= an.z)
                axis = 0;
            else if (an.y >= an.z)
                axis = 1;
            projected.resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                glm::dvec3 q(at(i));
                // (u, v) so that the normal's dominant component points "up" (CCW stays CCW).
                if (axis == 0)
                    projected[i] = normal.x >= 0 ? glm::dvec2(q.y, q.z) : glm::dvec2(q.z, q.y);
                else if (axis == 1)
                    projected[i] = normal.y >= 0 ? glm::dvec2(q.z, q.x) : glm::dvec2(q.x, q.z);
                else
                    projected[i] = normal.z >= 0 ? glm::dvec2(q.x, q.y) : glm::dvec2(q.y, q.x);
            }
            // Convex (all turns the same way)? Then a fan, as VRML97 6.23 describes.
            bool convex = true;
            for (std::size_t i = 0; i < n && convex; ++i) {
                const glm::dvec2& a = projected[i];
                const glm::dvec2& b = projected[(i + 1) % n];
                const glm::dvec2& c = projected[(i + 2) % n];
                double z = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
                if (z < 0) convex = false;
            }
            if (convex) {
                for (std::size_t i = 1; i + 1 < n; ++i) emit(face[0], face[i], face[i + 1], f);
            } else {
                local.clear();
                earClip(projected, local);
                for (std::size_t t = 0; t + 2 < local.size(); t += 3)
                    emit(face[local[t]], face[local[t + 1]], face[local[t + 2]], f);
            }
        }
        face.clear();
    };
    bool bad = false;
    for (std::size_t i = 0; i < coordIndex.size(); ++i) {
        double d = coordIndex[i];
        if (d == -1.0) {
            finish(bad);
            bad = false;
            continue;
        }
        if (!(d >= 0 && d < double(points.size())) || d != std::floor(d))
            bad = true;
        else if (const glm::vec3& q = points[std::size_t(d)];
                 !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
            bad = true; // e.g. 1e50 overflows float
        else
            face.push_back(static_cast<std::uint32_t>(i));
    }
    if (!face.empty() || bad) finish(bad);
    return tri;
}

// --- primitives -----------------------------------------------------------------------------

void warnDroppedFaces(Builder& b, const Node& faceSet, const Triangulation& tri,
                      std::size_t pointCount, const char* coordinateNode) {
    if (tri.badFaces == 0) return;
    const Value* v = faceSet.find("coordIndex");
    b.warn(v->line, v->column,
           std::to_string(tri.badFaces) + " of " + std::to_string(tri.faceCount) +
               " face(s) have a coordIndex outside the " + std::to_string(pointCount) +
               " coordinates" + (coordinateNode ? std::string(" (") + coordinateNode + ")" : "") +
               " or a non-finite point: dropped");
}

long long indexAt(std::span<const double> list, std::size_t i) {
    if (i >= list.size()) return -1;
    double d = list[i];
    return (d >= 0 && d < 4294967296.0) ? static_cast<long long>(d) : -1;
}

void markPolygonEdges(const Triangulation& tri, Mesh& mesh) {
    // A face's corners are consecutive numbers first..last in coordIndex, and its triangles use
    // all of them and follow one another: an edge is the polygon's when its two corners are
    // neighbours in that cycle.
    const std::size_t triangles = tri.faces.size();
    mesh.polygonEdges.assign(triangles, 7);
    bool anyDiagonal = false;
    for (std::size_t begin = 0; begin < triangles;) {
        std::size_t end = begin;
        std::uint32_t first = tri.corners[3 * begin], last = first;
        for (; end < triangles && tri.faces[end] == tri.faces[begin]; ++end)
            for (int k = 0; k < 3; ++k) {
                first = std::min(first, tri.corners[3 * end + k]);
                last = std::max(last, tri.corners[3 * end + k]);
            }
        for (std::size_t t = begin; t < end; ++t)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t a = tri.corners[3 * t + k],
                                    b = tri.corners[3 * t + (k + 1) % 3];
                const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
                if (hi - lo == 1 || (lo == first && hi == last)) continue;
                mesh.polygonEdges[t] &= std::uint8_t(~(1u << k));
                anyDiagonal = true;
            }
        begin = end;
    }
    if (!anyDiagonal) mesh.polygonEdges.clear();
}

Mesh faceSetMesh(std::span<const glm::vec3> points, std::span<const double> coordIndex,
                 const Triangulation& tri, std::span<const glm::vec3> cornerNormals,
                 std::span<const glm::u8vec4> cornerColors, float creaseAngleDegrees,
                 std::span<const glm::vec2> cornerTexCoords) {
    PositionWelder welder(points.size());
    constexpr std::uint32_t kNotWelded = 0xFFFFFFFFu;
    std::vector<std::uint32_t> remap, indices;
    reserveHuge(remap, points.size());
    remap.assign(points.size(), kNotWelded);
    reserveHuge(indices, tri.corners.size());
    indices.resize(tri.corners.size());
    // In blocks, as binary STL welds: the points first seen in a block of corners are hashed
    // and their table slots prefetched, then added in order of first appearance (the same
    // numbering as adding them one by one), so the table's cache misses overlap.
    constexpr std::uint32_t kPending = 0xFFFFFFFEu;
    constexpr std::size_t kBlock = 64;
    std::size_t pending[kBlock];
    glm::vec3 pendingPoints[kBlock];
    std::uint64_t pendingHashes[kBlock];
    std::size_t pendingCount = 0, blockBegin = 0;
    auto pointOf = [&](std::size_t k) {
        return static_cast<std::size_t>(coordIndex[tri.corners[k]]);
    };
    auto flush = [&](std::size_t blockEnd) {
        for (std::size_t i = 0; i < pendingCount; ++i) {
            pendingPoints[i] = PositionWelder::canonical(points[pending[i]]);
            pendingHashes[i] = PositionWelder::hash(pendingPoints[i]);
            welder.prefetch(pendingHashes[i]);
        }
        for (std::size_t i = 0; i < pendingCount; ++i)
            remap[pending[i]] = welder.addHashed(pendingPoints[i], pendingHashes[i]);
        for (std::size_t k = blockBegin; k < blockEnd; ++k) indices[k] = remap[pointOf(k)];
        pendingCount = 0;
        blockBegin = blockEnd;
    };
    for (std::size_t k = 0; k < tri.corners.size(); ++k) {
        const std::size_t p = pointOf(k);
        if (remap[p] != kNotWelded) continue;
        remap[p] = kPending;
        pending[pendingCount++] = p;
        if (pendingCount == kBlock) flush(k + 1);
    }
    flush(tri.corners.size());
    MeshBuildInput in;
    in.positions = welder.positions;
    in.indices = indices;
    in.cornerNormals = cornerNormals;
    in.cornerColors = cornerColors;
    in.cornerTexCoords = cornerTexCoords;
    in.creaseAngleDegrees = creaseAngleDegrees;
    Mesh mesh = buildDisplayMesh(in);
    markPolygonEdges(tri, mesh);
    return mesh;
}

Mesh soupToMesh(const TriangleSoup& soup, bool withTexCoords) {
    PositionWelder welder(soup.positions.size());
    std::vector<std::uint32_t> indices(soup.positions.size());
    for (std::size_t i = 0; i < soup.positions.size(); ++i)
        indices[i] = welder.add(soup.positions[i]);
    MeshBuildInput in;
    in.positions = welder.positions;
    in.indices = indices;
    in.cornerNormals = soup.normals;
    if (withTexCoords) in.cornerTexCoords = soup.texCoords;
    return buildDisplayMesh(in);
}

namespace {

void addTriangle(TriangleSoup& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 na, glm::vec3 nb,
                 glm::vec3 nc, glm::vec2 ta, glm::vec2 tb, glm::vec2 tc) {
    s.positions.insert(s.positions.end(), {a, b, c});
    s.normals.insert(s.normals.end(), {na, nb, nc});
    s.texCoords.insert(s.texCoords.end(), {ta, tb, tc});
}

// a b c d counter-clockwise from outside, a at the image's lower left: the whole image.
void addQuad(TriangleSoup& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 n) {
    addTriangle(s, a, b, c, n, n, n, {0, 0}, {1, 0}, {1, 1});
    addTriangle(s, a, c, d, n, n, n, {0, 0}, {1, 1}, {0, 1});
}

float angleOf(int i, int segments) {
    return float(2.0 * std::numbers::pi * double(i) / double(segments));
}

// Unit direction of rim point i of `segments` around the Y axis (phi = 0 at +Z).
glm::vec3 rimDirection(int i, int segments) {
    float phi = angleOf(i, segments);
    return glm::vec3(std::sin(phi), 0.0f, std::cos(phi));
}

// Texture s of rim point i on the side segment that starts at rim point `first`: 0 at the back
// (-Z, i = segments / 2), counter-clockwise seen from +Y (phi = 0 at +Z is s = 0.5); the
// segments from the back on are shifted down by 1 so the seam lies at the back.
float sideS(int i, int first, int segments) {
    double s = double(i) / double(segments) + 0.5;
    if (double(first) / double(segments) + 0.5 >= 1.0) s -= 1.0;
    return float(s);
}

// A cap's texture coordinate at rim direction d: the circle cut out of the unit square;
// flipT for the top cap (right side up with the top tilted towards +Z).
glm::vec2 capTexCoord(glm::vec3 d, bool flipT) {
    return glm::vec2(0.5f + 0.5f * d.x, flipT ? 0.5f - 0.5f * d.z : 0.5f + 0.5f * d.z);
}

} // namespace

// VRML97 6.7 Box: centred at the origin, size x y z along the axes. Each face shows the whole
// image upright seen from outside with +Y up; the top with -Z up, the bottom with +Z up.
TriangleSoup boxSoup(glm::vec3 size) {
    TriangleSoup s;
    glm::vec3 h = size * 0.5f;
    glm::vec3 c[8];
    for (int i = 0; i < 8; ++i)
        c[i] = glm::vec3((i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z);
    addQuad(s, c[4], c[5], c[7], c[6], {0, 0, 1});  // +z
    addQuad(s, c[1], c[0], c[2], c[3], {0, 0, -1}); // -z
    addQuad(s, c[5], c[1], c[3], c[7], {1, 0, 0});  // +x
    addQuad(s, c[0], c[4], c[6], c[2], {-1, 0, 0}); // -x
    addQuad(s, c[6], c[7], c[3], c[2], {0, 1, 0});  // +y
    addQuad(s, c[0], c[1], c[5], c[4], {0, -1, 0}); // -y
    return s;
}

Mesh boxMesh(glm::vec3 size, bool withTexCoords) {
    Mesh mesh = soupToMesh(boxSoup(size), withTexCoords);
    // addQuad splits a b c d into a b c and a c d: the diagonal a-c is the last edge of the
    // first triangle and the first of the second. A flat box may lose degenerate triangles in
    // the mesh builder; then every edge stays (no flags).
    if (mesh.triangleCount() == 12) {
        mesh.polygonEdges.resize(12);
        for (std::size_t t = 0; t < 12; ++t) mesh.polygonEdges[t] = t % 2 == 0 ? 0b011 : 0b110;
    }
    return mesh;
}

// VRML97 6.43 Sphere: centred at the origin. `segments` around the Y axis, half as many rings.
// t runs from 0 at the south pole to 1 at the north pole; a pole corner takes the s of the
// middle of its segment.
TriangleSoup sphereSoup(float radius, int segments) {
    TriangleSoup s;
    const int rings = std::max(2, segments / 2);
    auto point = [&](int ring, int seg) {
        float theta = float(std::numbers::pi * double(ring) / double(rings)); // from +Y
        float phi = angleOf(seg, segments);
        // phi = 0 at +Z, increasing towards +X (counter-clockwise seen from +Y).
        return glm::vec3(std::sin(theta) * std::sin(phi), std::cos(theta),
                         std::sin(theta) * std::cos(phi));
    };
    auto ringT = [&](int ring) { return float(1.0 - double(ring) / double(rings)); };
    for (int r = 0; r < rings; ++r)
        for (int i = 0; i < segments; ++i) {
            glm::vec3 a = point(r, i), b = point(r + 1, i), c = point(r + 1, i + 1),
                      d = point(r, i + 1);
            const float s0 = sideS(i, i, segments), s1 = sideS(i + 1, i, segments);
            const float sMid = 0.5f * (s0 + s1);
            if (r != 0)
                addTriangle(s, a * radius, b * radius, d * radius, a, b, d, {s0, ringT(r)},
                            {r + 1 == rings ? sMid : s0, ringT(r + 1)}, {s1, ringT(r)});
            if (r != rings - 1)
                addTriangle(s, b * radius, c * radius, d * radius, b, c, d, {s0, ringT(r + 1)},
                            {s1, ringT(r + 1)}, {r == 0 ? sMid : s1, ringT(r)});
        }
    return s;
}

// VRML97 6.11 Cone: axis Y, base at y = -height/2, apex at +height/2. Side: t from 0 at the
// base to 1 at the apex; bottom: right side up with the top tilted towards -Z.
TriangleSoup coneSoup(float bottomRadius, float height, bool side, bool bottom, int segments) {
    TriangleSoup s;
    const float h = height * 0.5f;
    // Side normal: perpendicular to the slant, (r-dir * height, bottomRadius) normalised.
    for (int i = 0; i < segments; ++i) {
        glm::vec3 a = rimDirection(i, segments), b = rimDirection(i + 1, segments);
        glm::vec3 pa = a * bottomRadius + glm::vec3(0, -h, 0);
        glm::vec3 pb = b * bottomRadius + glm::vec3(0, -h, 0);
        auto sideNormal = [&](glm::vec3 dir) {
            glm::vec3 n = dir * height + glm::vec3(0, bottomRadius, 0);
            float len = glm::length(n);
            return len > 0 ? n / len : glm::vec3(0, 1, 0);
        };
        if (side) {
            float phi = float(2.0 * std::numbers::pi * (double(i) + 0.5) / double(segments));
            glm::vec3 apexDir(std::sin(phi), 0.0f, std::cos(phi));
            const float s0 = sideS(i, i, segments), s1 = sideS(i + 1, i, segments);
            addTriangle(s, pa, pb, glm::vec3(0, h, 0), sideNormal(a), sideNormal(b),
                        sideNormal(apexDir), {s0, 0}, {s1, 0}, {0.5f * (s0 + s1), 1});
        }
        if (bottom) {
            glm::vec3 n(0, -1, 0);
            addTriangle(s, glm::vec3(0, -h, 0), pb, pa, n, n, n, {0.5f, 0.5f},
                        capTexCoord(b, false), capTexCoord(a, false));
        }
    }
    return s;
}

// VRML97 6.14 Cylinder: axis Y, from y = -height/2 to +height/2. Side: t from 0 at the bottom
// to 1 at the top; top cap right side up with the top tilted towards +Z, bottom towards -Z.
TriangleSoup cylinderSoup(float radius, float height, bool side, bool top, bool bottom,
                          int segments) {
    TriangleSoup s;
    const float h = height * 0.5f;
    for (int i = 0; i < segments; ++i) {
        glm::vec3 a = rimDirection(i, segments), b = rimDirection(i + 1, segments);
        glm::vec3 a0 = a * radius + glm::vec3(0, -h, 0), b0 = b * radius + glm::vec3(0, -h, 0);
        glm::vec3 a1 = a * radius + glm::vec3(0, h, 0), b1 = b * radius + glm::vec3(0, h, 0);
        if (side) {
            const float s0 = sideS(i, i, segments), s1 = sideS(i + 1, i, segments);
            addTriangle(s, a0, b0, b1, a, b, b, {s0, 0}, {s1, 0}, {s1, 1});
            addTriangle(s, a0, b1, a1, a, b, a, {s0, 0}, {s1, 1}, {s0, 1});
        }
        if (top) {
            glm::vec3 n(0, 1, 0);
            addTriangle(s, glm::vec3(0, h, 0), a1, b1, n, n, n, {0.5f, 0.5f}, capTexCoord(a, true),
                        capTexCoord(b, true));
        }
        if (bottom) {
            glm::vec3 n(0, -1, 0);
            addTriangle(s, glm::vec3(0, -h, 0), b0, a0, n, n, n, {0.5f, 0.5f},
                        capTexCoord(b, false), capTexCoord(a, false));
        }
    }
    return s;
}

} // namespace facet::vrml
