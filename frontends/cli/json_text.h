// frontends/cli/json_text.h: the pieces of JSON the commands write by hand (`facet info
// --json`, `facet check --json`): strings and numbers.
//
// Contract
// - jsonString(): the text as a JSON string literal (RFC 8259 7): '"' and '\' escaped, \n \r \t
//   by name, every other byte below 0x20 as \u00XX; other bytes (UTF-8) are copied unchanged.
// - jsonNumber(float): the shortest decimal that reads back as the same float (std::to_chars),
//   so coordinates compare exactly with the file's; jsonNumber(double): "%.17g", exact for a
//   double. Both give null for NaN and infinities, which JSON cannot hold.
// - Thread-safety: pure functions.
#pragma once

#include <string>

namespace facet {

std::string jsonString(const std::string& text);
std::string jsonNumber(float value);
std::string jsonNumber(double value);

} // namespace facet
