// Tests of frontends/cli/info_command.h, convert_command.h and cli.h: `facet info` text and JSON
// (exact for a tiny file), `facet convert` round trips and exit codes, `facet render` on VRML
// (--viewpoint, the file's background, --no-inline) and goldens of the project's own VRML files.
#include "formats/io/image_io.h"
#include "formats/model_file.h"
#include "frontends/cli/cli.h"
#include "frontends/cli/convert_command.h"
#include "frontends/cli/info_command.h"
#include "frontends/cli/render_command.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/view_settings.h"
#include "tests/support/golden_scenes.h"
#include "tests/support/image_compare.h"
#include "tests/support/parse_args.h"
#include "tests/support/test_files.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace facet {
namespace {

const std::string kVrml = std::string(FACET_TEST_DATA_DIR) + "/vrml/";
const std::string kTiny = kVrml + "info_tiny_v2.wrl";
const std::string kLights = kVrml + "lights_viewpoints_v2.wrl";
const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

using test::readText;
using test::RunResult;
using test::writeText;

RunResult facet(const std::vector<std::string>& args) {
    return test::runCapturing(runFacetCommandLine, args);
}

std::string scratch(const std::string& name) {
    return test::scratchPath("frontends_info_convert", name);
}

// Needed bytes of info_tiny_v2.wrl, counted by hand from the file: the header line (15),
// skyColor "[ 0.1 0.2 0.3 ]" (15), Viewpoint position "2 0.5 6" (7) and description "\"front\""
// (7), DirectionalLight direction "0 0 -1" (6), diffuseColor "1 0 0" (5), point
// "[ 0 0 0, 1 0 0, 1 1 0, 0 1 0 ]" (30), coordIndex "[ 0 1 2 3 -1 ]" (14), translation
// "3 0 0" (5) = 104 of 500. The USE'd quad counts once; WorldInfo, names, braces, comments not.
TEST(InfoCommand, TextOfATinyFileIsExact) {
    RunResult r = facet({"info", kTiny});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out, kTiny + "\n"
                             "  format:      vrml2 (#VRML V2.0 utf8)\n"
                             "  shapes:      2 (1 meshes)\n"
                             "  triangles:   4 drawn, 2 unique\n"
                             "  lines:       0 segments, 0 points\n"
                             "  vertices:    4 welded, 6 with normal/colour/texcoord splits\n"
                             "  bounds:      min 0 0 0, max 4 1 0\n"
                             "  materials:   1\n"
                             "  textures:    0\n"
                             "  lights:      1\n"
                             "  viewpoints:  1: 1 \"front\"\n"
                             "  not needed:  396 of 500 bytes (79.2 %)\n"
                             "  warnings:    0\n");
}

TEST(InfoCommand, JsonOfATinyFileIsExact) {
    RunResult r = facet({"info", "--json", kTiny});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "{\"file\": \"" + kTiny +
                         "\", \"format\": \"vrml2\", \"header\": \"#VRML V2.0 utf8\", \"gzip\": "
                         "false, \"shapes\": 2, \"meshes\": 1, \"triangles\": 4, "
                         "\"uniqueTriangles\": 2, \"lineSegments\": 0, \"points\": 0, "
                         "\"weldedVertices\": 4, \"vertices\": 6, \"bounds\": {\"min\": [0, 0, "
                         "0], \"max\": [4, 1, 0]}, \"materials\": 1, \"textures\": 0, "
                         "\"textureImages\": [], "
                         "\"lights\": 1, \"viewpoints\": [\"front\"], \"fileBytes\": 500, "
                         "\"measuredBytes\": 500, \"neededBytes\": 104, \"unneededBytes\": 396, "
                         "\"warningCount\": 0, \"warnings\": [], \"warningSummary\": []}\n");
}

