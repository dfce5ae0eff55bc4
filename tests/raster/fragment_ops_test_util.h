// tests/raster/fragment_ops_test_util.h: the random scenes of the scissor, stencil and blending
// tests (tests/raster/test_scissor.cpp, test_stencil.cpp, test_blending.cpp): triangles of every
// size (micro, small, large), textured triangles, lines and points, drawn in window units in two
// passes (the second with GL_LEQUAL, flat shading, wide lines and big points), so every
// rasteriser path writes fragments. The caller's function sets the per-fragment state of each
// pass; the result is the whole framebuffer (colour, depth and stencil).
#pragma once

#include "raster/texture.h"
#include "raster_test_util.h"

#include <functional>
#include <random>
#include <vector>

namespace facet::test {

// Not multiples of the tile size or the stamp: the last tile column is 5 pixels wide (the
// stamp walk of narrow clips) and stamps hang over the right and top edges (the per-pixel path).
constexpr int kOpsWidth = 133, kOpsHeight = 71;

enum class OpsScene { Triangles, TexturedTriangles, FoggedTriangles, Lines, Points, PolygonLines };

struct OpsGeometry {
    std::vector<glm::vec3> positions;
    std::vector<glm::u8vec4> colors;
    std::vector<glm::vec2> texCoords;
    std::vector<std::uint32_t> indices;
};

// `count` primitives of `perPrimitive` vertices; each vertex with its own colour (alpha too)
// and depth, so depth tests fail for some fragments and pass for others.
inline OpsGeometry opsGeometry(int perPrimitive, int count) {
    std::mt19937 rng(4321);
    std::uniform_real_distribution<float> x(-10, kOpsWidth + 10), y(-10, kOpsHeight + 10);
    std::uniform_real_distribution<float> z(-0.9f, 0.9f), unit(0, 1);
    std::uniform_int_distribution<int> byte(0, 255);
    const float sizes[] = {1.5f, 6, 20, 90};
    OpsGeometry g;
    for (int i = 0; i < count; ++i) {
        const glm::vec2 centre{x(rng), y(rng)};
        const float size = sizes[i % 4];
        for (int k = 0; k < perPrimitive; ++k) {
            g.indices.push_back(std::uint32_t(g.positions.size()));
            g.positions.push_back(
                {centre + size * glm::vec2(unit(rng) - 0.5f, unit(rng) - 0.5f), z(rng)});
            g.colors.push_back({std::uint8_t(byte(rng)), std::uint8_t(byte(rng)),
                                std::uint8_t(byte(rng)), std::uint8_t(byte(rng))});
            g.texCoords.push_back({unit(rng) * 2, unit(rng) * 2});
        }
    }
    return g;
}

struct OpsFrame {
    ColorBuffer color;
    DepthBuffer depth;
    std::vector<std::uint8_t> stencil; // empty when the frame never allocated one
};

// Sets the state of pass 0 or 1 (the scene has set the rest).
using OpsStateFunction = std::function<void(PipelineState&, int pass)>;
// Runs before the draws, after the framebuffer was cleared to kOpsOldColor and depth 1.
using OpsPrepareFunction = std::function<void(Renderer&, Framebuffer&)>;

inline const glm::vec4 kOpsOldColor{0.1f, 0.45f, 0.7f, 0.3f};

inline OpsFrame drawOpsScene(OpsScene scene, int threads, const OpsStateFunction& setState,
                             const OpsPrepareFunction& prepare = {}, int count = 400) {
    Renderer r(threads);
    Framebuffer fb;
    fb.resize(kOpsWidth, kOpsHeight);
    r.clear(fb, kClearColor | kClearDepth, kOpsOldColor);
    if (prepare) prepare(r, fb);
    PipelineState s = windowState(kOpsWidth, kOpsHeight);
    s.depthTest = true;
    static const Texture texture =
        makeTexture(2, 2, TextureFormat::Rgba,
                    std::vector<std::uint8_t>{255, 40, 0, 200, 10, 250, 90, 255, 0, 60, 255, 128,
                                              200, 200, 200, 30});
    const int per = scene == OpsScene::Lines ? 2 : scene == OpsScene::Points ? 1 : 3;
    const OpsGeometry g = opsGeometry(per, count);
    VertexArrays arrays{g.positions, {}, g.colors};
    arrays.texCoords = g.texCoords;
    for (int pass = 0; pass < 2; ++pass) {
        PipelineState t = s;
        if (pass == 1) {
            t.depthFunc = CompareFunc::LessEqual;
            t.shadeModel = ShadeModel::Flat;
            t.lineWidth = 3;
            t.pointSize = 4;
        }
        if (scene == OpsScene::TexturedTriangles) {
            t.texture.enabled = true;
            t.texture.texture = &texture;
            t.texture.sampler.minFilter = TextureFilter::Nearest;
            t.texture.sampler.magFilter = TextureFilter::Nearest;
        }
        if (scene == OpsScene::FoggedTriangles) {
            t.fog.enabled = true;
            t.fog.color = {0.9f, 0.1f, 0.5f, 0.7f};
        }
        if (scene == OpsScene::PolygonLines) {
            t.polygonModeFront = t.polygonModeBack =
                pass == 0 ? PolygonMode::Line : PolygonMode::Point;
        }
        setState(t, pass);
        switch (scene) {
        case OpsScene::Lines:
            r.drawLines(fb, t, arrays, g.indices);
            break;
        case OpsScene::Points:
            r.drawPoints(fb, t, arrays, g.indices);
            break;
        default:
            r.drawTriangles(fb, t, arrays, g.indices);
            break;
        }
    }
    r.finish();
    return {fb.color, fb.depth, {}};
}

inline const char* opsSceneName(OpsScene s) {
    switch (s) {
    case OpsScene::Triangles:
        return "Triangles";
    case OpsScene::TexturedTriangles:
        return "TexturedTriangles";
    case OpsScene::FoggedTriangles:
        return "FoggedTriangles";
    case OpsScene::Lines:
        return "Lines";
    case OpsScene::Points:
        return "Points";
    case OpsScene::PolygonLines:
        return "PolygonLines";
    }
    return "?";
}

} // namespace facet::test
