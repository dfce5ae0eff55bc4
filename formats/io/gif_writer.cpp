#include "formats/io/gif_writer.h"

#include "formats/io/atomic_file.h"

#include <array>
#include <gif_lib.h>
#include <stdexcept>
#include <utility>

namespace facet {

namespace {

constexpr int kRedLevels = 6, kGreenLevels = 7, kBlueLevels = 6;

int nearestLevel(std::uint8_t c, int levels) {
    return (int(c) * (levels - 1) + 127) / 255;
}

std::uint8_t levelColor(int level, int levels) {
    return static_cast<std::uint8_t>((level * 255 + (levels - 1) / 2) / (levels - 1));
}

// giflib's output callback: appends to the writer's byte buffer (GifFileType::UserData).
int appendBytes(GifFileType* gif, const GifByteType* data, int length) {
    auto* bytes = static_cast<std::vector<std::byte>*>(gif->UserData);
    const auto* first = reinterpret_cast<const std::byte*>(data);
    bytes->insert(bytes->end(), first, first + length);
    return length;
}

} // namespace

std::uint8_t quantiseToCube(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    return static_cast<std::uint8_t>(
        (nearestLevel(r, kRedLevels) * kGreenLevels + nearestLevel(g, kGreenLevels)) * kBlueLevels +
        nearestLevel(b, kBlueLevels));
}

AnimatedGifWriter::AnimatedGifWriter(std::string path, int width, int height, int delayCentiseconds)
    : path_(std::move(path)), width_(width), height_(height), delay_(delayCentiseconds) {
    if (width < 1 || height < 1 || width > 65535 || height > 65535)
        throw std::runtime_error(path_ + ": a GIF is 1 to 65535 pixels wide and high");
    int error = 0;
    gif_ = EGifOpen(&bytes_, appendBytes, &error);
    if (!gif_) fail("cannot start the GIF", error);
    EGifSetGifVersion(gif_, true);

    std::array<GifColorType, 256> colors{};
    for (int r = 0; r < kRedLevels; ++r)
        for (int g = 0; g < kGreenLevels; ++g)
            for (int b = 0; b < kBlueLevels; ++b)
                colors[std::size_t((r * kGreenLevels + g) * kBlueLevels + b)] = {
                    levelColor(r, kRedLevels), levelColor(g, kGreenLevels),
                    levelColor(b, kBlueLevels)};
    ColorMapObject* map = GifMakeMapObject(256, colors.data());
    if (!map) fail("out of memory", E_GIF_ERR_NOT_ENOUGH_MEM);
    const int put = EGifPutScreenDesc(gif_, width, height, 8, 0, map); // copies the map
    GifFreeMapObject(map);
    if (put == GIF_ERROR) fail("cannot write the screen descriptor", gif_->Error);

    static const char kNetscape[] = "NETSCAPE2.0";
    const GifByteType loopForever[3] = {1, 0, 0}; // sub-block 1, loop count 0 (little endian)
    if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 11, kNetscape) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 3, loopForever) == GIF_ERROR ||
        EGifPutExtensionTrailer(gif_) == GIF_ERROR)
        fail("cannot write the loop extension", gif_->Error);
    row_.resize(std::size_t(width));
}

AnimatedGifWriter::~AnimatedGifWriter() {
    if (gif_) EGifCloseFile(gif_, nullptr);
}

void AnimatedGifWriter::fail(const std::string& what, int error) {
    const char* reason = GifErrorString(error);
    throw std::runtime_error(path_ + ": " + what + (reason ? std::string(": ") + reason : ""));
}

void AnimatedGifWriter::addFrame(const Image& frame) {
    if (!gif_) throw std::runtime_error(path_ + ": the GIF is already finished");
    if (frame.width != width_ || frame.height != height_ ||
        frame.rgba.size() != std::size_t(width_) * std::size_t(height_) * 4)
        throw std::runtime_error(path_ + ": a frame of another size than the first");
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.UserInputFlag = false;
    control.DelayTime = delay_;
    control.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    EGifGCBToExtension(&control, extension);
    if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, 4, extension) == GIF_ERROR ||
        EGifPutImageDesc(gif_, 0, 0, width_, height_, false, nullptr) == GIF_ERROR)
        fail("cannot write a frame", gif_->Error);
    for (int y = 0; y < height_; ++y) {
        const std::uint8_t* pixel = frame.rgba.data() + std::size_t(y) * std::size_t(width_) * 4;
        for (int x = 0; x < width_; ++x, pixel += 4)
            row_[std::size_t(x)] = quantiseToCube(pixel[0], pixel[1], pixel[2]);
        if (EGifPutLine(gif_, row_.data(), width_) == GIF_ERROR)
            fail("cannot write a frame", gif_->Error);
    }
}

void AnimatedGifWriter::finish() {
    if (!gif_) throw std::runtime_error(path_ + ": the GIF is already finished");
    int error = 0;
    const int closed = EGifCloseFile(gif_, &error); // frees gif_ either way
    gif_ = nullptr;
    if (closed == GIF_ERROR) fail("cannot finish the GIF", error);
    writeFileAtomically(path_, bytes_);
}

} // namespace facet
