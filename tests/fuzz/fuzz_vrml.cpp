// tests/fuzz/fuzz_vrml.cpp: libFuzzer target for the VRML reader (both versions, gzip). Any
// input must either read into meshes that pass checkMesh() or throw LoadError; anything else
// (a crash, a sanitizer report, another exception, a hang, unbounded memory) is a finding.
// Inline and texture files are off: the fuzzer must not read files (PixelTexture and Texture2
// image, decoded from the input itself, stay on). The view-dependent step (Billboard, LOD) and
// the viewer-independent bounds run on every scene read.
#include "formats/load_error.h"
#include "formats/model_file.h"
#include "formats/scene_view.h"
#include "formats/vrml/vrml.h"

#include <cstddef>
#include <cstdint>
#include <span>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
    facet::ModelOptions options;
    options.vrml.allowInline = false;
    options.vrml.allowTextureFiles = false;
    options.vrml.maxInflatedBytes = 16u << 20;
    options.vrml.maxShapes = 100000;
    options.vrml.circleSegments = 8;
    try {
        facet::Scene scene = facet::readModel(bytes, "fuzz.wrl", options);
        for (const facet::Mesh& mesh : scene.meshes) facet::checkMesh(mesh);
        (void)facet::sceneBounds(scene);
        (void)facet::resolveView(scene, facet::SceneViewer{});
    } catch (const facet::LoadError&) {
    }
    return 0;
}
