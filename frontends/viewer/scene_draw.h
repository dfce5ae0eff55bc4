// frontends/viewer/scene_draw.h: a facet::Scene as facet::Renderer draw calls, the way the thesis
// viewer drew it with OpenGL 1.x.
//
// Contract
// - viewerPipelineState() is the viewer's GL state: depth test GL_LESS, lighting with
//   GL_NORMALIZE (CAD models come in any unit), light 0 a white headlight at eye-space
//   (0, 0, 1, 0) (2.14.1, table 2.10), scene ambient 0.2, the chosen shading, sides and culling.
// - drawScene() issues one drawTriangles per drawn Shape, modelview = view * its transform, in
//   DrawSettings::material when overrideFileMaterials is set or the shape has none, else the
//   file's (lit == false: lighting off, its diffuse colour); per-vertex colours through
//   GL_COLOR_MATERIAL (AMBIENT_AND_DIFFUSE), in DrawSettings::display's mode (drawShapeInMode,
//   then drawDisplayEdges: frontends/viewer/display_draw.h). Then Scene::lines, unlit
//   (linesPipelineState).
//   Transparent shapes and lines (VRML Material transparency: frontends/viewer/transparency.h)
//   wait for a last pass: sorted back to front, blended, depth writes off.
// - Scene lights become GL lights in eye space, the headlight first, at most kMaxLights per
//   shape (applySceneLights: the VRML97 4.14.4 / 6.29 rules); the light-model ambient is
//   formats/scene_lighting.h's sceneGlobalAmbient() (VRML97: none; STL, VRML 1.0: GL's 0.2).
//   Textures: the VRML rules of scene_textures.h; DrawSettings::modelTexture (--texture,
//   frontends/viewer/texture_mapping.h) replaces them on every shape.
// - View-dependent nodes (Billboard, LOD: formats/scene_view.h): `views` (resolveView() for the
//   camera) says which shapes are drawn and with which transform; without views, those
//   drawnWithoutViewer() with Shape::transform.
// - renderScene() = clear (DrawSettings::clearBits) + lights + fog (DrawSettings::fog, else the
//   file's) + floor grid + views (only for scenes with view nodes) + drawScene + finish;
//   frontends/viewer/frame.h gives it the camera and settings of a front end.
//   Given a cell (a sheet, frontends/viewer/tiling.h), the same in that rectangle of fb:
//   viewport = the cell (the projection's aspect its own) and the scissor test on it (4.1.2),
//   so that the clear and every draw stay inside it.
// - Memory: what drawScene() reuses between frames lives in a DrawScratch the caller owns, so a
//   steady loop does not allocate (a scene with view nodes allocates its ShapeView list).
// - Not thread-safe (one Renderer and DrawScratch per thread); the Scene is only read.
#pragma once

#include "formats/scene.h"
#include "formats/scene_view.h"
#include "frontends/viewer/camera.h"
#include "frontends/viewer/cut_settings.h"
#include "frontends/viewer/display_geometry.h"
#include "frontends/viewer/floor_grid.h"
#include "frontends/viewer/luma_colors.h"
#include "frontends/viewer/scene_textures.h"
#include "frontends/viewer/texture_mapping.h"
#include "frontends/viewer/tiling.h"
#include "frontends/viewer/transparency.h"
#include "raster/framebuffer.h"
#include "raster/renderer.h"
#include "raster/state.h"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace facet {

