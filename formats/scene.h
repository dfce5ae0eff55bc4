// formats/scene.h: the in-memory model every reader produces and every front end draws.
//
// Contract
// - Only what display needs: indexed triangle meshes with per-vertex positions, normals,
//   colours and texture coordinates; the shapes that place them (a mesh may be drawn by several
//   shapes: instancing); materials in GL terms; decoded texture images. Units are the file's;
//   axes are the file's (right-handed).
// - A Mesh is "display-ready": normals has one entry per position (computed by the reader
//   where the file had none), colors and texcoords are empty or one entry per position, and
//   indices holds 3 entries per triangle, each < positions.size(). Validated by checkMesh().
// - Textures: texcoords are (s, t) as the file gives them (t = 0 at the bottom row of the
//   image); a Shape draws them through its textureTransform (the GL texture matrix, 2.10.2)
//   with Scene::textures[*texture]; a shape with a texture always draws a mesh with texcoords
//   (finite ones). Images are decoded once per distinct file and shared by the textures using them.
// - Plain values: a Scene owns all its data (no pointers into the file read); copying or
//   moving it is safe, and distinct Scenes may be used from distinct threads. Indices between
//   its parts (Shape::mesh, ::material, ::texture, ...) are positions in its vectors.
// - Errors: checkMesh() throws std::logic_error for a Mesh that breaks the rules above.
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
    std::vector<glm::vec3> normals;     // unit length, one per position
    std::vector<glm::u8vec4> colors;    // empty, or one RGBA8 per position (e.g. STL facet colours)
    std::vector<glm::vec2> texcoords;   // empty, or one (s, t) per position
    std::vector<std::uint32_t> indices; // triangles, counter-clockwise = front
    // Empty: every triangle edge is an edge of the model (STL facets, tessellated primitives).
    // Else one per triangle: bit k set when the edge from its corner k to corner k + 1 (mod 3)
    // is an edge of the file's polygon, clear for a diagonal the triangulation added (what GL's
    // edge flags carry, 2.6.2, so that a wireframe shows the polygons).
    std::vector<std::uint8_t> polygonEdges;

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
    // VRML97 Material.ambientIntensity (ambient = ambientIntensity * diffuse): kept so that a
    // texture replacing the diffuse colour (ISO/IEC 14772-1 4.14.5) keeps the ambient term.
    std::optional<float> ambientIntensity;
    // false: draw without lighting, colour = diffuse (VRML97 Appearance without a Material,
    // ISO/IEC 14772-1 4.14.2: "lighting is off", unlit white or the Color node's colours).
    bool lit = true;
};

// One drawn instance of a mesh.
struct Shape {
    std::uint32_t mesh = 0;
    std::optional<std::uint32_t>
        material;              // index into Scene::materials; none: the viewer's default
    glm::mat4 transform{1.0f}; // object -> model (world) coordinates
    // true: the file says the surface is closed and seen only from the front (VRML97
    // IndexedFaceSet solid TRUE, VRML 1.0 ShapeHints SOLID + known ordering): back faces may be
    // culled. false: both sides are visible (two-sided). STL leaves it false.
    bool solid = false;
    // Inside a Billboard or LOD (VRML97 6.6, 6.26; VRML 1.0 LOD): the innermost one
    // (Scene::viewNodes), which of its levels holds the shape (LOD), and object -> that node's
    // coordinates. `transform` is then the viewer-independent placement: every Billboard
    // unrotated (formats/scene_view.h resolves them for a viewer).
    std::optional<std::uint32_t> viewNode;
    std::uint32_t viewLevel = 0;
    glm::mat4 nodeTransform{1.0f};
    // Scoped lights (SceneLight::global false) that light this shape, as Scene::lights
    // indices in ascending order: VRML97 DirectionalLights of its enclosing groups (6.16),
    // VRML 1.0 lights before it in its separators (traversal state).
    std::vector<std::uint32_t> scopedLights;
    std::optional<std::uint32_t> texture; // index into Scene::textures; none: untextured
    // Applied to (s, t, 0, 1) before sampling (VRML97 6.49 TextureTransform, VRML 1.0
    // Texture2Transform; formats/vrml/vrml_texture.h).
    glm::mat4 textureTransform{1.0f};
};

// A decoded texture image. Rows bottom-up: row 0 is t = 0, as glTexImage2D takes them (3.8.1)
// and as VRML's SFImage lists them; image files (top row first) are flipped when read.
struct TextureImage {
    std::string source; // the file as opened, or "PixelTexture" / "Texture2 image" (FILE:LINE)
    // true: `source` is the image file read (ImageTexture url, Texture2 filename); false: the
    // pixels were written in the model file itself (PixelTexture, Texture2 image).
    bool fromFile = false;
    int width = 0, height = 0;
    // What the source holds, which selects the VRML97 lighting rule (ISO/IEC 14772-1 4.14,
    // table 4.5): 1 intensity, 2 intensity + alpha, 3 RGB, 4 RGBA.
    int components = 0;
    std::vector<std::uint8_t> rgba; // width * height * 4: R G B A (intensity: R = G = B = I)
};

