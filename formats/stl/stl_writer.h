// formats/stl/stl_writer.h: a Scene as one STL solid, binary or ASCII.
//
// Contract
// - STL has no transforms, instances, materials or lines: every shape's triangles are written
//   with its transform applied (positions by the matrix; a mirroring transform, determinant
//   < 0, swaps two corners so that the winding stays counter-clockwise seen from outside),
//   one facet per drawn triangle; lines and points are left out. The facet normal is the unit
//   normal of the written corners (right-hand rule), (0, 0, 0) for a zero-area facet. Shapes
//   as drawn without a viewer (formats/scene_view.h: LODs at their first level, Billboards
//   unrotated).
// - Binary: an 80-byte header "facet binary STL" padded with spaces (never starting with
//   "solid", so no reader takes it for ASCII), the little-endian count, 50 bytes per facet,
//   attribute word: with facetColors, the facet's colour in the VisCAM/SolidView layout (bit 15
//   set, red bits 10-14, green 5-9, blue 0-4, each channel the nearest 5-bit value), which
//   formats/stl/stl.h reads back in its Auto mode. The colour: the mean of the facet's three vertex
//   colours when its mesh has colours, else its shape's material diffuse colour. 0 (no
//   colour) for facets whose colour is the reader's neutral (204, 204, 204), whose shape has
//   no material or GL's default one (diffuse 0.8): a model with only the default material
//   gets no colour bits at all. Without facetColors every word is 0.
// - ASCII: "solid NAME" ... "endsolid NAME", numbers as "%.9g", which gives back every float
//   bit for bit when read as float (IEEE 754: 9 significant digits suffice), so ASCII -> binary
//   -> ASCII is exact.
// - writeStlFile() writes through formats/io/atomic_file.h (temporary file + rename); errors throw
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
                                 const std::string& solidName = "facet", bool facetColors = true);

void writeStlFile(const std::string& path, const Scene& scene, StlEncoding encoding,
                  bool facetColors = true);

} // namespace facet