TEST(InfoCommand, DecodedTexturesAreListedInTextAndJson) {
    const std::string path = kVrml + "texture_pixel_v2.wrl";
    RunResult text = facet({"info", path});
    ASSERT_EQ(text.code, 0) << text.err;
    EXPECT_NE(text.out.find("  textures:    2 (2 image(s) decoded)\n"
                            "    2 x 2, 3 components (RGB): PixelTexture " +
                            path +
                            ":6:32\n"
                            "    1 x 1, 2 components (intensity, alpha): PixelTexture " +
                            path + ":27:56\n"),
              std::string::npos)
        << text.out;
    RunResult json = facet({"info", "--json", path});
    ASSERT_EQ(json.code, 0) << json.err;
    EXPECT_NE(json.out.find("\"textures\": 2, \"textureImages\": [{\"source\": \"PixelTexture " +
                            path +
                            ":6:32\", \"width\": 2, \"height\": 2, \"components\": 3}, "
                            "{\"source\": \"PixelTexture " +
                            path + ":27:56\", \"width\": 1, \"height\": 1, \"components\": 2}]"),
              std::string::npos)
        << json.out;
    // A texture node whose image is missing is counted, nothing decoded.
    const std::string missing = scratch("missing_texture.wrl");
    writeText(missing, "#VRML V2.0 utf8\nShape { appearance Appearance { texture ImageTexture { "
                       "url \"nothere.png\" } } geometry Box { } }\n");
    RunResult none = facet({"info", missing});
    EXPECT_NE(none.out.find("  textures:    1 (0 image(s) decoded)\n  lights:"), std::string::npos)
        << none.out;
}

TEST(InfoCommand, WarningsAreCountedAndListedAndEscapedInJson) {
    std::string path = scratch("warns.wrl");
    writeText(path, "#VRML V2.0 utf8\nFrobnicator { }\nShape { geometry Box { } }\n");
    RunResult text = facet({"info", path});
    ASSERT_EQ(text.code, 0) << text.err;
    EXPECT_NE(text.out.find("  warnings:    1\n    " + path +
                            ":2:1: warning: unknown node type 'Frobnicator' skipped\n"),
              std::string::npos)
        << text.out;
    RunResult json = facet({"info", "--json", path});
    EXPECT_NE(json.out.find("\"warningCount\": 1, \"warnings\": [\"" + path +
                            ":2:1: warning: unknown node type 'Frobnicator' skipped\"]"),
              std::string::npos)
        << json.out;
}

// A VRML 1.0 file with renderer-specific Material fields: three 'reflSpecular' warnings and one
// 'transmission' warning. Without --verbose each distinct warning is printed once (its count
// and first line), with --verbose every one; in render, info and convert alike.
const std::string kRepeated = kVrml + "warnings_repeated_v1.wrl";
const std::string kReflSpecular = "unknown field 'reflSpecular' of Material ignored";
const std::string kTransmission =
    kRepeated + ":11:50: warning: unknown field 'transmission' of Material ignored\n";
const std::string kGrouped =
    kRepeated + ": warning: " + kReflSpecular + " (3 times, first at line 5)\n" + kTransmission;
const std::string kEvery = kRepeated + ":5:33: warning: " + kReflSpecular + "\n" + kRepeated +
                           ":8:33: warning: " + kReflSpecular + "\n" + kRepeated +
                           ":11:33: warning: " + kReflSpecular + "\n" + kTransmission;

TEST(Warnings, RenderAndConvertGroupThemUnlessVerbose) {
    const std::string png = scratch("repeated.png"), wrl = scratch("repeated.wrl");
    RunResult render = facet({"render", kRepeated, "-o", png, "--resolution", "8,6"});
    ASSERT_EQ(render.code, 0) << render.err;
    EXPECT_EQ(render.err, kGrouped);
    RunResult verbose = facet({"render", kRepeated, "-o", png, "--resolution", "8,6", "--verbose"});
    ASSERT_EQ(verbose.code, 0) << verbose.err;
    EXPECT_EQ(verbose.err, kEvery);

    RunResult convert = facet({"convert", kRepeated, wrl});
    ASSERT_EQ(convert.code, 0) << convert.err;
    EXPECT_EQ(convert.err, kGrouped);
    RunResult convertVerbose = facet({"convert", "--verbose", kRepeated, wrl});
    ASSERT_EQ(convertVerbose.code, 0) << convertVerbose.err;
    EXPECT_EQ(convertVerbose.err, kEvery);
}

