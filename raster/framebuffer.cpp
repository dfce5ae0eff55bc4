#include "raster/framebuffer.h"

#include <algorithm>
#include <cstring>
#include <new>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace facet {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
constexpr std::align_val_t kCacheLine{64};
} // namespace

void* allocateFrameMemory(std::size_t bytes) {
    if (bytes < kHugePage) return ::operator new(bytes, kCacheLine);
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = ::operator new (rounded, std::align_val_t{kHugePage});
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE); // advice only: failing (THP "never") changes nothing
#endif
    return p;
}

void freeFrameMemory(void* p, std::size_t bytes) {
    if (bytes < kHugePage)
        ::operator delete(p, kCacheLine);
    else
        ::operator delete (p, std::align_val_t{kHugePage});
}

void Framebuffer::resize(int w, int h) {
    width = w;
    height = h;
    std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    color.resize(n);
    depth.resize(n);
    if (!stencil.empty()) stencil.resize(n);
}

void Framebuffer::ensureStencil() {
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (stencil.size() != n) stencil.assign(n, 0);
}

glm::u8vec4 unpackRgba8(std::uint32_t p) {
    return {std::uint8_t(p & 0xff), std::uint8_t((p >> 8) & 0xff), std::uint8_t((p >> 16) & 0xff),
            std::uint8_t(p >> 24)};
}

std::vector<std::uint8_t> topDownRgba(const Framebuffer& fb) {
    std::vector<std::uint8_t> out(static_cast<std::size_t>(fb.width) * fb.height * 4);
    for (int y = 0; y < fb.height; ++y) {
        const std::uint32_t* src =
            fb.color.data() + static_cast<std::size_t>(fb.height - 1 - y) * fb.width;
        std::memcpy(out.data() + static_cast<std::size_t>(y) * fb.width * 4, src,
                    static_cast<std::size_t>(fb.width) * 4);
    }
    return out;
}

} // namespace facet
