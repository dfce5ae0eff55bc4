// frontends/cli/render_arguments.h: the printed `facet render` command line parses back into
// the same request (every float exact), quotes for a POSIX shell, and leaves out what the
// parser would refuse.
#include "frontends/cli/render_arguments.h"
#include "frontends/viewer/materials.h"
#include "tests/support/parse_args.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace facet {
namespace {

const std::string kModel = "model.stl";

// The words after "render", as parseRenderArgs() takes them.
std::vector<std::string> afterRender(const RenderArguments& arguments) {
    EXPECT_FALSE(arguments.words.empty());
    EXPECT_EQ(arguments.words.front(), "render");
    return std::vector<std::string>(arguments.words.begin() + 1, arguments.words.end());
}

std::string joined(const std::vector<std::string>& words) {
    std::string text;
    for (const std::string& w : words) text += w + " ";
    return text;
}

void expectSameCamera(const CameraOverrides& a, const CameraOverrides& b) {
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.focalPoint, b.focalPoint);
    EXPECT_EQ(a.viewUp, b.viewUp);
    EXPECT_EQ(a.viewAngle, b.viewAngle);
    EXPECT_EQ(a.clippingRange, b.clippingRange);
    EXPECT_EQ(a.azimuthDegrees, b.azimuthDegrees);
    EXPECT_EQ(a.elevationDegrees, b.elevationDegrees);
    EXPECT_EQ(a.orthographic, b.orthographic);
    EXPECT_EQ(a.orthographicHalfHeight, b.orthographicHalfHeight);
    EXPECT_EQ(a.walk, b.walk);
}

void expectSameSettings(const ViewSettings& a, const ViewSettings& b) {
    EXPECT_EQ(a.standardView, b.standardView);
    EXPECT_EQ(a.viewpoint, b.viewpoint);
    EXPECT_EQ(a.up, b.up);
    expectSameCamera(a.camera, b.camera);
    EXPECT_TRUE(sameMaterial(a.material, b.material));
    EXPECT_EQ(a.material.ambient.a, b.material.ambient.a);
    EXPECT_EQ(a.material.diffuse.a, b.material.diffuse.a);
    EXPECT_EQ(a.overrideFileMaterials, b.overrideFileMaterials);
    EXPECT_EQ(a.shading, b.shading);
    EXPECT_EQ(a.twoSidedLighting, b.twoSidedLighting);
    EXPECT_EQ(a.cull, b.cull);
    EXPECT_EQ(a.background, b.background);
    EXPECT_EQ(a.display.style, b.display.style);
    EXPECT_EQ(a.display.lineWidth, b.display.lineWidth);
    EXPECT_EQ(a.display.pointSize, b.display.pointSize);
    EXPECT_EQ(a.display.edgeColor, b.display.edgeColor);
    EXPECT_EQ(a.display.featureAngleDegrees, b.display.featureAngleDegrees);
    EXPECT_EQ(a.texture.image, b.texture.image);
    EXPECT_EQ(a.texture.mapping, b.texture.mapping);
    EXPECT_EQ(a.texture.repeat, b.texture.repeat);
    const StereoSettings &s = a.stereo, &t = b.stereo;
    EXPECT_EQ(s.mode, t.mode);
    EXPECT_EQ(s.glasses, t.glasses);
    EXPECT_EQ(s.pop, t.pop);
    EXPECT_EQ(s.eyeSeparation, t.eyeSeparation);
    EXPECT_EQ(s.focalDistance, t.focalDistance);
    EXPECT_EQ(s.keepColors, t.keepColors);
    EXPECT_EQ(s.method, t.method);
    EXPECT_EQ(s.crossEyed, t.crossEyed);
    EXPECT_EQ(s.antiAliasing, t.antiAliasing);
    EXPECT_EQ(a.fog.mode, b.fog.mode);
    EXPECT_EQ(a.fog.start, b.fog.start);
    EXPECT_EQ(a.fog.end, b.fog.end);
    EXPECT_EQ(a.fog.density, b.fog.density);
    EXPECT_EQ(a.fog.color, b.fog.color);
    EXPECT_EQ(a.fog.none, b.fog.none);
    EXPECT_EQ(a.grid.enabled, b.grid.enabled);
    EXPECT_EQ(a.grid.color, b.grid.color);
    ASSERT_EQ(a.cut.planes.size(), b.cut.planes.size());
    for (std::size_t i = 0; i < a.cut.planes.size(); ++i) {
        EXPECT_EQ(a.cut.planes[i].kind, b.cut.planes[i].kind);
        EXPECT_EQ(a.cut.planes[i].keepLarger, b.cut.planes[i].keepLarger);
        EXPECT_EQ(a.cut.planes[i].coefficients, b.cut.planes[i].coefficients);
    }
    EXPECT_EQ(a.cut.namedOffset, b.cut.namedOffset);
    EXPECT_EQ(a.cut.cap, b.cut.cap);
    EXPECT_EQ(a.cut.capColor, b.cut.capColor);
    EXPECT_EQ(a.cut.hatch, b.cut.hatch);
}

