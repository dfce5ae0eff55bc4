// frontends/cli/version.h: what `facet --version` prints.
//
// Contract
// - versionText() is the project version (CMake's project() VERSION) on the first line, then how
//   this build was made: compiler, -march (FACET_ARCH) and the widest vector code it compiled
//   (AVX-512, AVX2, SSE2 or none: the lanes of raster/simd.h and the stamps of
//   raster/triangle_raster.cpp follow it), build type, whether the Mesa conformance tests and
//   benchmarks were configured (FACET_MESA) and whether the window (facet-view) was built.
// - Pure; the text ends without a newline (CLI11 adds it).
#pragma once

#include <string>

namespace facet {

std::string versionText();

} // namespace facet
