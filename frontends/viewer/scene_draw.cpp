#include "frontends/viewer/scene_draw.h"

#include "formats/scene_lighting.h"
#include "frontends/viewer/cut_sections.h"
#include "frontends/viewer/display_draw.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace facet {

Material toMaterial(const SceneMaterial& m) {
    Material out;
    out.ambient = m.ambient;
    out.diffuse = m.diffuse;
    out.specular = m.specular;
    out.emission = m.emission;
    out.shininess = m.shininess;
    return out;
}

Light toGlLight(const SceneLight& l, const glm::mat4& view) {
    Light out;
    out.enabled = l.on;
    glm::vec3 c = l.color * l.intensity;
    out.ambient = glm::vec4(l.color * l.ambientIntensity, 1.0f);
    out.diffuse = glm::vec4(c, 1.0f);
    out.specular = glm::vec4(c, 1.0f);
    if (l.kind == SceneLight::Kind::Directional) {
        out.position = eyeLightPosition(view, glm::vec4(-l.direction, 0.0f));
        return out;
    }
    out.position = eyeLightPosition(view, glm::vec4(l.position, 1.0f));
    out.constantAttenuation = l.attenuation.x;
    out.linearAttenuation = l.attenuation.y;
    out.quadraticAttenuation = l.attenuation.z;
    if (out.constantAttenuation == 0 && out.linearAttenuation == 0 && out.quadraticAttenuation == 0)
        out.constantAttenuation = 1; // VRML97 6.37: 0 0 0 means no attenuation
    if (l.kind == SceneLight::Kind::Spot) {
        out.spotDirection = eyeSpotDirection(view, l.direction);
        float cutoff = std::min(l.cutOffAngle, 1.5707963f);
        out.spotCutoff = std::max(0.0f, glm::degrees(cutoff));
        if (l.beamWidth < cutoff && l.beamWidth > 0) {
            float e = std::log(0.5f) / std::log(std::cos(l.beamWidth));
            out.spotExponent = std::clamp(e, 0.0f, 128.0f);
        }
    }
    return out;
}

SceneLighting applySceneLights(PipelineState& state, const Scene& scene, const glm::mat4& view,
                               const Shape* shape) {
    SceneLighting result;
    result.headlight = scene.headlight.value_or(true);
    int next = 0;
    if (result.headlight) {
        state.lights[0] = defaultLight(0);
        state.lights[0].enabled = true;
        state.lights[0].position = glm::vec4(0, 0, 1, 0); // eye space: set with modelview I
        next = 1;
    }
    // The shape's scoped lights are ascending, like the scan: one pass merges them.
    std::size_t scoped = 0;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const SceneLight& l = scene.lights[i];
        bool applies = l.global;
        if (shape) {
            while (scoped < shape->scopedLights.size() && shape->scopedLights[scoped] < i) ++scoped;
            if (scoped < shape->scopedLights.size() && shape->scopedLights[scoped] == i)
                applies = true;
        }
        if (!applies || !l.on) continue;
        if (next >= kMaxLights) {
            ++result.dropped;
            continue;
        }
        state.lights[std::size_t(next++)] = toGlLight(l, view);
        ++result.fileLights;
    }
    for (int i = next; i < kMaxLights; ++i) state.lights[std::size_t(i)].enabled = false;
    state.lightModel.ambient = glm::vec4(glm::vec3(sceneGlobalAmbient(scene)), 1.0f);
    result.dark = !result.headlight && result.fileLights == 0;
    return result;
}

