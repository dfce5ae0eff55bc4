#include "frontends/viewer/warning_summary.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <utility>

namespace facet {

namespace {

constexpr std::string_view kMarker = ": warning: ";

bool allDigits(std::string_view s) {
    return !s.empty() && s.size() < 20 && std::all_of(s.begin(), s.end(), [](char c) {
        return std::isdigit(static_cast<unsigned char>(c));
    });
}

struct SplitWarning {
    std::string file, message;
    std::optional<std::uint64_t> line, byteOffset;
};

// "FILE:LINE:COLUMN", "FILE: byte OFFSET" or "FILE" before the marker. The place is read from
// the end, so a FILE with colons in it stays whole.
SplitWarning split(const std::string& warning) {
    SplitWarning w;
    std::size_t at = warning.find(kMarker);
    if (at == std::string::npos) {
        w.message = warning;
        return w;
    }
    std::string_view prefix(warning.data(), at);
    w.message = warning.substr(at + kMarker.size());
    w.file = std::string(prefix);
    std::size_t colon2 = prefix.rfind(':');
    if (colon2 != std::string_view::npos && colon2 > 0) {
        std::size_t colon1 = prefix.rfind(':', colon2 - 1);
        std::string_view column = prefix.substr(colon2 + 1);
        if (colon1 != std::string_view::npos && allDigits(column)) {
            std::string_view line = prefix.substr(colon1 + 1, colon2 - colon1 - 1);
            if (allDigits(line)) {
                w.file = std::string(prefix.substr(0, colon1));
                w.line = std::stoull(std::string(line));
                return w;
            }
        }
    }
    constexpr std::string_view kByte = ": byte ";
    std::size_t byte = prefix.rfind(kByte);
    if (byte != std::string_view::npos && allDigits(prefix.substr(byte + kByte.size()))) {
        w.file = std::string(prefix.substr(0, byte));
        w.byteOffset = std::stoull(std::string(prefix.substr(byte + kByte.size())));
    }
    return w;
}

} // namespace

std::vector<WarningGroup> groupWarnings(const std::vector<std::string>& warnings) {
    std::vector<WarningGroup> groups;
    std::map<std::pair<std::string, std::string>, std::size_t> index;
    for (const std::string& warning : warnings) {
        SplitWarning w = split(warning);
        auto [it, added] = index.try_emplace({w.file, w.message}, groups.size());
        if (added) {
            WarningGroup g;
            g.file = std::move(w.file);
            g.message = std::move(w.message);
            g.first = warning;
            g.firstLine = w.line;
            g.firstByteOffset = w.byteOffset;
            groups.push_back(std::move(g));
        }
        ++groups[it->second].count;
    }
    return groups;
}

std::string summaryLine(const WarningGroup& group) {
    if (group.count <= 1) return group.first;
    std::string line =
        group.file.empty() ? group.message : group.file + std::string(kMarker) + group.message;
    line += " (" + std::to_string(group.count) + " times";
    if (group.firstLine)
        line += ", first at line " + std::to_string(*group.firstLine);
    else if (group.firstByteOffset)
        line += ", first at byte " + std::to_string(*group.firstByteOffset);
    return line + ")";
}

std::vector<std::string> summarizeWarnings(const std::vector<std::string>& warnings, bool verbose) {
    if (verbose) return warnings;
    std::vector<std::string> lines;
    for (const WarningGroup& group : groupWarnings(warnings)) lines.push_back(summaryLine(group));
    return lines;
}

} // namespace facet
