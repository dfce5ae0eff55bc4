// formats/vrml/vrml.h: VRML 1.0, VRML97 (VRML 2.0) and Inventor 2.1 ascii (read as VRML 1.0).
//
// Contract
// - Reads the whole file (gzip-compressed data is inflated first, see formats/io/gzip.h) into a
//   Scene: one Mesh per geometry node (a geometry reached through USE, or a DEF'd Shape used
//   again, is one Mesh drawn by several Shapes), one Shape per drawn instance with its world
//   transform and material; lights, viewpoints, background, fog, headlight, lines and points
//   as formats/scene.h describes. Scene::format is "vrml1" or "vrml2".
// - Polygons are triangulated in their own plane (ear clipping; convex ones as a fan),
//   positions welded, normals from the file or from the crease angle (formats/mesh_build.h):
//   VRML97 creaseAngle default 0 (flat), VRML 1.0 ShapeHints default 0.5 rad.
// - Unknown nodes and fields, bad indices, missing USE names or Inline files, out-of-range
//   values (clamped): warnings "FILE:LINE:COL: warning: ..." in Scene::warnings, never fatal.
//   Syntax errors and limits: LoadError "FILE:LINE:COL: error: expected X, got Y".
// - Inline / WWWInline: relative urls resolved against the including file's directory; only
//   regular files no bigger than maxInlineBytes, at most maxInlineDepth deep, no cycles;
//   allowInline false skips them all (with a warning). Urls: formats/vrml/vrml_url.h (file: urls,
//   no network).
// - Textures (formats/vrml/vrml_texture.h): ImageTexture / PixelTexture / TextureTransform, VRML 1.0
//   Texture2 / Texture2Transform / TextureCoordinate2, into Scene::textures and
//   Scene::textureImages; texture files follow the Inline rules (relative to the file, regular
//   files of at most maxInlineBytes) and are decoded only when a drawn shape uses them;
//   allowTextureFiles false reads none (warning). Textured shapes' meshes carry texcoords: the
//   file's, or the spec's default mapping (bounding box for face sets, the grid for
//   ElevationGrid, each primitive's own), split at seams.
// - Thread-safety: free functions with no shared state.
#pragma once

#include "formats/scene.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace facet {

struct VrmlOptions {
    bool allowInline = true;
    int maxInlineDepth = 8;
    std::uint64_t maxInlineBytes = 256ull << 20;
    std::uint64_t maxInflatedBytes = 1ull << 30; // gzip output cap
    std::string baseDirectory;                   // for Inline urls; empty: the directory of `name`
    int maxNestingDepth = 200;                   // node / list nesting in the file
    std::size_t maxShapes = 2'000'000;           // drawn instances (USE chains can multiply them)
    int circleSegments = 32;       // Sphere/Cone/Cylinder tessellation around the axis
    bool allowTextureFiles = true; // ImageTexture urls, Texture2 filename
    std::uint64_t maxTexturePixels = 1ull << 26; // per image (decoded: 4 bytes per pixel)
};

// `name` is used in messages and, without options.baseDirectory, to resolve Inline urls.
Scene readVrml(std::span<const std::byte> data, const std::string& name,
               const VrmlOptions& options = {});
Scene readVrmlFile(const std::string& path, const VrmlOptions& options = {});

} // namespace facet
