// formats/stl_writer.h: a Scene as one STL solid, binary or ASCII.
//
// Contract
// - STL has no transforms, instances, materials or lines: every shape's triangles are written
//   with its transform applied (positions by the matrix; a mirroring transform, determinant
//   < 0, swaps two corners so that the winding stays counter-clockwise seen from outside),
//   one facet per drawn triangle; lines and points are left out. The facet normal is the unit
//   normal of the written corners (right-hand rule), (0, 0, 0) for a zero-area facet.
// - Binary: an 80-byte header "facet binary STL" padded with spaces (never starting with
//   "solid", so no reader takes it for ASCII), the little-endian count, 50 bytes per facet,
//   attribute word 0 (no colour).
// - ASCII: "solid NAME" ... "endsolid NAME", numbers as "%.9g", which gives back every float
//   bit for bit when read as float (IEEE 754: 9 significant digits suffice), so ASCII -> binary
//   -> ASCII is exact.
// - writeStlFile() writes through formats/atomic_file.h (temporary file + rename); errors throw
//   std::runtime_error naming the file.
// - Thread-safety: free functions, the Scene is only read.
#pragma once

#include "formats/scene.h"

#include <cstddef>
#include <string>
#include <vector>

namespace facet {

enum class StlEncoding { Binary, Ascii };

std::vector<std::byte> encodeStl(const Scene& scene, StlEncoding encoding,
                                 const std::string& solidName = "facet");

void writeStlFile(const std::string& path, const Scene& scene, StlEncoding encoding);

} // namespace facet
