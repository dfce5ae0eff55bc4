// Tests of frontends/viewer/transparency.h and its step in drawScene(): which draws are
// transparent, their order, their state, and the picture of tests/data/vrml/transparency_v2.wrl.
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/transparency.h"
#include "tests/support/golden_scenes.h"
#include "tests/support/image_compare.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <sstream>

namespace facet {
namespace {

const std::string kTransparency = std::string(FACET_TEST_DATA_DIR) + "/vrml/transparency_v2.wrl";

TEST(Transparency, ADrawIsTransparentWhenItsAlphaIsBelowOne) {
    PipelineState s;
    s.lighting = true;
    EXPECT_FALSE(isTransparent(s));
    s.frontMaterial.diffuse.a = 0.5f;
    EXPECT_TRUE(isTransparent(s));
    s.colorMaterial = true; // the colours' alpha replaces the material's
    EXPECT_FALSE(isTransparent(s));
    s.colorMaterial = false;
    s.lighting = false; // unlit: the current colour
    EXPECT_FALSE(isTransparent(s));
    s.currentColor.a = 0.25f;
    EXPECT_TRUE(isTransparent(s));
}

TEST(Transparency, SortIsBackToFrontThenFileOrderShapesBeforeLines) {
    std::vector<TransparentDraw> draws{{-1.0f, false, 0}, {-5.0f, true, 1},  {-3.0f, false, 2},
                                       {-5.0f, false, 7}, {-5.0f, false, 3}, {2.0f, false, 4}};
    sortBackToFront(draws);
    const std::vector<std::pair<bool, std::uint32_t>> expected{{false, 3}, {false, 7}, {true, 1},
                                                               {false, 2}, {false, 0}, {false, 4}};
    ASSERT_EQ(draws.size(), expected.size());
    for (std::size_t i = 0; i < draws.size(); ++i) {
        EXPECT_EQ(draws[i].lines, expected[i].first) << i;
        EXPECT_EQ(draws[i].index, expected[i].second) << i;
    }
}

TEST(Transparency, KeyIsTheEyeDepthOfTheBoundingBoxCentre) {
    // Box x 0..2, y -1..1, z -4..0 (centre (1, 0, -2)); the modelview moves it 3 further away.
    const std::vector<glm::vec3> points{{0, -1, 0}, {2, 1, -4}, {1, 0, -1}, {0.5f, 0.5f, -3}};
    const glm::mat4 modelview = glm::translate(glm::mat4(1.0f), glm::vec3(5, 7, -3));
    EXPECT_EQ(eyeDepthOfCentre(modelview, points), -5.0f);
    EXPECT_EQ(eyeDepthOfCentre(modelview, {}), 0.0f);
}

TEST(Transparency, PassStateBlendsAndKeepsDepthAndAlpha) {
    PipelineState s;
    s.depthTest = true;
    const PipelineState t = transparentPassState(s);
    EXPECT_TRUE(t.depthTest);
    EXPECT_EQ(t.depthFunc, s.depthFunc);
    EXPECT_FALSE(t.depthMask);
    EXPECT_EQ(t.colorMask, (ColorMask{true, true, true, false}));
    EXPECT_TRUE(t.blend.enabled);
    EXPECT_EQ(t.blend.src, BlendFactor::SrcAlpha);
    EXPECT_EQ(t.blend.dst, BlendFactor::OneMinusSrcAlpha);
    EXPECT_EQ(t.blend.equation, BlendEquation::Add);
}

Framebuffer renderTransparency(int threads) {
    const Scene scene = loadModel(kTransparency, ModelOptions{});
    FrameResources resources = prepareFrameResources(scene);
    Renderer renderer(threads);
    Framebuffer fb;
    renderFrame(renderer, scene, ViewSettings{}, 320, 200, resources, fb);
    return fb;
}

glm::ivec4 rgba(const Framebuffer& fb, int x, int y) {
    const std::uint32_t c = fb.colorAt(x, y);
    return {int(c & 0xff), int((c >> 8) & 0xff), int((c >> 16) & 0xff), int(c >> 24)};
}

// Where a camera at `eye` sees the world point p, in window pixels of a 320 x 200 frame.
glm::ivec2 windowOf(const Framebuffer& fb, const Scene& scene, glm::vec3 p) {
    FrameResources resources = prepareFrameResources(scene);
    const Camera c = frameCamera(scene, resources, ViewSettings{}, fb.width, fb.height);
    const glm::vec4 clip = projectionMatrix(c, float(fb.width) / float(fb.height)) * viewMatrix(c) *
                           glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {int((ndc.x + 1) * 0.5f * float(fb.width)), int((ndc.y + 1) * 0.5f * float(fb.height))};
}

TEST(Transparency, SceneIsDrawnOpaqueFirstThenBackToFront) {
    const Framebuffer fb = renderTransparency(2);
    const Scene scene = loadModel(kTransparency, ModelOptions{});
    // Where the blue box (nearer, first in the file) overlaps the red one: blue drawn last, so
    // it dominates (0.5 blue + 0.25 red + ...); file order would leave red on top.
    const glm::ivec2 overlap = windowOf(fb, scene, {0.0f, 0.0f, 2.2f});
    const glm::ivec4 both = rgba(fb, overlap.x, overlap.y);
    EXPECT_GT(both.b, both.r + 20) << both.r << "," << both.g << "," << both.b;
    EXPECT_GT(both.r, 20); // and red shows through
    // The green sphere (transparent, first in the file) over the opaque yellow one: both show.
    // Had it been drawn before the yellow sphere without writing depth, yellow would cover it.
    const glm::ivec2 spheres = windowOf(fb, scene, {3.0f, 0.0f, 1.8f});
    const glm::ivec4 g = rgba(fb, spheres.x, spheres.y);
    EXPECT_GT(g.g, g.r + 20) << g.r << "," << g.g << "," << g.b;
    EXPECT_GT(g.r, 40); // yellow through green
    // The picture stays opaque.
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) ASSERT_EQ(rgba(fb, x, y).a, 255) << x << "," << y;
    // The same for another thread count.
    const Framebuffer one = renderTransparency(1);
    EXPECT_EQ(test::compareImages(test::toImage(one), test::toImage(fb), 0).differingPixels, 0u);
}

// The golden (tests/support/golden_scenes.cpp): regenerate with FACET_UPDATE_GOLDEN=1 and this
// test's filter only, and look at it.
TEST(TransparencyGolden, BoxesAndSpheres) {
    const test::GoldenScene& scene = test::goldenScene("frontends_vrml_transparency");
    const std::string out = test::testOutputPath("frontends_vrml_transparency.png");
    std::ostringstream o, e;
    ASSERT_EQ(runFacetCommandLine(test::renderArguments(scene, out), o, e), 0) << e.str();
    EXPECT_TRUE(test::matchesGolden(readImage(out), scene.name));
}

} // namespace
} // namespace facet
