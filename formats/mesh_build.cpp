#include "formats/mesh_build.h"

// How buildDisplayMesh() works (the contract is in the header):
// - Smoothing groups: at each position, the corners of the triangles around it are joined
//   (union-find) when their triangles share an edge at that position and the geometric face
//   normals differ by less than the crease angle, transitively, so a finely tessellated
//   cylinder side is one group while its cap edge stays sharp. At a position with more than
//   kSmallFan (16) corners (poles, non-manifold edges) the corners on one edge are compared in
//   a chain (sorted by their other end: each with the first and with its neighbour) instead of
//   all pairs, to bound the work; on manifold meshes both give the same groups.
// - Group normal: the mean of the faces' shading normals weighted by the triangle's angle at
//   the corner (Thuermer and Wuethrich 1998; unlike area weights, angle weights do not tilt
//   normals where a quad is split into two triangles). The angle uses approxAcos (Abramowitz
//   and Stegun 4.4.45, error < 7e-5 rad): it is only a weight.
// - Output vertices: one per distinct key (normal bits, colour, texcoord bits) among a
//   position's corners, numbered in the order of the positions and, within a position, in
//   the order the keys sort.
// - Meshes of 300k+ corners are processed on two threads, two halves of the positions, the
//   second half renumbered after the first: the same result as one thread, bit for bit.

#include "formats/io/file_io.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>

