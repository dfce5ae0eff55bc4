// formats/load_error.h: the one error type every reader throws on input it cannot read.
//
// what() is the complete message for the user, "FILE:LINE:COLUMN: error: MESSAGE" for text
// formats or "FILE: byte OFFSET: error: MESSAGE" for binary ones, the way compilers print them.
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