PipelineState viewerPipelineState(const Camera& camera, int width, int height,
                                  const DrawSettings& settings) {
    PipelineState state;
    float aspect = static_cast<float>(width) / static_cast<float>(height);
    state.modelview = viewMatrix(camera);
    state.projection = projectionMatrix(camera, aspect);
    state.viewport = Viewport{0, 0, width, height, 0.0f, 1.0f};

    state.depthTest = true;
    state.depthFunc = CompareFunc::Less;
    state.depthMask = true;
    state.cull = settings.cull;
    state.frontFace = FrontFace::CCW;
    state.shadeModel = settings.shading;

    state.lighting = true;
    state.normalize = true;
    // Light 0 as GL defines it, set while the modelview is the identity: a headlight.
    state.lights[0] = defaultLight(0);
    state.lights[0].enabled = true;
    state.lights[0].position = glm::vec4(0, 0, 1, 0);
    state.lightModel.ambient = glm::vec4(0.2f, 0.2f, 0.2f, 1.0f);
    state.lightModel.twoSide = settings.twoSidedLighting;
    state.lightModel.localViewer = false;
    state.frontMaterial = settings.luma ? lumaMaterial(settings.material) : settings.material;
    state.backMaterial = state.frontMaterial;
    state.colorMask = settings.colorMask;
    return state;
}

PipelineState shapePipelineState(const PipelineState& base, const Scene& scene, const Shape& shape,
                                 const DrawSettings& settings) {
    if (shape.mesh >= scene.meshes.size())
        throw std::out_of_range("drawScene: shape refers to mesh " + std::to_string(shape.mesh) +
                                " of " + std::to_string(scene.meshes.size()));
    PipelineState state = base;
    Material material = settings.material;
    if (!settings.overrideFileMaterials && shape.material &&
        *shape.material < scene.materials.size()) {
        const SceneMaterial& fileMaterial = scene.materials[*shape.material];
        material = toMaterial(fileMaterial);
        if (!fileMaterial.lit) { // unlit: the colour array, or the diffuse colour as it is
            state.lighting = false;
            state.currentColor = fileMaterial.diffuse;
        }
    }
    if (settings.luma) {
        material = lumaMaterial(material);
        state.currentColor = lumaColor(state.currentColor);
    }
    state.frontMaterial = material;
    state.backMaterial = material;
    state.colorMaterial = !scene.meshes[shape.mesh].colors.empty();
    state.modelview = base.modelview * shape.transform;
    if (!shape.scopedLights.empty()) applySceneLights(state, scene, base.modelview, &shape);
    return state;
}

PipelineState linesPipelineState(const PipelineState& base, const Scene& scene,
                                 const SceneLines& lines, const DrawSettings& settings) {
    PipelineState state = base;
    state.modelview = base.modelview * lines.transform;
    state.lighting = false;
    state.colorMaterial = false;
    state.currentColor = settings.material.diffuse; // the viewer's colour when the file has none
    if (!settings.overrideFileMaterials && lines.material &&
        *lines.material < scene.materials.size()) {
        // formats/scene_lighting.h: VRML97's emissiveColor, VRML 1.0's diffuse where that is black.
        state.currentColor = unlitLineColor(scene, scene.materials[*lines.material]);
    }
    if (settings.luma) state.currentColor = lumaColor(state.currentColor);
    return state;
}

namespace {

// PointSet indices 0, 1, 2, ..., n - 1, grown (allocating) only for a larger set than before.
std::span<const std::uint32_t> pointIndices(DrawScratch& scratch, std::size_t n) {
    std::vector<std::uint32_t>& allPoints = scratch.pointIndices;
    if (allPoints.size() < n) {
        const std::size_t from = allPoints.size();
        allPoints.resize(n);
        for (std::size_t i = from; i < allPoints.size(); ++i)
            allPoints[i] = static_cast<std::uint32_t>(i);
    }
    return std::span(allPoints).first(n);
}

// Scene::lines[set], which is `lines`.
void drawOneLines(Renderer& renderer, Framebuffer& fb, const SceneLines& lines, std::size_t set,
                  const PipelineState& state, const DrawSettings& settings, DrawScratch& scratch) {
    VertexArrays arrays;
    arrays.positions = lines.positions;
    if (!settings.overrideFileMaterials)
        arrays.colors = settings.luma ? settings.luma->lineColors[set] : lines.colors;
    if (lines.points)
        renderer.drawPoints(fb, state, arrays, pointIndices(scratch, lines.positions.size()));
    else if (!lines.indices.empty())
        renderer.drawLines(fb, state, arrays, lines.indices);
}

// The opaque lines now; the transparent ones (linesAlpha < 1, no colour array) join the
// transparent pass.
void drawSceneLines(Renderer& renderer, Framebuffer& fb, const Scene& scene,
                    const PipelineState& base, const DrawSettings& settings, DrawScratch& scratch) {
    for (std::size_t i = 0; i < scene.lines.size(); ++i) {
        const SceneLines& lines = scene.lines[i];
        if (lines.positions.empty()) continue;
        const PipelineState state = linesPipelineState(base, scene, lines, settings);
        const bool colored = !settings.overrideFileMaterials && !lines.colors.empty();
        if (!colored && linesAlpha(scene, lines, settings) < 1.0f) {
            scratch.transparent.push_back(
                {eyeDepthOfCentre(state.modelview, lines.positions), true, std::uint32_t(i)});
            continue;
        }
        drawOneLines(renderer, fb, lines, i, state, settings, scratch);
    }
}

} // namespace

