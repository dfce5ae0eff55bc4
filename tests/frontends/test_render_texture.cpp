// Tests of frontends/cli/texture_options.h: `facet render --texture*` in-process: every bad
// value exits 2 naming its option, every bad image exits 1 naming the file, the help gives the
// formulas, the goldens of the sample bracket, and what the texture replaces and keeps.
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/render_command.h"
#include "tests/support/golden_scenes.h"
#include "tests/support/image_compare.h"
#include "tests/support/parse_args.h"
#include "tests/support/test_files.h"

#include <cstdint>
#include <filesystem>
#include <gtest/gtest.h>
#include <stb_image_write.h>
#include <string>
#include <vector>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";
const std::string kImages = std::string(FACET_SOURCE_DIR) + "/tests/data/images/";
const std::string kWood = kImages + "wood.png";

test::RunResult run(const std::vector<std::string>& args) {
    return test::runCapturing(runFacetCommandLine, args);
}

std::string scratch(const std::string& name) {
    return test::scratchPath("frontends_texture", name);
}

std::vector<std::string> renderSample(const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args{"render", kSample, "-o", out,      "--resolution",
                                  "64,48",  "--up",  "+Z", "--view", "iso"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
}

// `render ARGS...` as the CLI parses it (tests/support/parse_args.h).
constexpr auto parse = test::parseRenderArgs;

TEST(RenderTexture, OptionsReachTheViewSettings) {
    const RenderRequest none = parse({kSample, "-o", "x.png"});
    EXPECT_TRUE(none.view.texture.image.empty());
    const RenderRequest plain = parse({kSample, "-o", "x.png", "--texture", kWood});
    EXPECT_EQ(plain.view.texture.image, kWood);
    EXPECT_FALSE(plain.view.texture.mapping.has_value());
    EXPECT_EQ(plain.view.texture.repeat, 1.0f);
    const char* names[] = {"planar-xy", "planar-xz", "planar-yz", "box", "cylinder", "sphere"};
    for (int i = 0; i < 6; ++i) {
        const RenderRequest r = parse({kSample, "-o", "x.png", "--texture", kWood,
                                       "--texture-mapping", names[i], "--texture-repeat", "2.5"});
        EXPECT_EQ(r.view.texture.mapping, std::optional(static_cast<TextureMapping>(i)));
        EXPECT_EQ(r.view.texture.repeat, 2.5f);
    }
}

TEST(RenderTexture, BadValuesExitWith2NamingTheOption) {
    const std::string out = scratch("bad.png");
    struct Case {
        std::vector<std::string> extra;
        std::string option;
    };
    const std::vector<Case> cases{
        {{"--texture", kWood, "--texture-mapping", "planar"}, "--texture-mapping"},
        {{"--texture", kWood, "--texture-mapping", "Box"}, "--texture-mapping"},
        {{"--texture", kWood, "--texture-mapping", ""}, "--texture-mapping"},
        {{"--texture", kWood, "--texture-repeat", "0"}, "--texture-repeat"},
        {{"--texture", kWood, "--texture-repeat", "-1"}, "--texture-repeat"},
        {{"--texture", kWood, "--texture-repeat", "nan"}, "--texture-repeat"},
        {{"--texture", kWood, "--texture-repeat", "inf"}, "--texture-repeat"},
        {{"--texture", kWood, "--texture-repeat", "2x"}, "--texture-repeat"},
        {{"--texture", kWood, "--texture-repeat", "10001"}, "--texture-repeat"},
        {{"--texture", ""}, "--texture"},
        {{"--texture"}, "--texture"},
        {{"--texture-mapping", "box"}, "--texture-mapping"},
        {{"--texture-repeat", "2"}, "--texture-repeat"},
    };
    for (const Case& c : cases) {
        const test::RunResult r = run(renderSample(out, c.extra));
        EXPECT_EQ(r.code, 2) << c.extra.back() << ": " << r.err;
        EXPECT_NE(r.err.find(c.option), std::string::npos) << c.extra.back() << ": " << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(out));
}

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}

std::string bigEndian(std::uint32_t v) {
    return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
}

