// formats/texture_file.h: an image file read as a texture image (formats/scene.h TextureImage),
// under the limits every texture file Facet opens follows: VRML's ImageTexture and Texture2
// filename, and `facet render --texture`.
//
// Contract
// - readTextureImageFile(path, limits): the file's bytes through readWholeFile() with
//   FileLimits{regularOnly, maxBytes} (formats/io/file_io.h: anything but a regular file is
//   refused before it is opened, so a FIFO or device never blocks), then decodeImage()
//   (formats/io/image_io.h: PNG, JPEG, GIF, BMP, TGA, ... through stb_image) with maxPixels
//   checked against the header before any pixel is decoded, so a small file claiming 100000 x
//   100000 pixels costs nothing. Memory is bounded by maxBytes + 4 * maxPixels bytes.
// - The result's rows are bottom-up (row 0 is t = 0, as glTexImage2D takes them): the file's
//   top row is the last row, t = 1. source = path, fromFile = true, components as decodeImage()
//   counts them (1 grey, 2 grey + alpha, 3 RGB, 4 RGBA).
// - TextureFileLimits' defaults are VrmlOptions' (formats/vrml/vrml.h maxInlineBytes,
//   maxTexturePixels): 256 MiB and 2^26 pixels.
// - Errors: LoadError "PATH: error: REASON" for a file that cannot be read (missing, not a
//   regular file, larger than maxBytes); std::runtime_error "PATH: cannot read image: REASON"
//   (truncated, corrupt, not an image) or "PATH: image W x H has more than MAX pixels".
// - Thread-safety: a free function; stb_image keeps its failure reason per thread.
#pragma once

#include "formats/scene.h"

#include <cstdint>
#include <string>

namespace facet {

struct TextureFileLimits {
    std::uint64_t maxBytes = 256ull << 20;
    std::uint64_t maxPixels = 1ull << 26;
};

TextureImage readTextureImageFile(const std::string& path, const TextureFileLimits& limits = {});

} // namespace facet
