// formats/vrml/vrml_extrusion.h: the VRML97 Extrusion node (ISO/IEC 14772-1 6.18) as polygons.
//
// Contract
// - Input: the node's fields already read (vrml2.cpp reads them, with the spec defaults when a
//   field is absent). No Node here: the geometry is a pure function, testable by value.
// - Spine-aligned cross-section planes (SCP, 6.18.1), one per spine point, in this order:
//   * Coincident consecutive spine points are merged first: they share one SCP ("if two points
//     are coincident, they both have the same SCP"); the rules below run on the distinct ones.
//   * The spine is closed when its first and last points are equal (exactly).
//   * Y: interior point i: spine[i+1] - spine[i-1]; first/last point of an open spine: the
//     first/last segment; first and last of a closed spine: spine[1] - spine[n-2]. A zero Y
//     (the spine turns back on itself) takes the segment to the next point.
//   * Z: interior point i: (spine[i+1] - spine[i]) x (spine[i-1] - spine[i]); first/last of an
//     open spine: the Z of the second / second-to-last point; first and last of a closed spine:
//     (spine[1] - spine[0]) x (spine[n-2] - spine[0]). A zero Z (collinear points) takes the
//     previous point's Z, or for the leading collinear points the first defined one. When the Z
//     of a point points against the previous one's (dot < 0) it is negated, so the SCP does not
//     flip at an inflection.
//   * Entirely collinear spine: every SCP is the rotation taking +Y to the spine direction
//     applied to the identity frame (so Z = that rotation of +Z; for a spine along -Y, the half
//     turn about X). A spine of one distinct point has the identity frame.
//   * X = Y x Z; Z is then re-made perpendicular (Z = X x Y), all unit length.
// - Point (j, k) = spine[j] + SCP_j * orientation_j * (crossSection[k].x * scale_j.x, 0,
//   crossSection[k].y * scale_j.y) (6.18.1: scaled, then rotated by orientation relative to the
//   SCP, then placed). scale and orientation: one value for all points, or one per spine point;
//   a list of another length uses its last value for the points it lacks (warned by the
//   reader: the spec leaves it undefined).
// - Faces: per spine segment and cross-section segment one quad (j,k) (j,k+1) (j+1,k+1) (j+1,k),
//   which faces outwards for the default counter-clockwise (seen from +Y) crossSection. Caps
//   (beginCap at spine[0] facing back along the spine, endCap at the last point facing forward)
//   are the crossSection polygon (its closing point, when equal to the first, left out),
//   triangulated like IndexedFaceSet faces (formats/vrml/vrml_build.h triangulateFaces: convex
//   polygons as fans, others ear-clipped; the convex field is not trusted). ccw FALSE turns
//   every face. Normals: creaseAngle as for IndexedFaceSet (positions welded, so a closed spine
//   or crossSection smooths across its seam).
// - Texture coordinates (6.18.1, only when asked for: "Textures are mapped so that the
//   coordinates range in the U direction from 0 to 1 along the crossSection curve (with 0
//   corresponding to the first point in crossSection and 1 to the last) and in the V direction
//   from 0 to 1 along the spine curve"): side point (j, k) gets s = the crossSection's length
//   (of the field's 2D points, unscaled) up to point k over its whole length, t = the spine's
//   length up to point j over its whole length (coincident points add nothing; a total length
//   of 0 gives k / (m - 1), j / (n - 1)). Caps: "the crossSection curve is uniformly scaled and
//   translated so that the larger dimension of the cross-section (X or Z) produces texture
//   coordinates that range from 0.0 to 1.0", S and T along X and Z: s = (x - minX) / d,
//   t = (z - minZ) / d with d the larger side of the cap points' bounding box (0 when d is 0);
//   both caps alike, as the spec says (Coin flips T on the end cap and scales the axes
//   separately: not followed). Texture coordinates are per corner (formats/mesh_build.h): a
//   side corner and a cap corner at one position are split wherever their coordinates differ
//   (one vertex only where position, normal and coordinate all agree), and a closed
//   crossSection or spine gets seam vertices (s or t 0 and 1 at one position) while smoothing
//   still runs across the seam.
// - Fewer than 2 spine points or 2 crossSection points, or a non-finite point: no geometry.
// - Thread-safety: pure functions.
#pragma once

#include "formats/scene.h"

#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace facet::vrml {

struct ExtrusionFields {
    std::vector<glm::vec3> spine{{0, 0, 0}, {0, 1, 0}};
    std::vector<glm::vec2> crossSection{{1, 1}, {1, -1}, {-1, -1}, {-1, 1}, {1, 1}};
    std::vector<glm::vec2> scale{{1, 1}};
    std::vector<glm::vec4> orientation{{0, 0, 1, 0}}; // axis, angle (radians)
    bool beginCap = true;
    bool endCap = true;
    bool ccw = true;
    bool convex = true;
    float creaseAngleRadians = 0.0f;
};

// The SCP of each spine point as a matrix whose columns are X, Y, Z (see above).
std::vector<glm::mat3> extrusionFrames(std::span<const glm::vec3> spine);

// The extrusion as IndexedFaceSet data: points (spine point j, cross-section point k at
// j * crossSection.size() + k) and a coordIndex of polygons ended by -1: the side quads in
// spine-segment order, then the begin cap, then the end cap. Empty when there is no geometry.
// withTexCoords: texCoords holds one texture coordinate per coordIndex entry (the -1 ends get
// (0, 0)) as above; otherwise it is empty.
struct ExtrusionPolygons {
    std::vector<glm::vec3> points;
    std::vector<double> coordIndex;
    std::vector<glm::vec2> texCoords;
};
ExtrusionPolygons extrusionPolygons(const ExtrusionFields& fields, bool withTexCoords = false);

// The display mesh (empty when there is no geometry); textured: it carries the texture
// coordinates above (seams split vertices), else none.
Mesh extrusionMesh(const ExtrusionFields& fields, bool textured = false);

} // namespace facet::vrml
