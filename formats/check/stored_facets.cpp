#include "formats/check/stored_facets.h"

#include "formats/io/file_io.h"
#include "formats/io/gzip.h"
#include "formats/load_error.h"
#include "formats/model_file.h"
#include "formats/position_welder.h"
#include "formats/scene_view.h"
#include "formats/stl/stl.h"

#include <utility>

namespace facet {

namespace {

// One VRML shape's triangles in world coordinates, welded again: the display mesh splits
// positions where normals or colours differ, and the check wants one vertex per position.
FacetPart shapePart(const Mesh& mesh, const Shape& shape, std::size_t shapeNumber) {
    FacetPart part;
    part.label = "shape " + std::to_string(shapeNumber);
    PositionWelder welder(mesh.positions.size());
    // The same arithmetic as formats/stl/stl_writer.cpp forEachFacet, so that a checked shape
    // and the STL `facet convert` writes of it have the same corners bit for bit.
    std::vector<std::uint32_t> world(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i)
        world[i] = welder.add(glm::vec3(shape.transform * glm::vec4(mesh.positions[i], 1.0f)));
    const bool mirrored = glm::determinant(glm::mat3(shape.transform)) < 0;
    part.indices.reserve(mesh.indices.size());
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::uint32_t a = world[mesh.indices[t]], b = world[mesh.indices[t + 1]],
                      c = world[mesh.indices[t + 2]];
        if (mirrored) std::swap(b, c);
        part.indices.insert(part.indices.end(), {a, b, c});
    }
    part.positions = std::move(welder.positions);
    return part;
}

} // namespace

StoredFacets readStoredFacets(std::span<const std::byte> data, const std::string& name,
                              const VrmlOptions& vrmlOptions) {
    std::vector<std::byte> inflated;
    if (detectModelFormat(data) == ModelFormat::Gzip) {
        inflated = gunzip(data, name, vrmlOptions.maxInflatedBytes);
        data = inflated;
        if (detectModelFormat(data) == ModelFormat::Gzip)
            throw LoadError(name, SourcePlace{}, "gzip inside gzip is not read");
    }
    StoredFacets stored;
    if (detectModelFormat(data) == ModelFormat::Stl) {
        StlFacets stl = readStlFacets(data, name);
        stored.format = std::move(stl.format);
        stored.warnings = std::move(stl.warnings);
        FacetPart part;
        part.positions = std::move(stl.positions);
        part.indices = std::move(stl.indices);
        part.fileNormals = std::move(stl.normals);
        stored.parts.push_back(std::move(part));
        return stored;
    }
    Scene scene = readVrml(data, name, vrmlOptions);
    stored.format = scene.format;
    stored.warnings = std::move(scene.warnings);
    for (std::size_t s = 0; s < scene.shapes.size(); ++s) {
        const Shape& shape = scene.shapes[s];
        if (shape.mesh >= scene.meshes.size() || !drawnWithoutViewer(scene, shape)) continue;
        stored.parts.push_back(shapePart(scene.meshes[shape.mesh], shape, s + 1));
    }
    return stored;
}

StoredFacets readStoredFacetsFile(const std::string& path, const VrmlOptions& vrmlOptions) {
    FileBytes file = readWholeFile(path);
    return readStoredFacets(file.bytes(), path, vrmlOptions);
}

} // namespace facet
