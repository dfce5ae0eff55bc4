// frontends/viewer/texture_mapping.h: how a ModelTexture (frontends/viewer/model_texture.h) is
// wrapped around a scene: the mapping formulas, and their GL state and texture coordinates
// prepared once per scene and reused by every frame.
//
// Contract: the formulas. Coordinates are world ("model") coordinates, Shape::transform
// applied (for an STL the file's own), over B = the scene's viewer-independent bounding box
// (formats/scene.h sceneBounds) with min m, extent e = max - m and centre c; K = repeat. A
// coordinate whose axis has e = 0 is 0. Results are s, t before GL_REPEAT.
// - planar-xy: s = K (x - m_x) / e_x, t = K (y - m_y) / e_y; planar-xz: x and z; planar-yz:
//   y and z. Drawn as GL's OBJECT_LINEAR texgen (2.11.4) of s and t with the world planes
//   (K / e_a, 0 in the other two, -(K / e_a) m_a) taken to each shape's object coordinates as
//   p_object = p_world * Shape::transform (g = p . x is then the same function of the point).
//   Default mapping: the two longest box axes (ties: x before y before z), s on the first.
// - box: per triangle, n = (p1 - p0) x (p2 - p0) in world coordinates picks the axis plane most
//   perpendicular to it: |n_x| >= |n_y|, |n_z|: planar-yz; else |n_y| >= |n_z|: planar-xz; else
//   planar-xy; its formula gives the three corners' (s, t). Every triangle has its own three
//   vertices, so the texture is continuous within a region of one plane and has a seam where
//   neighbouring facets pick different planes; facets facing -x, +y or -z see the image
//   mirrored (the planar formulas, unchanged).
// - cylinder and sphere use the up axis U (frontends/viewer/camera.h) and the frame (u, v, h)
//   with u x v = h = U: +Z (x, y, z), -Z (y, x, -z), +Y (z, x, y), -Y (x, z, -y), +X (y, z, x),
//   -X (z, y, -x); d = p - c in that frame. theta = atan2(d_v, d_u) in [0, 2 pi): the angle
//   counter-clockwise about U from +u, so s grows to the right seen from outside.
//   cylinder: s = K theta / (2 pi), t = K (h - h_min) / e_h (the box's extent along U).
//   sphere: s = K theta / (2 pi), t = K (phi / pi + 1/2), phi = atan2(d_h, sqrt(d_u^2 + d_v^2))
//   the latitude (t = 0 at the bottom pole, K at the top).
//   Seam: every triangle has its own vertices; when its corners' theta / (2 pi) differ by more
//   than 1/2 the ones below 1/2 get + 1 before K scales them (the triangle spans the seam the
//   short way, and GL_REPEAT shows the image continuous across it). A corner on the axis
//   (d_u = d_v = 0) takes the mean of the other corners' unwrapped values (0 if all are on it).
// - Arithmetic of generated coordinates in double, rounded once to float; atan2 is
//   atan2Deterministic() (IEEE operations only), so the pictures never depend on the CPU's libm.
//
// Contract: the resources.
// - A shape whose mesh has texture coordinates (a textured VRML shape: the file's, or VRML's
//   default mapping) keeps them and its TextureTransform; every other shape gets the mapping.
//   The image replaces the file's textures on every shape; GL_MODULATE with the shape's colour
//   (lit: the lit colour; the file's materials and colours as without a texture), mipmaps as
//   glGenerateMipmap (raster/texture.h buildMipmaps), LINEAR_MIPMAP_LINEAR, LINEAR, REPEAT.
//   Lines and points are not textured.
// - prepareModelTexture() builds a ModelTextureResources for (scene, bounds, texture, up):
//   reads the image (formats/texture_file.h, VRML ImageTexture's limits: a regular file of at
//   most 256 MiB, at most 2^26 pixels checked from its header before decoding), the planes of
//   planar shapes, and for box / cylinder / sphere one generated Mesh per shape (3 vertices per
//   triangle). It does nothing when they were prepared for the same arguments, and clears them
//   for an empty image. Throws what readTextureImageFile() throws (the message names the
//   image); the resources are then cleared. Each preparation that reads an image gets a new
//   `generation` (1, 2, ... per ModelTextureResources), so that copies made from it
//   (frontends/viewer/luma_colors.h) can tell that it changed.
// - applyModelTexture() sets the texture unit, texgen and texture matrix of shape `i`'s draw
//   and points `arrays` / `indices` at its generated mesh where it has one. No allocation.
// - Thread-safety: pure functions; a ModelTextureResources is read-only while frames draw.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/model_texture.h"
#include "raster/renderer.h"
#include "raster/state.h"
#include "raster/texture.h"

#include <array>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace facet {

// atan2(y, x) in [-pi, pi] from IEEE operations only (|error| < 1e-15); atan2(0, 0) = 0.
double atan2Deterministic(double y, double x);

// The s and t axes (0 x, 1 y, 2 z) of a planar mapping.
std::array<int, 2> planarAxes(TextureMapping planar);
TextureMapping defaultPlanarMapping(const Bounds& bounds);
// The world planes of s and t for OBJECT_LINEAR texgen (see above).
std::array<glm::vec4, 2> planarTexGenPlanes(const Bounds& bounds, TextureMapping planar,
                                            float repeat);
// planar-yz, planar-xz or planar-xy for a box-mapped triangle of normal `n` (see above).
TextureMapping boxPlane(glm::dvec3 n);

// One triangle's generated coordinates for box, cylinder or sphere; `corners` in world
// coordinates.
std::array<glm::vec2, 3> generatedTexCoords(TextureMapping mapping, const Bounds& bounds, UpAxis up,
                                            float repeat, const std::array<glm::dvec3, 3>& corners);

struct ShapeTextureMapping {
    enum class Kind : std::uint8_t { None, OwnCoords, TexGen, Generated };
    Kind kind = Kind::None;
    std::array<glm::vec4, 2> objectPlanes{}; // TexGen: s and t planes in object coordinates
    std::uint32_t generated = 0;             // Generated: index into generatedMeshes
};

struct ModelTextureResources {
    // What they were prepared for; image empty: nothing prepared.
    ModelTexture prepared;
    UpAxis preparedUp = UpAxis::PosY;
    TextureMapping mapping = TextureMapping::PlanarXY; // resolved
    Texture texture;                                   // mipmapped
    std::vector<ShapeTextureMapping> shapes;           // one per Scene::shapes entry
    std::vector<Mesh> generatedMeshes;
    std::uint64_t generation = 0; // of the image and meshes above; 0: nothing prepared yet
};

void prepareModelTexture(ModelTextureResources& resources, const Scene& scene, const Bounds& bounds,
                         const ModelTexture& texture, UpAxis up);

inline bool modelTextureActive(const ModelTextureResources& resources) {
    return !resources.prepared.image.empty();
}

void applyModelTexture(const ModelTextureResources& resources, const Scene& scene, std::size_t i,
                       PipelineState& state, VertexArrays& arrays,
                       std::span<const std::uint32_t>& indices);

} // namespace facet
