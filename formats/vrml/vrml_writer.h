// formats/vrml/vrml_writer.h: a Scene as a compact VRML97 (VRML 2.0 utf8) file with only what the
// display needs.
//
// Contract
// - Output, in this order: NavigationInfo { headlight } when the scene says, Background
//   { skyColor } and Fog when it has them, its Viewpoints (position, orientation axis-angle,
//   fieldOfView, description), lights (world coordinates; at the top level, so they light the
//   whole file, except scoped DirectionalLights, SceneLight::global false: those are written
//   into a Group { children [ lights, shapes ] } around each run of consecutive shapes that
//   list the same ones, so they light only those (VRML97 6.16); scoped Point/SpotLights, from
//   VRML 1.0, cannot be scoped in VRML97 and light everything), then one Shape per scene shape
//   drawn without a viewer (formats/scene_view.h: LODs at their first level, Billboards unrotated)
//   and one per SceneLines.
// - Geometry: IndexedFaceSet with coord, normal and (when the mesh has them) per-vertex colour,
//   coordIndex 3 per triangle; normalIndex/colorIndex are left out (they default to
//   coordIndex, VRML97 6.23). solid follows Shape::solid; creaseAngle is not written (the
//   normals are). A mesh drawn by one shape, or by a shape whose transform is not a similarity
//   (rotation, uniform positive scale, translation), is written with the transform applied
//   (Transform-free). A mesh drawn by several shapes with similarity transforms is written
//   once (DEF M<index>) and reused (USE) inside a Transform per further shape, so instancing
//   survives a round trip.
// - Materials: Appearance { Material } with diffuseColor, ambientIntensity (the file's
//   SceneMaterial::ambientIntensity when it had one, which the texture rules use, else
//   ambient/diffuse), specularColor, emissiveColor, shininess (GL exponent / 128),
//   transparency (1 - alpha); each Material DEF'd once per emissive colour (Mat<index>, then
//   Mat<index>_<n>), then USE'd. A material with lit false becomes an Appearance without
//   Material (VRML97 4.14.2: unlit); a shape without material gets GL's default material.
// - The look is kept (a VRML97 reader draws what the source's reader draws): a source drawn
//   with a GL global ambient (formats/scene_lighting.h sceneGlobalAmbient() g > 0: STL, VRML
//   1.0), which VRML97 has not (4.14.4), gets an ambient-only top-level DirectionalLight
//   (white, intensity 0, ambientIntensity g) after its global lights, when it has shapes. Its
//   materials' ambientIntensity is then the largest (<= 1) with ambientIntensity * diffuse <=
//   ambient in every channel, and the rest g * (ambient - ambientIntensity * diffuse) is added
//   to emissiveColor (clamped to 1; GL sums emission and ambient, 2.14.1), except for meshes
//   with per-vertex colours (colour material: the colour is the ambient colour on both sides).
//   Lines and points get emissiveColor = unlitLineColor() (VRML 1.0: the diffuse colour where
//   the emissive one is black). Exact but for a VRML 1.0 RGB(A) texture on a non-white
//   diffuse colour (below).
// - Textures (a shape whose Shape::texture names a texture with a non-empty image, drawing a
//   mesh with texcoords): the IndexedFaceSet gets texCoord TextureCoordinate (6.48), one point
//   per vertex; texCoordIndex is left out (it defaults to coordIndex, 6.23). The Appearance
//   gets the texture, one node per Scene::textures entry, DEF T<index> where first written and
//   USE'd by every further shape drawing it:
//   * ImageTexture (6.22) when the image was read from a file (TextureImage::fromFile) and
//     VrmlWriteOptions::embedTextures is false: url is that file relative to
//     VrmlWriteOptions::directory (symlinks resolved on both sides, as the reader's OS will
//     resolve them), or its absolute path when no relative path leads there (another Windows
//     drive). A path with '#', '%' or a leading "name:" is written as a "file:" url with %XX
//     escapes (formats/vrml/vrml_url.h); one with a backslash (POSIX names only) cannot be written
//     as a url and the texture is embedded instead. Reading the file back decodes the same
//     file: the same pixels and component count.
//   * PixelTexture (6.33) otherwise (PixelTexture / Texture2 image sources, or embedTextures):
//     SFImage with the source's component count (1 intensity, 2 intensity + alpha, 3 RGB,
//     4 RGBA; a count outside 1..4 is written as 4), rows bottom first, one row per line, each
//     pixel in hex. PixelTexture holds its own wraps, so an image used by two textures with
//     different wraps is written twice (and read back as two images).
//   repeatS / repeatT are written when FALSE.
// - Shape::textureTransform acts on (s, t, 0, 1) (GL texture matrix, 2.10.2). VRML97
//   TextureTransform (6.49) expresses the affine maps whose linear part is a scale times a
//   rotation: those are written as the fields formats/vrml/vrml_texture_transform.h fits (reading
//   them back gives the same matrix, bit for bit, for every transform a VRML reader makes);
//   the identity writes no node. Any other matrix (a shear, a non-uniform scale after a
//   rotation as VRML 1.0 Texture2Transforms make them, a projective q') is baked into the
//   shape's written texture coordinates: (s'/q', t'/q') per vertex (exact at the vertices; a
//   projective map would interpolate differently between them); the shape's mesh is then
//   written for it alone (no instancing) and without a TextureTransform.
// - Appearances are DEF'd once per (material, texture, written TextureTransform) and USE'd:
//   A<material> for an untextured one, AT<n> for a textured one; a textured shape without a
//   material gets GL's default material, an unlit material (lit false) no Material (4.14.2).
// - VRML 1.0 sources: Inventor modulates every texture with the material colour, VRML97 lets
//   an RGB(A) texture replace the diffuse colour (4.14.5): after conversion the VRML97 rule
//   applies (the same picture when the material's diffuse colour is white, its ambient colour
//   grey and the mesh has no per-vertex colours).
// - Numbers "%.9g" (floats round-trip exactly); colours "%.6g". Per-vertex colour alpha is
//   lost (VRML Color is RGB).
// - writeVrmlFile() writes through formats/io/atomic_file.h, with urls relative to the directory
//   of `path`; errors throw std::runtime_error naming the file.
// - Thread-safety: free functions, the Scene is only read.
#pragma once

#include "formats/scene.h"

#include <string>

namespace facet {

struct VrmlWriteOptions {
    // The directory the text will be stored in: ImageTexture urls are relative to it. Empty:
    // the current directory.
    std::string directory;
    // true: every texture as a PixelTexture with its decoded pixels: the file stands alone.
    bool embedTextures = false;
};

std::string encodeVrml2(const Scene& scene, const VrmlWriteOptions& options = {});

void writeVrmlFile(const std::string& path, const Scene& scene, bool embedTextures = false);

} // namespace facet