namespace facet {

float approxAcos(float x) {
    x = std::clamp(x, -1.0f, 1.0f);
    float a = std::fabs(x);
    float r =
        std::sqrt(1.0f - a) * (1.5707288f + a * (-0.2121144f + a * (0.0742610f - 0.0187293f * a)));
    return x >= 0.0f ? r : 3.14159265f - r;
}

namespace {

struct FaceNormals {
    std::span<const glm::vec3> geometric; // unit, or 0 for a degenerate triangle
    std::span<const glm::vec3> shading;   // unit always
    // Backing for the spans when computed here, not given precomputed.
    std::vector<glm::vec3> geometricStorage, shadingStorage;
};

// Unit vector of v computed in double (no overflow for any finite float input), or 0.
glm::vec3 unitOrZero(glm::dvec3 v) {
    double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (!(len > 0.0) || !std::isfinite(len)) return glm::vec3(0.0f);
    glm::vec3 u(v / len);
    float len2 = u.x * u.x + u.y * u.y + u.z * u.z;
    if (!(len2 > 0.5f)) return glm::vec3(0.0f); // denormal underflow
    return u;
}

bool usable(glm::vec3 n) {
    return std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z) &&
           (n.x != 0.0f || n.y != 0.0f || n.z != 0.0f);
}

// Fills faces in place: its spans point into its own storage, so it is never moved.
void computeFaceNormals(const MeshBuildInput& in, FaceNormals& faces) {
    if (!in.geometricFaceNormals.empty()) {
        faces.geometric = in.geometricFaceNormals;
        faces.shading = in.shadingFaceNormals;
        return;
    }
    const std::size_t triangles = in.indices.size() / 3;
    reserveHuge(faces.geometricStorage, triangles);
    reserveHuge(faces.shadingStorage, triangles);
    faces.geometricStorage.resize(triangles);
    faces.shadingStorage.resize(triangles);
    const bool hints = !in.faceNormals.empty();
    for (std::size_t t = 0; t < triangles; ++t) {
        FaceNormal n = computeFaceNormal(
            in.positions[in.indices[3 * t]], in.positions[in.indices[3 * t + 1]],
            in.positions[in.indices[3 * t + 2]], hints ? in.faceNormals[t] : glm::vec3(0.0f));
        faces.geometricStorage[t] = n.geometric;
        faces.shadingStorage[t] = n.shading;
    }
    faces.geometric = faces.geometricStorage;
    faces.shading = faces.shadingStorage;
}

glm::u8vec4 cornerColor(const MeshBuildInput& in, std::size_t corner) {
    if (!in.cornerColors.empty()) return in.cornerColors[corner];
    return in.faceColors[corner / 3];
}

Mesh buildFlat(const MeshBuildInput& in, const FaceNormals& faces, bool colors, bool texcoords) {
    const std::size_t corners = in.indices.size();
    Mesh mesh;
    reserveHuge(mesh.positions, corners);
    reserveHuge(mesh.normals, corners);
    reserveHuge(mesh.indices, corners);
    mesh.positions.resize(corners);
    mesh.normals.resize(corners);
    mesh.indices.resize(corners);
    if (colors) {
        reserveHuge(mesh.colors, corners);
        mesh.colors.resize(corners);
    }
    if (texcoords) mesh.texcoords.assign(in.cornerTexCoords.begin(), in.cornerTexCoords.end());
    for (std::size_t c = 0; c < corners; ++c) {
        mesh.positions[c] = in.positions[in.indices[c]];
        mesh.normals[c] = faces.shading[c / 3];
        mesh.indices[c] = static_cast<std::uint32_t>(c);
        if (colors) mesh.colors[c] = cornerColor(in, c);
    }
    return mesh;
}

// What makes an output vertex distinct at one position: its normal's bits and its colour;
// with texture coordinates also their bits. Two key types, so a mesh without texcoords (every
// STL) sorts and compares 16-byte keys, as before texcoords existed.
struct VertexKey {
    std::uint32_t nx, ny, nz, rgba;
    auto operator<=>(const VertexKey&) const = default;
};
struct TexturedVertexKey {
    std::uint32_t nx, ny, nz, rgba, s, t;
    auto operator<=>(const TexturedVertexKey&) const = default;
};

std::uint32_t zeroFreeBits(float f) {
    return std::bit_cast<std::uint32_t>(f == 0.0f ? 0.0f : f);
}

// Scratch memory for one position's fan of corners, grown on demand and reused.
template <class Key>
struct FanScratch {
    std::vector<std::uint32_t> parent;     // union-find over local corner numbers
    std::vector<std::uint32_t> next, prev; // the other two positions of each corner's triangle
    std::vector<std::uint32_t> firstOfKey, vertexOfKey, order, emitted;
    std::vector<std::uint64_t> edgeEntries;          // (other position << 32) | local corner
    std::vector<glm::vec3> sums;                     // per root: weighted sum of shading normals
    std::vector<glm::vec3> normals;                  // per local corner: final normal
    std::vector<std::pair<Key, std::uint32_t>> keys; // per local corner
};

constexpr std::uint32_t kNext[3] = {1, 2, 0};
constexpr std::uint32_t kPrev[3] = {2, 0, 1};
// Fans up to this degree use quadratic pair tests and linear key search (fast for the
// typical 4-8); bigger ones sort, so no fan costs more than O(d log d).
constexpr std::uint32_t kSmallFan = 16;

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t i) {
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
    a = findRoot(parent, a);
    b = findRoot(parent, b);
    if (a == b) return;
    if (a < b)
        parent[b] = a; // smallest local index is the root: deterministic
    else
        parent[a] = b;
}