void expectSameRequest(const RenderRequest& a, const RenderRequest& b) {
    EXPECT_EQ(a.models, b.models);
    EXPECT_EQ(a.output, b.output);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    expectSameSettings(a.view, b.view);
    EXPECT_EQ(a.stl.colorMode, b.stl.colorMode);
    EXPECT_EQ(a.stl.creaseAngleDegrees, b.stl.creaseAngleDegrees);
    EXPECT_EQ(a.allowInline, b.allowInline);
    EXPECT_EQ(a.tile, b.tile);
}

TEST(RenderArguments, FloatsRoundTripThroughCli11sReading) {
    EXPECT_EQ(floatText(0.1f), "0.1");
    EXPECT_EQ(floatText(1.0f), "1");
    EXPECT_EQ(floatText(-2.5f), "-2.5");
    EXPECT_EQ(floatText(0.0f), "0");
    EXPECT_EQ(floatText(-0.0f), "-0");
    EXPECT_EQ(floatText(1e30f), "1e+30");
    // Every float a 32-bit pattern walk meets (finite ones), read as CLI11 2.1 reads it.
    std::uint32_t bits = 12345u;
    for (int i = 0; i < 200000; ++i) {
        bits = bits * 1664525u + 1013904223u;
        float v;
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v)) continue;
        const std::string text = floatText(v);
        const float back = static_cast<float>(std::strtold(text.c_str(), nullptr));
        ASSERT_EQ(std::memcmp(&back, &v, sizeof v), 0) << text;
    }
}

TEST(RenderArguments, ShellQuoting) {
    EXPECT_EQ(shellQuoted("samples/bracket.stl"), "samples/bracket.stl");
    EXPECT_EQ(shellQuoted("--camera-position=-1,2.5,3e-05"), "--camera-position=-1,2.5,3e-05");
    EXPECT_EQ(shellQuoted("my model.stl"), "'my model.stl'");
    EXPECT_EQ(shellQuoted("it's.wrl"), "'it'\\''s.wrl'");
    EXPECT_EQ(shellQuoted(""), "''");
    EXPECT_EQ(shellQuoted("$HOME/a.stl"), "'$HOME/a.stl'");
    EXPECT_EQ(shellQuoted("a;rm -rf b"), "'a;rm -rf b'");
    EXPECT_EQ(shellQuoted("*.stl"), "'*.stl'");
    EXPECT_EQ(shellQuoted("caf\xc3\xa9.stl"), "'caf\xc3\xa9.stl'");
    EXPECT_EQ(shellCommand({"render", "a b.stl", "-o", "x.png"}),
              "facet render 'a b.stl' -o x.png");
}

TEST(RenderArguments, TheShellSplitsTheLineBackIntoTheWords) {
    const std::vector<std::string> words{"render", "a b.stl", "it's",    "$HOME", "`x`",
                                         "\\n",    "\"q\"",   "*",       "",      "~",
                                         "-o",     "#c",      "x y'z\"", "!"};
    std::string command = shellCommand(words);
    ASSERT_EQ(command.rfind("facet ", 0), 0u);
    command = "printf '%s\\n' " + command.substr(6);
    FILE* pipe = popen(command.c_str(), "r");
    ASSERT_TRUE(pipe);
    std::string output;
    char buffer[256];
    while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
    EXPECT_EQ(pclose(pipe), 0);
    std::string expected;
    for (const std::string& w : words) expected += w + "\n";
    EXPECT_EQ(output, expected);
}

