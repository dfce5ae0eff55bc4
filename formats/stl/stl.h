// formats/stl/stl.h: ASCII and binary STL.
//
// Contract
// - The kind is told by content, never by the first word alone: SolidWorks writes binary files
//   whose header starts with "solid". ASCII needs "solid" at the start (after an optional UTF-8
//   BOM and whitespace) and text after it (no NUL bytes, "facet"/"endsolid" next or a size
//   that is not 84 + 50 * count); everything else is binary, with a count that must fit the
//   size (extra bytes after the last facet: a warning). See readStl() in stl.cpp.
// - ASCII: keywords in any case, any whitespace (tabs, CRLF, lone CR), several solids, empty
//   solids, no final newline; numbers through fast_float. Positions in the messages are
//   1-based line and byte column (a BOM counts as 3 bytes of line 1).
// - Vertices are welded by exact position (formats/mesh_build.h), normals are the file's where
//   they agree with the vertex order, else recomputed; vertex normals are smoothed across edges
//   whose face normals differ by less than creaseAngleDegrees (0: flat facets); vertices are
//   split where normal or colour differ.
// - Binary colour (attribute word; layouts and sources in stl.cpp): Auto picks Magics when the
//   header holds "COLOR=", else VisCAM when any facet has bit 15 set, else none. Facets without
//   their own colour get the part colour (Magics COLOR=/MATERIAL=) or, when there is none,
//   (204, 204, 204, 255), GL's default diffuse. Mesh::colors is empty when no facet has colour.
//   A Magics MATERIAL= also becomes Scene::materials[0], used by the shape.
// - readStlFacets(): the facets as the file stores them, for checking the file (formats/check/)
//   rather than drawing it: corners welded exactly (formats/position_welder.h), in file order,
//   and each facet's own normal; no display mesh, no smoothing, colours not decoded. Same
//   detection, errors and warnings as readStl().
// - NaN/infinite vertex coordinates are errors; a NaN/infinite facet normal is only a warning
//   (the normal is recomputed). Warnings go to Scene::warnings, formatted like LoadError.
// - Errors throw LoadError naming the file and the line (ASCII) or byte offset (binary).
// - Thread-safety: free functions with no shared state.
#pragma once

#include "formats/scene.h"

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

namespace facet {

// Per-facet colour in the binary attribute bytes.
enum class StlColorMode {
    Auto,   // Magics when the header has "COLOR=", else VisCAM when any facet has bit 15 set
    VisCam, // VisCAM/SolidView: bit 15 set = own colour; red bits 10-14, green 5-9, blue 0-4
    Magics, // Materialise Magics: bit 15 CLEAR = own colour; red bits 0-4, green 5-9, blue 10-14
    Off,
};

struct StlOptions {
    StlColorMode colorMode = StlColorMode::Auto;
    float creaseAngleDegrees = 60.0f;
};

// `name` is used in messages only. The returned Scene has one Mesh and one Shape.
Scene readStl(std::span<const std::byte> data, const std::string& name,
              const StlOptions& options = {});
Scene readStlFile(const std::string& path, const StlOptions& options = {});

struct StlFacets {
    std::string format;                 // "stl-ascii" or "stl-binary", as Scene::format
    std::vector<glm::vec3> positions;   // distinct, in order of first appearance
    std::vector<std::uint32_t> indices; // 3 per facet: file order, corners in the file's order
    std::vector<glm::vec3> normals;     // 1 per facet, as stored; (0, 0, 0) where NaN/infinite
    std::vector<std::string> warnings;  // as Scene::warnings
};
StlFacets readStlFacets(std::span<const std::byte> data, const std::string& name);

} // namespace facet
