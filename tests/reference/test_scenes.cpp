#include "tests/reference/test_scenes.h"

#include "frontends/viewer/materials.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <set>
#include <stdexcept>

namespace facet::test {

namespace {

// Stacks (latitude bands) and slices (longitude columns) of a UV sphere. With s stacks and
// n slices the two pole bands have n triangles each and the others 2n: 2n(s - 1) in all.
struct SphereGrid {
    int stacks;
    int slices;
};

SphereGrid sphereGridFor(int triangles) {
    triangles = std::max(triangles, 16);
    // Slices about twice the stacks keeps the quads near square at the equator.
    const int stacks = std::max(3, static_cast<int>(std::lround(std::sqrt(triangles / 4.0))));
    const int slices = std::max(4, static_cast<int>(std::lround(triangles / (2.0 * (stacks - 1)))));
    return {stacks, slices};
}

std::uint8_t unorm8(float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

void appendQuad(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
}

} // namespace

Mesh makeSphere(int triangles, float radius, glm::vec3 center) {
    const SphereGrid grid = sphereGridFor(triangles);
    const int rowLength = grid.slices + 1;
    Mesh mesh;
    const std::size_t vertexCount = static_cast<std::size_t>(grid.stacks + 1) * rowLength;
    mesh.positions.reserve(vertexCount);
    mesh.normals.reserve(vertexCount);
    const double pi = std::numbers::pi;
    for (int i = 0; i <= grid.stacks; ++i) {
        // theta runs from the north pole (+y) to the south pole; the poles are exact.
        const double theta = pi * i / grid.stacks;
        const double sinTheta = (i == 0 || i == grid.stacks) ? 0.0 : std::sin(theta);
        const double cosTheta = (i == 0) ? 1.0 : (i == grid.stacks ? -1.0 : std::cos(theta));
        for (int j = 0; j <= grid.slices; ++j) {
            // The seam column j = slices repeats j = 0 exactly.
            const double phi = 2.0 * pi * (j == grid.slices ? 0 : j) / grid.slices;
            const glm::dvec3 n(sinTheta * std::sin(phi), cosTheta, sinTheta * std::cos(phi));
            const glm::vec3 unit(glm::normalize(n));
            mesh.normals.push_back(unit);
            mesh.positions.push_back(center + radius * unit);
            mesh.texCoords.push_back(
                {static_cast<float>(j) / static_cast<float>(grid.slices),
                 1.0f - static_cast<float>(i) / static_cast<float>(grid.stacks)});
        }
    }
    mesh.indices.reserve(static_cast<std::size_t>(2) * grid.slices * (grid.stacks - 1) * 3);
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * rowLength + j); };
    for (int i = 0; i < grid.stacks; ++i)
        for (int j = 0; j < grid.slices; ++j) {
            // Seen from outside, (i, j) is top-left and (i + 1, j) bottom-left, so (a, b, c) and
            // (a, c, d) are counter-clockwise. At a pole one of the two collapses: skip it.
            const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1),
                                d = at(i, j + 1);
            if (i != grid.stacks - 1) mesh.indices.insert(mesh.indices.end(), {a, b, c});
            if (i != 0) mesh.indices.insert(mesh.indices.end(), {a, c, d});
        }
    return mesh;
}

Mesh makeColoredSphere(int triangles, float radius, glm::vec3 center) {
    Mesh mesh = makeSphere(triangles, radius, center);
    mesh.colors.reserve(mesh.normals.size());
    for (const glm::vec3& n : mesh.normals)
        mesh.colors.push_back(
            {unorm8(0.5f + 0.5f * n.x), unorm8(0.5f + 0.5f * n.y), unorm8(0.5f + 0.5f * n.z), 255});
    return mesh;
}

