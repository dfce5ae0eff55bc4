#include "formats/io/file_io.h"

#include "formats/load_error.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utility>

namespace facet {

namespace {

// Why mmap: a mapping with MAP_POPULATE hands over the page cache's pages without a copy into
// fresh memory. On the virtual machines this runs on, the first touch of a new page costs
// about 10 us (docs/ARCHITECTURE.md, "Data path"), which for a 50 MB STL would cost more than
// parsing it. Transparent huge pages (adviseHugePages) halve that cost for the buffers the
// readers must allocate. Below this size a read() into a small buffer is as cheap as setting
// up a mapping.
constexpr std::size_t kMapThreshold = 256 * 1024;

[[noreturn]] void throwFileError(const std::string& path, const std::string& message) {
    throw LoadError(path, SourcePlace{}, message);
}

[[noreturn]] void throwSystemError(const std::string& path, const char* what, int err) {
    throwFileError(path, std::string(what) + ": " + std::strerror(err));
}

[[noreturn]] void throwTooLarge(const std::string& path, std::uint64_t maxBytes) {
    throwFileError(path, "larger than the size limit of " + std::to_string(maxBytes) + " bytes");
}

struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
};

} // namespace

FileBytes::FileBytes(FileBytes&& other) noexcept {
    *this = std::move(other);
}

FileBytes& FileBytes::operator=(FileBytes&& other) noexcept {
    if (this != &other) {
        release();
        data_ = std::exchange(other.data_, nullptr);
        size_ = std::exchange(other.size_, 0);
        mapped_ = std::exchange(other.mapped_, false);
        owned_ = std::move(other.owned_);
        if (!mapped_) data_ = owned_.data();
    }
    return *this;
}

FileBytes::~FileBytes() {
    release();
}

void FileBytes::release() {
    if (mapped_ && data_) ::munmap(const_cast<std::byte*>(data_), size_);
    mapped_ = false;
    data_ = nullptr;
    size_ = 0;
    owned_.clear();
}

FileBytes readWholeFile(const std::string& path, const FileLimits& limits) {
    struct stat st {};
    if (limits.regularOnly) {
        // Decided on the path before open(): opening a FIFO for reading would block.
        if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
            throwFileError(path, "no such regular file");
    }
    // O_NONBLOCK: a regular file swapped for a FIFO since the stat() still does not block.
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (limits.regularOnly ? O_NONBLOCK : 0));
    if (fd < 0) throwSystemError(path, "cannot open", errno);
    FdCloser closer{fd};
    if (::fstat(fd, &st) != 0) throwSystemError(path, "cannot stat", errno);
    if (limits.regularOnly && !S_ISREG(st.st_mode)) throwFileError(path, "no such regular file");
    if (S_ISDIR(st.st_mode)) throwFileError(path, "is a directory");
    if (S_ISREG(st.st_mode) && static_cast<std::uint64_t>(st.st_size) > limits.maxBytes)
        throwTooLarge(path, limits.maxBytes);

    FileBytes result;
    if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) >= kMapThreshold) {
        auto size = static_cast<std::size_t>(st.st_size);
        void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
        if (p != MAP_FAILED) {
            ::madvise(p, size, MADV_SEQUENTIAL);
            result.data_ = static_cast<const std::byte*>(p);
            result.size_ = size;
            result.mapped_ = true;
            return result;
        }
        // Fall through to read() (e.g. a file system without mmap).
    }

    // read() until EOF: also right for files whose st_size is 0 or wrong (/proc, pipes).
    std::size_t capacity = S_ISREG(st.st_mode) ? static_cast<std::size_t>(st.st_size) + 1 : 65536;
    std::vector<std::byte>& buf = result.owned_;
    buf.resize(capacity);
    std::size_t used = 0;
    for (;;) {
        if (used == buf.size()) buf.resize(buf.size() * 2);
        ssize_t n = ::read(fd, buf.data() + used, buf.size() - used);
        if (n < 0) {
            if (errno == EINTR) continue;
            throwSystemError(path, "read error", errno);
        }
        if (n == 0) break;
        used += static_cast<std::size_t>(n);
        if (used > limits.maxBytes) throwTooLarge(path, limits.maxBytes); // a growing file
    }
    buf.resize(used);
    result.data_ = buf.data();
    result.size_ = used;
    return result;
}

void adviseHugePages(void* data, std::size_t bytes) {
    constexpr std::uintptr_t kHuge = 2u << 20;
    if (!data || bytes < 2 * kHuge) return;
    auto begin = reinterpret_cast<std::uintptr_t>(data);
    std::uintptr_t alignedBegin = (begin + kHuge - 1) & ~(kHuge - 1);
    std::uintptr_t alignedEnd = (begin + bytes) & ~(kHuge - 1);
    if (alignedEnd > alignedBegin)
        ::madvise(reinterpret_cast<void*>(alignedBegin), alignedEnd - alignedBegin, MADV_HUGEPAGE);
}

} // namespace facet
