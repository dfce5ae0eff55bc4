// formats/scene_lighting.h: the lighting rules that depend on the format a scene was read from.
//
// Contract
// - sceneGlobalAmbient(): the GL light-model ambient (LIGHT_MODEL_AMBIENT, OpenGL 1.x 2.14.1)
//   the scene is drawn with, a grey level. VRML97 has none (ISO/IEC 14772-1 4.14.4: ambient
//   light comes only from the lights' ambientIntensity): 0. STL (no lighting of its own) and
//   VRML 1.0 (Inventor, drawn by GL) keep GL's default, 0.2 (table 2.11).
// - unlitLineColor(): the colour a SceneLines with this material is drawn in (unlit). VRML97
//   6.24 / 6.36, 4.14.2: the emissiveColor; an Appearance without Material (lit false): the
//   diffuse colour as stored (white). VRML 1.0 says less: its files colour lines by
//   emissiveColor, and where that is black by the diffuse colour (Inventor's BASE_COLOR for
//   lines without normals).
// - One home: frontends/viewer/scene_draw.h draws with these, formats/vrml/vrml_writer.h makes
//   a VRML97 file (whose rules are the vrml2 ones) look the same.
// - Header-only, pure functions.
#pragma once

#include "formats/scene.h"

namespace facet {

inline float sceneGlobalAmbient(const Scene& scene) {
    return scene.format == "vrml2" ? 0.0f : 0.2f;
}

inline glm::vec4 unlitLineColor(const Scene& scene, const SceneMaterial& m) {
    const bool vrml1Diffuse = scene.format == "vrml1" && glm::vec3(m.emission) == glm::vec3(0.0f);
    return !m.lit || vrml1Diffuse ? m.diffuse : m.emission;
}

} // namespace facet
