// frontends/viewer/recent_files.h: the files a user opened last, for a window's File > recent,
// kept between runs in one small text file.
//
// Contract
// - recentFilesPath(): $XDG_STATE_HOME/facet/recent-files, else $HOME/.local/state/facet/
//   recent-files (the XDG base directory specification's state directory: "actions history
//   (logs, history, recently used files, ...)"); empty when neither variable is set (then
//   nothing is kept).
// - The file: one absolute path per line, newest first, at most kMaxRecentFiles lines; lines
//   that are empty are skipped when read. A missing or unreadable file is an empty list.
// - addRecentFile(): `path` made absolute and lexically normal, moved (or added) to the front,
//   the list cut to kMaxRecentFiles.
// - writeRecentFiles(): the directories made, the list written by formats/io/atomic_file.h
//   writeFileAtomically() (never a half-written list); false with `error` set when that
//   fails (the caller warns; the window works on without it).
// - Plain functions; concurrent writers of the same file: the last rename wins.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace facet {

inline constexpr std::size_t kMaxRecentFiles = 10;

std::string recentFilesPath();
std::vector<std::string> readRecentFiles(const std::string& file);
void addRecentFile(std::vector<std::string>& recent, const std::string& path);
bool writeRecentFiles(const std::string& file, const std::vector<std::string>& recent,
                      std::string& error);

} // namespace facet
