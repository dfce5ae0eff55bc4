// formats/check/stored_facets.h: a model file's facets as it stores them, the input of the
// checks in formats/check/ (mesh_check.h) and of the repair (mesh_repair.h).
//
// Contract
// - STL (ASCII, binary, gzip-compressed): one part holding every facet in file order, corners
//   in the file's order, and each facet's stored normal (formats/stl/stl.h readStlFacets; the
//   display mesh is not built). VRML 1.0 / VRML97: one part per shape drawn without a viewer
//   (formats/scene_view.h drawnWithoutViewer: every LOD at its first level), in Scene::shapes
//   order, labelled "shape N" (1-based): the reader's triangles (its triangulation of each
//   polygon) in world coordinates, placed exactly as formats/stl/stl_writer.h writes them (the
//   shape's transform applied, two corners swapped under a mirroring transform, so that what
//   is checked is what `facet convert` would write); VRML stores no facet normals.
// - A part's positions are welded exactly (formats/position_welder.h): equal floats are one
//   vertex, nothing else is. A facet number a user sees is 1 + its index in a part.
// - Errors: LoadError (formats/load_error.h), as the readers throw; warnings as Scene::warnings.
// - Thread-safety: free functions with no shared state.
#pragma once

#include "formats/vrml/vrml.h"

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <string>
#include <vector>

namespace facet {

struct FacetPart {
    std::string label;                  // "" for STL's one part, "shape N" for VRML
    std::vector<glm::vec3> positions;   // distinct
    std::vector<std::uint32_t> indices; // 3 per facet, each < positions.size()
    std::vector<glm::vec3> fileNormals; // empty (the format stores none), or 1 per facet

    std::size_t facetCount() const { return indices.size() / 3; }
};

struct StoredFacets {
    std::string format; // Scene::format: stl-ascii, stl-binary, vrml1, vrml2
    std::vector<FacetPart> parts;
    std::vector<std::string> warnings;
};

// `name` is used in messages (and for VRML Inline urls, as readVrml does).
StoredFacets readStoredFacets(std::span<const std::byte> data, const std::string& name,
                              const VrmlOptions& vrmlOptions = {});
StoredFacets readStoredFacetsFile(const std::string& path, const VrmlOptions& vrmlOptions = {});

} // namespace facet
