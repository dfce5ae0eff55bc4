// formats/io/gzip.h: gzip detection and inflation (zlib) for compressed model files (.wrl.gz,
// .wrz, or any name: the content decides).
//
// Contract
// - isGzip(): the data starts with the gzip magic bytes 1f 8b (RFC 1952 2.3.1).
// - gunzip() inflates all members (concatenated gzip streams) into memory; more than maxBytes
//   of output, corrupt or truncated data throw LoadError naming `name` and the byte offset
//   of the compressed input where it stopped.
// - Thread-safety: free functions with no shared state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace facet {

bool isGzip(std::span<const std::byte> data);

std::vector<std::byte> gunzip(std::span<const std::byte> data, const std::string& name,
                              std::uint64_t maxBytes);

} // namespace facet
