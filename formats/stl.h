// formats/stl.h: ASCII and binary STL.
//
// Contract
// - The kind is told by content, never by the first word: a file is binary when its size is
//   84 + 50 * count (count = the uint32 at byte 80) or larger with a facet count that fits,
//   and does not read as ASCII; "solid" at the start is not enough (SolidWorks writes
//   binary files that start with it). See readStl() in stl.cpp for the exact rule.
// - Vertices are welded by exact position (and colour), normals are the file's where they
//   agree with the vertex order, else recomputed; vertex normals are smoothed across edges
//   whose face normals differ by less than creaseAngleDegrees (0: flat facets).
// - Errors throw LoadError naming the file and the line (ASCII) or byte offset (binary).
// - Thread-safety: free functions with no shared state.
#pragma once

#include "formats/scene.h"

#include <cstddef>
#include <span>
#include <string>

namespace facet {

// Per-facet colour in the binary attribute bytes.
enum class StlColorMode {
    Auto,   // Magics when the header has "COLOR=", else VisCAM when any facet has bit 15 set
    VisCam, // VisCAM/SolidView: bit 15 set = the facet has its own colour, RGB 5-5-5 (R low)
    Magics, // Materialise Magics: bit 15 CLEAR = own colour, BGR 5-5-5 (R low? see stl.cpp)
    Off,
};

struct StlOptions {
    StlColorMode colorMode = StlColorMode::Auto;
    float creaseAngleDegrees = 60.0f;
};

// `name` is used in messages only. The returned Scene has one Mesh and one Shape.
Scene readStl(std::span<const std::byte> data, const std::string& name, const StlOptions& options = {});
Scene readStlFile(const std::string& path, const StlOptions& options = {});

} // namespace facet