Mesh makeBox(glm::vec3 lo, glm::vec3 hi) {
    Mesh mesh;
    // Each face: normal, then its four corners counter-clockwise seen from outside.
    struct Face {
        glm::vec3 normal;
        glm::vec3 corners[4];
    };
    const Face faces[6] = {
        {{1, 0, 0},
         {{hi.x, lo.y, hi.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}}},
        {{-1, 0, 0},
         {{lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}}},
        {{0, 1, 0},
         {{lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}}},
        {{0, -1, 0},
         {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}}},
        {{0, 0, 1},
         {{lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}}},
        {{0, 0, -1},
         {{hi.x, lo.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}}},
    };
    for (const Face& face : faces) {
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        for (const glm::vec3& corner : face.corners) {
            mesh.positions.push_back(corner);
            mesh.normals.push_back(face.normal);
        }
        appendQuad(mesh, base, base + 1, base + 2, base + 3);
    }
    return mesh;
}

Mesh makeGrid(int cells, float halfSize) {
    Mesh mesh;
    const int rowLength = cells + 1;
    for (int i = 0; i <= cells; ++i)
        for (int j = 0; j <= cells; ++j) {
            const float x = -halfSize + 2.0f * halfSize * j / cells;
            const float y = -halfSize + 2.0f * halfSize * i / cells;
            mesh.positions.push_back({x, y, 0.0f});
            mesh.normals.push_back({0.0f, 0.0f, 1.0f});
            mesh.texCoords.push_back({static_cast<float>(j) / static_cast<float>(cells),
                                      static_cast<float>(i) / static_cast<float>(cells)});
        }
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * rowLength + j); };
    for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j)
            appendQuad(mesh, at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j));
    return mesh;
}

Mesh makeScreenQuads(int layers) {
    Mesh mesh;
    const float extent = 1.02f;
    for (int layer = 0; layer < layers; ++layer) {
        const float z = layers == 1 ? 0.0f : 0.9f - 1.8f * static_cast<float>(layer) / (layers - 1);
        const auto base = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back({-extent, -extent, z});
        mesh.positions.push_back({extent, -extent, z});
        mesh.positions.push_back({extent, extent, z});
        mesh.positions.push_back({-extent, extent, z});
        // Two colours a quad, varying with the layer, so the interpolators do real work.
        const auto shade = static_cast<std::uint8_t>(40 + (layer * 23) % 200);
        const glm::u8vec4 warm{shade, 80, static_cast<std::uint8_t>(255 - shade), 255};
        const glm::u8vec4 cool{static_cast<std::uint8_t>(255 - shade), shade, 160, 255};
        mesh.colors.insert(mesh.colors.end(), {warm, cool, warm, cool});
        appendQuad(mesh, base, base + 1, base + 2, base + 3);
    }
    return mesh;
}

Texture makeCheckerTexture(int width, int height, int cells, TextureFormat format) {
    std::vector<std::uint8_t> bytes;
    const int n = componentCount(format);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const bool dark = ((x * cells / width) + (y * cells / height)) % 2 == 0;
            const float fx = static_cast<float>(x) / static_cast<float>(width);
            const float fy = static_cast<float>(y) / static_cast<float>(height);
            const std::uint8_t r = unorm8(dark ? 0.15f + 0.3f * fx : 0.95f);
            const std::uint8_t g = unorm8(dark ? 0.2f : 0.6f + 0.4f * fy);
            const std::uint8_t b = unorm8(dark ? 0.6f * fy : 0.3f + 0.5f * fx);
            const std::uint8_t a = unorm8(dark ? 0.5f : 1.0f);
            const std::uint8_t pixel[4][4] = {{g}, {g, a}, {r, g, b}, {r, g, b, a}};
            bytes.insert(bytes.end(), pixel[n - 1], pixel[n - 1] + n);
        }
    return makeTexture(width, height, format, bytes);
}

std::uint64_t ReferenceScene::triangleCount() const {
    std::uint64_t total = 0;
    for (const ReferenceDraw& draw : draws)
        if (draw.primitive == ReferencePrimitive::Triangles) total += draw.indices.size() / 3;
    return total;
}

ReferenceDraw drawOf(const Mesh& mesh, const PipelineState& state) {
    return {state, mesh.arrays(), mesh.indices};
}

std::vector<std::uint32_t> edgeIndices(const Mesh& mesh) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    std::vector<std::uint32_t> out;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = mesh.indices[t + k], b = mesh.indices[t + (k + 1) % 3];
            if (seen.insert({std::min(a, b), std::max(a, b)}).second) out.insert(out.end(), {a, b});
        }
    return out;
}

