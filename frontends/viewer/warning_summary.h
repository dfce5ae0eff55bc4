// frontends/viewer/warning_summary.h: a reader's warnings grouped by what they say, so that a
// file with 300 copies of one problem prints one line, not 300.
//
// Contract
// - Input: Scene::warnings as the readers format them (formats/load_error.h's shapes with
//   "warning" for "error"): "FILE:LINE:COLUMN: warning: MESSAGE" (text formats),
//   "FILE: byte OFFSET: warning: MESSAGE" (binary) or "FILE: warning: MESSAGE" (no place).
//   A line without ": warning: " is its own group.
// - groupWarnings(): one WarningGroup per distinct (FILE, MESSAGE), the place left out, in the
//   order of first occurrence; `first` is the first warning of the group as it was.
// - summaryLine(): a group of one is its warning unchanged; a larger group is
//   "FILE: warning: MESSAGE (N times, first at line L)" ("first at byte B" for binary places,
//   just "(N times)" without a place). summarizeWarnings() is that for every group; with
//   `verbose` it is the warnings themselves, every one, in order (the --verbose option of
//   `facet render`, `info` and `convert`).
// - The VRML reader stops collecting its own (builder) warnings after 200 lines with "more
//   warnings not shown" (formats/vrml/vrml_build.cpp); counts of those are then lower bounds.
// - Pure functions: thread-safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace facet {

struct WarningGroup {
    std::string file;    // FILE, or empty for a line that is not "...: warning: ..."
    std::string message; // MESSAGE (the whole line when file is empty)
    std::string first;   // the first warning of the group, unchanged
    std::optional<std::uint64_t> firstLine;       // its line, for text formats
    std::optional<std::uint64_t> firstByteOffset; // its byte offset, for binary formats
    std::size_t count = 0;
};

std::vector<WarningGroup> groupWarnings(const std::vector<std::string>& warnings);

std::string summaryLine(const WarningGroup& group);

std::vector<std::string> summarizeWarnings(const std::vector<std::string>& warnings, bool verbose);

} // namespace facet
