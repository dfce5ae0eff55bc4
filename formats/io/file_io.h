// formats/io/file_io.h: reading a whole file into memory, fast, and big-buffer memory advice.
//
// Contract
// - readWholeFile() maps a regular file read-only (mmap, MAP_POPULATE) so its bytes come
//   straight from the page cache without a copy into fresh memory: on these virtual machines
//   the first touch of a new page costs about 10 us (see shared/docs/RASTERIZER.md), which
//   for a 50 MB STL would cost more than parsing it. Small files, and anything mmap cannot
//   map (pipes, /proc files), are read with read() into a buffer instead.
// - An empty file gives an empty span (no mapping). Errors (missing file, directory, read
//   error, a FileLimits rule broken) throw LoadError (formats/load_error.h) naming the path
//   and the reason: "PATH: error: cannot open: No such file or directory". Every reader's
//   *File() function, the info command and VRML Inline read files through this one function.
// - FileLimits: for files a reader opens on its own (VRML Inline), regularOnly refuses
//   anything but a regular file ("no such regular file", decided before opening, so a FIFO
//   or device never blocks the reader) and maxBytes refuses larger files.
// - adviseHugePages() asks the kernel for transparent huge pages on the page-aligned interior
//   of a large buffer that has not been touched yet (halves the first-touch cost here); it is
//   only advice, never fails, and does nothing for buffers under 4 MiB.
// - Thread-safety: FileBytes is a move-only value; distinct objects are independent.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace facet {

struct FileBytes {
    FileBytes() = default;
    FileBytes(FileBytes&& other) noexcept;
    FileBytes& operator=(FileBytes&& other) noexcept;
    FileBytes(const FileBytes&) = delete;
    FileBytes& operator=(const FileBytes&) = delete;
    ~FileBytes();

    std::span<const std::byte> bytes() const { return {data_, size_}; }
    void release(); // unmaps or frees now; bytes() is then empty

    // Internals, set by readWholeFile(): either a mapping (mapped_ true) or owned_ holds the bytes.
    const std::byte* data_ = nullptr;
    std::size_t size_ = 0;
    bool mapped_ = false;
    std::vector<std::byte> owned_;
};

struct FileLimits {
    bool regularOnly = false;
    std::uint64_t maxBytes = std::numeric_limits<std::uint64_t>::max();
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