Mesh makeLineGrid(int cells, float halfSize) {
    Mesh mesh = makeGrid(cells, halfSize);
    mesh.indices.clear();
    const int rowLength = cells + 1;
    for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
        const glm::vec2 st = mesh.texCoords[k];
        mesh.colors.push_back({static_cast<std::uint8_t>(80 + 175 * st.x),
                               static_cast<std::uint8_t>(230 - 150 * st.y), 90, 255});
    }
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i * rowLength + j); };
    for (int i = 0; i <= cells; ++i)
        for (int j = 0; j < cells; ++j) {
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i, j + 1)}); // along x
            mesh.indices.insert(mesh.indices.end(), {at(j, i), at(j + 1, i)}); // along y
        }
    return mesh;
}

std::vector<std::uint32_t> vertexIndices(const Mesh& mesh) {
    std::vector<std::uint32_t> out(mesh.positions.size());
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = static_cast<std::uint32_t>(k);
    return out;
}

PipelineState makeLookAtState(int width, int height, glm::vec3 eye, glm::vec3 target, glm::vec3 up,
                              float fovyDegrees, float zNear, float zFar) {
    PipelineState state;
    state.viewport = {0, 0, width, height, 0.0f, 1.0f};
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    state.projection = glm::perspective(glm::radians(fovyDegrees), aspect, zNear, zFar);
    state.modelview = glm::lookAt(eye, target, up);
    state.lighting = true;
    state.normalize = true;
    state.lights[0] = defaultLight(0);
    state.lights[0].enabled = true; // eye-space (0, 0, 1, 0): the headlight
    state.frontMaterial = materialPreset("brass");
    state.backMaterial = state.frontMaterial;
    state.depthTest = true;
    state.depthFunc = CompareFunc::Less;
    state.shadeModel = ShadeModel::Smooth;
    state.cull = CullMode::None;
    return state;
}

PipelineState makeStandardState(int width, int height, glm::vec3 center, float radius) {
    const float fovy = 30.0f;
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    // The narrower of the two fields of view decides the distance at which the sphere fits.
    const float halfVertical = glm::radians(fovy) / 2.0f;
    const float halfHorizontal = std::atan(std::tan(halfVertical) * aspect);
    const float halfAngle = std::min(halfVertical, halfHorizontal);
    const float distance = 1.1f * radius / std::sin(halfAngle);
    return makeLookAtState(width, height, center + glm::vec3(0.0f, 0.0f, distance), center,
                           {0.0f, 1.0f, 0.0f}, fovy, distance - 1.5f * radius,
                           distance + 1.5f * radius);
}

Material materialPreset(const std::string& name) {
    for (const MaterialPreset& preset : materialPresets())
        if (name == preset.name) return toMaterial(preset);
    throw std::invalid_argument("unknown material preset: " + name);
}

void renderWithFacet(Renderer& renderer, Framebuffer& fb, const ReferenceScene& scene) {
    if (fb.width != scene.width || fb.height != scene.height) fb.resize(scene.width, scene.height);
    // The stencil plane only for scenes that use it (Mesa clears its own always).
    unsigned bits = kClearColor | kClearDepth;
    for (const ReferenceDraw& draw : scene.draws)
        if (draw.state.stencil.enabled || (draw.clearBefore & kClearStencil)) bits |= kClearStencil;
    const ClearValues values{scene.clearColor, scene.clearDepth, scene.clearStencil};
    renderer.clear(fb, bits, values, PipelineState{});
    for (const ReferenceDraw& draw : scene.draws) {
        if (draw.clearBefore != 0) renderer.clear(fb, draw.clearBefore, values, draw.state);
        switch (draw.primitive) {
        case ReferencePrimitive::Triangles:
            renderer.drawTriangles(fb, draw.state, draw.vertices, draw.indices);
            break;
        case ReferencePrimitive::Lines:
            renderer.drawLines(fb, draw.state, draw.vertices, draw.indices);
            break;
        case ReferencePrimitive::Points:
            renderer.drawPoints(fb, draw.state, draw.vertices, draw.indices);
            break;
        }
    }
    renderer.finish();
}

} // namespace facet::test
