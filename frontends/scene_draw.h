// frontends/scene_draw.h: a facet::Scene as facet::Renderer draw calls, the way the thesis
// viewer drew it with OpenGL 1.x.
//
// Contract
// - viewerPipelineState() is the GL state of the viewer: depth test (GL_LESS), lighting with
//   GL_NORMALIZE (CAD models come in any unit and scale), light 0 enabled as GL leaves it -
//   a white headlight at eye-space (0, 0, 1, 0) (2.14.1, table 2.10) - scene ambient 0.2,
//   two-sided lighting unless asked otherwise, the chosen shade model and face culling.
// - drawScene() issues one drawTriangles per Shape with modelview = view * shape.transform.
//   Material: DrawSettings::material when overrideFileMaterials is set or the shape has none,
//   else the file's; front and back the same. A file material with lit == false (VRML
//   Appearance without Material) draws with lighting off in its diffuse colour. A mesh with
//   per-vertex colours draws with GL_COLOR_MATERIAL (AMBIENT_AND_DIFFUSE), so the colours replace
//   the material's ambient and diffuse (use --stl-color off to ignore STL facet colours).
// - renderScene() = clear + drawScene + finish.
// - Not thread-safe (a Renderer is used from one thread); the Scene is only read.
#pragma once

#include "formats/scene.h"
#include "frontends/camera.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"
#include "raster/state.h"

namespace facet {

struct DrawSettings {
    Material material;                  // the viewer's material (GL default unless chosen)
    bool overrideFileMaterials = false; // the user chose --material or --color
    ShadeModel shading = ShadeModel::Smooth;
    bool twoSidedLighting = true;
    CullMode cull = CullMode::None;
    glm::vec4 background{0.2f, 0.2f, 0.2f, 1.0f};
};

Material toMaterial(const SceneMaterial& m);

PipelineState viewerPipelineState(const Camera& camera, int width, int height,
                                  const DrawSettings& settings);

// The state of one shape's draw: `base` with modelview = base.modelview * shape.transform, the
// shape's material (see above) and colour material when its mesh has colours. Throws
// std::out_of_range when the shape's mesh index is not in the scene.
PipelineState shapePipelineState(const PipelineState& base, const Scene& scene, const Shape& shape,
                                 const DrawSettings& settings);

// `base` supplies everything but modelview (base.modelview is the view matrix), material and
// colour material, which are set per shape.
void drawScene(Renderer& renderer, Framebuffer& fb, const Scene& scene, const PipelineState& base,
               const DrawSettings& settings);

// fb must already have the wanted size.
void renderScene(Renderer& renderer, Framebuffer& fb, const Scene& scene, const Camera& camera,
                 const DrawSettings& settings);

} // namespace facet
