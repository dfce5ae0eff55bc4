// The viewer's pictures against Mesa (label: conformance): the sample model drawn with the
// exact draw calls of `facet render` (viewerPipelineState + shapePipelineState) through
// facet::Renderer and through OSMesa's fixed pipeline, compared pixel by pixel with the
// conformance tests' tolerance (2/255 per channel on 99.5 % of the pixels).
#include "frontends/camera.h"
#include "frontends/materials.h"
#include "frontends/render_command.h"
#include "frontends/scene_draw.h"
#include "tests/reference/osmesa_renderer.h"
#include "tests/support/image_compare.h"

#include <cstdio>
#include <gtest/gtest.h>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";

struct Case {
    const char* name;
    ViewName view;
    const char* material;
    ShadeModel shading;
    CullMode cull;
    bool twoSided;
};

class ViewerVersusMesa : public ::testing::TestWithParam<Case> {};

TEST_P(ViewerVersusMesa, SampleMatches) {
    const Case& c = GetParam();
    const int width = 320, height = 240;
    static const Scene scene = loadModel(kSample, StlOptions{});

    DrawSettings settings;
    settings.material = *findMaterial(c.material);
    settings.overrideFileMaterials = true;
    settings.shading = c.shading;
    settings.cull = c.cull;
    settings.twoSidedLighting = c.twoSided;
    Camera camera = resolveCamera(sceneBounds(scene), c.view, UpAxis::PosZ, CameraOverrides{},
                                  static_cast<float>(width) / height);

    Renderer renderer(2);
    Framebuffer ours;
    ours.resize(width, height);
    renderScene(renderer, ours, scene, camera, settings);

    test::ReferenceScene reference;
    reference.name = c.name;
    reference.width = width;
    reference.height = height;
    reference.clearColor = settings.background;
    PipelineState base = viewerPipelineState(camera, width, height, settings);
    for (const Shape& shape : scene.shapes) {
        const Mesh& mesh = scene.meshes[shape.mesh];
        reference.draws.push_back({shapePipelineState(base, scene, shape, settings),
                                   VertexArrays{mesh.positions, mesh.normals, mesh.colors},
                                   mesh.indices});
    }
    Framebuffer mesa = test::renderWithMesa(reference);

    test::ImageDiff diff = test::compareImages(test::toImage(ours), test::toImage(mesa), 2);
    double pixels = static_cast<double>(width) * height;
    double within = 100.0 * (pixels - static_cast<double>(diff.differingPixels)) / pixels;
    std::printf("[viewer vs mesa] %-28s %7.3f %% within 2/255, max difference %3d, %5zu pixels "
                "differ\n",
                c.name, within, diff.maxChannelDifference, diff.differingPixels);
    if (within < 99.5) {
        writePng(test::testOutputPath(std::string("frontends_mesa_") + c.name + ".facet.png"),
                 test::toImage(ours));
        writePng(test::testOutputPath(std::string("frontends_mesa_") + c.name + ".mesa.png"),
                 test::toImage(mesa));
    }
    EXPECT_GE(within, 99.5) << "first differences (facet vs Mesa):\n" << diff.firstDifferences;
}

INSTANTIATE_TEST_SUITE_P(
    Bracket, ViewerVersusMesa,
    ::testing::Values(
        Case{"iso_default", ViewName::Iso, "default", ShadeModel::Smooth, CullMode::None, true},
        Case{"front_chrome_flat", ViewName::Front, "chrome", ShadeModel::Flat, CullMode::None,
             true},
        Case{"top_gold_culled", ViewName::Top, "gold", ShadeModel::Smooth, CullMode::Back, true},
        Case{"bottom_ruby_one_sided", ViewName::Bottom, "ruby", ShadeModel::Smooth, CullMode::None,
             false},
        Case{"right_brass", ViewName::Right, "brass", ShadeModel::Smooth, CullMode::Front, true}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

} // namespace
} // namespace facet
