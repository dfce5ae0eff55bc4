#include "formats/load_error.h"

namespace facet {

std::string formatSourceMessage(const std::string& file, const SourcePlace& place,
                                const char* severity, const std::string& message) {
    std::string text = file;
    if (place.line) {
        text += ':' + std::to_string(*place.line);
        if (place.column) text += ':' + std::to_string(*place.column);
    } else if (place.byteOffset) {
        text += ": byte " + std::to_string(*place.byteOffset);
    }
    text += ": ";
    text += severity;
    text += ": ";
    text += message;
    return text;
}

LoadError::LoadError(const std::string& file, SourcePlace place, const std::string& message)
    : std::runtime_error(formatSourceMessage(file, place, "error", message)), file_(file),
      place_(place), message_(message) {}

} // namespace facet
