// tests/support/image_compare.h: golden-image comparison with a diff picture on failure.
//
// expectMatchesGolden() compares a rendered image with tests/golden/NAME.png byte for byte
// (or within a per-channel tolerance). On a mismatch it writes, under the build directory's
// test-output/ folder, NAME.actual.png and NAME.diff.png (differing pixels in red on a grey
// copy of the golden) and lists the first differing pixels. With FACET_UPDATE_GOLDEN=1 in the
// environment it (re)writes the golden instead and the test fails, so that an update is never
// silent.
#pragma once

#include "formats/io/image_io.h"
#include "raster/framebuffer.h"

#include <gtest/gtest.h>
#include <string>

namespace facet::test {

struct ImageDiff {
    std::size_t differingPixels = 0; // pixels with any channel differing by more than tolerance
    int maxChannelDifference = 0;
    std::string firstDifferences; // "(x,y) got r,g,b,a want r,g,b,a" lines, at most 10
};

ImageDiff compareImages(const Image& actual, const Image& expected, int tolerance);
// A grey copy of `expected` with the pixels where any channel of `actual` differs by more than
// `tolerance` in red; the images have the same size.
Image diffImage(const Image& actual, const Image& expected, int tolerance);
Image toImage(const Framebuffer& fb); // top-down RGBA

std::string goldenPath(const std::string& name);         // tests/golden/NAME.png in the source tree
std::string testOutputPath(const std::string& fileName); // BUILD/test-output/FILE

::testing::AssertionResult matchesGolden(const Image& actual, const std::string& name,
                                         int tolerance = 0);

} // namespace facet::test
