// frontends/viewer/scene_textures.h: a scene's texture images as raster Textures, and the texture
// state of one shape as the VRML lighting rules ask for it.
//
// Contract
// - prepareSceneTextures() builds one raster Texture (raster/texture.h) per Scene::textureImages
//   entry, with its full mip chain, once after loading: the base format follows the image's
//   component count (1 Luminance, 2 LuminanceAlpha, 3 Rgb, 4 Rgba; 3.8.1). The result must
//   outlive every frame drawn with it (the Renderer reads the texels at finish()).
// - applyShapeTexture() sets texture unit 0, the texture matrix and, where the rules replace the
//   diffuse colour, the materials, for a shape of `scene` whose texture is prepared in
//   `textures` (an empty SceneTextures leaves every shape untextured). Sampling: GL_REPEAT or
//   GL_CLAMP_TO_EDGE per repeatS / repeatT (VRML97 6.22: clamped coordinates), minification
//   GL_LINEAR_MIPMAP_LINEAR, magnification GL_LINEAR (what VRML browsers on GL use).
// - The lighting rules (ISO/IEC 14772-1 4.14.5, table 4.5), in GL terms:
//   * lit, 1- or 2-component (intensity) texture: the lit colour is modulated by the intensity
//     (GL_MODULATE with a Luminance(Alpha) texture);
//   * lit, 3- or 4-component texture: the texture colour replaces the diffuse colour (and the
//     Color node's colours): diffuse white, ambient = ambientIntensity, then GL_MODULATE;
//   * unlit (no Material): intensity textures modulate the colour (white or the Color node's),
//     RGB(A) textures replace it (GL_REPLACE).
//   VRML 1.0 (Inventor) modulates the material colour in every case; so does a material the user
//   chose with --material / --color (DrawSettings::overrideFileMaterials).
#pragma once

#include "formats/scene.h"
#include "raster/state.h"
#include "raster/texture.h"

#include <vector>

namespace facet {

struct SceneTextures {
    std::vector<Texture> images; // one per Scene::textureImages entry, mipmapped
};

SceneTextures prepareSceneTextures(const Scene& scene);

// One image as prepareSceneTextures() makes it: base format from its components, mipmapped.
Texture makeSceneTexture(const TextureImage& image);

// True when the shape is drawn textured; then `state` has texturing on. `colorsReplaced` is set
// when the texture replaces the per-vertex colours (the caller then draws without them).
bool applyShapeTexture(PipelineState& state, const Scene& scene, const Shape& shape,
                       const SceneTextures& textures, bool overrideFileMaterials,
                       bool& colorsReplaced);

} // namespace facet
