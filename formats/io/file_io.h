// formats/io/file_io.h: reading a whole file into memory, fast, and big-buffer memory advice.
//
// Contract
// - readWholeFile() gives all bytes of a file as one read-only span that lives as long as the
//   FileBytes (move-only; release() frees it early). Large regular files are memory-mapped,
//   anything else (small files, pipes, /proc) is read into memory: the caller cannot tell.
// - An empty file gives an empty span. Errors (missing file, directory, read error, a
//   FileLimits rule broken) throw LoadError (formats/load_error.h) naming the path and the
//   reason: "PATH: error: cannot open: No such file or directory". Every reader's *File()
//   function, the info command and VRML Inline read files through this one function.
// - FileLimits, for files a reader opens on its own (VRML Inline, textures): regularOnly
//   refuses anything but a regular file ("no such regular file", decided before opening, so a
//   FIFO or device never blocks the reader); maxBytes refuses larger files.
// - adviseHugePages() / reserveHuge(): advice for a large buffer not touched yet (transparent
//   huge pages make its first touch cheaper); never fails, changes no value, does nothing
//   under 4 MiB.
// - Thread-safety: free functions; distinct FileBytes are independent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace facet {

struct FileLimits {
    bool regularOnly = false;
    std::uint64_t maxBytes = std::numeric_limits<std::uint64_t>::max();
};

class FileBytes {
public:
    FileBytes() = default;
    FileBytes(FileBytes&& other) noexcept;
    FileBytes& operator=(FileBytes&& other) noexcept;
    FileBytes(const FileBytes&) = delete;
    FileBytes& operator=(const FileBytes&) = delete;
    ~FileBytes();

    std::span<const std::byte> bytes() const { return {data_, size_}; }
    void release(); // unmaps or frees now; bytes() is then empty

private:
    friend FileBytes readWholeFile(const std::string& path, const FileLimits& limits);
    // Either a mapping (mapped_ true) or owned_ holds the bytes.
    const std::byte* data_ = nullptr;
    std::size_t size_ = 0;
    bool mapped_ = false;
    std::vector<std::byte> owned_;
};

FileBytes readWholeFile(const std::string& path, const FileLimits& limits = {});

void adviseHugePages(void* data, std::size_t bytes);

// Reserves capacity for n elements and advises huge pages on it before anything touches it.
template <class T>
void reserveHuge(std::vector<T>& v, std::size_t n) {
    v.reserve(n);
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

} // namespace facet
