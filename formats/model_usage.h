// formats/model_usage.h: how much of a model file the display uses, for `facet info`.
//
// Contract
// - measureModelUsage() re-reads the file's bytes on its own (it does not build a Scene) and
//   counts the bytes the display needs; everything else is "not needed". Precisely:
//   * VRML 1.0 / VRML97 (gzip: the inflated text, after a UTF-8 BOM): needed are the header
//     line and, for every node the readers draw from (formats/vrml/vrml1.cpp, vrml2.cpp: reached
//     through the scene graph the way they traverse it - the chosen Switch child, every LOD
//     level (the viewer chooses among them), Shapes with a drawable geometry, lights, Viewpoints,
//     the first NavigationInfo / Background / Fog), the text of each field value the reader
//     interprets, from its first to its last byte ([ ] included; the parser reports these ranges,
//     Value::begin/end in formats/vrml/vrml_parser.h). A node-valued field counts only the needed
//     values of the nodes in it. Overlaps (USE, PROTO copies) count once. Not needed: comments,
//     white space and names between values, node type and field names, braces, DEF/USE
//     names, ROUTE, PROTO interfaces, Scripts, sensors, interpolators, Text, WorldInfo, unknown
//     nodes and fields. Textures count (texture nodes, their transforms, and texCoord /
//     texCoordIndex of geometry a textured Shape draws); MovieTexture does not (not read). VRML
//     1.0 property nodes (Material, Coordinate3, Texture2, ...) in a drawn part of the graph
//     count whether or not a shape follows them.
//   * Binary STL: needed are the facet count (4 bytes) and the 48 bytes of normal and corners
//     of every facet; the attribute words (2 bytes each) only when colour is read from them,
//     and the 80-byte header only when it carries a Magics COLOR= or MATERIAL= that is used.
//   * ASCII STL: needed are the bytes of the numbers after "vertex" and "normal" (3 each).
// - textures: distinct texture nodes (ImageTexture, PixelTexture, MovieTexture, Texture2)
//   in the drawn part of a VRML graph, whether or not their images load (Scene::textureImages
//   holds what was decoded).
// - Errors: the LoadError the readers would throw.
// - Thread-safety: free function, no shared state.
#pragma once

#include "formats/model_file.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace facet {

struct ModelUsage {
    bool gzip = false;
    std::string header;              // VRML header line ("#VRML V2.0 utf8"), empty for STL
    std::uint64_t fileBytes = 0;     // as stored (compressed for gzip)
    std::uint64_t measuredBytes = 0; // the text measured: the file, or the inflated text
    std::uint64_t neededBytes = 0;   // of measuredBytes
    std::size_t textures = 0;
    std::uint64_t unneededBytes() const { return measuredBytes - neededBytes; }
};

// `scene` is what readModel() made of the same bytes: its format tells ASCII from binary STL,
// and STL attribute words and header count as needed only when it has per-vertex colours or a
// material.
ModelUsage measureModelUsage(std::span<const std::byte> data, const std::string& name,
                             const ModelOptions& options, const Scene& scene);

} // namespace facet