struct DrawSettings {
    Material material;                  // the viewer's material (GL default unless chosen)
    bool overrideFileMaterials = false; // the user chose --material or --color
    ShadeModel shading = ShadeModel::Smooth;
    bool twoSidedLighting = true;
    CullMode cull = CullMode::None;
    glm::vec4 background{0.2f, 0.2f, 0.2f, 1.0f};
    // The scene's textures prepared once (frontends/viewer/scene_textures.h); null: draw
    // untextured. Must outlive the frames drawn with it.
    const SceneTextures* textures = nullptr;
    DisplayDraw display; // --mode (frontends/viewer/display_draw.h draws it)
    // --texture: the image and mapping prepared for this scene (frontends/viewer/
    // texture_mapping.h); set, it replaces `textures` on every shape. Null: off.
    const ModelTextureResources* modelTexture = nullptr;
    // The passes of one picture (frontends/viewer/stereo.h): every draw's glColorMask (4.2.2),
    // what renderScene() clears first (ClearBits; the colour with every channel on), and the
    // grey copies of an anaglyph (frontends/viewer/luma_colors.h; null: the scene's colours):
    // with them every material and unlit colour, the fog colour, the edge colour of the display
    // modes, the floor grid's and the cut caps' colours are lumaMaterial()/lumaColor() of
    // themselves and vertex colours and textures (the --texture image's too, which must then
    // be in luma->modelTexture: prepareLumaModelTexture) come from the copies.
    ColorMask colorMask{};
    unsigned clearBits = kClearColor | kClearDepth;
    const LumaSceneColors* luma = nullptr;
    // --fog (frontends/viewer/fog_settings.h resolveFog): replaces the file's Fog when set.
    std::optional<Fog> fog;
    // --grid (frontends/viewer/floor_grid.h): drawn after the clear, before the shapes.
    FloorGridDraw grid;
    // The cut planes and their caps (frontends/viewer/cut_sections.h); none by default.
    CutSections cut;
};

// What drawScene() reuses from frame to frame; one per thread that draws, owned by the caller.
struct DrawScratch {
    std::vector<std::uint32_t> pointIndices;  // PointSet: 0, 1, 2, ... as many as the largest
    std::vector<TransparentDraw> transparent; // frontends/viewer/transparency.h: the later pass
};

Material toMaterial(const SceneMaterial& m);

struct SceneLighting {
    bool headlight = true;
    int fileLights = 0;     // GL lights taken by the file's lights
    int dropped = 0;        // the file's lights that are on but found no free GL light
    int shapesDropping = 0; // lightingSummary(): shapes for which lights were dropped
    bool dark = false;      // no headlight and no light on: only emission shows
};

// One VRML light as a GL light; `view` is the world -> eye matrix (the light's modelview).
Light toGlLight(const SceneLight& light, const glm::mat4& view);

// applySceneLights() turns the file's lights into GL lights, in eye space through the view
// matrix (the reader already put them in world coordinates, i.e. in the coordinate system of
// the node that defines them). VRML97 4.14.4 / 6.29:
// * The headlight (GL light 0 as above: white, intensity 1, ambient 0, along the view) is on
//   unless the file's first NavigationInfo says headlight FALSE.
// * The file's lights that are on take the next GL lights (light 1.., or 0.. without a
//   headlight); more than fit are dropped (counted in SceneLighting::dropped).
//   ambient = colour * ambientIntensity, diffuse = specular = colour * intensity.
//   DirectionalLight: position (-direction, 0). PointLight/SpotLight: position (location, 1),
//   attenuation constant/linear/quadratic as GL's (VRML's max(..., 1) and radius are not
//   modelled). SpotLight: cutoff = cutOffAngle in degrees, exponent = ln 0.5 / ln cos(
//   beamWidth) when beamWidth < cutOffAngle (half intensity at the beam edge), else 0.
//   Scoping: a global light (PointLight, SpotLight) lights every shape; a scoped one
//   (SceneLight::global false: VRML97 DirectionalLight, 6.16, its group only; VRML 1.0 lights,
//   what follows them in their separator) only the shapes listing it in
//   Shape::scopedLights. Per shape the GL lights are the headlight, then the lights that
//   apply to it in file order; past kMaxLights the later ones are dropped for that shape
//   (deterministic; lightingSummary() says for how many shapes, so the CLI can warn).
// * The light-model ambient is formats/scene_lighting.h's sceneGlobalAmbient(): VRML97 has none
//   (0), so light comes only from the lights (and emissiveColor). A VRML97 file with no lights
//   and headlight FALSE shows lit shapes in their emissive colour only (black by default), as
//   VRML97 says; SceneLighting::dark reports it so the CLI can say so. STL and VRML 1.0 scenes
//   keep GL's 0.2 ambient.
//
// Sets state.lights (all kMaxLights of them) and state.lightModel.ambient from the scene (see
// above): the headlight and the global lights, plus `shape`'s scoped lights when given;
// state.modelview is not read, `view` is.
SceneLighting applySceneLights(PipelineState& state, const Scene& scene, const glm::mat4& view,
                               const Shape* shape = nullptr);

