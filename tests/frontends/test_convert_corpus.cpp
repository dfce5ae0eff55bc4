// `facet convert` keeps the look (label: corpus): every file of ../shared/corpus that converts
// to VRML97 renders, through `facet render` with its default options, as the original does
// (tests/frontends/convert_look.h: at least 99.5 % of the pixels within 2/255 per channel).
// The figure of every file is printed. What VRML97 cannot express (README, "facet convert":
// a VRML 1.0 texture modulating a non-white material colour) no corpus file needs: the one
// textured VRML 1.0 file's image is not there, and it is drawn untextured both ways, so no file
// is exempt (test_convert_look.cpp measures the case on a file of its own).
#include "tests/frontends/convert_look.h"
#include "tests/support/test_files.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace facet {
namespace {

std::vector<std::string> corpusFiles() {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(FACET_CORPUS_DIR)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && name != "README.md" && name != "MANIFEST.tsv")
            names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
}

TEST(ConvertCorpus, Vrml97RendersAsTheOriginal) {
    std::size_t converted = 0;
    for (const std::string& name : corpusFiles()) {
        SCOPED_TRACE(name);
        const std::string model = std::string(FACET_CORPUS_DIR) + "/" + name;
        const std::string out = test::scratchPath("convert_corpus", name + ".wrl");
        std::string err;
        if (!test::convertToVrml97(model, out, err)) {
            std::printf("%-46s does not convert\n", name.c_str());
            continue;
        }
        ++converted;
        const test::LookDifference d = test::lookDifference(model, out);
        std::printf("%-46s %7.3f %% of pixels within %d/255, max %3d/255\n", name.c_str(),
                    100.0 * d.share, test::kLookTolerance, d.maxChannelDifference);
        EXPECT_GE(d.share, test::kRequiredShare) << out << "\n" << d.firstDifferences;
    }
    EXPECT_GE(converted, 39u); // every model file of the corpus converts
}

} // namespace
} // namespace facet
