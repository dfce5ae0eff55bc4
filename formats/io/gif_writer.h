// formats/io/gif_writer.h: animated GIF output (giflib), frame by frame.
//
// Contract
// - AnimatedGifWriter encodes RGBA8 frames (formats/io/image_io.h Image, all of the size given
//   to the constructor) into one GIF89a that loops forever (NETSCAPE2.0 application extension,
//   loop count 0), each frame shown for delayCentiseconds hundredths of a second.
// - Palette: one global colour map, the fixed 6 x 7 x 6 RGB cube (252 colours, padded to 256
//   with black): levels r, b in 0..5 and g in 0..6, each channel's level the nearest one,
//   round(c * (n - 1) / 255), no dithering; the colour of level i is round(i * 255 / (n - 1)).
//   Deterministic and the same for every frame (quantiseToCube), so a turntable's frames do
//   not flicker between palettes. Alpha is ignored.
// - The encoded file is kept in memory and written by finish() through
//   formats/io/atomic_file.h writeFileAtomically (temporary name + rename): a failed run never
//   leaves half a GIF over a good file.
// - Errors (a frame of another size, giflib failing, the file not writable) throw
//   std::runtime_error "PATH: ..." naming the target.
// - Not thread-safe: one writer per thread.
#pragma once

#include "formats/io/image_io.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

struct GifFileType;

namespace facet {

// The cube index of one RGB colour: (r6 * 7 + g7) * 6 + b6.
std::uint8_t quantiseToCube(std::uint8_t r, std::uint8_t g, std::uint8_t b);

class AnimatedGifWriter {
public:
    AnimatedGifWriter(std::string path, int width, int height, int delayCentiseconds);
    ~AnimatedGifWriter();
    AnimatedGifWriter(const AnimatedGifWriter&) = delete;
    AnimatedGifWriter& operator=(const AnimatedGifWriter&) = delete;

    void addFrame(const Image& frame);
    void finish(); // closes the GIF and writes the file; once

private:
    [[noreturn]] void fail(const std::string& what, int error);

    std::string path_;
    int width_;
    int height_;
    int delay_;
    GifFileType* gif_ = nullptr;
    std::vector<std::byte> bytes_;
    std::vector<std::uint8_t> row_;
};

} // namespace facet