TEST(Warnings, InfoGroupsTheTextUnlessVerboseAndJsonHasBoth) {
    auto indented = [](const std::string& lines) {
        std::string out;
        std::istringstream in(lines);
        for (std::string line; std::getline(in, line);) out += "    " + line + "\n";
        return out;
    };
    RunResult text = facet({"info", kRepeated});
    ASSERT_EQ(text.code, 0) << text.err;
    EXPECT_NE(text.out.find("  warnings:    4\n" + indented(kGrouped)), std::string::npos)
        << text.out;
    RunResult verbose = facet({"info", "--verbose", kRepeated});
    EXPECT_NE(verbose.out.find("  warnings:    4\n" + indented(kEvery)), std::string::npos)
        << verbose.out;
    // JSON: every warning whatever --verbose says, and the grouped lines beside them.
    for (bool withVerbose : {false, true}) {
        std::vector<std::string> args = {"info", "--json", kRepeated};
        if (withVerbose) args.push_back("--verbose");
        RunResult json = facet(args);
        ASSERT_EQ(json.code, 0) << json.err;
        EXPECT_NE(json.out.find("\"warningCount\": 4, \"warnings\": [\"" + kRepeated + ":5:33: "),
                  std::string::npos)
            << json.out;
        EXPECT_NE(json.out.find("\"warningSummary\": [\"" + kRepeated + ": warning: " +
                                kReflSpecular + " (3 times, first at line 5)\", \"" +
                                kTransmission.substr(0, kTransmission.size() - 1) + "\"]}"),
                  std::string::npos)
            << json.out;
    }
}

TEST(Warnings, VerboseTakesNoValue) {
    RunResult r = facet({"info", "--verbose=often", kRepeated});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("verbose"), std::string::npos) << r.err;
}

TEST(InfoCommand, SeveralFilesGiveAnArrayAndAFailureExits1WithTheOthersPrinted) {
    std::string missing = scratch("missing.wrl");
    std::filesystem::remove(missing);
    RunResult r = facet({"info", "--json", kTiny, missing, kSample});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
    ASSERT_TRUE(r.out.starts_with("[\n  {\"file\": \"" + kTiny)) << r.out;
    EXPECT_NE(r.out.find(",\n  {\"file\": \"" + missing + "\", \"error\": \""), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find(",\n  {\"file\": \"" + kSample + "\", \"format\": \"stl-binary\""),
              std::string::npos)
        << r.out;
    EXPECT_TRUE(r.out.ends_with("}\n]\n")) << r.out;

    RunResult text = facet({"info", missing, kSample});
    EXPECT_EQ(text.code, 1);
    EXPECT_NE(text.out.find("  triangles:   25024 drawn, 25024 unique\n"), std::string::npos)
        << text.out;
}

TEST(InfoCommand, StlBytesNotNeededAreTheHeaderAndAttributeWords) {
    RunResult r = facet({"info", "--json", kSample});
    ASSERT_EQ(r.code, 0) << r.err;
    // Binary, no colour: 80 header bytes + 2 per facet are not needed.
    std::string expected = "\"unneededBytes\": " + std::to_string(80 + 2 * 25024) + ",";
    EXPECT_NE(r.out.find(expected), std::string::npos) << r.out;
}

TEST(InfoCommand, BadCommandLinesExitWith2) {
    EXPECT_EQ(facet({"info"}).code, 2);
    EXPECT_EQ(facet({"info", kTiny, "--frobnicate"}).code, 2);
}

// --- convert --------------------------------------------------------------------------------

Scene read(const std::string& path) {
    return readModelFile(path);
}

TEST(ConvertCommand, OutputFormatFromOptionOrExtension) {
    constexpr auto request = test::parseConvertArgs;
    EXPECT_EQ(request({"a.wrl", "b.stl"}).format, OutputFormat::StlBinary);
    EXPECT_EQ(request({"a.wrl", "b.STL"}).format, OutputFormat::StlBinary);
    EXPECT_EQ(request({"a.wrl", "b.stl", "--format", "stl-ascii"}).format, OutputFormat::StlAscii);
    EXPECT_EQ(request({"a.stl", "b.wrl"}).format, OutputFormat::Vrml2);
    EXPECT_EQ(request({"a.stl", "b.vrml"}).format, OutputFormat::Vrml2);
    EXPECT_EQ(request({"a.stl", "b.txt", "--format", "vrml2"}).format, OutputFormat::Vrml2);
    EXPECT_FALSE(request({"a.stl", "b.stl", "--no-inline"}).allowInline);
    EXPECT_FALSE(request({"a.wrl", "b.wrl"}).embedTextures);
    EXPECT_TRUE(request({"a.wrl", "b.wrl", "--embed-textures"}).embedTextures);
}