SceneLighting lightingSummary(const Scene& scene) {
    PipelineState probe;
    SceneLighting all = applySceneLights(probe, scene, glm::mat4(1.0f));
    bool anyLit = all.fileLights > 0;
    for (const Shape& shape : scene.shapes) {
        if (shape.scopedLights.empty()) continue;
        SceneLighting l = applySceneLights(probe, scene, glm::mat4(1.0f), &shape);
        anyLit |= l.fileLights > 0;
        if (l.dropped > 0) ++all.shapesDropping;
        if (l.dropped > all.dropped) {
            all.dropped = l.dropped;
            all.fileLights = l.fileLights;
        }
    }
    if (all.dropped > 0 && all.shapesDropping == 0) all.shapesDropping = int(scene.shapes.size());
    all.dark = !all.headlight && !anyLit;
    return all;
}

void applySceneFog(PipelineState& state, const Scene& scene) {
    if (!scene.fog || !(scene.fog->visibilityRange > 0.0f)) return;
    const SceneFog& f = *scene.fog;
    state.fog.enabled = true;
    state.fog.color = glm::vec4(f.color, 1.0f);
    if (f.exponential) {
        state.fog.mode = FogMode::Exp;
        state.fog.density = 2.0f / f.visibilityRange;
    } else {
        state.fog.mode = FogMode::Linear;
        state.fog.start = 0.0f;
        state.fog.end = f.visibilityRange;
    }
}

SceneViewer sceneViewer(const Camera& camera) {
    SceneViewer v;
    v.position = camera.position;
    glm::vec3 forward = camera.focalPoint - camera.position;
    if (glm::length(forward) > 0) v.viewDirection = glm::normalize(forward);
    glm::vec3 up = camera.viewUp - v.viewDirection * glm::dot(camera.viewUp, v.viewDirection);
    if (glm::length(up) > 0) v.up = glm::normalize(up);
    return v;
}

bool shapeDraw(const Scene& scene, std::size_t i, const PipelineState& base,
               const DrawSettings& settings, std::span<const ShapeView> views, PipelineState& state,
               VertexArrays& arrays, std::span<const std::uint32_t>& indices) {
    const Shape& shape = scene.shapes[i];
    if (!views.empty() && (i >= views.size() || !views[i].drawn)) return false;
    if (views.empty() && !drawnWithoutViewer(scene, shape)) return false;
    state = shapePipelineState(base, scene, shape, settings);
    if (!views.empty()) state.modelview = base.modelview * views[i].transform;
    const Mesh& mesh = scene.meshes[shape.mesh];
    if (mesh.indices.empty()) return false;
    arrays = VertexArrays{};
    arrays.positions = mesh.positions;
    arrays.normals = mesh.normals;
    arrays.colors = settings.luma ? settings.luma->meshColors[shape.mesh] : mesh.colors;
    indices = mesh.indices;
    bool colorsReplaced = false;
    const SceneTextures* textures =
        settings.luma && settings.textures ? &settings.luma->textures : settings.textures;
    if (settings.modelTexture) {
        applyModelTexture(*settings.modelTexture, scene, i, state, arrays, indices);
        if (settings.luma)
            applyLumaModelTexture(settings.luma->modelTexture, *settings.modelTexture, i, state,
                                  arrays);
    } else if (textures && applyShapeTexture(state, scene, shape, *textures,
                                             settings.overrideFileMaterials, colorsReplaced)) {
        arrays.texCoords = mesh.texcoords;
        if (colorsReplaced) arrays.colors = {};
    }
    return true;
}

