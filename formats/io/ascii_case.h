// formats/io/ascii_case.h: ASCII case folding for names that are compared without case (file
// extensions, url schemes, keywords, option values).
//
// Contract
// - asciiLowercase() maps A-Z to a-z and leaves every other byte as it is (UTF-8 sequences and
//   the C locale's notion of letters play no part: the result does not depend on the locale).
// - Pure function; usable from any thread.
#pragma once

#include <string>
#include <string_view>

namespace facet {

inline std::string asciiLowercase(std::string_view text) {
    std::string lower(text);
    for (char& c : lower)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return lower;
}

} // namespace facet
