// formats/vrml/vrml_build.h: what the VRML 1.0 and VRML97 readers share when they turn the parsed
// node tree (formats/vrml/vrml_parser.h) into a Scene: value access with defaults and clamping,
// material de-duplication, polygon triangulation, primitive tessellation, warnings, Inline.
//
// Contract
// - Private to the VRML reader (the .cpp files of formats/vrml/): callers use
//   formats/vrml/vrml.h. Builder holds the state of one read; matrices are object -> the
//   current view node's coordinates (world outside Billboard / LOD), see toWorld().
// - Bad values are warnings through Builder::warn ("FILE:LINE:COL: warning: ..."; after 200
//   in Scene::warnings one "more warnings not shown" ends the list), never errors.
// - Value accessors take the spec default when the field is absent or has too few numbers
//   (a short value is a warning). Clamped values warn once per field place.
// - triangulateFaces(): coordIndex polygons (ended by -1 or the end) -> triangles given as
//   corner numbers (positions in coordIndex), each with its face number. A face with an index
//   outside the coordinates is dropped (counted); faces with fewer than 3 corners are dropped
//   silently (VRML97 6.23: they are "undefined"). Convex polygons become a fan; others are ear
//   clipped in their plane (Newell normal), so concave outlines come out right.
// - Thread-safety: one Builder per read.
#pragma once

#include "formats/mesh_build.h"
#include "formats/scene.h"
#include "formats/vrml/vrml.h"
#include "formats/vrml/vrml_parser.h"
#include "formats/vrml/vrml_texture.h"

#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace facet::vrml {

struct Builder {
    Scene& scene;
    std::string name; // the file being read (changes inside Inline)
    const VrmlOptions& options;
    std::vector<std::string> inlineStack; // canonical paths of the files being read
    std::size_t shapesLeft = 0;
    bool shapeLimitWarned = false;
    std::map<std::vector<float>, std::uint32_t> materialIndex; // de-duplication
    // Billboard / LOD being read (formats/scene_view.h): the innermost view node, its level
    // being read, and its coordinates -> world. Inside one, the readers' matrices are relative
    // to that node; toWorld() gives world coordinates (lights, viewpoints, Shape::transform).
    std::optional<std::uint32_t> viewNode;
    std::uint32_t viewLevel = 0;
    glm::mat4 viewWorld{1.0f};
    // The scoped lights (Scene::lights indices, ascending) lighting what is read now: VRML97
    // DirectionalLights of the enclosing groups, VRML 1.0 lights of the traversal state at an
    // Inline. Shapes copy it into Shape::scopedLights.
    std::vector<std::uint32_t> scopedLights;
    TextureCache textures; // decoded images and textures, shared across Inline files

    void warn(std::uint32_t line, std::uint32_t column, const std::string& message);
    void warn(const Node& node, const std::string& message) {
        warn(node.line, node.column, message);
    }
    std::uint32_t addMaterial(const SceneMaterial& material);
    // Appends mesh to Scene::meshes and returns its index; nullopt (nothing added) when it has
    // no triangles.
    std::optional<std::uint32_t> addMesh(Mesh mesh);
    // false when the instance limit is reached (warned once).
    bool takeShape(const Node& at);
    glm::mat4 toWorld(const glm::mat4& m) const { return viewNode ? viewWorld * m : m; }
    // A shape at matrix m (relative to the current view node): transform, view node, lights.
    void placeShape(Shape& shape, const glm::mat4& m, const std::vector<std::uint32_t>& lights);
    // Starts view node `node` at matrix m (relative to the current one): appends it, returns
    // its index; enterView() makes it current for its level `level` (matrices then relative
    // to it); leaveView() restores what enterView() saved.
    std::uint32_t addViewNode(SceneViewNode node, const glm::mat4& m);
    struct ViewSaved {
        std::optional<std::uint32_t> node;
        std::uint32_t level;
        glm::mat4 world;
    };
    ViewSaved enterView(std::uint32_t node, std::uint32_t level);
    void leaveView(const ViewSaved& saved);
};

// --- values ---------------------------------------------------------------------------------
float getFloat(Builder& b, const Node& node, const char* field, float fallback);
// Clamped into [lo, hi] with a warning "FIELD VALUE out of range [lo, hi]: clamped".
float getClamped(Builder& b, const Node& node, const char* field, float fallback, float lo,
                 float hi);
glm::vec3 getVec3(Builder& b, const Node& node, const char* field, glm::vec3 fallback);
glm::vec3 getColor(Builder& b, const Node& node, const char* field, glm::vec3 fallback);
glm::vec4 getRotation(Builder& b, const Node& node, const char* field, glm::vec4 fallback);
bool getBool(Builder& b, const Node& node, const char* field, bool fallback);
std::string getWord(const Node& node, const char* field, const std::string& fallback);
int getInt(const Node& node, const char* field, int fallback);
const Node* getNode(const Node& node, const char* field); // first node of an SF/MFNode field
std::vector<NodePtr> getNodes(const Node& node, const char* field);
// MFVec3f / MFVec2f: a count that is not a multiple of 3 / 2 is warned and the incomplete last
// vector ignored. getVec2List (texture coordinates) makes non-finite values 0.
std::vector<glm::vec3> getVec3List(Builder& b, const Node& node, const char* field);
std::vector<glm::vec2> getVec2List(Builder& b, const Node& node, const char* field);
std::span<const double> getNumbers(const Node& node, const char* field);