TEST(ConvertCommand, HelpListsEveryOptionWithItsDefault) {
    RunResult r = facet({"convert", "--help"});
    EXPECT_EQ(r.code, 0);
    for (const char* text : {"--format", "--crease-angle", "=60", "--no-inline", "--no-color",
                             "--embed-textures", "(default: ImageTexture urls"})
        EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

TEST(ConvertCommand, BadCommandLinesExitWith2) {
    RunResult unknownFormat = facet({"convert", kTiny, scratch("x.stl"), "--format", "obj"});
    EXPECT_EQ(unknownFormat.code, 2);
    EXPECT_NE(unknownFormat.err.find("--format"), std::string::npos) << unknownFormat.err;
    RunResult unknownExtension = facet({"convert", kTiny, scratch("x.obj")});
    EXPECT_EQ(unknownExtension.code, 2);
    EXPECT_NE(unknownExtension.err.find("x.obj"), std::string::npos) << unknownExtension.err;
    EXPECT_EQ(facet({"convert", kTiny}).code, 2);
}

TEST(ConvertCommand, MissingInputAndUnwritableOutputExitWith1) {
    std::string missing = scratch("nothing_here.wrl");
    std::filesystem::remove(missing);
    RunResult in = facet({"convert", missing, scratch("x.stl")});
    EXPECT_EQ(in.code, 1);
    EXPECT_NE(in.err.find(missing), std::string::npos) << in.err;

    std::string dir = scratch("no_such_dir");
    std::filesystem::remove_all(dir);
    RunResult out = facet({"convert", kTiny, dir + "/x.stl"});
    EXPECT_EQ(out.code, 1);
    EXPECT_NE(out.err.find(dir + "/x.stl"), std::string::npos) << out.err;
    EXPECT_EQ(out.out, "");
}

TEST(ConvertCommand, FailedConversionLeavesTheOutputUntouched) {
    std::string target = scratch("keep.stl");
    writeText(target, "the previous file");
    std::string bad = scratch("bad.wrl");
    writeText(bad, "#VRML V2.0 utf8\nShape { geometry Box { size 1 2 } \n");
    EXPECT_EQ(facet({"convert", bad, target}).code, 1);
    EXPECT_EQ(readText(target), "the previous file");
}

TEST(ConvertCommand, VrmlToStlAndBackKeepsTrianglesAndBounds) {
    std::string stl = scratch("lights.stl"), back = scratch("lights_back.wrl");
    RunResult a = facet({"convert", kLights, stl});
    ASSERT_EQ(a.code, 0) << a.err;
    Scene original = read(kLights);
    EXPECT_EQ(a.out, "wrote " + stl + " (stl-binary, " + std::to_string(original.triangleCount()) +
                         " triangles)\n");
    RunResult b = facet({"convert", stl, back});
    ASSERT_EQ(b.code, 0) << b.err;
    Scene fromStl = read(stl), fromBack = read(back);
    EXPECT_EQ(fromStl.triangleCount(), original.triangleCount());
    EXPECT_EQ(fromBack.triangleCount(), original.triangleCount());
    EXPECT_EQ(fromStl.shapes.size(), 1u); // STL: one solid, transforms baked
    Bounds o = sceneBounds(original), s = sceneBounds(fromStl), v = sceneBounds(fromBack);
    EXPECT_EQ(s.min, o.min);
    EXPECT_EQ(s.max, o.max);
    EXPECT_EQ(v.min, o.min);
    EXPECT_EQ(v.max, o.max);
}

TEST(ConvertCommand, VrmlColoursSurviveBinaryStlUnlessNoColor) {
    std::string stl = scratch("lights_colour.stl"), plain = scratch("lights_plain.stl");
    ASSERT_EQ(facet({"convert", kLights, stl}).code, 0);
    RunResult r = facet({"convert", kLights, plain, "--no-color"});
    ASSERT_EQ(r.code, 0) << r.err;
    Scene coloured = read(stl), bare = read(plain);
    ASSERT_EQ(coloured.meshes.size(), 1u);
    EXPECT_FALSE(coloured.meshes[0].colors.empty());
    EXPECT_TRUE(bare.meshes[0].colors.empty());
    EXPECT_EQ(coloured.meshes[0].triangleCount(), bare.meshes[0].triangleCount());
    // The sample (no colours) stays without colour bits: byte-identical either way.
    std::string a = scratch("bracket_c.stl"), b = scratch("bracket_nc.stl");
    ASSERT_EQ(facet({"convert", kSample, a}).code, 0);
    ASSERT_EQ(facet({"convert", kSample, b, "--no-color"}).code, 0);
    EXPECT_EQ(readText(a), readText(b));
}

TEST(ConvertCommand, StlAsciiAndBinaryRoundTripExactly) {
    std::string ascii = scratch("bracket.stl"), binary = scratch("bracket_bin.stl"),
                ascii2 = scratch("bracket2.stl"), binary2 = scratch("bracket_bin2.stl");
    ASSERT_EQ(facet({"convert", kSample, ascii, "--format", "stl-ascii"}).code, 0);
    ASSERT_EQ(facet({"convert", ascii, binary}).code, 0);
    ASSERT_EQ(facet({"convert", binary, ascii2, "--format", "stl-ascii"}).code, 0);
    ASSERT_EQ(facet({"convert", ascii2, binary2, "--format", "stl-binary"}).code, 0);
    EXPECT_EQ(readText(ascii), readText(ascii2));
    EXPECT_EQ(readText(binary), readText(binary2));
    EXPECT_TRUE(readText(ascii).starts_with("solid facet\n  facet normal "));
    EXPECT_EQ(std::filesystem::file_size(binary), 84u + 50u * 25024u);
    Scene a = read(ascii), b = read(binary);
    EXPECT_EQ(a.format, "stl-ascii");
    EXPECT_EQ(b.format, "stl-binary");
    EXPECT_EQ(a.meshes[0].positions, b.meshes[0].positions);
    EXPECT_EQ(a.meshes[0].indices, b.meshes[0].indices);
}

TEST(ConvertCommand, VrmlToVrmlKeepsInstancingMaterialsLightsAndViewpoints) {
    std::string out = scratch("tiny_back.wrl");
    ASSERT_EQ(facet({"convert", kTiny, out}).code, 0);
    Scene a = read(kTiny), b = read(out);
    EXPECT_EQ(b.format, "vrml2");
    EXPECT_EQ(b.shapes.size(), a.shapes.size());
    EXPECT_EQ(b.meshes.size(), 1u); // DEF/USE kept
    EXPECT_EQ(b.materials.size(), a.materials.size());
    EXPECT_EQ(b.materials[0].diffuse, a.materials[0].diffuse);
    EXPECT_EQ(b.lights.size(), 1u);
    ASSERT_EQ(b.viewpoints.size(), 1u);
    EXPECT_EQ(b.viewpoints[0].description, "front");
    EXPECT_EQ(b.viewpoints[0].cameraToWorld, a.viewpoints[0].cameraToWorld);
    EXPECT_EQ(b.background, a.background);
    for (std::size_t i = 0; i < a.shapes.size(); ++i)
        EXPECT_EQ(b.shapes[i].transform, a.shapes[i].transform) << i;
    EXPECT_EQ(sceneBounds(b).min, sceneBounds(a).min);
    EXPECT_EQ(sceneBounds(b).max, sceneBounds(a).max);
}

// The PNG `facet render` writes for `model` (160 x 120, the file's viewpoint).
std::string renderBytes(const std::string& model, const std::string& name) {
    std::string png = scratch(name + ".png");
    RunResult r = facet({"render", model, "-o", png, "--resolution", "160,120"});
    EXPECT_EQ(r.code, 0) << r.err;
    return readText(png);
}

// Converted with urls (into another directory) and with --embed-textures, the textured files
// render byte for byte as their originals: ImageTexture (image_texture_v2.wrl: primitives, a
// repeating texCoord, an unlit TextureTransform) and PixelTexture (texture_pixel_v2.wrl:
// texCoordIndex, a rotating TextureTransform, an intensity + alpha texture).
TEST(ConvertCommand, TexturedVrmlRendersTheSameAfterConversion) {
    for (const char* name : {"image_texture_v2", "texture_pixel_v2"}) {
        const std::string model = kVrml + name + ".wrl";
        const std::string byUrl = scratch(std::string("converted/") + name + ".wrl");
        const std::string embedded = scratch(std::string("embedded/") + name + ".wrl");
        RunResult a = facet({"convert", model, byUrl});
        ASSERT_EQ(a.code, 0) << a.err;
        EXPECT_EQ(a.err, "");
        RunResult b = facet({"convert", model, embedded, "--embed-textures"});
        ASSERT_EQ(b.code, 0) << b.err;
        EXPECT_EQ(readText(embedded).find("ImageTexture"), std::string::npos) << name;
        // Embedded: the file stands alone, wherever it goes.
        const std::string moved = scratch(std::string("moved/") + name + ".wrl");
        std::filesystem::copy_file(embedded, moved,
                                   std::filesystem::copy_options::overwrite_existing);
        const std::string original = renderBytes(model, std::string(name) + "_original");
        ASSERT_FALSE(original.empty());
        EXPECT_TRUE(renderBytes(byUrl, std::string(name) + "_by_url") == original) << name;
        EXPECT_TRUE(renderBytes(moved, std::string(name) + "_embedded") == original) << name;
    }
    EXPECT_NE(readText(scratch("converted/image_texture_v2.wrl")).find("url \"../"),
              std::string::npos);
}

TEST(ConvertCommand, StlOutputLeavesTexturesOutWithANote) {
    const std::string model = kVrml + "image_texture_v2.wrl";
    const std::string stl = scratch("textured.stl");
    RunResult r = facet({"convert", model, stl, "--embed-textures"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, model + ": note: the textures of 4 shape(s) left out (STL has no textures)\n");
    EXPECT_EQ(read(stl).triangleCount(), read(model).triangleCount());
}

// --- render on VRML -------------------------------------------------------------------------

TEST(RenderVrml, ViewpointByNumberOrDescriptionAndUnknownExits2) {
    Scene scene = read(kLights);
    EXPECT_EQ(findViewpoint(scene, "1"), 0u);
    EXPECT_EQ(findViewpoint(scene, "2"), 1u);
    EXPECT_EQ(findViewpoint(scene, "top"), 1u);
    EXPECT_EQ(findViewpoint(scene, "overview"), 0u);
    EXPECT_FALSE(findViewpoint(scene, "3"));
    EXPECT_FALSE(findViewpoint(scene, "0"));
    EXPECT_FALSE(findViewpoint(scene, "side"));

    std::string top = scratch("top.png"), two = scratch("two.png");
    ASSERT_EQ(
        facet({"render", kLights, "-o", top, "--resolution", "80,60", "--viewpoint", "top"}).code,
        0);
    ASSERT_EQ(
        facet({"render", kLights, "-o", two, "--resolution", "80,60", "--viewpoint", "2"}).code, 0);
    test::ImageDiff same = test::compareImages(readImage(top), readImage(two), 0);
    EXPECT_EQ(same.differingPixels, 0u);
    std::string first = scratch("first.png");
    ASSERT_EQ(facet({"render", kLights, "-o", first, "--resolution", "80,60"}).code, 0);
    EXPECT_GT(test::compareImages(readImage(first), readImage(top), 0).differingPixels, 1000u);

    RunResult bad = facet({"render", kLights, "-o", scratch("bad.png"), "--resolution", "8,6",
                           "--viewpoint", "side"});
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("no such viewpoint; the file has 2: 1 \"overview\", 2 \"top\""),
              std::string::npos)
        << bad.err;
}

TEST(RenderVrml, FirstViewpointIsTheCameraUnlessViewIsGiven) {
    Scene scene = read(kLights);
    ViewSettings view;
    Camera c = renderCamera(scene, view, 0, 4.0f / 3.0f);
    EXPECT_EQ(c.position, glm::vec3(0, 4.5f, 13));
    EXPECT_FLOAT_EQ(c.viewAngle, glm::degrees(0.6f)); // wider than tall: fov is vertical
    Camera tall = renderCamera(scene, view, 0, 0.75f);
    EXPECT_FLOAT_EQ(tall.viewAngle, glm::degrees(2.0f * std::atan(std::tan(0.3f) / 0.75f)));
    EXPECT_EQ(startViewpoint(scene, view), 0u);
    view.camera.viewAngle = 50.0f;
    EXPECT_EQ(renderCamera(scene, view, 0, 1.0f).viewAngle, 50.0f);
    view.camera.position = glm::vec3(1, 2, 30);
    EXPECT_EQ(renderCamera(scene, view, 0, 1.0f).position, glm::vec3(1, 2, 30));
    view.standardView = ViewName::Top; // --view: no viewpoint, the fitted top view
    EXPECT_EQ(startViewpoint(scene, view), std::nullopt);
    view.viewpoint = "top"; // --viewpoint wins over --view, by description or number
    EXPECT_EQ(startViewpoint(scene, view), 1u);
    view.viewpoint = "1";
    EXPECT_EQ(startViewpoint(scene, view), 0u);
    view.viewpoint = "3"; // not in the file: fitted (runRender reports it before)
    EXPECT_EQ(startViewpoint(scene, view), std::nullopt);
}

TEST(RenderVrml, BackgroundComesFromTheFileUnlessGiven) {
    std::string file = scratch("bg_file.png"), given = scratch("bg_given.png");
    ASSERT_EQ(facet({"render", kLights, "-o", file, "--resolution", "40,30"}).code, 0);
    ASSERT_EQ(facet({"render", kLights, "-o", given, "--resolution", "40,30", "--background-color",
                     "1,1,1"})
                  .code,
              0);
    Image a = readImage(file), b = readImage(given);
    // Top-left corner: sky (0.15 0.1 0.25) -> 38 26 64; given white.
    EXPECT_EQ(a.rgba[0], 38);
    EXPECT_EQ(a.rgba[1], 26);
    EXPECT_EQ(a.rgba[2], 64);
    EXPECT_EQ(b.rgba[0], 255);
    EXPECT_EQ(b.rgba[2], 255);
}

TEST(RenderVrml, NoInlineSkipsInlineFiles) {
    std::string inner = scratch("inner.wrl"), outer = scratch("outer.wrl");
    writeText(inner, "#VRML V2.0 utf8\nShape { geometry Box { } }\n");
    writeText(outer, "#VRML V2.0 utf8\nInline { url \"inner.wrl\" }\n");
    RunResult with = facet({"render", outer, "-o", scratch("inl.png"), "--resolution", "20,10"});
    EXPECT_EQ(with.code, 0) << with.err;
    EXPECT_EQ(with.err.find("no triangles"), std::string::npos) << with.err;
    RunResult without = facet(
        {"render", outer, "-o", scratch("noinl.png"), "--resolution", "20,10", "--no-inline"});
    EXPECT_EQ(without.code, 0) << without.err;
    EXPECT_NE(without.err.find("no triangles"), std::string::npos) << without.err;
    RunResult info = facet({"info", "--no-inline", outer});
    EXPECT_NE(info.out.find("triangles:   0 drawn"), std::string::npos) << info.out;
}

TEST(RenderVrml, HeadlightOffWithoutLightsIsDarkAndSaysSo) {
    std::string path = scratch("dark.wrl");
    writeText(path, "#VRML V2.0 utf8\nNavigationInfo { headlight FALSE }\n"
                    "Background { skyColor 0 0 1 }\n"
                    "Shape { appearance Appearance { material Material { diffuseColor 1 1 1 "
                    "emissiveColor 0.2 0 0 } } geometry Box { } }\n");
    std::string out = scratch("dark.png");
    RunResult r = facet({"render", path, "-o", out, "--resolution", "20,20"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("headlight FALSE and no lights"), std::string::npos) << r.err;
    Image image = readImage(out);
    const std::uint8_t* centre = &image.rgba[(10 * 20 + 10) * 4];
    EXPECT_EQ(centre[0], 51); // emission 0.2 only: no ambient, no light (VRML97 4.14.4)
    EXPECT_EQ(centre[1], 0);
    EXPECT_EQ(centre[2], 0);
}

// Goldens of the project's own VRML files (look at them when regenerating with
// FACET_UPDATE_GOLDEN=1); each one's command line is in tests/support/golden_scenes.cpp.
void expectVrmlGolden(const std::string& name, std::vector<std::string> extra = {}) {
    std::string out = scratch(name + ".png");
    RunResult r = facet(test::renderArguments(test::goldenScene(name), out, extra));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(test::matchesGolden(readImage(out), name));
}

TEST(RenderVrmlGolden, LightsAndFirstViewpoint) {
    expectVrmlGolden("frontends_vrml_lights_overview");
}

TEST(RenderVrmlGolden, LightsFromTheTopViewpoint) {
    expectVrmlGolden("frontends_vrml_lights_top");
}

TEST(RenderVrmlGolden, Vrml1CameraAndPerFaceMaterials) {
    expectVrmlGolden("frontends_vrml1_camera_materials");
}

TEST(RenderVrmlGolden, IndexedLineSetAndPointSet) {
    expectVrmlGolden("frontends_vrml_lines_points");
}

// An ImageTexture read from a PNG beside the file, on primitives and a face set, lit and unlit.
TEST(RenderVrmlGolden, ImageTextureOnPrimitivesAndAFaceSet) {
    expectVrmlGolden("frontends_vrml_image_texture");
}

TEST(RenderVrmlGolden, ExtrusionTorusVaseAndStar) {
    expectVrmlGolden("frontends_vrml_extrusion");
}

// Extrusions with the VRML97 6.18.1 texture coordinates (a PixelTexture): sides by accumulated
// length, the seam of a closed crossSection, caps by the crossSection's bounding box.
TEST(RenderVrmlGolden, TexturedExtrusionSidesSeamAndCaps) {
    for (const char* threads : {"1", "2", "8"})
        expectVrmlGolden("frontends_vrml_extrusion_texture", {"--threads", threads});
}

// From the file's viewpoint: one LOD at its second level, one at its first, a Billboard about
// +Y facing the viewer (edge-on without turning) and a screen-aligned one.
TEST(RenderVrmlGolden, BillboardAndLodFromTheViewpoint) {
    expectVrmlGolden("frontends_vrml_billboard_lod");
    // Same picture on 1 and 8 threads.
    std::string one = scratch("bb1.png"), eight = scratch("bb8.png");
    for (auto [out, threads] : {std::pair{one, "1"}, std::pair{eight, "8"}})
        ASSERT_EQ(facet({"render", kVrml + "billboard_lod_v2.wrl", "-o", out, "--resolution",
                         "160,120", "--threads", threads})
                      .code,
                  0);
    EXPECT_EQ(readText(one), readText(eight));
    // The upper left LOD (centre (-3, 1.5, 0), range 8): 10.5 away its red box, 7.8 away (the
    // eye at (0, 0, 7)) its green sphere.
    Image far = readImage(one);
    const std::uint8_t* box = &far.rgba[(38 * 160 + 36) * 4];
    EXPECT_GT(box[0], 2 * box[1]);
    std::string nearPng = scratch("bb_near.png");
    ASSERT_EQ(facet({"render", kVrml + "billboard_lod_v2.wrl", "-o", nearPng, "--resolution",
                     "160,120", "--camera-position", "0,0,7", "--camera-focal-point", "0,0,0"})
                  .code,
              0);
    Image near = readImage(nearPng);
    const std::uint8_t* sphere = &near.rgba[(29 * 160 + 18) * 4];
    EXPECT_GT(sphere[1], 2 * sphere[0]);
}

// A DirectionalLight in a group lights only that group: the right box (outside it) is dark.
TEST(RenderVrml, DirectionalLightLightsOnlyItsGroup) {
    std::string model = scratch("scoped.wrl"), out = scratch("scoped.png");
    writeText(model,
              "#VRML V2.0 utf8\nNavigationInfo { headlight FALSE }\n"
              "Viewpoint { position 0 0 10 }\n"
              "Transform { translation -2 0 0 children [ DirectionalLight { } "
              "Shape { appearance Appearance { material Material { } } geometry Box { } } ] }\n"
              "Transform { translation 2 0 0 children "
              "Shape { appearance Appearance { material Material { } } geometry Box { } } }\n");
    RunResult r = facet({"render", model, "-o", out, "--resolution", "80,40"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err.find("headlight FALSE and no lights"), std::string::npos) << r.err;
    Image image = readImage(out);
    auto at = [&](int x, int y) { return &image.rgba[std::size_t(y * 80 + x) * 4]; };
    EXPECT_EQ(at(29, 20)[0], 204); // left box: 0.8 diffuse, n.L = 1
    EXPECT_EQ(at(51, 20)[0], 0);   // right box: no light
}

TEST(RenderVrml, TooManyLightsForAShapeWarns) {
    std::string model = scratch("many_lights.wrl"), out = scratch("many_lights.png");
    std::string lights;
    for (int i = 0; i < 9; ++i) lights += "DirectionalLight { intensity 0.1 } ";
    writeText(model, "#VRML V2.0 utf8\nGroup { children [ " + lights +
                         "Shape { geometry Box { } } ] }\nShape { geometry Sphere { } }\n");
    RunResult r = facet({"render", model, "-o", out, "--resolution", "20,10"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find(model + ": warning: 2 lights dropped: GL has 8 lights (for 1 shape(s); "
                                 "kept: the headlight, then the file's lights in file order)"),
              std::string::npos)
        << r.err;
}

} // namespace
} // namespace facet
