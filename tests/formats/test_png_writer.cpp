// tests/formats/test_png_writer.cpp: formats/io/png_writer.h -- a standard PNG (checked chunk by
// chunk and inflated by zlib itself, which verifies the Adler-32), the pixels back exactly, the
// same bytes for any thread count, bottom-up rows through a negative stride, and its errors.
#include "formats/io/image_io.h"
#include "formats/io/png_writer.h"

#include <cstring>
#include <gtest/gtest.h>
#include <stdexcept>
#include <string>
#include <vector>
#include <zlib.h>

namespace facet {
namespace {

// Pixels that make every filter and deflate path work: gradients, noise, flat runs.
Image testImage(int w, int h) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.resize(std::size_t(w) * h * 4);
    std::uint32_t noise = 12345;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = &img.rgba[(std::size_t(y) * w + x) * 4];
            noise = noise * 1664525u + 1013904223u;
            const bool flat = (x / 16 + y / 16) % 3 == 0;
            p[0] = flat ? 40 : std::uint8_t(x * 7);
            p[1] = flat ? 40 : std::uint8_t(y * 3);
            p[2] = flat ? 40 : std::uint8_t(noise >> 24);
            p[3] = std::uint8_t(255 - (x ^ y));
        }
    return img;
}

ImageRows rowsOf(const Image& img) {
    return {img.width, img.height, img.rgba.data(), std::ptrdiff_t(img.width) * 4};
}

std::uint32_t bigEndian32(const std::uint8_t* p) {
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 | p[3];
}

struct Chunks {
    std::vector<std::string> types;
    std::vector<std::uint8_t> ihdr;
    std::vector<std::uint8_t> zlibStream; // the IDATs' data, concatenated
};

// Walks the chunks, checking every length and CRC-32 (ISO/IEC 15948 5.3).
Chunks readChunks(const std::vector<std::uint8_t>& png) {
    static const std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    Chunks out;
    EXPECT_GE(png.size(), 8u);
    EXPECT_EQ(std::memcmp(png.data(), kSignature, 8), 0);
    std::size_t at = 8;
    while (at + 12 <= png.size()) {
        const std::uint32_t length = bigEndian32(&png[at]);
        EXPECT_LE(at + 12 + length, png.size());
        if (at + 12 + length > png.size()) break;
        const std::string type(reinterpret_cast<const char*>(&png[at + 4]), 4);
        const std::uint32_t crc = bigEndian32(&png[at + 8 + length]);
        EXPECT_EQ(crc, std::uint32_t(crc32(0, &png[at + 4], uInt(length + 4)))) << type;
        out.types.push_back(type);
        const std::uint8_t* data = &png[at + 8];
        if (type == "IHDR") out.ihdr.assign(data, data + length);
        if (type == "IDAT") out.zlibStream.insert(out.zlibStream.end(), data, data + length);
        at += 12 + length;
    }
    EXPECT_EQ(at, png.size());
    return out;
}

