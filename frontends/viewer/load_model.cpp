#include "frontends/viewer/load_model.h"

#include "formats/io/ascii_case.h"
#include "formats/load_error.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <span>
#include <stdexcept>

namespace facet {

Scene loadModel(const std::string& path, const ModelOptions& options) {
    try {
        return readModelFile(path, options);
    } catch (const LoadError& e) {
        std::string ext = asciiLowercase(std::filesystem::path(path).extension().string());
        std::error_code ec;
        if (ext == ".stl" || !std::filesystem::is_regular_file(path, ec)) throw;
        // Not VRML, not gzip, not STL: say what the file is not rather than an STL parse error.
        char head[64] = {};
        std::FILE* f = std::fopen(path.c_str(), "rb");
        std::size_t n = f ? std::fread(head, 1, sizeof head, f) : 0;
        if (f) std::fclose(f);
        if (detectModelFormat(std::as_bytes(std::span(head, n))) != ModelFormat::Stl) throw;
        throw std::runtime_error(
            path + ": error: unknown model format" +
            (ext.empty() ? std::string(" (no file extension)") : " '" + ext + "'") +
            "; facet reads STL and VRML (1.0, 97) files (as STL: " + e.message() + ")");
    }
}

Scene loadModel(const std::string& path, const StlOptions& stl) {
    ModelOptions options;
    options.stl = stl;
    return loadModel(path, options);
}

} // namespace facet
