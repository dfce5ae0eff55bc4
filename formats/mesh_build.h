// formats/mesh_build.h: from indexed triangles over distinct positions to a display-ready Mesh.
//
// Contract
// - buildDisplayMesh() returns a Mesh as formats/scene.h defines it (positions in the input's
//   units, counter-clockwise = front). Per triangle the geometric normal comes from the vertex
//   order; a file normal (faceNormals) shades only where it agrees with it (dot > 0, nonzero,
//   finite). The crease test always uses the geometric normal.
// - Smoothing: corners at a position that share an edge there and whose faces differ by less
//   than creaseAngleDegrees form one group (transitively), normal = the angle-weighted mean of
//   the faces' shading normals. <= 0: flat facets (3 vertices per triangle); >= 180: smooth
//   across every shared edge. Zero-area triangles are kept, join no group and get the file
//   normal if usable, else (0, 0, 1): never NaN.
// - cornerNormals replace smoothing (unusable ones fall back to the face); cornerColors,
//   faceColors and cornerTexCoords are attributes: a position whose corners differ in normal,
//   colour or texcoord (bitwise, -0 = +0) becomes several vertices, never otherwise.
// - Deterministic: same input, same Mesh bit for bit, whatever the thread count (big meshes
//   are smoothed on two threads). Precomputed face normals / corner weights (a reader that has
//   the corners at hand) give the same result as computing them here.
// - Errors: std::invalid_argument when span sizes or an index break MeshBuildInput's rules.
// - Thread-safety: no shared state; calls on distinct inputs may run concurrently.
#pragma once

#include "formats/scene.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace facet {

struct MeshBuildInput {
    std::span<const glm::vec3> positions;       // distinct (formats/position_welder.h)
    std::span<const std::uint32_t> indices;     // 3 per triangle, each < positions.size()
    std::span<const glm::vec3> faceNormals;     // empty, or one per triangle: the file's normal
    std::span<const glm::u8vec4> faceColors;    // empty, or one per triangle
    std::span<const glm::u8vec4> cornerColors;  // empty, or one per index (wins over faceColors)
    std::span<const glm::vec3> cornerNormals;   // empty, or one per index: explicit normals
    std::span<const glm::vec2> cornerTexCoords; // empty, or one per index
    // Empty, or one per triangle each: computeFaceNormal() of the triangle, precomputed by a
    // reader that has the corners at hand anyway (binary STL computes them on a second
    // thread while it welds). faceNormals is then ignored.
    std::span<const glm::vec3> geometricFaceNormals;
    std::span<const glm::vec3> shadingFaceNormals;
    // Empty, or one per index: cornerWeight() of that corner, precomputed likewise.
    std::span<const float> cornerWeights;
    float creaseAngleDegrees = 60.0f;
};

// One triangle's normals as the contract above defines them: geometric (unit, or 0 when
// degenerate) from the corner order, and shading (the file's hint where it agrees, else the
// geometric one; unit always). hint is the file's normal, or 0 when it has none. The corners
// must be PositionWelder::canonical() (formats/position_welder.h; welded positions are) for
// the result to be the same, bit for bit, as buildDisplayMesh computes from welded positions.
struct FaceNormal {
    glm::vec3 geometric;
    glm::vec3 shading;
};
FaceNormal computeFaceNormal(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 hint);

// The smoothing weight of a triangle's corner at `here` whose other corners are `next` and
// `prev` (in the triangle's order): approxAcos of the corner's angle, 0 where it is undefined
// (a zero or non-finite edge). Same canonical() rule as computeFaceNormal.
float cornerWeight(glm::vec3 here, glm::vec3 next, glm::vec3 prev);

// Throws std::invalid_argument when the spans' sizes or an index break the rules above.
Mesh buildDisplayMesh(const MeshBuildInput& input);

// acos(x) for x in [-1, 1] within 7e-5 rad (Abramowitz and Stegun 4.4.45); clamps x.
float approxAcos(float x);

} // namespace facet
