// formats/io/png_writer.h: PNG encoding of RGBA8 rows, fast enough for a 1080p frame per call.
//
// Contract
// - ImageRows is a view, not a copy: `top` points at the first byte of the TOP row, and row y
//   (y = 0 at the top) starts at top + y * rowStride bytes. A negative stride reads a bottom-up
//   buffer (a Framebuffer, raster/framebuffer.h) without flipping it first. Pixels are 4 bytes,
//   R, G, B, A; the rows must stay alive and unchanged during the call.
// - encodePng() gives a standard PNG (ISO/IEC 15948): 8-bit RGBA, no interlace, every row with
//   filter type 2 (Up), one zlib stream at compression level 2 (zlib, RFC 1950/1951) split over
//   as many IDAT chunks as there are bands. Bands of rows (about 256 KiB of filtered bytes each,
//   a number of rows that depends only on the width) are deflated on their own -- each from a
//   fresh dictionary, ended by a full flush -- and concatenated, as pigz does, so the bands run
//   on all cores and the bytes are the same whatever the thread count (tests/formats).
// - Why not stb_image_write: its deflate took 40 % of a 1080p `facet render` (240 ms for one
//   picture); this writer takes ~7 ms on 2 cores and its files are smaller.
// - writePng() encodes in memory first, then writes through formats/io/atomic_file.h (temporary
//   name + rename): a failure never leaves a half-written file.
// - Errors throw std::runtime_error naming the file ("PATH: ..."): an empty image, a width whose
//   rows do not fit the format (over 2^29 pixels), a zlib failure, and the writer's errors.
// - Thread-safety: free functions with no shared state; encodePng() starts and joins its own
//   threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace facet {

struct ImageRows {
    int width = 0;
    int height = 0;
    const std::uint8_t* top = nullptr; // first byte of the top row
    std::ptrdiff_t rowStride = 0;      // bytes from one row to the next one down
};

// `name` only labels the error messages. threads: how many threads deflate the bands (0: one per
// hardware thread, at most 8); the bytes do not depend on it.
std::vector<std::uint8_t> encodePng(const ImageRows& rows, const std::string& name = "PNG",
                                    int threads = 0);
void writePng(const std::string& path, const ImageRows& rows);

} // namespace facet