// VRML97 Fog (6.19) as GL fog (3.10) on `state`; nothing when the scene has none or its
// visibilityRange is 0. The distance is GL's |z_eye| (raster/fog.h), the eye distance VRML names,
// approximated as Mesa's fixed function does. LINEAR: f = (visibilityRange - d) /
// visibilityRange, exactly GL_LINEAR from 0 to visibilityRange. EXPONENTIAL:
// f = exp(-d / (visibilityRange - d)) has no GL fog mode; GL_EXP with density 2 /
// visibilityRange equals it at half the range (f = 1/e) and, like it, fades to nearly nothing
// (0.14) at the range.
void applySceneFog(PipelineState& state, const Scene& scene);

// Over every shape: dropped = the most lights dropped for one shape (fileLights then that
// shape's), shapesDropping = how many shapes lose lights, dark = no headlight and no shape
// lit by any light.
SceneLighting lightingSummary(const Scene& scene);

// The camera as formats/scene_view.h's viewer: eye, unit view direction, up made
// perpendicular to it.
SceneViewer sceneViewer(const Camera& camera);

PipelineState viewerPipelineState(const Camera& camera, int width, int height,
                                  const DrawSettings& settings);

// The state of one shape's draw: `base` with modelview = base.modelview * shape.transform, the
// shape's material (see above), colour material when its mesh has colours, and its lights
// (applySceneLights with the shape) when it has scoped ones. Throws
// std::out_of_range when the shape's mesh index is not in the scene.
PipelineState shapePipelineState(const PipelineState& base, const Scene& scene, const Shape& shape,
                                 const DrawSettings& settings);

// Scene::lines (VRML IndexedLineSet / PointSet) are drawn after the shapes, in file order, with
// drawLines / drawPoints (width and size 1, depth test as the shapes), unlit (VRML97 6.24,
// 6.36, 4.14.2): in their per-vertex colours, else formats/scene_lighting.h's unlitLineColor()
// (emissiveColor; VRML 1.0: the diffuse colour where the emissive one is black; no Material:
// white). With
// overrideFileMaterials, or without a file material, they take DrawSettings::material's diffuse
// colour.
//
// The state of one SceneLines draw: lighting off, modelview = base.modelview *
// lines.transform, currentColor from the material.
PipelineState linesPipelineState(const PipelineState& base, const Scene& scene,
                                 const SceneLines& lines, const DrawSettings& settings);

// The state, arrays and indices drawScene() draws shape `i` (of scene.shapes) with: the mesh's
// indices, or the generated mesh's of DrawSettings::modelTexture; false when drawScene() draws
// nothing for it (not drawn for these views, no triangles).
// `base` supplies everything but modelview (base.modelview is the view matrix), material and
// colour material, which are set per shape.
bool shapeDraw(const Scene& scene, std::size_t i, const PipelineState& base,
               const DrawSettings& settings, std::span<const ShapeView> views, PipelineState& state,
               VertexArrays& arrays, std::span<const std::uint32_t>& indices);

void drawScene(Renderer& renderer, Framebuffer& fb, const Scene& scene, const PipelineState& base,
               const DrawSettings& settings, DrawScratch& scratch,
               std::span<const ShapeView> views = {});

// fb must already have the wanted size; `cell` (null: the whole framebuffer) lies inside it.
void renderScene(Renderer& renderer, Framebuffer& fb, const Scene& scene, const Camera& camera,
                 const DrawSettings& settings, DrawScratch& scratch,
                 const CellRect* cell = nullptr);

} // namespace facet