TEST(PngWriter, IsAStandardPngWithTheExactPixels) {
    // 700 x 300: 2801 bytes a row, 93 rows a band, so four bands (the last one shorter).
    const Image img = testImage(700, 300);
    const std::vector<std::uint8_t> png = encodePng(rowsOf(img));
    const Chunks chunks = readChunks(png);
    ASSERT_GE(chunks.types.size(), 3u);
    EXPECT_EQ(chunks.types.front(), "IHDR");
    EXPECT_EQ(chunks.types.back(), "IEND");
    EXPECT_EQ(chunks.types.size(), 2u + 4u) << "one IDAT per band";
    ASSERT_EQ(chunks.ihdr.size(), 13u);
    EXPECT_EQ(bigEndian32(&chunks.ihdr[0]), 700u);
    EXPECT_EQ(bigEndian32(&chunks.ihdr[4]), 300u);
    EXPECT_EQ(chunks.ihdr[8], 8);  // bit depth
    EXPECT_EQ(chunks.ihdr[9], 6);  // RGBA
    EXPECT_EQ(chunks.ihdr[12], 0); // no interlace

    // zlib's own inflate checks the header and the Adler-32 of the whole stream.
    const std::size_t rowBytes = 700 * 4;
    std::vector<std::uint8_t> raw((rowBytes + 1) * 300 + 1);
    uLongf rawSize = uLongf(raw.size());
    ASSERT_EQ(
        uncompress(raw.data(), &rawSize, chunks.zlibStream.data(), uLong(chunks.zlibStream.size())),
        Z_OK);
    ASSERT_EQ(rawSize, (rowBytes + 1) * 300);
    // Every row is filter type 2 (Up): undo it by hand.
    for (int y = 0; y < 300; ++y) {
        const std::uint8_t* row = &raw[std::size_t(y) * (rowBytes + 1)];
        ASSERT_EQ(row[0], 2) << "row " << y;
        for (std::size_t i = 0; i < rowBytes; ++i) {
            const std::uint8_t above = y > 0 ? img.rgba[std::size_t(y - 1) * rowBytes + i] : 0;
            ASSERT_EQ(std::uint8_t(row[1 + i] + above), img.rgba[std::size_t(y) * rowBytes + i])
                << "row " << y << " byte " << i;
        }
    }

    // And a PNG reader (stb_image) gives the pixels back.
    const DecodedImage decoded =
        decodeImage(std::as_bytes(std::span(png.data(), png.size())), "test.png");
    EXPECT_EQ(decoded.components, 4);
    EXPECT_EQ(decoded.image.width, 700);
    EXPECT_EQ(decoded.image.height, 300);
    EXPECT_TRUE(decoded.image.rgba == img.rgba);
}

TEST(PngWriter, BytesDoNotDependOnTheThreadCount) {
    const Image img = testImage(640, 900); // 2561 bytes a row: 102 rows a band, 9 bands
    const std::vector<std::uint8_t> one = encodePng(rowsOf(img), "t", 1);
    for (int threads : {2, 3, 8, 0}) EXPECT_TRUE(encodePng(rowsOf(img), "t", threads) == one);
}

TEST(PngWriter, NegativeStrideReadsBottomUpRows) {
    const Image img = testImage(33, 21);
    // The same pixels stored bottom row first, as a Framebuffer holds them.
    std::vector<std::uint8_t> bottomUp(img.rgba.size());
    const std::size_t rowBytes = 33 * 4;
    for (int y = 0; y < 21; ++y)
        std::memcpy(&bottomUp[std::size_t(20 - y) * rowBytes], &img.rgba[std::size_t(y) * rowBytes],
                    rowBytes);
    const ImageRows flipped{33, 21, bottomUp.data() + 20 * rowBytes, -std::ptrdiff_t(rowBytes)};
    EXPECT_TRUE(encodePng(flipped) == encodePng(rowsOf(img)));
}

TEST(PngWriter, TinyAndOneRowImages) {
    for (auto [w, h] : {std::pair{1, 1}, std::pair{5, 1}, std::pair{1, 7}, std::pair{100000, 1}}) {
        const Image img = testImage(w, h);
        const std::vector<std::uint8_t> png = encodePng(rowsOf(img));
        readChunks(png);
        const DecodedImage decoded =
            decodeImage(std::as_bytes(std::span(png.data(), png.size())), "tiny.png");
        EXPECT_TRUE(decoded.image.rgba == img.rgba) << w << " x " << h;
    }
}

TEST(PngWriter, EmptyImageIsAnErrorNamingTheFile) {
    const std::uint8_t pixel[4] = {};
    for (const ImageRows& rows :
         {ImageRows{0, 1, pixel, 4}, ImageRows{1, 0, pixel, 4}, ImageRows{1, 1, nullptr, 4}}) {
        try {
            encodePng(rows, "out/empty.png");
            ADD_FAILURE() << "no error";
        } catch (const std::runtime_error& e) {
            EXPECT_EQ(std::string(e.what()), "out/empty.png: cannot write an empty image");
        }
    }
}

} // namespace
} // namespace facet
