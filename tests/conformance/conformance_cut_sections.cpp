// Conformance of cut sections (frontends/viewer/cut_sections.h): the sample model cut and
// capped by the viewer's real frame (renderFrame, what `facet render --cut ... --cut-cap`
// draws) against Mesa given the same calls, rebuilt from the same building blocks: the shapes
// (shapeDraw) from the base state with the cut planes (applyCutPlanes), then per plane a
// stencil clear, the parity pass of every shape (parityPassState) and the cap quad
// (capPassState, capQuad), and with the hatch its lines (hatchPassState, hatchLines). At least 99.5
// % of the pixels within 2/255, as every conformance scene; the figures are printed and both
// pictures written to BUILD/test-output/conformance_cut_NAME.{facet,mesa}.png.
#include "formats/io/image_io.h"
#include "frontends/viewer/cut_sections.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/scene_draw.h"
#include "tests/reference/osmesa_renderer.h"
#include "tests/support/image_compare.h"

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <gtest/gtest.h>

namespace facet::test {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kTolerance = 2;
constexpr double kRequiredWithin = 99.5;

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

constexpr std::uint32_t kQuadIndices[6] = {0, 1, 2, 0, 2, 3};

// The reference scene and the cap quads its draws point into.
struct CutReference {
    ReferenceScene scene;
    std::deque<std::array<glm::vec3, 4>> quads;
    std::deque<std::array<glm::vec3, 2 * kMaxHatchLines>> hatches;
    std::array<std::uint32_t, 2 * kMaxHatchLines> hatchIndices{};
};

// renderFrame()'s calls for `settings` (cut.cap on), as a Mesa scene.
void buildReference(CutReference& out, const Scene& scene, const FrameResources& resources,
                    const ViewSettings& settings) {
    const Camera camera = frameCamera(scene, resources, settings, kWidth, kHeight);
    DrawSettings draw = drawSettings(scene, settings, &resources.textures);
    draw.cut = resolveCutSections(settings.cut, scene, resources.bounds, draw.material,
                                  draw.overrideFileMaterials);
    ReferenceScene& ref = out.scene;
    ref.width = kWidth;
    ref.height = kHeight;
    ref.clearColor = draw.background;
    PipelineState base = viewerPipelineState(camera, kWidth, kHeight, draw);
    applySceneLights(base, scene, base.modelview);
    applySceneFog(base, scene);
    applyCutPlanes(base, draw.cut);
    PipelineState state;
    VertexArrays arrays;
    std::span<const std::uint32_t> indices;
    for (std::size_t i = 0; i < scene.shapes.size(); ++i)
        if (shapeDraw(scene, i, base, draw, {}, state, arrays, indices))
            ref.draws.push_back({state, arrays, indices});
    for (int plane = 0; plane < draw.cut.planeCount; ++plane) {
        bool first = true;
        for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
            if (!shapeDraw(scene, i, base, draw, {}, state, arrays, indices)) continue;
            ReferenceDraw parity{parityPassState(state, draw.cut, plane), arrays, indices};
            if (first) parity.clearBefore = kClearStencil; // glClear(GL_STENCIL_BUFFER_BIT), 0
            first = false;
            ref.draws.push_back(parity);
        }
        out.quads.push_back(
            capQuad(cutPlaneFrame(draw.cut.worldPlanes[std::size_t(plane)], draw.cut.bounds)));
        VertexArrays quad;
        quad.positions = out.quads.back();
        ref.draws.push_back({capPassState(base, draw.cut, plane), quad, kQuadIndices});
        if (!draw.cut.hatch) continue;
        const int endpoints =
            hatchLines(cutPlaneFrame(draw.cut.worldPlanes[std::size_t(plane)], draw.cut.bounds),
                       draw.cut.hatchSpacing, out.hatches.emplace_back());
        for (std::size_t k = 0; k < out.hatchIndices.size(); ++k)
            out.hatchIndices[k] = std::uint32_t(k);
        VertexArrays lines;
        lines.positions = std::span(out.hatches.back()).first(std::size_t(endpoints));
        ReferenceDraw hatch{hatchPassState(base, draw.cut, plane), lines,
                            std::span(out.hatchIndices).first(std::size_t(endpoints))};
        hatch.primitive = ReferencePrimitive::Lines;
        ref.draws.push_back(hatch);
    }
}

