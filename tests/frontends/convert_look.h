// tests/frontends/convert_look.h: how far a model converted to VRML97 looks from its original,
// for the `facet convert` look tests (test_convert_look.cpp on tests/data, test_convert_corpus.cpp
// on ../shared/corpus).
//
// Contract
// - convertToVrml97(): runConvert (frontends/cli/convert_command.h) IN -> OUT as VRML97 with
//   the default options; false (and the message in `err`) when it does not convert.
// - lookDifference(): renders ORIGINAL and CONVERTED the way `facet render MODEL` does with its
//   default options, at kLookWidth x kLookHeight, to PNGs beside CONVERTED, and compares them
//   with tests/support/image_compare.h at kLookTolerance per channel: the share of pixels within
//   it and the largest channel difference. A render that fails is a test failure (ADD_FAILURE)
//   and gives share 0.
// - The requirement (issue "One home for each idea"): share >= kRequiredShare.
// - Header-only; not thread-safe (the render command is not).
#pragma once

#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/convert_command.h"
#include "tests/support/image_compare.h"

#include <gtest/gtest.h>
#include <sstream>
#include <string>

namespace facet::test {

constexpr int kLookWidth = 320, kLookHeight = 240;
constexpr int kLookTolerance = 2;        // per channel, of 255
constexpr double kRequiredShare = 0.995; // of the pixels within kLookTolerance

inline bool convertToVrml97(const std::string& in, const std::string& out, std::string& err) {
    ConvertRequest request;
    request.input = in;
    request.output = out;
    request.format = OutputFormat::Vrml2;
    std::ostringstream o, e;
    const bool ok = runConvert(request, o, e) == 0;
    err = e.str();
    return ok;
}

struct LookDifference {
    double share = 0; // of the pixels within kLookTolerance
    int maxChannelDifference = 0;
    std::string firstDifferences;
};

inline LookDifference lookDifference(const std::string& original, const std::string& converted) {
    auto render = [](const std::string& model, const std::string& png) {
        std::ostringstream o, e;
        const int code =
            runFacetCommandLine({"render", model, "-o", png, "--resolution",
                                 std::to_string(kLookWidth) + "," + std::to_string(kLookHeight)},
                                o, e);
        if (code != 0) ADD_FAILURE() << "facet render " << model << ": " << e.str();
        return code == 0;
    };
    LookDifference result;
    const std::string before = converted + ".original.png", after = converted + ".png";
    if (!render(original, before) || !render(converted, after)) return result;
    const Image a = readImage(after), b = readImage(before);
    const ImageDiff diff = compareImages(a, b, kLookTolerance);
    result.share = 1.0 - double(diff.differingPixels) / (double(a.width) * a.height);
    result.maxChannelDifference = diff.maxChannelDifference;
    result.firstDifferences = diff.firstDifferences;
    return result;
}

} // namespace facet::test
