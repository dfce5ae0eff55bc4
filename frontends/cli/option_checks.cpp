#include "frontends/cli/option_checks.h"

#include <cmath>
#include <sstream>

namespace facet {

namespace {

bool parsesAsFinite(const std::string& text, double& value) {
    std::istringstream in(text);
    in >> value;
    return in && in.peek() == std::char_traits<char>::eof() && std::isfinite(value);
}

} // namespace

CLI::Validator finiteNumberIn(double lo, double hi, bool openLow, bool openHigh) {
    std::ostringstream range;
    range << (openLow ? "(" : "[") << lo << ", " << hi << (openHigh ? ")" : "]");
    const std::string what = range.str();
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            double v = 0;
            if (parsesAsFinite(text, v) && (openLow ? v > lo : v >= lo) &&
                (openHigh ? v < hi : v <= hi))
                return {};
            return "'" + text + "' is not a number in " + what;
        },
        "", "");
}

CLI::Validator finiteNumber() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            double v = 0;
            if (parsesAsFinite(text, v)) return {};
            return "'" + text + "' is not a finite number";
        },
        "", "");
}

} // namespace facet