void expectCutMatchesMesa(const std::string& name, const ViewSettings& settings) {
    const Scene scene = loadModel(kSample, ModelOptions{});
    FrameResources resources = prepareFrameResources(scene);
    Renderer renderer(2);
    Framebuffer facetFb;
    renderFrame(renderer, scene, settings, kWidth, kHeight, resources, facetFb);

    CutReference reference;
    reference.scene.name = name;
    buildReference(reference, scene, resources, settings);
    const Framebuffer mesaFb = renderWithMesa(reference.scene);

    const Image facetImage = toImage(facetFb);
    const Image mesaImage = toImage(mesaFb);
    writePng(testOutputPath("conformance_cut_" + name + ".facet.png"), facetImage);
    writePng(testOutputPath("conformance_cut_" + name + ".mesa.png"), mesaImage);
    const ImageDiff diff = compareImages(facetImage, mesaImage, kTolerance);
    const double pixels = double(kWidth) * kHeight;
    const double within = 100.0 * (pixels - double(diff.differingPixels)) / pixels;
    // The cap must really be there: Mesa's pixels within 1/255 of the flat cap colour.
    const glm::u8vec4 cap = unpackRgba8(
        packRgba8(glm::vec4(resolveCutSections(settings.cut, scene, resources.bounds,
                                               settings.material, settings.overrideFileMaterials)
                                .capColor,
                            1.0f)));
    std::size_t capPixels = 0;
    for (std::uint32_t p : mesaFb.color) {
        const glm::ivec4 d = glm::ivec4(unpackRgba8(p)) - glm::ivec4(cap);
        capPixels += std::abs(d.r) <= 1 && std::abs(d.g) <= 1 && std::abs(d.b) <= 1;
    }
    std::printf("[ cut %s ] %.3f %% of pixels within %d/255 (max difference %d), cap pixels "
                "%.2f %%\n",
                name.c_str(), within, kTolerance, diff.maxChannelDifference,
                100.0 * double(capPixels) / pixels);
    EXPECT_GE(within, kRequiredWithin) << diff.firstDifferences;
    EXPECT_GT(double(capPixels) / pixels, 0.02) << "the cap does not show";
    if (within < kRequiredWithin)
        writePng(testOutputPath("conformance_cut_" + name + ".diff.png"),
                 diffImage(facetImage, mesaImage, kTolerance));
}

ViewSettings bracketIso() {
    ViewSettings settings;
    settings.standardView = ViewName::Iso;
    settings.up = UpAxis::PosZ;
    settings.cut.cap = true;
    return settings;
}

TEST(ConformanceCut, BracketCappedBackHalf) {
    ViewSettings settings = bracketIso();
    settings.cut.planes = {*parseCutPlane("-xz")};
    expectCutMatchesMesa("bracket_capped_back_half", settings);
}

// Two planes: each cap is clipped by the other plane, and the second stencil clear matters.
TEST(ConformanceCut, BracketTwoPlanesCapped) {
    ViewSettings settings = bracketIso();
    settings.cut.planes = {*parseCutPlane("-xz"), *parseCutPlane("yz")};
    settings.cut.namedOffset = 5.0f;
    settings.cut.capColor = glm::vec3(0.8f, 0.3f, 0.2f);
    expectCutMatchesMesa("bracket_two_planes_capped", settings);
}

// The hatch: the cap decrements the stencil where it was drawn, 1-pixel lines follow there.
TEST(ConformanceCut, BracketCappedAndHatched) {
    ViewSettings settings = bracketIso();
    settings.cut.planes = {*parseCutPlane("-xz")};
    settings.cut.hatch = true;
    expectCutMatchesMesa("bracket_capped_hatched", settings);
}

} // namespace
} // namespace facet::test
