#include "formats/texture_file.h"

#include "formats/io/file_io.h"
#include "formats/io/image_io.h"

#include <algorithm>

namespace facet {

namespace {

TextureImage imageFromBytes(const std::string& path, std::span<const std::byte> bytes,
                            std::uint64_t maxPixels) {
    DecodedImage decoded = decodeImage(bytes, path, maxPixels);
    TextureImage image;
    image.source = path;
    image.fromFile = true;
    image.width = decoded.image.width;
    image.height = decoded.image.height;
    image.components = decoded.components;
    const std::size_t row = std::size_t(image.width) * 4;
    image.rgba.resize(decoded.image.rgba.size());
    for (int y = 0; y < image.height; ++y)
        std::copy_n(decoded.image.rgba.data() + std::size_t(image.height - 1 - y) * row, row,
                    image.rgba.data() + std::size_t(y) * row);
    return image;
}

} // namespace

TextureImage readTextureImageFile(const std::string& path, const TextureFileLimits& limits) {
    const FileBytes bytes = readWholeFile(path, {.regularOnly = true, .maxBytes = limits.maxBytes});
    return imageFromBytes(path, bytes.bytes(), limits.maxPixels);
}

} // namespace facet
