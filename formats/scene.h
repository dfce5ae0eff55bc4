// formats/scene.h: the in-memory model every reader produces and every front end draws.
//
// Contract
// - Only what display needs: indexed triangle meshes with per-vertex positions, normals,
//   colours; the shapes that place them (a mesh may be drawn by several shapes: instancing);
//   materials in GL terms. Units are the file's; axes are the file's (right-handed).
// - A Mesh is "display-ready": normals has one entry per position (computed by the reader
//   where the file had none), colors is empty or one entry per position, and indices holds
//   3 entries per triangle, each < positions.size(). Validated by checkMesh().
// - No rasterizer types here: formats/ does not depend on raster/.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace facet {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;   // unit length, one per position
    std::vector<glm::u8vec4> colors;  // empty, or one RGBA8 per position (e.g. STL facet colours)
    std::vector<std::uint32_t> indices; // triangles, counter-clockwise = front

    std::size_t triangleCount() const { return indices.size() / 3; }
};

// A material as the file describes it, in GL fixed-function terms (colours 0..1).
struct SceneMaterial {
    std::string name;
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1};
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1};
    glm::vec4 specular{0, 0, 0, 1};
    glm::vec4 emission{0, 0, 0, 1};
    float shininess = 0; // GL exponent 0..128
};

// One drawn instance of a mesh.
struct Shape {
    std::uint32_t mesh = 0;
    std::optional<std::uint32_t> material; // index into Scene::materials; none: the viewer's default
    glm::mat4 transform{1.0f};            // object -> model (world) coordinates
};

struct Bounds {
    glm::vec3 min{0};
    glm::vec3 max{0};
    bool empty = true;
    void extend(glm::vec3 p);
    void extend(const Bounds& b);
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 size() const { return max - min; }
};

struct Scene {
    std::string format;     // "stl-ascii", "stl-binary", later "vrml1", "vrml2"
    std::vector<Mesh> meshes;
    std::vector<SceneMaterial> materials;
    std::vector<Shape> shapes;
    std::vector<std::string> warnings; // non-fatal problems, already formatted with file and place

    std::size_t triangleCount() const; // over shapes (instances count once per use)
};

// Bounding box of all shapes in world coordinates.
Bounds sceneBounds(const Scene& scene);

// Throws std::logic_error when a Mesh breaks the contract above (for tests and readers).
void checkMesh(const Mesh& mesh);

} // namespace facet
