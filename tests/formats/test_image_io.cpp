// tests/formats/test_image_io.cpp: PNG write/read round trip and the no-half-written-file rule.
#include "formats/io/image_io.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <stdexcept>
#include <unistd.h>

namespace facet {
namespace {

namespace fs = std::filesystem;

// A fresh, empty directory under the system temp dir, removed at the end of the test.
struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() /
               ("facet_image_io_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(path)) names.push_back(e.path().filename());
        std::sort(names.begin(), names.end());
        return names;
    }
};

Image gradient(int w, int h) {
    Image img;
    img.width = w;
    img.height = h;
    img.rgba.resize(std::size_t(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = &img.rgba[(std::size_t(y) * w + x) * 4];
            p[0] = std::uint8_t(x * 17);
            p[1] = std::uint8_t(y * 31);
            p[2] = std::uint8_t(x ^ y);
            p[3] = std::uint8_t(255 - x);
        }
    return img;
}

std::string fileBytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ImageIo, PngRoundTripIsExact) {
    TempDir dir;
    const Image img = gradient(13, 7);
    const fs::path file = dir.path / "out.png";
    writePng(file, img);
    Image back = readImage(file);
    EXPECT_EQ(back.width, 13);
    EXPECT_EQ(back.height, 7);
    EXPECT_EQ(back.rgba, img.rgba);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"}); // no temporary left
}

TEST(ImageIo, OverwriteReplacesTheFile) {
    TempDir dir;
    const fs::path file = dir.path / "out.png";
    writePng(file, gradient(4, 4));
    writePng(file, gradient(5, 3));
    EXPECT_EQ(readImage(file).width, 5);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.png"});
}

TEST(ImageIo, UnwritablePathThrowsAndLeavesNoTemporary) {
    TempDir dir;
    // A directory that does not exist: the temporary cannot even be created.
    EXPECT_THROW(writePng(dir.path / "missing" / "out.png", gradient(2, 2)), std::runtime_error);
    EXPECT_TRUE(dir.entries().empty());
    // The target is a directory: the temporary is written, the rename fails, the temporary
    // must be removed again.
    fs::create_directory(dir.path / "target.png");
    EXPECT_THROW(writePng(dir.path / "target.png", gradient(2, 2)), std::runtime_error);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"target.png"});
    EXPECT_TRUE(fs::is_directory(dir.path / "target.png"));
}

TEST(ImageIo, FailedWriteLeavesAnExistingPngUntouched) {
    TempDir dir;
    const fs::path file = dir.path / "good.png";
    writePng(file, gradient(6, 6));
    const std::string before = fileBytes(file);
    // An inconsistent image is refused before anything is written.
    Image broken = gradient(6, 6);
    broken.rgba.pop_back();
    EXPECT_THROW(writePng(file, broken), std::runtime_error);
    EXPECT_EQ(fileBytes(file), before);
    // The temporary's name is taken by a directory: creating it fails; the PNG stays.
    fs::create_directory(file.string() + ".tmp" + std::to_string(::getpid()));
    EXPECT_THROW(writePng(file, gradient(3, 3)), std::runtime_error);
    EXPECT_EQ(fileBytes(file), before);
    EXPECT_EQ(readImage(file).width, 6);
}

TEST(ImageIo, ReadingAMissingOrBadFileThrows) {
    TempDir dir;
    EXPECT_THROW(readImage(dir.path / "none.png"), std::runtime_error);
    std::ofstream(dir.path / "bad.png") << "not a png";
    EXPECT_THROW(readImage(dir.path / "bad.png"), std::runtime_error);
}

std::span<const std::byte> asBytes(const std::string& s) {
    return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

TEST(ImageIo, DecodeImageSaysHowManyComponentsTheFileHas) {
    TempDir dir;
    const Image img = gradient(3, 2);
    writePng(dir.path / "rgba.png", img);
    DecodedImage rgba = decodeImage(asBytes(fileBytes(dir.path / "rgba.png")), "rgba.png");
    EXPECT_EQ(rgba.components, 4);
    EXPECT_EQ(rgba.image.width, 3);
    EXPECT_EQ(rgba.image.height, 2);
    EXPECT_EQ(rgba.image.rgba, img.rgba); // top row first, as written
    // Opaque: the PNG encoder still writes 4 channels; alpha 255 everywhere.
    Image opaque = img;
    for (std::size_t i = 3; i < opaque.rgba.size(); i += 4) opaque.rgba[i] = 255;
    writePng(dir.path / "opaque.png", opaque);
    EXPECT_EQ(decodeImage(asBytes(fileBytes(dir.path / "opaque.png")), "o").components, 4);
}

TEST(ImageIo, DecodeImageRefusesGarbageAndHugeImagesBeforeDecoding) {
    TempDir dir;
    try {
        decodeImage(asBytes("not an image"), "bad.png");
        ADD_FAILURE() << "no throw";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()).rfind("bad.png: cannot read image: ", 0), 0u) << e.what();
    }
    writePng(dir.path / "big.png", gradient(10, 10));
    try {
        decodeImage(asBytes(fileBytes(dir.path / "big.png")), "big.png", 99);
        ADD_FAILURE() << "no throw";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "big.png: image 10 x 10 has more than 99 pixels");
    }
    EXPECT_EQ(decodeImage(asBytes(fileBytes(dir.path / "big.png")), "big.png", 100).image.width,
              10);
}

} // namespace
} // namespace facet