// A PNG signature and IHDR claiming `width` x `height` RGB pixels, and a few bytes of IDAT.
std::string pngHeaderClaiming(std::uint32_t width, std::uint32_t height) {
    const std::string ihdr =
        "IHDR" + bigEndian(width) + bigEndian(height) + std::string("\x08\x02\x00\x00\x00", 5);
    const std::string idat = "IDAT" + std::string("\x78\x9c\x00\x00\x00\xff\xff", 7);
    return std::string("\x89PNG\r\n\x1a\n", 8) + bigEndian(13) + ihdr + bigEndian(crc32(ihdr)) +
           bigEndian(7) + idat + bigEndian(crc32(idat));
}

TEST(RenderTexture, BadImagesExitWith1NamingTheFile) {
    const std::string out = scratch("bad_image.png");
    const std::string wood = test::readText(kWood);
    ASSERT_GT(wood.size(), 1000u);
    const std::string truncated = scratch("truncated.png");
    test::writeText(truncated, wood.substr(0, wood.size() / 2));
    // stb_image itself refuses 100000 x 100000 RGB (more than 2^30 bytes) in its header scan;
    // 10000 x 10000 passes it and meets decodeImage()'s limit of 2^26 pixels. Neither decodes.
    const std::string huge = scratch("huge_header.png");
    test::writeText(huge, pngHeaderClaiming(100000, 100000));
    const std::string large = scratch("large_header.png");
    test::writeText(large, pngHeaderClaiming(10000, 10000));
    const std::string text = scratch("not_an_image.png");
    test::writeText(text, "solid cube\nthis is not a picture\n");
    const std::string empty = scratch("empty.png");
    test::writeText(empty, "");
    const std::string missing = scratch("missing.png");
    const std::string directory = scratch("a_directory.png");
    std::filesystem::create_directories(directory);
    struct Case {
        std::string image;
        std::string reason;
    };
    const std::vector<Case> cases{
        {missing, "no such regular file"},
        {truncated, "cannot read image"},
        {huge, "cannot read image"},
        {large, "image 10000 x 10000 has more than 67108864 pixels"},
        {text, "cannot read image"},
        {empty, "cannot read image"},
        {directory, "no such regular file"},
    };
    for (const Case& c : cases) {
        const test::RunResult r = run(renderSample(out, {"--texture", c.image}));
        EXPECT_EQ(r.code, 1) << c.image << ": " << r.err;
        EXPECT_NE(r.err.find(c.image), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.reason), std::string::npos) << r.err;
        EXPECT_EQ(r.out, "");
    }
    EXPECT_FALSE(std::filesystem::exists(out)); // nothing written
}

