// formats/model_file.h: open any model file Facet reads, telling the format from the content.
//
// Contract
// - Detection, in this order, never by the file name: gzip magic 1f 8b (inflated, then
//   detected again; formats/io/gzip.h), "#VRML V1.0 ascii" / "#Inventor V2.1 ascii" (VRML 1.0),
//   "#VRML V2.0 utf8" (VRML97), else STL (formats/stl/stl.h decides ASCII or binary). A UTF-8 BOM
//   before a VRML header is allowed. Gzip-compressed STL is read too.
// - Errors are LoadError naming the path, as the readers throw them.
// - Thread-safety: free functions with no shared state.
#pragma once

#include "formats/scene.h"
#include "formats/stl/stl.h"
#include "formats/vrml/vrml.h"

#include <cstddef>
#include <span>
#include <string>

namespace facet {

struct ModelOptions {
    StlOptions stl;
    VrmlOptions vrml;
};

enum class ModelFormat { Stl, Vrml1, Vrml2, Gzip };

// What the first bytes say (Gzip: compressed, the inner format is known after inflating).
ModelFormat detectModelFormat(std::span<const std::byte> data);

Scene readModel(std::span<const std::byte> data, const std::string& name,
                const ModelOptions& options = {});
Scene readModelFile(const std::string& path, const ModelOptions& options = {});

} // namespace facet