// Key: VertexKey, or TexturedVertexKey for a mesh with texcoords.
template <class Key>
Mesh buildSmooth(const MeshBuildInput& in, const FaceNormals& faces, bool colors) {
    constexpr bool texcoords = std::is_same_v<Key, TexturedVertexKey>;
    const std::size_t positionCount = in.positions.size();
    const std::size_t corners = in.indices.size();

    // Corners around each position (CSR): offsets[p] .. offsets[p + 1] in fan, ascending.
    std::vector<std::uint32_t> offsets;
    reserveHuge(offsets, positionCount + 1);
    offsets.assign(positionCount + 1, 0);
    for (std::uint32_t index : in.indices) ++offsets[index + 1];
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<std::uint32_t> fan;
    reserveHuge(fan, corners);
    fan.resize(corners);
    // Scattered through offsets itself (no copy of it): offsets[p] then ends where p + 1
    // starts, and shifting the array by one restores it.
    for (std::size_t c = 0; c < corners; ++c)
        fan[offsets[in.indices[c]]++] = static_cast<std::uint32_t>(c);
    for (std::size_t p = positionCount; p > 0; --p) offsets[p] = offsets[p - 1];
    offsets[0] = 0;

    const bool explicitNormals = !in.cornerNormals.empty();
    const bool weights = !in.cornerWeights.empty();
    const float crease = in.creaseAngleDegrees;
    const float cosCrease =
        crease >= 180.0f ? -2.0f
                         : static_cast<float>(std::cos(double(crease) * std::numbers::pi / 180.0));
    auto compatible = [&](std::uint32_t faceA, std::uint32_t faceB) {
        const glm::vec3& a = faces.geometric[faceA];
        const glm::vec3& b = faces.geometric[faceB];
        if (a == glm::vec3(0.0f) || b == glm::vec3(0.0f)) return false;
        return a.x * b.x + a.y * b.y + a.z * b.z > cosCrease;
    };

    // Explicit corner normals come without precomputed face normals (buildDisplayMesh): a
    // face's shading normal is computed here for the corners that need it, as
    // computeFaceNormals() would.
    auto faceShading = [&](std::uint32_t t) {
        if (!faces.shading.empty()) return faces.shading[t];
        return computeFaceNormal(in.positions[in.indices[3 * t]],
                                 in.positions[in.indices[3 * t + 1]],
                                 in.positions[in.indices[3 * t + 2]],
                                 in.faceNormals.empty() ? glm::vec3(0.0f) : in.faceNormals[t])
            .shading;
    };

    std::vector<std::uint32_t> outIndices;
    reserveHuge(outIndices, corners);
    outIndices.resize(corners);

    // Output vertices of a range of positions; indices get range-local numbers first.
    struct Part {
        std::vector<glm::vec3> positions, normals;
        std::vector<glm::u8vec4> colors;
        std::vector<glm::vec2> texcoords;
    };
    auto processRange = [&](std::size_t pBegin, std::size_t pEnd, Part& mesh) {
        std::uint32_t* const indicesOut = outIndices.data();
        const std::size_t bound = offsets[pEnd] - offsets[pBegin];
        reserveHuge(mesh.positions, bound);
        reserveHuge(mesh.normals, bound);
        if (colors) reserveHuge(mesh.colors, bound);
        if constexpr (texcoords) reserveHuge(mesh.texcoords, bound);
        FanScratch<Key> s;
        for (std::size_t p = pBegin; p < pEnd; ++p) {
            const std::uint32_t begin = offsets[p];
            const std::uint32_t degree = offsets[p + 1] - begin;
            if (degree == 0) continue;
            const std::uint32_t* fanCorners = fan.data() + begin;
            if (s.normals.size() < degree) {
                for (auto* v : {&s.parent, &s.next, &s.prev, &s.firstOfKey, &s.vertexOfKey,
                                &s.order, &s.emitted})
                    v->resize(degree);
                s.edgeEntries.resize(2 * std::size_t(degree));
                s.sums.resize(degree);
                s.normals.resize(degree);
                s.keys.resize(degree);
            }

            if (explicitNormals) {
                for (std::uint32_t i = 0; i < degree; ++i) {
                    std::uint32_t c = fanCorners[i];
                    glm::vec3 n = usable(in.cornerNormals[c])
                                      ? unitOrZero(glm::dvec3(in.cornerNormals[c]))
                                      : glm::vec3(0.0f);
                    s.normals[i] = n == glm::vec3(0.0f) ? faceShading(c / 3) : n;
                }
            } else {
                // Smoothing groups: unite corners whose triangles share an edge at p and agree.
                for (std::uint32_t i = 0; i < degree; ++i) {
                    std::uint32_t c = fanCorners[i];
                    std::uint32_t t = c / 3, k = c % 3;
                    s.next[i] = in.indices[3 * t + kNext[k]];
                    s.prev[i] = in.indices[3 * t + kPrev[k]];
                    s.parent[i] = i;
                }
                auto tryUnite = [&](std::uint32_t i, std::uint32_t j) {
                    if (i != j && compatible(fanCorners[i] / 3, fanCorners[j] / 3))
                        unite(s.parent, i, j);
                };
                if (degree <= kSmallFan) {
                    // Every pair that shares an edge (either direction: a flipped neighbour shares
                    // it too, and its normal then decides).
                    for (std::uint32_t i = 0; i < degree; ++i)
                        for (std::uint32_t j = i + 1; j < degree; ++j)
                            if (s.next[i] == s.prev[j] || s.prev[i] == s.next[j] ||
                                s.next[i] == s.next[j] || s.prev[i] == s.prev[j])
                                tryUnite(i, j);
                } else {
                    // Large fans (poles, non-manifold edges): sort the edges by their other end and
                    // unite along runs, first-to-each and neighbour-to-neighbour: O(d log d).
                    for (std::uint32_t i = 0; i < degree; ++i) {
                        s.edgeEntries[2 * i] = std::uint64_t(s.next[i]) << 32 | i;
                        s.edgeEntries[2 * i + 1] = std::uint64_t(s.prev[i]) << 32 | i;
                    }
                    const std::size_t entries = 2 * std::size_t(degree);
                    std::sort(s.edgeEntries.begin(), s.edgeEntries.begin() + entries);
                    for (std::size_t runBegin = 0; runBegin < entries;) {
                        std::size_t runEnd = runBegin + 1;
                        std::uint32_t other = std::uint32_t(s.edgeEntries[runBegin] >> 32);
                        while (runEnd < entries &&
                               std::uint32_t(s.edgeEntries[runEnd] >> 32) == other)
                            ++runEnd;
                        for (std::size_t b = runBegin + 1; b < runEnd; ++b) {
                            tryUnite(std::uint32_t(s.edgeEntries[runBegin]),
                                     std::uint32_t(s.edgeEntries[b]));
                            tryUnite(std::uint32_t(s.edgeEntries[b - 1]),
                                     std::uint32_t(s.edgeEntries[b]));
                        }
                        runBegin = runEnd;
                    }
                }

                // Angle-weighted sum of shading normals per group (float: it is only a weight;
                // a non-finite or zero weight counts as 0, and a zero sum falls back below).
                const glm::vec3 here = in.positions[p];
                for (std::uint32_t i = 0; i < degree; ++i) s.sums[i] = glm::vec3(0.0f);
                for (std::uint32_t i = 0; i < degree; ++i) {
                    float weight = weights ? in.cornerWeights[fanCorners[i]]
                                           : cornerWeight(here, in.positions[s.next[i]],
                                                          in.positions[s.prev[i]]);
                    s.sums[findRoot(s.parent, i)] += weight * faces.shading[fanCorners[i] / 3];
                }
                for (std::uint32_t i = 0; i < degree; ++i) {
                    std::uint32_t root = findRoot(s.parent, i);
                    if (root == i) {
                        glm::vec3 sum = s.sums[i];
                        float len2 = glm::dot(sum, sum);
                        glm::vec3 n(0.0f);
                        if (len2 > 1e-30f && len2 <= std::numeric_limits<float>::max())
                            n = sum / std::sqrt(len2);
                        else
                            n = unitOrZero(glm::dvec3(sum));
                        s.sums[i] = n == glm::vec3(0.0f) ? faces.shading[fanCorners[i] / 3] : n;
                    }
                    s.normals[i] = s.sums[root];
                }
            }

            // One output vertex per distinct (normal, colour) at this position, numbered in the
            // order of their first corner.
            for (std::uint32_t i = 0; i < degree; ++i) {
                const glm::vec3& n = s.normals[i];
                std::uint32_t rgba = 0;
                if (colors) rgba = std::bit_cast<std::uint32_t>(cornerColor(in, fanCorners[i]));
                if constexpr (texcoords) {
                    const glm::vec2 st = in.cornerTexCoords[fanCorners[i]];
                    s.keys[i] = {Key{zeroFreeBits(n.x), zeroFreeBits(n.y), zeroFreeBits(n.z), rgba,
                                     zeroFreeBits(st.x), zeroFreeBits(st.y)},
                                 i};
                } else {
                    s.keys[i] = {Key{zeroFreeBits(n.x), zeroFreeBits(n.y), zeroFreeBits(n.z), rgba},
                                 i};
                }
            }
            auto emit = [&](std::uint32_t i) {
                mesh.positions.push_back(in.positions[p]);
                mesh.normals.push_back(s.normals[i]);
                if (colors) mesh.colors.push_back(cornerColor(in, fanCorners[i]));
                if constexpr (texcoords)
                    mesh.texcoords.push_back(in.cornerTexCoords[fanCorners[i]]);
                return static_cast<std::uint32_t>(mesh.positions.size() - 1);
            };
            if (degree <= kSmallFan) {
                std::uint32_t distinct = 0; // s.firstOfKey[0..distinct): local corner of each key
                for (std::uint32_t i = 0; i < degree; ++i) {
                    std::uint32_t d = 0;
                    while (d < distinct && !(s.keys[s.firstOfKey[d]].first == s.keys[i].first)) ++d;
                    if (d == distinct) {
                        s.firstOfKey[distinct++] = i;
                        s.vertexOfKey[d] = emit(i);
                    }
                    indicesOut[fanCorners[i]] = s.vertexOfKey[d];
                }
            } else {
                // Sort by key, then number the keys by their first corner.
                std::sort(s.keys.begin(), s.keys.begin() + degree);
                std::uint32_t distinct = 0;
                for (std::uint32_t j = 0; j < degree; ++j) {
                    if (j == 0 || s.keys[j].first != s.keys[j - 1].first) {
                        s.firstOfKey[distinct] = s.keys[j].second; // smallest i: sorted after key
                        ++distinct;
                    }
                    s.vertexOfKey[j] = distinct - 1; // key number of sorted entry j
                }
                // Emit keys in the order of their first corner.
                for (std::uint32_t d = 0; d < distinct; ++d) s.order[d] = d;
                std::sort(s.order.begin(), s.order.begin() + distinct,
                          [&](std::uint32_t a, std::uint32_t b) {
                              return s.firstOfKey[a] < s.firstOfKey[b];
                          });
                for (std::uint32_t d = 0; d < distinct; ++d)
                    s.emitted[s.order[d]] = emit(s.firstOfKey[s.order[d]]);
                for (std::uint32_t j = 0; j < degree; ++j)
                    indicesOut[fanCorners[s.keys[j].second]] = s.emitted[s.vertexOfKey[j]];
            }
        }
    };

    // Two halves (by corner count) on two threads when the mesh is big enough to pay for it;
    // each half numbers its vertices from 0, the second is shifted after: same result as one
    // thread, bit for bit.
    const unsigned threads =
        corners >= 300000 && std::thread::hardware_concurrency() >= 2 ? 2u : 1u;
    std::size_t split = positionCount;
    if (threads == 2)
        split = std::size_t(std::lower_bound(offsets.begin(), offsets.end(), offsets.back() / 2) -
                            offsets.begin());
    split = std::min(split, positionCount);
    Part first, second;
    if (threads == 2) {
        std::thread worker([&] { processRange(split, positionCount, second); });
        processRange(0, split, first);
        worker.join();
    } else {
        processRange(0, positionCount, first);
    }

    Mesh mesh;
    mesh.positions = std::move(first.positions);
    mesh.normals = std::move(first.normals);
    mesh.colors = std::move(first.colors);
    mesh.texcoords = std::move(first.texcoords);
    const auto shift = static_cast<std::uint32_t>(mesh.positions.size());
    if (!second.positions.empty()) {
        mesh.positions.insert(mesh.positions.end(), second.positions.begin(),
                              second.positions.end());
        mesh.normals.insert(mesh.normals.end(), second.normals.begin(), second.normals.end());
        mesh.colors.insert(mesh.colors.end(), second.colors.begin(), second.colors.end());
        mesh.texcoords.insert(mesh.texcoords.end(), second.texcoords.begin(),
                              second.texcoords.end());
        for (std::size_t c = offsets[split]; c < corners; ++c) outIndices[fan[c]] += shift;
    }
    mesh.indices = std::move(outIndices);
    return mesh;
}

} // namespace

