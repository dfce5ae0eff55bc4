// formats/vrml/vrml_url.h: turning a VRML url (Inline, WWWInline, ImageTexture, Texture2 filename)
// into a local file path. Facet reads local files only: no network access, ever.
//
// Contract
// - localUrlPath(url, base): the path a url names, or why it names none.
//   * "file:" urls: "file:///abs/path", "file://localhost/abs/path" and "file:rel/path"; their
//     %XX escapes are decoded (RFC 2396 2.4.1). Other schemes ("http:", "https:", "ftp:", ...;
//     a scheme has two or more letters, so a DOS drive "C:" is not one) are not fetched: the
//     reason is "not fetched: Facet reads local files only".
//   * A '#fragment' (a Viewpoint name) is cut off; backslashes become slashes (paths written
//     on Windows, ISO/IEC 14772-1 4.5.3 allows only '/'); relative paths are resolved against
//     `baseDirectory` (the directory of the file holding the url); absolute ones are kept.
//   * An empty url names nothing (reason "empty url").
// - readUrlFile(path, maxBytes): the file's bytes through readWholeFile() with the rules every
//   file a reader opens on its own follows (formats/io/file_io.h FileLimits): regular files only
//   (a FIFO or device is refused before it is opened) and at most maxBytes.
// - Thread-safety: free functions, no shared state.
#pragma once

#include "formats/io/file_io.h"

#include <cstdint>
#include <string>

namespace facet::vrml {

struct LocalUrlPath {
    std::string path;   // empty when the url names no local file
    std::string reason; // why, when path is empty
};

LocalUrlPath localUrlPath(const std::string& url, const std::string& baseDirectory);

// Throws LoadError "PATH: error: REASON" (missing, not regular, too big, unreadable).
FileBytes readUrlFile(const std::string& path, std::uint64_t maxBytes);

// The canonical form of path (symlinks and ".." resolved as far as the path exists), or path
// itself when that fails: the key under which a file read twice is recognised.
std::string canonicalPath(const std::string& path);

} // namespace facet::vrml
