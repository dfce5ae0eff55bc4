// formats/load_error.h: the one error type every reader throws on input it cannot read, and
// the one shape of its messages (warnings use it too).
//
// Contract
// - what() is the complete message for the user, the way compilers print them:
//   "FILE:LINE:COLUMN: error: MESSAGE" for text formats (line and column 1-based, the column
//   in bytes), "FILE: byte OFFSET: error: MESSAGE" for binary ones, "FILE: error: MESSAGE"
//   when there is no place (a file that cannot be opened). file(), place() and message() give
//   the parts.
// - formatSourceMessage() builds that text for any severity ("error", "warning"): readers
//   format their Scene::warnings with it, so warnings and errors read alike.
// - Thread-safety: a value type; no shared state.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace facet {

struct SourcePlace {
    std::optional<std::uint64_t> line;   // 1-based
    std::optional<std::uint64_t> column; // 1-based, in bytes
    std::optional<std::uint64_t> byteOffset;
};

// "FILE[:LINE[:COLUMN] | : byte OFFSET]: SEVERITY: MESSAGE", as described above.
std::string formatSourceMessage(const std::string& file, const SourcePlace& place,
                                const char* severity, const std::string& message);

class LoadError : public std::runtime_error {
public:
    LoadError(const std::string& file, SourcePlace place, const std::string& message);
    const std::string& file() const { return file_; }
    const SourcePlace& place() const { return place_; }
    const std::string& message() const { return message_; }

private:
    std::string file_;
    SourcePlace place_;
    std::string message_;
};

} // namespace facet