TEST(RenderArguments, EveryOptionParsesBackToTheSameRequest) {
    const std::vector<std::vector<std::string>> cases{
        {},
        {"--resolution", "321,123", "--view", "iso", "--up", "-Z"},
        {"--camera-position", "-1.5,2e-7,3", "--camera-focal-point", "0.1,0.2,-0.3",
         "--camera-view-up", "0,0,1", "--camera-view-angle", "33.3", "--camera-clipping-range",
         "0.01,1000", "--camera-azimuth-angle", "-12.5", "--camera-elevation-angle", "7"},
        {"--camera-orthographic", "--camera-parallel-scale", "12.75", "--view", "top"},
        {"--viewpoint", "-odd name"},
        {"--material", "gold"},
        {"--material", "jade", "--color", "0.1,0.2,0.3"},
        {"--color", "0.3,0.6,0.9"},
        {"--material", "default"},
        {"--shading", "flat", "--lighting", "one-sided", "--cull", "back", "--background-color",
         "1,0.5,0"},
        {"--cull", "front", "--mode", "solid+edges", "--line-width", "2.5", "--point-size", "3",
         "--edge-color", "1,0,0", "--feature-angle", "45"},
        {"--mode", "points"},
        {"--texture", "my texture.png", "--texture-mapping", "cylinder", "--texture-repeat", "2.5"},
        {"--texture", "-dash.png"},
        {"--stereo", "anaglyph", "--anaglyph", "green-magenta", "--pop", "out", "--anaglyph-colors",
         "--stereo-method", "accumulation", "--eye-separation", "0.123", "--focal-distance", "42.5",
         "--anti-aliasing", "4"},
        {"--stereo", "side-by-side", "--cross-eyed"},
        {"--stereo", "anaglyph", "--anaglyph", "red-cyan"},
        {"--fog", "linear", "--fog-start", "-3", "--fog-end", "77.7", "--fog-color", "0,0,1"},
        {"--fog", "exp2", "--fog-density", "0.0333"},
        {"--fog", "exp"},
        {"--fog", "none"},
        {"--grid", "--grid-color", "0,1,0", "--walk", "--camera-view-angle", "60"},
        {"--cut", "xy", "--cut", "-yz", "--cut", "-1,0.5,0,-2.25", "--cut-offset", "-1.5",
         "--cut-cap-color", "1,1,0", "--cut-hatch"},
        {"--cut", "0,0,-1,3", "--cut-cap"},
        {"--crease-angle", "0", "--stl-color", "magics", "--no-inline"},
        {"--stl-color", "off", "--tile", "auto"},
        {"--crease-angle", "33", "--stl-color", "viscam", "--tile", "1x1"},
    };
    for (const std::vector<std::string>& options : cases) {
        std::vector<std::string> args{kModel, "-o", "out.png"};
        args.insert(args.end(), options.begin(), options.end());
        const RenderRequest request = test::parseRenderArgs(args);
        const RenderArguments printed = renderArguments(request, nullptr);
        EXPECT_TRUE(printed.notes.empty()) << joined(options);
        SCOPED_TRACE(joined(printed.words));
        expectSameRequest(test::parseRenderArgs(afterRender(printed)), request);
    }
    // Several models, a grid of cells, paths that need quoting or start with '-'.
    // (The parser itself takes no model or -o that starts with '-': set them afterwards.)
    RenderRequest sheet = test::parseRenderArgs(
        {"a b.stl", "c.wrl", "d.stl", "-o", "sheet.png", "--tile", "3x2", "--view", "left"});
    sheet.models[1] = "-c.wrl";
    sheet.output = "-sheet.png";
    const RenderArguments printed = renderArguments(sheet, nullptr);
    RenderRequest back = test::parseRenderArgs(afterRender(printed));
    EXPECT_EQ(back.models, (std::vector<std::string>{"a b.stl", "./-c.wrl", "d.stl"}));
    EXPECT_EQ(back.output, "./-sheet.png");
    back.models = sheet.models;
    back.output = sheet.output;
    expectSameRequest(back, sheet);
}

TEST(RenderArguments, DefaultsAreNotPrinted) {
    const RenderRequest request = test::parseRenderArgs({kModel, "-o", "out.png"});
    EXPECT_EQ(shellCommand(renderArguments(request, nullptr).words),
              "facet render model.stl -o out.png --resolution 1000,600");
}

