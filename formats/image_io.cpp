#include "formats/image_io.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <unistd.h>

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
    if (!stbi_write_png_to_func(appendToVector, &png, image.width, image.height, 4, image.rgba.data(),
                                image.width * 4))
        throw std::runtime_error(path + ": PNG encoding failed");

    // Temporary name in the same directory, so the rename is atomic.
    std::string tmp = path + ".tmp" + std::to_string(::getpid());
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw std::runtime_error(path + ": cannot create " + tmp + ": " + std::strerror(errno));
    bool ok = std::fwrite(png.data(), 1, png.size(), f) == png.size();
    ok = (std::fflush(f) == 0) && ok;
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) {
        int err = errno;
        std::remove(tmp.c_str());
        throw std::runtime_error(path + ": write failed: " + std::strerror(err));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        int err = errno;
        std::remove(tmp.c_str());
        throw std::runtime_error(path + ": cannot rename " + tmp + ": " + std::strerror(err));
    }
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
