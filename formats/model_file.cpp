#include "formats/model_file.h"

#include "formats/io/file_io.h"
#include "formats/io/gzip.h"
#include "formats/load_error.h"
#include "formats/vrml/vrml_tokenizer.h"

#include <string_view>

namespace facet {

ModelFormat detectModelFormat(std::span<const std::byte> data) {
    if (isGzip(data)) return ModelFormat::Gzip;
    std::string_view text(reinterpret_cast<const char*>(data.data()), data.size());
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    vrml::Header header;
    if (vrml::parseHeader(text, header))
        return header.version == vrml::Version::V1 ? ModelFormat::Vrml1 : ModelFormat::Vrml2;
    return ModelFormat::Stl;
}

Scene readModel(std::span<const std::byte> data, const std::string& name,
                const ModelOptions& options) {
    std::vector<std::byte> inflated;
    if (detectModelFormat(data) == ModelFormat::Gzip) {
        inflated = gunzip(data, name, options.vrml.maxInflatedBytes);
        data = inflated;
        if (detectModelFormat(data) == ModelFormat::Gzip)
            throw LoadError(name, SourcePlace{}, "gzip inside gzip is not read");
    }
    switch (detectModelFormat(data)) {
    case ModelFormat::Vrml1:
    case ModelFormat::Vrml2:
        return readVrml(data, name, options.vrml);
    default:
        return readStl(data, name, options.stl);
    }
}

Scene readModelFile(const std::string& path, const ModelOptions& options) {
    FileBytes file = readWholeFile(path);
    return readModel(file.bytes(), path, options);
}

} // namespace facet
