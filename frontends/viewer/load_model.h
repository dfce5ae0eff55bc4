// frontends/viewer/load_model.h: a model file of any format as a facet::Scene, for every front end.
//
// Contract
// - loadModel() reads STL, VRML 1.0, VRML97 and gzip-compressed files, told by content
//   (formats/model_file.h readModelFile), with the options given (STL crease angle and colour
//   convention, VRML Inline policy and limits).
// - Errors: a file that is neither VRML nor gzip and does not read as STL, with an extension
//   other than .stl, is reported as "PATH: error: unknown model format '.EXT'; ..." (a
//   std::runtime_error) rather than as an STL parse error; every other failure is the reader's
//   LoadError (or std::runtime_error for I/O), whose message names the file.
// - Non-fatal problems are in Scene::warnings, one formatted line each, as the readers produced
//   them (frontends/viewer/warning_summary.h groups them for printing).
// - No shared state: thread-safe for different scenes.
#pragma once

#include "formats/model_file.h"

#include <string>

namespace facet {

Scene loadModel(const std::string& path, const ModelOptions& options);
Scene loadModel(const std::string& path, const StlOptions& stl);

} // namespace facet
