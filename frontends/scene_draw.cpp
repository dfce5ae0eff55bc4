#include "frontends/scene_draw.h"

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
    state.frontMaterial = settings.material;
    state.backMaterial = settings.material;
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
    state.frontMaterial = material;
    state.backMaterial = material;
    state.colorMaterial = !scene.meshes[shape.mesh].colors.empty();
    state.modelview = base.modelview * shape.transform;
    return state;
}

void drawScene(Renderer& renderer, Framebuffer& fb, const Scene& scene, const PipelineState& base,
               const DrawSettings& settings) {
    for (const Shape& shape : scene.shapes) {
        PipelineState state = shapePipelineState(base, scene, shape, settings);
        const Mesh& mesh = scene.meshes[shape.mesh];
        if (mesh.indices.empty()) continue;
        VertexArrays arrays;
        arrays.positions = mesh.positions;
        arrays.normals = mesh.normals;
        arrays.colors = mesh.colors;
        renderer.drawTriangles(fb, state, arrays, mesh.indices);
    }
}

void renderScene(Renderer& renderer, Framebuffer& fb, const Scene& scene, const Camera& camera,
                 const DrawSettings& settings) {
    PipelineState base = viewerPipelineState(camera, fb.width, fb.height, settings);
    renderer.clear(fb, kClearColor | kClearDepth, settings.background, 1.0f);
    drawScene(renderer, fb, scene, base, settings);
    renderer.finish();
}

} // namespace facet
