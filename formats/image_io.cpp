#include "formats/image_io.h"

#include "formats/atomic_file.h"

#include <span>
#include <stb_image.h>
#include <stb_image_write.h>
#include <stdexcept>

namespace facet {

namespace {

void appendToVector(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

} // namespace

void writePng(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
        throw std::runtime_error(path + ": cannot write an empty or inconsistent image");

    // Encode in memory first: a failure then never touches the file system.
    std::vector<std::uint8_t> png;
    if (!stbi_write_png_to_func(appendToVector, &png, image.width, image.height, 4,
                                image.rgba.data(), image.width * 4))
        throw std::runtime_error(path + ": PNG encoding failed");

    writeFileAtomically(path, std::as_bytes(std::span(png)));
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

} // namespace facet
