#include "formats/load_error.h"

namespace facet {

namespace {

// "FILE:LINE:COLUMN: error: MESSAGE", "FILE: byte OFFSET: error: MESSAGE" or "FILE: error:
// MESSAGE".
std::string formatLoadError(const std::string& file, const SourcePlace& place,
                            const std::string& message) {
    std::string text = file;
    if (place.line) {
        text += ':' + std::to_string(*place.line);
        if (place.column) text += ':' + std::to_string(*place.column);
    } else if (place.byteOffset) {
        text += ": byte " + std::to_string(*place.byteOffset);
    }
    text += ": error: ";
    text += message;
    return text;
}

} // namespace

LoadError::LoadError(const std::string& file, SourcePlace place, const std::string& message)
    : std::runtime_error(formatLoadError(file, place, message)), file_(file), place_(place),
      message_(message) {}

} // namespace facet
