// formats/vrml/vrml_extrusion.h: the VRML97 Extrusion node (ISO/IEC 14772-1 6.18) as polygons.
//
// Contract
// - Input: the node's fields already read (vrml2.cpp reads them, with the spec defaults when a
//   field is absent). No Node here: the geometry is a pure function, testable by value. Units
//   and axes are the file's (object coordinates).
// - Point (j, k) = spine[j] + SCP_j * orientation_j * (crossSection[k].x * scale_j.x, 0,
//   crossSection[k].y * scale_j.y), with the spine-aligned cross-section planes (SCP) of
//   6.18.1. Where the spec leaves a case open (coincident or collinear spine points, a closed
//   spine, a Z that flips at an inflection, scale / orientation lists of another length than
//   the spine: their last value), the rule chosen is written out in vrml_extrusion.cpp.
// - Faces: one quad (j,k) (j,k+1) (j+1,k+1) (j+1,k) per spine segment and cross-section
//   segment, outward for the default counter-clockwise crossSection; caps (beginCap at
//   spine[0] facing back, endCap facing forward) are the crossSection polygon, triangulated
//   like IndexedFaceSet faces (formats/vrml/vrml_build.h triangulateFaces; convex not
//   trusted). ccw FALSE turns every face. Normals: creaseAngle as for IndexedFaceSet
//   (positions welded, so a closed spine or crossSection smooths across its seam).
// - Texture coordinates (only when asked for): 6.18.1, sides by accumulated length along the
//   crossSection (s) and the spine (t), caps by the cap's bounding box, both caps alike;
//   per corner, so seams and side / cap edges split vertices (formats/mesh_build.h).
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