TEST(RenderArguments, WhatTheParserWouldRefuseInThisStateIsLeftOut) {
    RenderRequest request = test::parseRenderArgs({kModel, "-o", "out.png"});
    ViewSettings& v = request.view;
    v.stereo.pop = StereoPop::Out; // pop without anaglyph
    v.stereo.eyeSeparation = 2.0f; // separation without stereo
    v.stereo.crossEyed = true;     // without side by side
    v.fog.density = 0.5f;          // fog off
    v.fog.start = 1.0f;
    v.cut.cap = true; // cap without a plane
    v.cut.hatch = true;
    v.cut.namedOffset = 3.0f;
    v.grid.color = glm::vec3(1, 0, 0); // without the grid
    v.texture.repeat = 4;              // without an image
    const RenderArguments none = renderArguments(request, nullptr);
    EXPECT_EQ(shellCommand(none.words), "facet render model.stl -o out.png --resolution 1000,600");
    v.fog.mode = FogMode::Linear; // density is for exp and exp2
    v.cut.planes = {CutPlaneChoice{CutPlaneKind::Explicit, {1, 0, 0, 0}}}; // no named plane
    const RenderArguments some = renderArguments(request, nullptr);
    const std::string line = shellCommand(some.words);
    EXPECT_EQ(line.find("--fog-density"), std::string::npos) << line;
    EXPECT_EQ(line.find("--cut-offset"), std::string::npos) << line;
    EXPECT_NE(line.find("--fog-start 1"), std::string::npos) << line;
    EXPECT_NE(line.find("--cut-cap"), std::string::npos) << line;
    const RenderRequest back = test::parseRenderArgs(afterRender(some));
    EXPECT_EQ(back.view.fog.start, 1.0f);
    EXPECT_TRUE(back.view.cut.cap);
}

TEST(RenderArguments, AMovedCameraReplacesTheSettingsCameraChoices) {
    RenderRequest request = test::parseRenderArgs(
        {kModel, "-o", "out.png", "--view", "iso", "--camera-azimuth-angle", "30",
         "--camera-clipping-range", "0.5,900", "--camera-view-angle", "35"});
    Camera camera;
    camera.position = {1.0f / 3.0f, -2.0f / 7.0f, 1e-8f};
    camera.focalPoint = {0.1f, 0.2f, 0.7f};
    camera.viewUp = {0.6f, 0.8f, 0.0f};
    camera.viewAngle = 41.123456f;
    const RenderArguments printed = renderArguments(request, &camera);
    const std::string line = shellCommand(printed.words);
    EXPECT_EQ(line.find("--view"), std::string::npos) << line;
    EXPECT_EQ(line.find("--camera-azimuth-angle"), std::string::npos) << line;
    const RenderRequest back = test::parseRenderArgs(afterRender(printed));
    EXPECT_EQ(back.view.camera.position, camera.position);
    EXPECT_EQ(back.view.camera.focalPoint, camera.focalPoint);
    EXPECT_EQ(back.view.camera.viewUp, camera.viewUp);
    EXPECT_EQ(back.view.camera.viewAngle, camera.viewAngle);
    EXPECT_EQ(back.view.camera.clippingRange, glm::vec2(0.5f, 900.0f));
    EXPECT_FALSE(back.view.standardView);
    EXPECT_FALSE(back.view.camera.azimuthDegrees);
    EXPECT_FALSE(back.view.camera.orthographic);
    // Orthographic: the half height as --camera-parallel-scale.
    request.view.camera.orthographic = true;
    camera.orthographic = true;
    camera.orthographicHalfHeight = 7.0f / 3.0f;
    const RenderRequest ortho =
        test::parseRenderArgs(afterRender(renderArguments(request, &camera)));
    EXPECT_TRUE(ortho.view.camera.orthographic);
    EXPECT_EQ(ortho.view.camera.orthographicHalfHeight, 7.0f / 3.0f);
    // A walk start becomes the explicit camera too: --walk is not printed.
    request.view.camera.walk = true;
    request.view.standardView.reset();
    const std::string walk = shellCommand(renderArguments(request, &camera).words);
    EXPECT_EQ(walk.find("--walk"), std::string::npos) << walk;
}

TEST(RenderArguments, AMaterialNoOptionGivesIsNamedInTheNotes) {
    RenderRequest request = test::parseRenderArgs({kModel, "-o", "out.png"});
    request.view.overrideFileMaterials = true;
    request.view.material.diffuse = glm::vec4(0.5f, 0.25f, 0.125f, 1.0f);
    request.view.material.ambient = glm::vec4(0.1f, 0.1f, 0.1f, 1.0f);
    const RenderArguments printed = renderArguments(request, nullptr);
    ASSERT_EQ(printed.notes.size(), 1u);
    EXPECT_NE(printed.notes[0].find("--color 0.5,0.25,0.125"), std::string::npos)
        << printed.notes[0];
    const RenderRequest back = test::parseRenderArgs(afterRender(printed));
    EXPECT_EQ(back.view.material.diffuse, request.view.material.diffuse);
}

} // namespace
} // namespace facet
