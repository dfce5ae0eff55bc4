// tests/data/vrml/transparency_v2.wrl drawn by the viewer (renderFrame: opaque shapes, then the
// transparent shapes and lines sorted and blended, frontends/viewer/transparency.h) against
// OSMesa given the same draws in the same order with the same GL state (label: conformance).
// The rule of the conformance scenes: at least 99.5 % of the pixels within 2/255; the figures
// are printed.
#include "formats/io/image_io.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/transparency.h"
#include "tests/reference/osmesa_renderer.h"
#include "tests/support/image_compare.h"

#include <cstdio>
#include <gtest/gtest.h>

namespace facet {
namespace {

const std::string kTransparency = std::string(FACET_TEST_DATA_DIR) + "/vrml/transparency_v2.wrl";

TEST(TransparencyVersusMesa, SortedBlendedPassMatches) {
    const int width = 320, height = 200;
    const Scene scene = loadModel(kTransparency, ModelOptions{});
    ASSERT_TRUE(scene.viewNodes.empty());
    FrameResources resources = prepareFrameResources(scene);
    const ViewSettings view;
    Renderer renderer(2);
    Framebuffer ours;
    renderFrame(renderer, scene, view, width, height, resources, ours);

    // The draws of drawScene(), written out with the same functions.
    const Camera camera = frameCamera(scene, resources, view, width, height);
    const DrawSettings settings = drawSettings(scene, view, &resources.textures);
    PipelineState base = viewerPipelineState(camera, width, height, settings);
    applySceneLights(base, scene, base.modelview);
    applySceneFog(base, scene);
    test::ReferenceScene reference;
    reference.name = "vrml_transparency";
    reference.width = width;
    reference.height = height;
    reference.clearColor = settings.background;
    std::vector<TransparentDraw> later;
    PipelineState state;
    VertexArrays arrays;
    std::span<const std::uint32_t> indices;
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        if (!shapeDraw(scene, i, base, settings, {}, state, arrays, indices)) continue;
        if (isTransparent(state))
            later.push_back(
                {eyeDepthOfCentre(state.modelview, arrays.positions), false, std::uint32_t(i)});
        else
            reference.draws.push_back({state, arrays, indices});
    }
    for (std::size_t i = 0; i < scene.lines.size(); ++i) {
        const SceneLines& lines = scene.lines[i];
        ASSERT_LT(linesAlpha(scene, lines, settings), 1.0f); // the file's lines are transparent
        const PipelineState s = linesPipelineState(base, scene, lines, settings);
        later.push_back({eyeDepthOfCentre(s.modelview, lines.positions), true, std::uint32_t(i)});
    }
    ASSERT_EQ(later.size(), 4u);
    sortBackToFront(later);
    for (const TransparentDraw& d : later) {
        if (d.lines) {
            const SceneLines& lines = scene.lines[d.index];
            PipelineState s = linesPipelineState(base, scene, lines, settings);
            s.currentColor.a = linesAlpha(scene, lines, settings);
            VertexArrays v;
            v.positions = lines.positions;
            reference.draws.push_back(
                {transparentPassState(s), v, lines.indices, test::ReferencePrimitive::Lines});
        } else {
            shapeDraw(scene, d.index, base, settings, {}, state, arrays, indices);
            reference.draws.push_back({transparentPassState(state), arrays, indices});
        }
    }
    const Framebuffer mesa = test::renderWithMesa(reference);

    const test::ImageDiff diff = test::compareImages(test::toImage(ours), test::toImage(mesa), 2);
    const double pixels = double(width) * height;
    const double within = 100.0 * (pixels - double(diff.differingPixels)) / pixels;
    std::printf("[viewer vs mesa] %-28s %7.3f %% within 2/255, max difference %3d, %5zu pixels "
                "differ\n",
                reference.name.c_str(), within, diff.maxChannelDifference, diff.differingPixels);
    if (within < 99.5) {
        writePng(test::testOutputPath("vrml_mesa_transparency.facet.png"), test::toImage(ours));
        writePng(test::testOutputPath("vrml_mesa_transparency.mesa.png"), test::toImage(mesa));
    }
    EXPECT_GE(within, 99.5) << diff.firstDifferences;
}

} // namespace
} // namespace facet