// A texture as a shape uses it: an image and its wrap modes (GL_REPEAT or GL_CLAMP, 3.8.7).
struct SceneTexture {
    std::uint32_t image = 0; // index into Scene::textureImages
    bool repeatS = true;
    bool repeatT = true;
};

// A grouping node whose effect depends on the viewer: VRML97 Billboard (6.6), LOD (6.26),
// VRML 1.0 LOD. Stored in traversal (pre-)order: a parent comes before its children.
struct SceneViewNode {
    enum class Kind { Billboard, Lod };
    Kind kind = Kind::Billboard;
    std::optional<std::uint32_t> parent; // enclosing view node; none: the world
    std::uint32_t parentLevel = 0;       // the parent LOD's level that holds this node
    glm::mat4 transform{1.0f};           // this node's coordinates -> the parent's (or world)
    glm::vec3 axisOfRotation{0, 1, 0};   // Billboard, its coordinates; 0 0 0: screen-aligned
    glm::vec3 center{0};                 // LOD, its coordinates
    std::vector<float> range;            // LOD: level i for range[i-1] <= distance < range[i]
    std::uint32_t levels = 0;            // LOD: number of levels
};

// A light source from the file, in world coordinates (VRML97 6.16 DirectionalLight,
// 6.37 PointLight, 6.45 SpotLight; VRML 1.0 DirectionalLight/PointLight/SpotLight).
struct SceneLight {
    enum class Kind { Directional, Point, Spot };
    Kind kind = Kind::Directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;         // 0..1
    float ambientIntensity = 0.0f;  // 0..1
    glm::vec3 position{0.0f};       // Point, Spot (world)
    glm::vec3 direction{0, 0, -1};  // Directional, Spot (world, unit)
    glm::vec3 attenuation{1, 0, 0}; // constant, linear, quadratic (Point, Spot)
    float radius = 100.0f;          // Point, Spot: reach in world units (VRML97; 0 = unbounded)
    float beamWidth = 1.570796f;    // Spot, radians
    float cutOffAngle = 0.785398f;  // Spot, radians
    bool on = true;
    // false: lights only the shapes that list it in Shape::scopedLights (VRML97
    // DirectionalLight: its group, 6.16; VRML 1.0 lights: what follows in their separator).
    bool global = true;
};

// A camera from the file (VRML97 6.53 Viewpoint, VRML 1.0 PerspectiveCamera).
struct SceneViewpoint {
    std::string description;
    glm::mat4 cameraToWorld{1.0f}; // camera at the origin looking down -Z, +Y up, into world
    float fieldOfView = 0.785398f; // radians (VRML97: the smaller of the two view angles)
};

// Linear fog (VRML97 6.19 Fog): fogType "LINEAR" or "EXPONENTIAL", visibilityRange in
// world units (0: no fog).
struct SceneFog {
    glm::vec3 color{1.0f};
    bool exponential = false;
    float visibilityRange = 0.0f;
};

// Lines and points the file draws (VRML IndexedLineSet, PointSet); frontends/viewer/scene_draw.h
// draws them unlit.
struct SceneLines {
    std::vector<glm::vec3> positions;   // object coordinates
    std::vector<glm::u8vec4> colors;    // empty, or one per position
    std::vector<std::uint32_t> indices; // 2 per segment (lines); empty for points
    glm::mat4 transform{1.0f};
    std::optional<std::uint32_t> material;
    bool points = false;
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
    std::string format; // "stl-ascii", "stl-binary", later "vrml1", "vrml2"
    std::vector<Mesh> meshes;
    std::vector<SceneMaterial> materials;
    std::vector<Shape> shapes;
    std::vector<std::string> warnings; // non-fatal problems, already formatted with file and place
    // What VRML files carry besides shapes (empty for STL).
    std::vector<SceneLight> lights;
    std::vector<SceneViewpoint> viewpoints; // in file order; the first is the initial one
    std::vector<SceneLines> lines;          // IndexedLineSet / PointSet geometry
    std::optional<glm::vec3> background;    // VRML97 Background.skyColor[0]
    std::optional<SceneFog> fog;
    std::optional<bool> headlight;        // VRML97 NavigationInfo.headlight; none: not said
    std::optional<float> avatarHeight;    // VRML97 NavigationInfo.avatarSize[1] (eye height)
    std::vector<SceneViewNode> viewNodes; // Billboards and LODs (see Shape::viewNode)
    std::vector<SceneTexture> textures;
    std::vector<TextureImage> textureImages;

    // Over the shapes drawn without a viewer (every LOD at its first level; instances count
    // once per use).
    std::size_t triangleCount() const;
};

// Bounding box of all shapes and lines/points in world coordinates, independent of the viewer:
// every LOD level, and a shape inside a Billboard by the sphere it sweeps as the Billboard turns
// (formats/scene_view.h viewIndependentBounds).
Bounds sceneBounds(const Scene& scene);

// Throws std::logic_error when a Mesh breaks the contract above (for tests and readers).
void checkMesh(const Mesh& mesh);

} // namespace facet
