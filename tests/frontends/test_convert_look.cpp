// `facet convert` to VRML97 keeps the look, on the project's own files (tests/data): STL and
// VRML 1.0 are drawn with GL's global ambient of 0.2 (formats/scene_lighting.h), which VRML97
// has not; the written file makes up for it with an ambient-only DirectionalLight and, for
// ambient colours that are not a multiple of the diffuse one, the emissive colour
// (formats/vrml/vrml_writer.h). Without that light the converted file renders darker. What
// VRML97 cannot express (a VRML 1.0 texture modulating a non-white material colour) is
// measured, so that the README's figure stays true.
#include "tests/frontends/convert_look.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>
#include <string>

namespace facet {
namespace {

const std::string kData = std::string(FACET_TEST_DATA_DIR) + "/";

std::string scratch(const std::string& name) {
    return test::scratchPath("convert_look", name);
}

// Converts tests/data/FILE (or a scratch file) and measures the converted file's look.
test::LookDifference converted(const std::string& model, const std::string& name) {
    const std::string out = scratch(name + ".wrl");
    std::string err;
    EXPECT_TRUE(test::convertToVrml97(model, out, err)) << err;
    return test::lookDifference(model, out);
}

class ConvertLook : public ::testing::TestWithParam<const char*> {};

TEST_P(ConvertLook, Vrml97RendersAsTheOriginal) {
    const std::string file = GetParam();
    const test::LookDifference d = converted(kData + file, file.substr(file.find('/') + 1));
    EXPECT_GE(d.share, test::kRequiredShare) << d.firstDifferences;
    EXPECT_LE(d.maxChannelDifference, test::kLookTolerance);
}

INSTANTIATE_TEST_SUITE_P(Data, ConvertLook,
                         ::testing::Values("stl/cube_ascii.stl",         // default material
                                           "stl/cube_viscam_binary.stl", // per-vertex colours
                                           "vrml/camera_materials_v1.wrl", "vrml/separator_v1.wrl",
                                           "vrml/lights_viewpoints_v2.wrl"));

// The ambient-only light carries GL's 0.2 global ambient: taken out, the cube is darker by
// 0.2 * 0.2 (ambient 0.2 of the default material) = 10/255 wherever it is drawn.
TEST(ConvertLook, TheAmbientLightMakesUpForGlsGlobalAmbient) {
    const std::string model = kData + "stl/cube_ascii.stl";
    const std::string out = scratch("cube_without_ambient.wrl");
    std::string err;
    ASSERT_TRUE(test::convertToVrml97(model, out, err)) << err;
    std::string text = test::readText(out);
    const std::string light = "DirectionalLight {\n  on TRUE\n  color 1 1 1\n  intensity 0\n"
                              "  ambientIntensity 0.2\n";
    const std::size_t at = text.find(light);
    ASSERT_NE(at, std::string::npos) << text.substr(0, 400);
    text.replace(at + light.size() - 4, 3, "0.0"); // ambientIntensity 0.0
    test::writeText(out, text);
    const test::LookDifference d = test::lookDifference(model, out);
    EXPECT_LT(d.share, 0.9);
    EXPECT_EQ(d.maxChannelDifference, 10);
}

// A VRML 1.0 ambient colour that is no multiple of the diffuse colour (red ambient, blue
// diffuse): the part the ambientIntensity cannot carry goes into the emissive colour.
TEST(ConvertLook, PerChannelAmbientColourGoesIntoTheEmissiveColour) {
    const std::string model = scratch("ambient_per_channel_v1.wrl");
    test::writeText(model, "#VRML V1.0 ascii\n"
                           "Separator {\n"
                           "  Material { ambientColor 1 0.5 0 diffuseColor 0.2 0.3 0.9 }\n"
                           "  Cube { }\n"
                           "}\n");
    const test::LookDifference d = converted(model, "ambient_per_channel_v1");
    EXPECT_GE(d.share, test::kRequiredShare) << d.firstDifferences;
    EXPECT_LE(d.maxChannelDifference, test::kLookTolerance);
    const std::string text = test::readText(scratch("ambient_per_channel_v1.wrl"));
    // ambientIntensity = min(1 / 0.2, 0.5 / 0.3, 0 / 0.9) = 0, emissive = 0.2 * ambient.
    EXPECT_NE(text.find("ambientIntensity 0\n"), std::string::npos) << text;
    EXPECT_NE(text.find("emissiveColor 0.2 0.1 0\n"), std::string::npos) << text;
}

// Not expressible: VRML 1.0 modulates an RGB(A) texture with the material colour (here GL's
// grey 0.8), a VRML97 RGB texture replaces it (4.14.5). Measured, with the README's figure.
TEST(ConvertLook, Vrml1TextureOnAColourIsTheListedDifference) {
    const test::LookDifference d = converted(kData + "vrml/texture_v1.wrl", "texture_v1");
    std::printf("texture_v1.wrl: %.3f %% of pixels within %d/255, max %d/255\n", 100.0 * d.share,
                test::kLookTolerance, d.maxChannelDifference);
    EXPECT_NEAR(d.share, 0.949, 0.005);
    EXPECT_EQ(d.maxChannelDifference, 41);
}

} // namespace
} // namespace facet
