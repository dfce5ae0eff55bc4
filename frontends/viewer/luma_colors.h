// frontends/viewer/luma_colors.h: a scene's colours as the grey of their luminance, for anaglyph
// pictures (the thesis: "they are gray", so that each eye's channel carries the shading).
//
// Contract
// - The luminance is Rec. 601 luma, Y = 0.299 R + 0.587 G + 0.114 B, in that order of
//   additions (float, no contraction: the same on every CPU); a colour becomes (Y, Y, Y, alpha).
//   Bytes: round(Y) of the byte values (Y <= 255 since the weights sum to 1).
// - lumaMaterial() greys ambient, diffuse, specular and emission, before lighting (2.14.1): each
//   eye keeps its shading. drawScene() applies it to every material (file or viewer) and unlit
//   colour when DrawSettings::luma is set (frontends/viewer/scene_draw.h).
// - prepareLumaColors() makes, once per scene, the grey copies of the per-vertex colours of
//   every mesh and line set (empty where the source has none) and of every prepared texture:
//   the base level's texels greyed, then the mip chain built again (raster/texture.h
//   buildMipmaps), as scene_textures.h prepares the originals. The result must belong to the
//   scene and the SceneTextures it was made from and outlive the frames drawn with it.
// - The --texture image (frontends/viewer/texture_mapping.h ModelTextureResources) has its grey
//   copy in LumaSceneColors::modelTexture, made the same way (base level greyed, mip chain
//   rebuilt), with the grey vertex colours of its generated meshes (box, cylinder, sphere).
//   prepareLumaModelTexture() makes it only when it was not made from the same resources at the
//   same generation, so an image is greyed once, not per frame; with no resources (null or
//   nothing prepared) it empties the copy. applyLumaModelTexture() is called after
//   applyModelTexture() (scene_draw.h shapeDraw does it when DrawSettings::luma is set): it
//   points shape i's texture unit and generated colours at the grey copy; it throws
//   std::logic_error if the copy was not prepared for these resources at their generation.
// - Pure functions except the two above (which write only their LumaModelTexture, or the
//   draw's state and arrays); thread-safe on distinct data.
#pragma once

#include "formats/scene.h"
#include "frontends/viewer/scene_textures.h"
#include "frontends/viewer/texture_mapping.h"
#include "raster/state.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace facet {

float rec601Luma(glm::vec3 rgb);
glm::vec4 lumaColor(glm::vec4 rgba);
glm::u8vec4 lumaColor(glm::u8vec4 rgba);
Material lumaMaterial(const Material& m);

// `texture` with its base level's texels greyed and, if it had them, its mipmaps built again.
Texture lumaTexture(const Texture& texture);

struct LumaModelTexture {
    const ModelTextureResources* source = nullptr; // what the copy was made from; null: none
    std::uint64_t generation = 0;                  // source->generation at the time
    Texture texture;
    std::vector<std::vector<glm::u8vec4>> generatedColors; // one per generatedMeshes entry
};

struct LumaSceneColors {
    std::vector<std::vector<glm::u8vec4>> meshColors; // one per Scene::meshes entry
    std::vector<std::vector<glm::u8vec4>> lineColors; // one per Scene::lines entry
    SceneTextures textures;                           // one per SceneTextures::images entry
    LumaModelTexture modelTexture;                    // --texture's (prepareLumaModelTexture)
};

// The grey copies of `scene`'s colours and `textures`, and of `modelTexture` when given.
LumaSceneColors prepareLumaColors(const Scene& scene, const SceneTextures& textures,
                                  const ModelTextureResources* modelTexture = nullptr);

void prepareLumaModelTexture(LumaModelTexture& grey, const ModelTextureResources* resources);

void applyLumaModelTexture(const LumaModelTexture& grey, const ModelTextureResources& resources,
                           std::size_t i, PipelineState& state, VertexArrays& arrays);

} // namespace facet
