// Tests of formats/io/ascii_case.h.
#include "formats/io/ascii_case.h"

#include <gtest/gtest.h>

namespace facet {
namespace {

TEST(AsciiCase, LowercasesOnlyAsciiLetters) {
    EXPECT_EQ(asciiLowercase(".WRL.GZ"), ".wrl.gz");
    EXPECT_EQ(asciiLowercase("File:"), "file:");
    EXPECT_EQ(asciiLowercase("Az@[`{09"), "az@[`{09");
    // UTF-8 bytes (here "Ä", C3 84) are left as they are.
    EXPECT_EQ(asciiLowercase("\xC3\x84X"), "\xC3\x84x");
    EXPECT_EQ(asciiLowercase(""), "");
}

} // namespace
} // namespace facet