void drawScene(Renderer& renderer, Framebuffer& fb, const Scene& scene, const PipelineState& base,
               const DrawSettings& settings, DrawScratch& scratch,
               std::span<const ShapeView> views) {
    PipelineState state;
    VertexArrays arrays;
    std::span<const std::uint32_t> indices;
    std::vector<TransparentDraw>& transparent = scratch.transparent;
    transparent.clear();
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        if (!shapeDraw(scene, i, base, settings, views, state, arrays, indices)) continue;
        if (isTransparent(state)) {
            transparent.push_back(
                {eyeDepthOfCentre(state.modelview, arrays.positions), false, std::uint32_t(i)});
            continue;
        }
        drawShapeInMode(renderer, fb, scene, i, state, arrays, indices, settings.display);
    }
    drawDisplayEdges(renderer, fb, scene, base, settings, views);
    drawSceneLines(renderer, fb, scene, base, settings, scratch);
    if (transparent.empty()) return;

    sortBackToFront(transparent);
    for (const TransparentDraw& draw : transparent) {
        if (draw.lines) {
            const SceneLines& lines = scene.lines[draw.index];
            PipelineState linesState = linesPipelineState(base, scene, lines, settings);
            linesState.currentColor.a = linesAlpha(scene, lines, settings);
            drawOneLines(renderer, fb, lines, draw.index, transparentPassState(linesState),
                         settings, scratch);
        } else {
            shapeDraw(scene, draw.index, base, settings, views, state, arrays, indices);
            PipelineState blended = transparentPassState(state);
            drawShapeInMode(renderer, fb, scene, draw.index, blended, arrays, indices,
                            settings.display);
        }
    }
}

void renderScene(Renderer& renderer, Framebuffer& fb, const Scene& scene, const Camera& camera,
                 const DrawSettings& settings, DrawScratch& scratch, const CellRect* cell) {
    PipelineState base = cell ? viewerPipelineState(camera, cell->width, cell->height, settings)
                              : viewerPipelineState(camera, fb.width, fb.height, settings);
    if (cell) {
        base.viewport.x = cell->x;
        base.viewport.y = cell->y;
        base.scissor = Scissor{true, cell->x, cell->y, cell->width, cell->height};
    }
    applySceneLights(base, scene, base.modelview);
    applySceneFog(base, scene);
    if (settings.fog) base.fog = *settings.fog;
    if (settings.luma) base.fog.color = lumaColor(base.fog.color); // an anaglyph's grey
    if (settings.clearBits != 0) {
        // The clear is never colour-masked (a stereo frame masks only its draws); in a cell,
        // only the cell is cleared.
        PipelineState clearState = base;
        clearState.colorMask = ColorMask{};
        if (cell)
            renderer.clear(fb, settings.clearBits, ClearValues{settings.background, 1.0f},
                           clearState);
        else
            renderer.clear(fb, settings.clearBits, settings.background, 1.0f);
    }
    FloorGridDraw grid = settings.grid;
    if (settings.luma) grid.color = glm::vec3(rec601Luma(grid.color)); // an anaglyph's grey
    drawFloorGrid(renderer, fb, base, grid); // before the cut: the grid is never cut
    applyCutPlanes(base, settings.cut);
    if (scene.viewNodes.empty()) { // nothing depends on the viewer: no per-frame allocation
        drawScene(renderer, fb, scene, base, settings, scratch);
        drawCutCaps(renderer, fb, scene, base, settings);
    } else {
        const std::vector<ShapeView> views = resolveView(scene, sceneViewer(camera));
        drawScene(renderer, fb, scene, base, settings, scratch, views);
        drawCutCaps(renderer, fb, scene, base, settings, views);
    }
    renderer.finish();
}

} // namespace facet
