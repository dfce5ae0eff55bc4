// tests/fuzz/fuzz_stl.cpp: libFuzzer target for the STL reader. Any input must either read
// into a mesh that passes checkMesh() or throw LoadError; anything else (a crash, a sanitizer
// report, another exception, a hang, unbounded memory) is a finding.
#include "formats/load_error.h"
#include "formats/stl/stl.h"

#include <cstddef>
#include <cstdint>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
    facet::StlOptions options[2];
    options[1].colorMode = facet::StlColorMode::Magics;
    options[1].creaseAngleDegrees = 0; // the flat path
    for (const facet::StlOptions& o : options) {
        try {
            facet::Scene scene = facet::readStl(bytes, "fuzz.stl", o);
            for (const facet::Mesh& mesh : scene.meshes) facet::checkMesh(mesh);
        } catch (const facet::LoadError&) {
            return 0; // rejecting bad input is fine; the second options see the same verdict
        }
    }
    return 0;
}
