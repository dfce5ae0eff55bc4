#include "tests/support/image_compare.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace facet::test {

ImageDiff compareImages(const Image& actual, const Image& expected, int tolerance) {
    ImageDiff diff;
    if (actual.width != expected.width || actual.height != expected.height) {
        diff.differingPixels = static_cast<std::size_t>(
            std::max(actual.width * actual.height, expected.width * expected.height));
        diff.maxChannelDifference = 255;
        diff.firstDifferences = "size differs";
        return diff;
    }
    std::ostringstream lines;
    int listed = 0;
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            std::size_t i = (static_cast<std::size_t>(y) * actual.width + x) * 4;
            int worst = 0;
            for (int c = 0; c < 4; ++c)
                worst = std::max(worst, std::abs(actual.rgba[i + c] - expected.rgba[i + c]));
            diff.maxChannelDifference = std::max(diff.maxChannelDifference, worst);
            if (worst <= tolerance) continue;
            ++diff.differingPixels;
            if (listed++ < 10) {
                lines << "  (" << x << "," << y << ") got ";
                for (int c = 0; c < 4; ++c) lines << int(actual.rgba[i + c]) << (c < 3 ? "," : "");
                lines << " want ";
                for (int c = 0; c < 4; ++c)
                    lines << int(expected.rgba[i + c]) << (c < 3 ? "," : "");
                lines << "\n";
            }
        }
    diff.firstDifferences = lines.str();
    return diff;
}

Image toImage(const Framebuffer& fb) {
    Image image;
    image.width = fb.width;
    image.height = fb.height;
    image.rgba = topDownRgba(fb);
    return image;
}

std::string goldenPath(const std::string& name) {
    return std::string(FACET_SOURCE_DIR) + "/tests/golden/" + name + ".png";
}

std::string testOutputPath(const std::string& fileName) {
    const std::filesystem::path path = std::filesystem::current_path() / "test-output" / fileName;
    std::filesystem::create_directories(path.parent_path()); // "ui/panel.actual.png" too
    return path.string();
}

Image diffImage(const Image& actual, const Image& expected, int tolerance) {
    Image out = expected;
    for (std::size_t i = 0; i + 3 < out.rgba.size(); i += 4) {
        bool differs = false;
        for (int c = 0; c < 4; ++c)
            differs |= std::abs(actual.rgba[i + c] - expected.rgba[i + c]) > tolerance;
        std::uint8_t grey = static_cast<std::uint8_t>(
            (expected.rgba[i] + expected.rgba[i + 1] + expected.rgba[i + 2]) / 6);
        out.rgba[i] = differs ? 255 : grey;
        out.rgba[i + 1] = differs ? 0 : grey;
        out.rgba[i + 2] = differs ? 0 : grey;
        out.rgba[i + 3] = 255;
    }
    return out;
}

::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name,
                                         int tolerance) {
    const std::string golden = goldenPath(name);
    const char* update = std::getenv("FACET_UPDATE_GOLDEN");
    if (update && std::string(update) == "1") {
        std::filesystem::create_directories(std::filesystem::path(golden).parent_path());
        writePng(golden, actual);
        return ::testing::AssertionFailure()
               << "golden " << golden << " rewritten (FACET_UPDATE_GOLDEN=1)";
    }
    if (!std::filesystem::exists(golden))
        return ::testing::AssertionFailure()
               << "golden " << golden << " missing; run with FACET_UPDATE_GOLDEN=1 to create it";
    Image expected = readImage(golden);
    ImageDiff diff = compareImages(actual, expected, tolerance);
    if (diff.differingPixels == 0) return ::testing::AssertionSuccess();
    std::string actualPath = testOutputPath(name + ".actual.png");
    writePng(actualPath, actual);
    std::string diffNote;
    if (actual.width == expected.width && actual.height == expected.height) {
        std::string diffPath = testOutputPath(name + ".diff.png");
        writePng(diffPath, diffImage(actual, expected, tolerance));
        diffNote = ", diff " + diffPath;
    }
    return ::testing::AssertionFailure()
           << name << ": " << diff.differingPixels << " pixels differ by more than " << tolerance
           << " (max " << diff.maxChannelDifference << "); actual " << actualPath << diffNote
           << "\n"
           << diff.firstDifferences;
}

} // namespace facet::test