TEST(RenderTexture, HelpGivesTheDefaultsAndFormulas) {
    const test::RunResult r = run({"render", "--help"});
    ASSERT_EQ(r.code, 0);
    for (const char* text :
         {"--texture ", "--texture-mapping", "--texture-repeat", "planar-xy: s = K (x - m_x) / e_x",
          "t = K (y - m_y) / e_y", "OBJECT_LINEAR", "box: per facet", "cylinder: about the --up",
          "s = K theta / 360 deg", "t = K (h - h_min) / e_h", "t = K (latitude / 180 deg + 1/2)",
          "Default: planar on the two longest box axes", "GL_MODULATE", "top row at t = 1",
          "2^26 pixels", "(0 < K <= 10000)", "keeps them"})
        EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

void expectGolden(const std::string& name) {
    const std::string out = scratch(name + ".png");
    const test::RunResult r = run(test::renderArguments(test::goldenScene(name), out));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_TRUE(test::matchesGolden(readImage(out), name));
}

TEST(RenderTextureGolden, BracketWoodDefaultPlanar) {
    expectGolden("frontends_bracket_texture_wood");
}
TEST(RenderTextureGolden, BracketMarbleBox) {
    expectGolden("frontends_bracket_texture_marble_box");
}
TEST(RenderTextureGolden, BracketWoodCylinder) {
    expectGolden("frontends_bracket_texture_cylinder");
}
TEST(RenderTextureGolden, BracketMarbleSphereRepeated) {
    expectGolden("frontends_bracket_texture_sphere");
}

TEST(RenderTexture, PixelsDoNotDependOnTheThreadCount) {
    for (const char* name :
         {"frontends_bracket_texture_wood", "frontends_bracket_texture_sphere"}) {
        const test::GoldenScene& scene = test::goldenScene(name);
        const std::string one = scratch(std::string(name) + "_1.png");
        const std::string eight = scratch(std::string(name) + "_8.png");
        ASSERT_EQ(run(test::renderArguments(scene, one, {"--threads", "1"})).code, 0);
        ASSERT_EQ(run(test::renderArguments(scene, eight, {"--threads", "8"})).code, 0);
        const test::ImageDiff d = test::compareImages(readImage(eight), readImage(one), 0);
        EXPECT_EQ(d.differingPixels, 0u) << name << d.firstDifferences;
    }
}

// The mapping matters (each option gives its own picture), and so does K.
TEST(RenderTexture, EveryMappingAndRepeatChangesThePicture) {
    std::vector<Image> pictures;
    for (const std::vector<std::string>& extra : std::vector<std::vector<std::string>>{
             {},
             {"--texture", kWood},
             {"--texture", kWood, "--texture-repeat", "3"},
             {"--texture", kWood, "--texture-mapping", "planar-xz"},
             {"--texture", kWood, "--texture-mapping", "planar-yz"},
             {"--texture", kWood, "--texture-mapping", "box"},
             {"--texture", kWood, "--texture-mapping", "cylinder"},
             {"--texture", kWood, "--texture-mapping", "sphere"}}) {
        const std::string out = scratch("mapping_" + std::to_string(pictures.size()) + ".png");
        const test::RunResult r = run(renderSample(out, extra));
        ASSERT_EQ(r.code, 0) << r.err;
        pictures.push_back(readImage(out));
    }
    for (std::size_t i = 0; i < pictures.size(); ++i)
        for (std::size_t j = i + 1; j < pictures.size(); ++j)
            EXPECT_GT(test::compareImages(pictures[i], pictures[j], 0).differingPixels, 50u)
                << i << " vs " << j;
    // planar-xy is the default for the bracket (120 x 50 x 50: y wins the tie with z).
    const std::string xy = scratch("mapping_xy.png");
    ASSERT_EQ(run(renderSample(xy, {"--texture", kWood, "--texture-mapping", "planar-xy"})).code,
              0);
    EXPECT_EQ(test::compareImages(readImage(xy), pictures[1], 0).differingPixels, 0u);
}

// JPEG works as PNG does: the same image through both gives nearly the same picture.
TEST(RenderTexture, JpegImagesWork) {
    const Image wood = readImage(kWood);
    const std::string jpeg = scratch("wood.jpg");
    ASSERT_NE(stbi_write_jpg(jpeg.c_str(), wood.width, wood.height, 4, wood.rgba.data(), 95), 0);
    const std::string fromPng = scratch("from_png.png"), fromJpeg = scratch("from_jpeg.png");
    ASSERT_EQ(run(renderSample(fromPng, {"--texture", kWood})).code, 0);
    const test::RunResult r = run(renderSample(fromJpeg, {"--texture", jpeg}));
    ASSERT_EQ(r.code, 0) << r.err;
    const test::ImageDiff d = test::compareImages(readImage(fromJpeg), readImage(fromPng), 12);
    EXPECT_LT(d.differingPixels, 20u) << d.firstDifferences;
}

// A VRML shape with texture coordinates keeps them (the mapping does not touch it), with the
// user's image instead of the file's.
TEST(RenderTexture, VrmlShapesWithTextureCoordinatesKeepThem) {
    const std::string file = std::string(FACET_TEST_DATA_DIR) + "/vrml/image_texture_v2.wrl";
    auto render = [&](const std::string& name, std::vector<std::string> extra) {
        const std::string out = scratch(name);
        std::vector<std::string> args{"render", file, "-o", out, "--resolution", "96,72"};
        args.insert(args.end(), extra.begin(), extra.end());
        const test::RunResult r = run(args);
        EXPECT_EQ(r.code, 0) << r.err;
        return readImage(out);
    };
    const Image own = render("vrml_own.png", {});
    const Image box = render("vrml_box.png", {"--texture", kWood, "--texture-mapping", "box"});
    const Image sphere =
        render("vrml_sphere.png", {"--texture", kWood, "--texture-mapping", "sphere"});
    EXPECT_GT(test::compareImages(box, own, 0).differingPixels, 500u);  // the image replaced
    EXPECT_EQ(test::compareImages(box, sphere, 0).differingPixels, 0u); // every shape has coords
}

} // namespace
} // namespace facet
