// Tests of frontends/viewer/frame.h and view_settings.h: one frame from (scene, view settings,
// size) is what `facet render` writes, and the settings resolve against the scene as documented.
#include "formats/io/image_io.h"
#include "frontends/cli/cli.h"
#include "frontends/viewer/frame.h"
#include "frontends/viewer/load_model.h"
#include "frontends/viewer/materials.h"
#include "frontends/viewer/view_settings.h"
#include "tests/support/image_compare.h"
#include "tests/support/test_files.h"

#include <gtest/gtest.h>

namespace facet {
namespace {

const std::string kSample = std::string(FACET_SOURCE_DIR) + "/samples/bracket.stl";
const std::string kLights = std::string(FACET_TEST_DATA_DIR) + "/vrml/lights_viewpoints_v2.wrl";

// renderFrame() with the settings the options give is byte for byte the PNG `facet render`
// writes: the CLI has no drawing of its own.
TEST(Frame, RenderFrameIsWhatFacetRenderWrites) {
    const std::string png = test::scratchPath("frontends_frame", "chrome_top.png");
    test::RunResult r = test::runCapturing(
        runFacetCommandLine, {"render", kSample, "-o", png, "--resolution", "64,48", "--up", "+Z",
                              "--view", "top", "--material", "chrome", "--shading", "flat"});
    ASSERT_EQ(r.code, 0) << r.err;

    const Scene scene = loadModel(kSample, StlOptions{});
    ViewSettings view;
    view.up = UpAxis::PosZ;
    view.standardView = ViewName::Top;
    view.material = *findMaterial("chrome");
    view.overrideFileMaterials = true;
    view.shading = ShadeModel::Flat;
    FrameResources resources = prepareFrameResources(scene);
    Renderer renderer(2);
    Framebuffer fb;
    renderFrame(renderer, scene, view, 64, 48, resources, fb);
    ASSERT_EQ(fb.width, 64);
    ASSERT_EQ(fb.height, 48);
    test::ImageDiff d = test::compareImages(test::toImage(fb), readImage(png), 0);
    EXPECT_EQ(d.differingPixels, 0u) << d.firstDifferences;

    // The same resources and framebuffer again, another size, then back: the same pixels.
    renderFrame(renderer, scene, view, 20, 10, resources, fb);
    EXPECT_EQ(fb.width, 20);
    renderFrame(renderer, scene, view, 64, 48, resources, fb);
    d = test::compareImages(test::toImage(fb), readImage(png), 0);
    EXPECT_EQ(d.differingPixels, 0u) << d.firstDifferences;

    // The settings matter (the comparison above is not trivially true).
    view.shading = ShadeModel::Smooth;
    renderFrame(renderer, scene, view, 64, 48, resources, fb);
    EXPECT_GT(test::compareImages(test::toImage(fb), readImage(png), 0).differingPixels, 0u);
}

TEST(ViewSettings, BackgroundIsTheSettingElseTheFilesElseGrey) {
    const Scene vrml = loadModel(kLights, ModelOptions{});
    ASSERT_TRUE(vrml.background);
    ViewSettings view;
    EXPECT_EQ(drawSettings(vrml, view, nullptr).background, glm::vec4(*vrml.background, 1));
    EXPECT_EQ(drawSettings(Scene{}, view, nullptr).background, glm::vec4(kDefaultBackground, 1));
    view.background = glm::vec3(1, 0, 0.5f);
    EXPECT_EQ(drawSettings(vrml, view, nullptr).background, glm::vec4(1, 0, 0.5f, 1));
}

TEST(ViewSettings, DrawSettingsCarryMaterialShadingLightingAndTextures) {
    ViewSettings view;
    view.material = *findMaterial("gold");
    view.overrideFileMaterials = true;
    view.shading = ShadeModel::Flat;
    view.twoSidedLighting = false;
    view.cull = CullMode::Front;
    const SceneTextures textures;
    const DrawSettings d = drawSettings(Scene{}, view, &textures);
    EXPECT_EQ(d.material.diffuse, view.material.diffuse);
    EXPECT_TRUE(d.overrideFileMaterials);
    EXPECT_EQ(d.shading, ShadeModel::Flat);
    EXPECT_FALSE(d.twoSidedLighting);
    EXPECT_EQ(d.cull, CullMode::Front);
    EXPECT_EQ(d.textures, &textures);
}

// Without a file viewpoint the camera is the fitted standard view, front when none is set.
TEST(ViewSettings, WithoutViewpointTheCameraIsTheFittedView) {
    const Scene scene = loadModel(kSample, StlOptions{});
    ViewSettings view;
    view.up = UpAxis::PosZ;
    EXPECT_EQ(startViewpoint(scene, view), std::nullopt);
    const Bounds bounds = sceneBounds(scene);
    const Camera front = renderCamera(scene, view, std::nullopt, 1.5f);
    const Camera expected =
        resolveCamera(bounds, ViewName::Front, UpAxis::PosZ, CameraOverrides{}, 1.5f);
    EXPECT_EQ(front.position, expected.position);
    EXPECT_EQ(front.viewAngle, 30.0f);
    view.standardView = ViewName::Iso;
    FrameResources resources = prepareFrameResources(scene);
    EXPECT_EQ(frameCamera(scene, resources, view, 300, 200).position,
              resolveCamera(bounds, ViewName::Iso, UpAxis::PosZ, CameraOverrides{}, 1.5f).position);
}

} // namespace
} // namespace facet
