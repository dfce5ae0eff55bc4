// formats/image_io.h: reading and writing RGBA8 images (PNG, JPEG through stb_image).
//
// Contract
// - Images are top-down rows of 4 bytes per pixel (R, G, B, A), as PNG stores them.
// - writePng() writes to a temporary file beside the target and renames it over the target,
//   so a failed or interrupted run never leaves a half-written PNG over a good one.
// - Errors throw std::runtime_error naming the file.
#pragma once

#include <cstdint>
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

} // namespace facet
