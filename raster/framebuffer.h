// raster/framebuffer.h: the colour and depth buffers a Renderer draws into.
//
// Contract
// - Row 0 is the BOTTOM row (GL window coordinates, y up). Image writers flip once at output.
// - The stencil plane (4.1.5, 8 bits) is allocated only when a frame first uses it:
//   ensureStencil() (the Renderer calls it for a draw with the stencil test on or a stencil
//   clear) zero-fills it once; frames that never use stencil never touch it. resize() keeps an
//   allocated plane the size of the others (its contents are then undefined, as in GL).
// - Colour is RGBA8, one std::uint32_t per pixel with R in the lowest byte (so the bytes in
//   memory are R, G, B, A, as PNG writers want them). Depth is float window z in [0, 1].
// - A Framebuffer is plain data: resize() allocates once, later frames reuse the memory.
//   It is not thread-safe; the Renderer owns it for the duration of a frame.
// - The accumulation buffer (raster/accumulation.h) is allocated on first use by
//   Renderer::accumulate() or a clear with kClearAccum; resize() leaves it alone (it is sized
//   again at its next use).
#pragma once

#include "raster/accumulation.h"

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace facet {

// The memory of FrameMemoryAllocator: `bytes` on a 64-byte boundary, or for 2 MiB and more on a
// 2 MiB boundary advised as huge pages. freeFrameMemory() takes the same size. Throws
// std::bad_alloc. Also used for the Renderer's per-draw vertex arrays (raster/renderer.cpp), the
// other big arrays a one-frame `facet render` touches for the first time.
void* allocateFrameMemory(std::size_t bytes);
void freeFrameMemory(void* p, std::size_t bytes);

// The allocator of the framebuffer planes. Buffers start on a cache line (64 bytes): with a width
// that is a multiple of 16 every tile row then starts on a line, which lets the streaming clear
// write whole lines (unaligned, it is several times slower on the machines measured). Buffers of 2
// MiB and more start on a 2 MiB boundary and are advised as transparent huge pages (Linux madvise
// MADV_HUGEPAGE, where THP is in "madvise" mode as Debian's default): the first touch of a 1080p
// colour + depth pair then costs 8 page faults instead of 4000, which on a virtual machine is ~40
// ms of a `facet render`.
template <typename T>
struct FrameMemoryAllocator {
    using value_type = T;
    FrameMemoryAllocator() = default;
    template <typename U>
    FrameMemoryAllocator(const FrameMemoryAllocator<U>&) {}
    T* allocate(std::size_t n) { return static_cast<T*>(allocateFrameMemory(n * sizeof(T))); }
    void deallocate(T* p, std::size_t n) { freeFrameMemory(p, n * sizeof(T)); }
    template <typename U>
    bool operator==(const FrameMemoryAllocator<U>&) const {
        return true;
    }
};

template <typename T>
using FrameArray = std::vector<T, FrameMemoryAllocator<T>>;
using ColorBuffer = FrameArray<std::uint32_t>;
using DepthBuffer = FrameArray<float>;
using StencilBuffer = FrameArray<std::uint8_t>;

struct Framebuffer {
    int width = 0;
    int height = 0;
    ColorBuffer color;               // width * height, row 0 at the bottom
    DepthBuffer depth;               // width * height
    StencilBuffer stencil;           // width * height once ensureStencil() ran, else empty
    AccumulationBuffer accumulation; // empty until first used (raster/accumulation.h)

    void resize(int w, int h);
    void ensureStencil();
    std::uint32_t& colorAt(int x, int y) { return color[static_cast<std::size_t>(y) * width + x]; }
    std::uint32_t colorAt(int x, int y) const {
        return color[static_cast<std::size_t>(y) * width + x];
    }
    float depthAt(int x, int y) const { return depth[static_cast<std::size_t>(y) * width + x]; }
    std::uint8_t stencilAt(int x, int y) const {
        return stencil[static_cast<std::size_t>(y) * width + x];
    }
};

// GL's colour quantisation (2.14.9): round(c * 255) after clamping to [0, 1]; NaN gives 0.
inline std::uint8_t quantizeUnorm8(float c) {
    if (!(c > 0.0f)) return 0;
    if (c >= 1.0f) return 255;
    return static_cast<std::uint8_t>(c * 255.0f + 0.5f);
}
inline std::uint32_t packRgba8(glm::vec4 c) {
    return std::uint32_t(quantizeUnorm8(c.r)) | (std::uint32_t(quantizeUnorm8(c.g)) << 8) |
           (std::uint32_t(quantizeUnorm8(c.b)) << 16) | (std::uint32_t(quantizeUnorm8(c.a)) << 24);
}
glm::u8vec4 unpackRgba8(std::uint32_t p);

// Rows top to bottom, 4 bytes per pixel: what stb_image_write and the SDL texture want.
std::vector<std::uint8_t> topDownRgba(const Framebuffer& fb);

} // namespace facet
