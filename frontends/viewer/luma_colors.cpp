#include "frontends/viewer/luma_colors.h"

#include "raster/texture.h"

#include <stdexcept>

namespace facet {

namespace {

std::vector<glm::u8vec4> lumaColors(const std::vector<glm::u8vec4>& colors) {
    std::vector<glm::u8vec4> out(colors.size());
    for (std::size_t i = 0; i < colors.size(); ++i) out[i] = lumaColor(colors[i]);
    return out;
}

} // namespace

float rec601Luma(glm::vec3 rgb) {
    return 0.299f * rgb.r + 0.587f * rgb.g + 0.114f * rgb.b;
}

glm::vec4 lumaColor(glm::vec4 rgba) {
    const float y = rec601Luma(glm::vec3(rgba));
    return {y, y, y, rgba.a};
}

glm::u8vec4 lumaColor(glm::u8vec4 rgba) {
    const float y = rec601Luma(glm::vec3(rgba)) + 0.5f;
    const auto grey = static_cast<std::uint8_t>(y < 255.0f ? y : 255.0f);
    return {grey, grey, grey, rgba.a};
}

Material lumaMaterial(const Material& m) {
    Material out = m;
    out.ambient = lumaColor(m.ambient);
    out.diffuse = lumaColor(m.diffuse);
    out.specular = lumaColor(m.specular);
    out.emission = lumaColor(m.emission);
    return out;
}

LumaSceneColors prepareLumaColors(const Scene& scene, const SceneTextures& textures,
                                  const ModelTextureResources* modelTexture) {
    LumaSceneColors out;
    out.meshColors.reserve(scene.meshes.size());
    for (const Mesh& mesh : scene.meshes) out.meshColors.push_back(lumaColors(mesh.colors));
    out.lineColors.reserve(scene.lines.size());
    for (const SceneLines& lines : scene.lines) out.lineColors.push_back(lumaColors(lines.colors));
    out.textures.images.reserve(textures.images.size());
    for (const Texture& texture : textures.images)
        out.textures.images.push_back(lumaTexture(texture));
    prepareLumaModelTexture(out.modelTexture, modelTexture);
    return out;
}

Texture lumaTexture(const Texture& texture) {
    Texture grey;
    grey.format = texture.format;
    if (!texture.levels.empty()) grey.levels.push_back(texture.levels[0]);
    for (TextureLevel& level : grey.levels)
        for (glm::u8vec4& t : level.texels) t = lumaColor(t);
    if (texture.levels.size() > 1) buildMipmaps(grey);
    return grey;
}

void prepareLumaModelTexture(LumaModelTexture& grey, const ModelTextureResources* resources) {
    if (!resources || !modelTextureActive(*resources)) {
        grey = LumaModelTexture{};
        return;
    }
    if (grey.source == resources && grey.generation == resources->generation) return;
    grey.texture = lumaTexture(resources->texture);
    grey.generatedColors.clear();
    for (const Mesh& mesh : resources->generatedMeshes)
        grey.generatedColors.push_back(lumaColors(mesh.colors));
    grey.source = resources;
    grey.generation = resources->generation;
}

void applyLumaModelTexture(const LumaModelTexture& grey, const ModelTextureResources& resources,
                           std::size_t i, PipelineState& state, VertexArrays& arrays) {
    if (grey.source != &resources || grey.generation != resources.generation)
        throw std::logic_error("applyLumaModelTexture: the grey copy was not prepared for this "
                               "model texture");
    if (i >= resources.shapes.size()) return;
    if (state.texture.texture == &resources.texture) state.texture.texture = &grey.texture;
    const ShapeTextureMapping& m = resources.shapes[i];
    if (m.kind == ShapeTextureMapping::Kind::Generated && !arrays.colors.empty())
        arrays.colors = grey.generatedColors[m.generated];
}

} // namespace facet
