// formats/io/atomic_file.h: writing a whole file so that readers never see half of it.
//
// Contract
// - writeFileAtomically() writes the bytes to a temporary file beside the target
//   ("PATH.tmpPID", same directory, so the rename cannot cross file systems), flushes and closes
//   it, then renames it over the target (POSIX rename: atomic). On any failure the temporary
//   file is removed and the target is left as it was.
// - Errors throw std::runtime_error "PATH: WHAT: REASON" naming the target.
// - Thread-safety: free function; two threads of one process writing the same path at once
//   share the temporary name and must not do that.
#pragma once

#include <cstddef>
#include <span>
#include <string>

namespace facet {

void writeFileAtomically(const std::string& path, std::span<const std::byte> bytes);

} // namespace facet
