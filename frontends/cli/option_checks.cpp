#include "frontends/cli/option_checks.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <sstream>

namespace facet {

namespace {

// One float and nothing after it: std::istream refuses what a float cannot hold.
bool parsesAsFiniteFloat(const std::string& text, float& value) {
    std::istringstream in(text);
    in >> value;
    return in && in.peek() == std::char_traits<char>::eof() && std::isfinite(value);
}

} // namespace

CLI::Validator textCheck(std::function<bool(const std::string&)> ok, std::string what) {
    return CLI::Validator(
        [ok = std::move(ok), what = std::move(what)](std::string& text) -> std::string {
            if (ok(text)) return {};
            return "'" + text + "' is not " + what;
        },
        "", "");
}

CLI::Validator finiteNumberIn(float lo, float hi, bool openLow, bool openHigh) {
    std::ostringstream range;
    range << "a number in " << (openLow ? "(" : "[") << lo << ", " << hi << (openHigh ? ")" : "]");
    return textCheck(
        [=](const std::string& text) {
            float v = 0;
            return parsesAsFiniteFloat(text, v) && (openLow ? v > lo : v >= lo) &&
                   (openHigh ? v < hi : v <= hi);
        },
        range.str());
}

CLI::Validator finiteNumber() {
    return textCheck(
        [](const std::string& text) {
            float v = 0;
            return parsesAsFiniteFloat(text, v);
        },
        "a finite number");
}

bool optionGiven(const CLI::Option* option) {
    return option && option->count() > 0;
}

} // namespace facet
