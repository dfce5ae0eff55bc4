// tests/formats/test_load_error.cpp: the one message shape of errors and warnings.
#include "formats/load_error.h"

#include <gtest/gtest.h>

namespace facet {
namespace {

TEST(LoadError, MessageShapes) {
    EXPECT_STREQ(LoadError("a.wrl", SourcePlace{3, 7, std::nullopt}, "expected X").what(),
                 "a.wrl:3:7: error: expected X");
    EXPECT_STREQ(LoadError("a.stl", SourcePlace{std::nullopt, std::nullopt, 84}, "short").what(),
                 "a.stl: byte 84: error: short");
    EXPECT_STREQ(LoadError("a.stl", SourcePlace{}, "cannot open").what(),
                 "a.stl: error: cannot open");
    LoadError e("f", SourcePlace{2, std::nullopt, std::nullopt}, "m");
    EXPECT_STREQ(e.what(), "f:2: error: m");
    EXPECT_EQ(e.file(), "f");
    EXPECT_EQ(e.message(), "m");
    EXPECT_EQ(*e.place().line, 2u);
}

TEST(LoadError, WarningsHaveTheSameShape) {
    EXPECT_EQ(formatSourceMessage("a.wrl", SourcePlace{3, 7, std::nullopt}, "warning", "w"),
              "a.wrl:3:7: warning: w");
    EXPECT_EQ(
        formatSourceMessage("a.stl", SourcePlace{std::nullopt, std::nullopt, 9}, "warning", "w"),
        "a.stl: byte 9: warning: w");
    EXPECT_EQ(formatSourceMessage("a", SourcePlace{}, "warning", "w"), "a: warning: w");
    // A file name that itself contains ": error: " stays as it is.
    EXPECT_EQ(formatSourceMessage("x: error: y", SourcePlace{}, "warning", "w"),
              "x: error: y: warning: w");
}

} // namespace
} // namespace facet
