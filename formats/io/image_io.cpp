#include "formats/io/image_io.h"

#include <algorithm>
#include <limits>
#include <span>
#include <stb_image.h>
#include <stdexcept>

namespace facet {

void writePng(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
        throw std::runtime_error(path + ": cannot write an empty or inconsistent image");
    writePng(path, ImageRows{image.width, image.height, image.rgba.data(),
                             std::ptrdiff_t(image.width) * 4});
}

Image readImage(const std::string& path) {
    int w = 0, h = 0, channels = 0;
    stbi_uc* pixels = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (!pixels) throw std::runtime_error(path + ": cannot read image: " + stbi_failure_reason());
    Image image;
    image.width = w;
    image.height = h;
    image.rgba.assign(pixels, pixels + static_cast<std::size_t>(w) * h * 4);
    stbi_image_free(pixels);
    return image;
}

DecodedImage decodeImage(std::span<const std::byte> data, const std::string& name,
                         std::uint64_t maxPixels) {
    auto fail = [&](const std::string& why) {
        throw std::runtime_error(name + ": cannot read image: " + why);
    };
    if (data.size() > std::size_t(std::numeric_limits<int>::max())) fail("file too large");
    const auto* bytes = reinterpret_cast<const stbi_uc*>(data.data());
    const int size = static_cast<int>(data.size());
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(bytes, size, &w, &h, &channels)) fail(stbi_failure_reason());
    if (w <= 0 || h <= 0) fail("empty image");
    if (std::uint64_t(w) * std::uint64_t(h) > maxPixels)
        throw std::runtime_error(name + ": image " + std::to_string(w) + " x " + std::to_string(h) +
                                 " has more than " + std::to_string(maxPixels) + " pixels");
    stbi_uc* pixels = stbi_load_from_memory(bytes, size, &w, &h, &channels, 4);
    if (!pixels) fail(stbi_failure_reason());
    DecodedImage out;
    out.image.width = w;
    out.image.height = h;
    out.image.rgba.assign(pixels, pixels + static_cast<std::size_t>(w) * h * 4);
    stbi_image_free(pixels);
    out.components = std::clamp(channels, 1, 4);
    if (out.components == 1 || out.components == 3) {
        // A tRNS colour key (grey or RGB PNG) gives alpha without an alpha channel.
        for (std::size_t i = 3; i < out.image.rgba.size(); i += 4)
            if (out.image.rgba[i] != 255) {
                ++out.components;
                break;
            }
    }
    return out;
}

} // namespace facet