FaceNormal computeFaceNormal(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 hint) {
    glm::vec3 crossF = glm::cross(b - a, c - a);
    float len2 = glm::dot(crossF, crossF);
    glm::dvec3 cross(crossF);
    glm::vec3 geometric;
    if (len2 > 1e-30f && len2 <= std::numeric_limits<float>::max()) {
        geometric = crossF / std::sqrt(len2);
    } else {
        // Tiny or huge: redo in double so neither underflow nor overflow loses it.
        cross = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
        geometric = unitOrZero(cross);
    }
    glm::vec3 shading = geometric;
    if (usable(hint)) {
        glm::dvec3 h(hint);
        bool agrees = glm::dot(h, cross) > 0.0;
        bool degenerate = geometric == glm::vec3(0.0f);
        if (agrees || degenerate) {
            glm::vec3 u = unitOrZero(h);
            if (u != glm::vec3(0.0f)) shading = u;
        }
    }
    if (shading == glm::vec3(0.0f)) shading = glm::vec3(0.0f, 0.0f, 1.0f);
    return {geometric, shading};
}

float cornerWeight(glm::vec3 here, glm::vec3 next, glm::vec3 prev) {
    // Float: it is only a weight; a non-finite or zero weight counts as 0 (a zero sum falls
    // back to the face normal).
    glm::vec3 e1 = next - here;
    glm::vec3 e2 = prev - here;
    float len2 = glm::dot(e1, e1) * glm::dot(e2, e2);
    float weight = 0.0f;
    if (len2 > 0.0f && len2 <= std::numeric_limits<float>::max()) {
        float cosine = glm::dot(e1, e2) / std::sqrt(len2);
        if (cosine == cosine) weight = approxAcos(cosine);
    }
    return weight;
}

