#include "frontends/viewer/scene_textures.h"

#include <cstdint>

namespace facet {

namespace {

TextureFormat formatOf(int components) {
    switch (components) {
    case 1:
        return TextureFormat::Luminance;
    case 2:
        return TextureFormat::LuminanceAlpha;
    case 3:
        return TextureFormat::Rgb;
    default:
        return TextureFormat::Rgba;
    }
}

} // namespace

Texture makeSceneTexture(const TextureImage& image) {
    // TextureImage holds RGBA with R = G = B = I for intensity images: keep the channels the
    // base format has, in glTexImage2D's order (L, LA, RGB, RGBA).
    const TextureFormat format = formatOf(image.components);
    const int n = componentCount(format);
    const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
    std::vector<std::uint8_t> texels(pixels * n);
    for (std::size_t i = 0; i < pixels; ++i) {
        const std::uint8_t* rgba = &image.rgba[4 * i];
        std::uint8_t* t = &texels[n * i];
        if (n == 2) {
            t[0] = rgba[0];
            t[1] = rgba[3];
        } else {
            for (int k = 0; k < n; ++k) t[k] = rgba[k];
        }
    }
    Texture texture = makeTexture(image.width, image.height, format, texels);
    buildMipmaps(texture);
    return texture;
}

SceneTextures prepareSceneTextures(const Scene& scene) {
    SceneTextures out;
    out.images.reserve(scene.textureImages.size());
    for (const TextureImage& image : scene.textureImages)
        out.images.push_back(makeSceneTexture(image));
    return out;
}

bool applyShapeTexture(PipelineState& state, const Scene& scene, const Shape& shape,
                       const SceneTextures& textures, bool overrideFileMaterials,
                       bool& colorsReplaced) {
    colorsReplaced = false;
    if (!shape.texture || *shape.texture >= scene.textures.size()) return false;
    const SceneTexture& sceneTexture = scene.textures[*shape.texture];
    if (sceneTexture.image >= textures.images.size()) return false;
    const Texture& texture = textures.images[sceneTexture.image];
    const int components = scene.textureImages[sceneTexture.image].components;

    TextureUnit& unit = state.texture;
    unit.enabled = true;
    unit.texture = &texture;
    unit.sampler.wrapS = sceneTexture.repeatS ? TextureWrap::Repeat : TextureWrap::ClampToEdge;
    unit.sampler.wrapT = sceneTexture.repeatT ? TextureWrap::Repeat : TextureWrap::ClampToEdge;
    unit.sampler.minFilter = TextureFilter::LinearMipmapLinear;
    unit.sampler.magFilter = TextureFilter::Linear;
    unit.envMode = TextureEnvMode::Modulate;
    state.textureMatrix = shape.textureTransform;

    const bool colourTexture = components >= 3;
    if (!colourTexture || overrideFileMaterials || scene.format == "vrml1") return true;
    colorsReplaced = true; // 4.14.5: an RGB(A) texture replaces the Color node's colours
    state.colorMaterial = false;
    if (!state.lighting) {
        unit.envMode = TextureEnvMode::Replace;
        return true;
    }
    // Lit: the texture colour is the diffuse colour; the ambient term is ambientIntensity times
    // it, which MODULATE gives from an ambient of ambientIntensity.
    const SceneMaterial* file = shape.material && *shape.material < scene.materials.size()
                                    ? &scene.materials[*shape.material]
                                    : nullptr;
    const float ambient = file && file->ambientIntensity ? *file->ambientIntensity : 0.2f;
    for (Material* m : {&state.frontMaterial, &state.backMaterial}) {
        m->diffuse = glm::vec4(1.0f, 1.0f, 1.0f, m->diffuse.a);
        m->ambient = glm::vec4(ambient, ambient, ambient, 1.0f);
    }
    return true;
}

} // namespace facet
