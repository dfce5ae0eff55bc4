// Tests of frontends/viewer/warning_summary.h: warnings grouped by message, the place left out.
#include "frontends/viewer/warning_summary.h"

#include <gtest/gtest.h>

namespace facet {
namespace {

using Lines = std::vector<std::string>;

TEST(WarningSummary, GroupsByFileAndMessageInOrderOfFirstOccurrence) {
    const Lines warnings = {
        "a.wrl:170:3: warning: unknown field 'reflSpecular' of Material ignored",
        "a.wrl:171:9: warning: unknown field 'transmission' of Material ignored",
        "a.wrl:200:3: warning: unknown field 'reflSpecular' of Material ignored",
        "b.wrl:4:1: warning: unknown field 'reflSpecular' of Material ignored", // another file
        "a.wrl:230:3: warning: unknown field 'reflSpecular' of Material ignored",
    };
    const std::vector<WarningGroup> groups = groupWarnings(warnings);
    ASSERT_EQ(groups.size(), 3u);
    EXPECT_EQ(groups[0].file, "a.wrl");
    EXPECT_EQ(groups[0].message, "unknown field 'reflSpecular' of Material ignored");
    EXPECT_EQ(groups[0].count, 3u);
    EXPECT_EQ(groups[0].first, warnings[0]);
    EXPECT_EQ(groups[0].firstLine, 170u);
    EXPECT_EQ(groups[1].count, 1u);
    EXPECT_EQ(groups[2].file, "b.wrl");
    EXPECT_EQ(groups[2].count, 1u);
    EXPECT_EQ(summarizeWarnings(warnings, false),
              (Lines{"a.wrl: warning: unknown field 'reflSpecular' of Material ignored (3 times, "
                     "first at line 170)",
                     warnings[1], warnings[3]}));
}

TEST(WarningSummary, VerboseIsEveryWarningAsItWas) {
    const Lines warnings = {"a.wrl:1:1: warning: x", "a.wrl:2:1: warning: x"};
    EXPECT_EQ(summarizeWarnings(warnings, true), warnings);
    EXPECT_EQ(summarizeWarnings(warnings, false),
              (Lines{"a.wrl: warning: x (2 times, first at line 1)"}));
    EXPECT_EQ(summarizeWarnings({}, false), Lines{});
}

TEST(WarningSummary, BinaryPlacesNoPlaceAndOtherLines) {
    const Lines warnings = {
        "m.stl: byte 84: warning: 3 facet normal(s) NaN or infinite: recomputed",
        "m.stl: byte 134: warning: 3 facet normal(s) NaN or infinite: recomputed",
        "m.wrl: warning: more warnings not shown",
        "m.wrl: warning: more warnings not shown",
        "no marker here",
        "no marker here",
    };
    EXPECT_EQ(
        summarizeWarnings(warnings, false),
        (Lines{"m.stl: warning: 3 facet normal(s) NaN or infinite: recomputed (2 times, "
               "first at byte 84)",
               "m.wrl: warning: more warnings not shown (2 times)", "no marker here (2 times)"}));
}

// The place is read from the end: a file name with colons or digits stays whole, and a
// message that itself says ": warning: " is not split again.
TEST(WarningSummary, PlaceIsReadFromTheEnd) {
    const Lines warnings = {"C:/models/v2:1.wrl:12:4: warning: a: warning: b",
                            "C:/models/v2:1.wrl:13:4: warning: a: warning: b"};
    const std::vector<WarningGroup> groups = groupWarnings(warnings);
    ASSERT_EQ(groups.size(), 1u);
    EXPECT_EQ(groups[0].file, "C:/models/v2:1.wrl");
    EXPECT_EQ(groups[0].message, "a: warning: b");
    EXPECT_EQ(groups[0].firstLine, 12u);
    EXPECT_FALSE(groups[0].firstByteOffset);
    // Not a place: "x:y" is part of the file name.
    const std::vector<WarningGroup> named = groupWarnings({"dir:x:y: warning: m"});
    ASSERT_EQ(named.size(), 1u);
    EXPECT_EQ(named[0].file, "dir:x:y");
    EXPECT_FALSE(named[0].firstLine);
}

} // namespace
} // namespace facet