Mesh buildDisplayMesh(const MeshBuildInput& in) {
    const std::size_t corners = in.indices.size();
    const std::size_t triangles = corners / 3;
    auto fail = [](const std::string& what) {
        throw std::invalid_argument("buildDisplayMesh: " + what);
    };
    if (corners % 3 != 0) fail("indices is not a multiple of 3");
    if (corners > 0xFFFFFFF0u) fail("too many triangles for 32-bit indices");
    if (!in.faceNormals.empty() && in.faceNormals.size() != triangles)
        fail("faceNormals needs one normal per triangle");
    if (!in.faceColors.empty() && in.faceColors.size() != triangles)
        fail("faceColors needs one colour per triangle");
    if (!in.cornerColors.empty() && in.cornerColors.size() != corners)
        fail("cornerColors needs one colour per index");
    if (!in.cornerNormals.empty() && in.cornerNormals.size() != corners)
        fail("cornerNormals needs one normal per index");
    if (!in.cornerTexCoords.empty() && in.cornerTexCoords.size() != corners)
        fail("cornerTexCoords needs one texture coordinate per index");
    if (in.geometricFaceNormals.size() != in.shadingFaceNormals.size() ||
        (!in.geometricFaceNormals.empty() && in.geometricFaceNormals.size() != triangles))
        fail("precomputed face normals need one geometric and one shading normal per triangle");
    if (!in.cornerWeights.empty() && in.cornerWeights.size() != corners)
        fail("cornerWeights needs one weight per index");
    for (std::uint32_t index : in.indices)
        if (index >= in.positions.size()) fail("index out of range");

    // With explicit corner normals a face's normal is needed only where a corner's is unusable
    // (buildSmooth computes it there): CAD files give every corner one, and the two arrays of
    // 12 bytes a triangle are not worth writing (first touch of fresh memory is slow on VMs).
    FaceNormals faces;
    if (in.cornerNormals.empty() || !in.geometricFaceNormals.empty()) computeFaceNormals(in, faces);
    const bool colors = !in.faceColors.empty() || !in.cornerColors.empty();
    const bool texcoords = !in.cornerTexCoords.empty();
    if (in.cornerNormals.empty() && !(in.creaseAngleDegrees > 0.0f))
        return buildFlat(in, faces, colors, texcoords);
    return texcoords ? buildSmooth<TexturedVertexKey>(in, faces, colors)
                     : buildSmooth<VertexKey>(in, faces, colors);
}

} // namespace facet
