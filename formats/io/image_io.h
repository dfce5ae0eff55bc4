// formats/io/image_io.h: reading RGBA8 images (PNG, JPEG, ... through stb_image) and writing an
// Image as PNG.
//
// Contract
// - Images are top-down rows of 4 bytes per pixel (R, G, B, A), as PNG stores them.
// - writePng(path, Image) is formats/io/png_writer.h's writePng of the image's rows (temporary
//   file + rename, so a failed or interrupted run never leaves a half-written PNG over a good
//   one); an image whose rgba is not width * height * 4 bytes is an error.
// - decodeImage() decodes a file's bytes already in memory (PNG, JPEG, GIF's first frame, BMP,
//   TGA, ... whatever stb_image reads) and says how many components the file holds: 1 grey,
//   2 grey + alpha, 3 RGB, 4 RGBA (palette PNGs count as RGB, or RGBA with a tRNS chunk; a
//   grey or RGB file whose transparency key made some pixel non-opaque counts one more). The
//   dimensions are checked against maxPixels before any pixel is decoded, so a small file
//   claiming a huge image costs nothing.
// - Errors throw std::runtime_error naming the file.
// - Thread-safety: stb_image keeps its failure reason per thread; no other shared state.
#pragma once

#include "formats/io/png_writer.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace facet {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba; // width * height * 4, top row first
};

void writePng(const std::string& path, const Image& image);
Image readImage(const std::string& path); // PNG, JPEG, ... (anything stb_image reads), as RGBA8

struct DecodedImage {
    Image image; // RGBA8, top row first
    int components = 0;
};
// Throws "NAME: cannot read image: REASON" or "NAME: image W x H has more than MAX pixels".
DecodedImage decodeImage(std::span<const std::byte> data, const std::string& name,
                         std::uint64_t maxPixels = 1ull << 26);

} // namespace facet
