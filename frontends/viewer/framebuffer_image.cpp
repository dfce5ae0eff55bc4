#include "frontends/viewer/framebuffer_image.h"

#include <cstddef>

namespace facet {

ImageRows framebufferRows(const Framebuffer& fb) {
    ImageRows rows;
    rows.width = fb.width;
    rows.height = fb.height;
    if (fb.width <= 0 || fb.height <= 0) return rows; // encodePng() reports the empty image
    const std::ptrdiff_t rowBytes = std::ptrdiff_t(fb.width) * 4;
    rows.top = reinterpret_cast<const std::uint8_t*>(fb.color.data()) + (fb.height - 1) * rowBytes;
    rows.rowStride = -rowBytes;
    return rows;
}

Image framebufferImage(const Framebuffer& fb) {
    Image image;
    image.width = fb.width;
    image.height = fb.height;
    image.rgba = topDownRgba(fb);
    return image;
}

} // namespace facet
