// frontends/scene_textures: raster Textures from the scene's images, and the VRML lighting rules
// for a textured shape (ISO/IEC 14772-1 4.14.5) as texture unit state.
#include "frontends/viewer/scene_textures.h"

#include <gtest/gtest.h>

namespace facet::test {
namespace {

// A scene with one image of `components` (2x1 texels) used by one shape with `material`.
Scene texturedScene(int components, std::optional<SceneMaterial> material) {
    Scene scene;
    scene.format = "vrml2";
    TextureImage image;
    image.source = "test";
    image.width = 2;
    image.height = 1;
    image.components = components;
    image.rgba = {10, 20, 30, 40, 50, 60, 70, 80};
    scene.textureImages.push_back(image);
    scene.textures.push_back({0, true, false});
    scene.meshes.emplace_back();
    Shape shape;
    shape.texture = 0;
    shape.textureTransform = glm::mat4(2.0f);
    if (material) {
        scene.materials.push_back(*material);
        shape.material = 0;
    }
    scene.shapes.push_back(shape);
    return scene;
}

SceneMaterial litMaterial() {
    SceneMaterial m;
    m.diffuse = {0.5f, 0.25f, 1.0f, 0.75f};
    m.ambient = {0.15f, 0.075f, 0.3f, 1.0f};
    m.ambientIntensity = 0.3f;
    return m;
}

TEST(SceneTextures, ImagesBecomeTexturesOfTheirBaseFormatWithMipmaps) {
    for (int components = 1; components <= 4; ++components) {
        const SceneTextures t = prepareSceneTextures(texturedScene(components, std::nullopt));
        ASSERT_EQ(t.images.size(), 1u);
        const Texture& texture = t.images[0];
        const TextureFormat want[] = {TextureFormat::Luminance, TextureFormat::LuminanceAlpha,
                                      TextureFormat::Rgb, TextureFormat::Rgba};
        EXPECT_EQ(texture.format, want[components - 1]);
        EXPECT_EQ(texture.levels.size(), 2u); // 2x1 and 1x1
        const glm::u8vec4 first = texture.levels[0].texels[0];
        const glm::u8vec4 want3[] = {
            {10, 10, 10, 255}, {10, 10, 10, 40}, {10, 20, 30, 255}, {10, 20, 30, 40}};
        EXPECT_EQ(first, want3[components - 1]);
    }
}

TEST(SceneTextures, LitRgbTextureReplacesTheDiffuseColour) {
    const Scene scene = texturedScene(3, litMaterial());
    const SceneTextures t = prepareSceneTextures(scene);
    PipelineState state;
    state.lighting = true;
    state.colorMaterial = true;
    state.frontMaterial.diffuse = scene.materials[0].diffuse;
    bool replaced = false;
    ASSERT_TRUE(applyShapeTexture(state, scene, scene.shapes[0], t, false, replaced));
    EXPECT_TRUE(replaced);
    EXPECT_FALSE(state.colorMaterial);
    EXPECT_TRUE(state.texture.enabled);
    EXPECT_EQ(state.texture.texture, &t.images[0]);
    EXPECT_EQ(state.texture.envMode, TextureEnvMode::Modulate);
    EXPECT_EQ(state.texture.sampler.wrapS, TextureWrap::Repeat);
    EXPECT_EQ(state.texture.sampler.wrapT, TextureWrap::ClampToEdge);
    EXPECT_EQ(state.texture.sampler.minFilter, TextureFilter::LinearMipmapLinear);
    EXPECT_EQ(state.textureMatrix, glm::mat4(2.0f));
    EXPECT_EQ(state.frontMaterial.diffuse, glm::vec4(1, 1, 1, 0.75f)); // alpha kept
    EXPECT_EQ(state.frontMaterial.ambient, glm::vec4(0.3f, 0.3f, 0.3f, 1));
    EXPECT_EQ(state.backMaterial.ambient, glm::vec4(0.3f, 0.3f, 0.3f, 1));
}

TEST(SceneTextures, UnlitRgbTextureReplacesTheColour) {
    SceneMaterial unlit;
    unlit.lit = false;
    const Scene scene = texturedScene(4, unlit);
    const SceneTextures t = prepareSceneTextures(scene);
    PipelineState state;
    state.lighting = false;
    bool replaced = false;
    ASSERT_TRUE(applyShapeTexture(state, scene, scene.shapes[0], t, false, replaced));
    EXPECT_TRUE(replaced);
    EXPECT_EQ(state.texture.envMode, TextureEnvMode::Replace);
}

TEST(SceneTextures, IntensityTexturesModulateAndKeepColours) {
    for (int components : {1, 2}) {
        const Scene scene = texturedScene(components, litMaterial());
        const SceneTextures t = prepareSceneTextures(scene);
        PipelineState state;
        state.lighting = true;
        state.colorMaterial = true;
        const Material before = state.frontMaterial;
        bool replaced = true;
        ASSERT_TRUE(applyShapeTexture(state, scene, scene.shapes[0], t, false, replaced));
        EXPECT_FALSE(replaced);
        EXPECT_TRUE(state.colorMaterial);
        EXPECT_EQ(state.texture.envMode, TextureEnvMode::Modulate);
        EXPECT_EQ(state.frontMaterial.diffuse, before.diffuse);
    }
}

TEST(SceneTextures, Vrml1AndUserMaterialsModulate) {
    Scene vrml1 = texturedScene(3, litMaterial());
    vrml1.format = "vrml1";
    const SceneTextures t = prepareSceneTextures(vrml1);
    PipelineState state;
    state.lighting = true;
    bool replaced = true;
    ASSERT_TRUE(applyShapeTexture(state, vrml1, vrml1.shapes[0], t, false, replaced));
    EXPECT_FALSE(replaced);
    EXPECT_EQ(state.frontMaterial.diffuse, Material{}.diffuse);
    const Scene vrml2 = texturedScene(3, litMaterial());
    PipelineState user;
    user.lighting = true;
    ASSERT_TRUE(applyShapeTexture(user, vrml2, vrml2.shapes[0], t, true, replaced));
    EXPECT_FALSE(replaced);
    EXPECT_EQ(user.frontMaterial.diffuse, Material{}.diffuse);
}

TEST(SceneTextures, UntexturedOrUnpreparedShapesStayUntextured) {
    Scene scene = texturedScene(3, litMaterial());
    PipelineState state;
    bool replaced = true;
    EXPECT_FALSE(
        applyShapeTexture(state, scene, scene.shapes[0], SceneTextures{}, false, replaced));
    EXPECT_FALSE(replaced);
    EXPECT_FALSE(state.texture.enabled);
    const SceneTextures t = prepareSceneTextures(scene);
    scene.shapes[0].texture.reset();
    EXPECT_FALSE(applyShapeTexture(state, scene, scene.shapes[0], t, false, replaced));
    scene.shapes[0].texture = 7; // out of range: drawn untextured, not a crash
    EXPECT_FALSE(applyShapeTexture(state, scene, scene.shapes[0], t, false, replaced));
}

} // namespace
} // namespace facet::test