// --- math -----------------------------------------------------------------------------------
glm::mat4 rotationMatrix(glm::vec4 axisAngle); // identity for a zero axis
glm::vec3 transformPoint(const glm::mat4& m, glm::vec3 p);
glm::vec3 transformDirection(const glm::mat4& m, glm::vec3 d); // normalised
glm::u8vec4 toColor8(glm::vec3 c, float alpha = 1.0f);

// --- geometry -------------------------------------------------------------------------------
struct Triangulation {
    std::vector<std::uint32_t> corners; // 3 per triangle: positions in coordIndex
    std::vector<std::uint32_t> faces;   // one per triangle: the face number
    std::size_t faceCount = 0;          // faces in coordIndex (including dropped ones)
    std::size_t badFaces = 0;           // dropped: index out of range or non-finite point
};
Triangulation triangulateFaces(std::span<const glm::vec3> points,
                               std::span<const double> coordIndex, bool ccw, bool convexHint);

// When tri dropped faces: the warning at faceSet's coordIndex, "N of M face(s) have a
// coordIndex outside the P coordinates[ (coordinateNode)] or a non-finite point: dropped".
void warnDroppedFaces(Builder& b, const Node& faceSet, const Triangulation& tri,
                      std::size_t pointCount, const char* coordinateNode = nullptr);

// list[i] as an index into something: -1 when i is past the end or the value lies outside
// [0, 2^32) (a fraction is cut off).
long long indexAt(std::span<const double> list, std::size_t i);

// Mesh::polygonEdges of `mesh`, built from `tri` (one triangle of the mesh per triangle of
// `tri`, in order): clear bits for the diagonals; left empty when there are none.
void markPolygonEdges(const Triangulation& tri, Mesh& mesh);

// An IndexedFaceSet's display mesh (Mesh::polygonEdges marked): welds the coordinates its triangles
// use (coordIndex at each corner of `tri`) and builds it with the per-corner normals, colours and
// texture coordinates (each empty or one per corner of `tri`).
Mesh faceSetMesh(std::span<const glm::vec3> points, std::span<const double> coordIndex,
                 const Triangulation& tri, std::span<const glm::vec3> cornerNormals,
                 std::span<const glm::u8vec4> cornerColors, float creaseAngleDegrees,
                 std::span<const glm::vec2> cornerTexCoords = {});

// Triangles with explicit per-corner normals -> display mesh (positions welded). The
// primitives fill texCoords as their VRML97 nodes define the mapping (6.7 Box, 6.11 Cone,
// 6.14 Cylinder, 6.43 Sphere; VRML 1.0 Cube, Cone, Cylinder, Sphere map the same way): the
// side of a round primitive starts at s = 0 at the back (-Z) and runs counterclockwise seen
// from above, the seam's vertices are doubled (s = 0 and s = 1); caps are the circle cut out
// of the unit square. With an odd segment count no rim vertex lies on the seam: the segment
// across it runs past s = 1 (right for repeatS, the edge texel for a clamped texture).
struct TriangleSoup {
    std::vector<glm::vec3> positions; // 3 per triangle
    std::vector<glm::vec3> normals;   // 3 per triangle
    std::vector<glm::vec2> texCoords; // empty, or 3 per triangle
};
// withTexCoords: the mesh carries soup.texCoords (seams split vertices); else none.
Mesh soupToMesh(const TriangleSoup& soup, bool withTexCoords = false);

TriangleSoup boxSoup(glm::vec3 size);
// boxSoup(size) as a Mesh whose six faces are the file's polygons (VRML97 6.7 Box, VRML 1.0
// Cube): Mesh::polygonEdges keeps each face's diagonal out of a wireframe.
Mesh boxMesh(glm::vec3 size, bool withTexCoords);
TriangleSoup sphereSoup(float radius, int segments);
TriangleSoup coneSoup(float bottomRadius, float height, bool side, bool bottom, int segments);
TriangleSoup cylinderSoup(float radius, float height, bool side, bool top, bool bottom,
                          int segments);

// --- readers (vrml1.cpp, vrml2.cpp) and Inline (vrml.cpp) -------------------------------------
void buildVrml1(Builder& b, const std::vector<NodePtr>& roots, const glm::mat4& matrix);
void buildVrml2(Builder& b, const std::vector<NodePtr>& roots, const glm::mat4& matrix);
// The directory relative urls of the file being read are resolved against.
std::string urlBaseDirectory(const Builder& b);
// Reads `url` relative to the current file and adds its content under `matrix`.
void addInline(Builder& b, const std::vector<std::string>& urls, const glm::mat4& matrix,
               const Node& at);

} // namespace facet::vrml
