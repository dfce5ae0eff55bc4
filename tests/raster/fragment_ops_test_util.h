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
#include <span>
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

inline const Texture& opsTexture() {
    static const Texture texture =
        makeTexture(2, 2, TextureFormat::Rgba,
                    std::vector<std::uint8_t>{255, 40, 0, 200, 10, 250, 90, 255, 0, 60, 255, 128,
                                              200, 200, 200, 30});
    return texture;
}

inline int opsVerticesPerPrimitive(OpsScene scene) {
    return scene == OpsScene::Lines ? 2 : scene == OpsScene::Points ? 1 : 3;
}

// The scene's state of pass 0 or 1, before the caller's function.
inline PipelineState opsSceneState(OpsScene scene, int pass) {
    PipelineState t = windowState(kOpsWidth, kOpsHeight);
    t.depthTest = true;
    if (pass == 1) {
        t.depthFunc = CompareFunc::LessEqual;
        t.shadeModel = ShadeModel::Flat;
        t.lineWidth = 3;
        t.pointSize = 4;
    }
    if (scene == OpsScene::TexturedTriangles) {
        t.texture.enabled = true;
        t.texture.texture = &opsTexture();
        t.texture.sampler.minFilter = TextureFilter::Nearest;
        t.texture.sampler.magFilter = TextureFilter::Nearest;
    }
    if (scene == OpsScene::FoggedTriangles) {
        t.fog.enabled = true;
        t.fog.color = {0.9f, 0.1f, 0.5f, 0.7f};
    }
    if (scene == OpsScene::PolygonLines)
        t.polygonModeFront = t.polygonModeBack = pass == 0 ? PolygonMode::Line : PolygonMode::Point;
    return t;
}

inline void drawOpsPrimitives(Renderer& r, Framebuffer& fb, OpsScene scene, const PipelineState& t,
                              const VertexArrays& arrays, std::span<const std::uint32_t> indices) {
    switch (scene) {
    case OpsScene::Lines:
        r.drawLines(fb, t, arrays, indices);
        break;
    case OpsScene::Points:
        r.drawPoints(fb, t, arrays, indices);
        break;
    default:
        r.drawTriangles(fb, t, arrays, indices);
        break;
    }
}

inline OpsFrame drawOpsScene(OpsScene scene, int threads, const OpsStateFunction& setState,
                             const OpsPrepareFunction& prepare = {}, int count = 400) {
    Renderer r(threads);
    Framebuffer fb;
    fb.resize(kOpsWidth, kOpsHeight);
    r.clear(fb, kClearColor | kClearDepth, kOpsOldColor);
    if (prepare) prepare(r, fb);
    const OpsGeometry g = opsGeometry(opsVerticesPerPrimitive(scene), count);
    VertexArrays arrays{g.positions, {}, g.colors};
    arrays.texCoords = g.texCoords;
    for (int pass = 0; pass < 2; ++pass) {
        PipelineState t = opsSceneState(scene, pass);
        setState(t, pass);
        drawOpsPrimitives(r, fb, scene, t, arrays, g.indices);
    }
    r.finish();
    return {fb.color, fb.depth, {fb.stencil.begin(), fb.stencil.end()}};
}

// The oracle of the stencil tests: per pixel, how many fragments the scene's two passes make
// (`depthTest` false) or how many of them pass the depth test (true, the depth buffer evolving
// as in the scene), counted with the plain path one fragment-producing element at a time
// (a primitive; for polygon modes one edge or vertex, via edge flags), as the pixels an
// untextured white draw changes from 0.
inline std::vector<int> opsFragmentCounts(OpsScene scene, bool depthTest, int count = 400) {
    Renderer r(1);
    Framebuffer fb;
    fb.resize(kOpsWidth, kOpsHeight);
    r.clear(fb, kClearColor | kClearDepth, {0, 0, 0, 0});
    r.finish();
    const int per = opsVerticesPerPrimitive(scene);
    const OpsGeometry g = opsGeometry(per, count);
    std::vector<std::vector<std::uint8_t>> flags(3, std::vector<std::uint8_t>(g.positions.size()));
    for (std::size_t v = 0; v < g.positions.size(); ++v)
        for (int k = 0; k < 3; ++k) flags[k][v] = v % 3 == std::size_t(k);
    std::vector<int> counts(fb.color.size(), 0);
    for (int pass = 0; pass < 2; ++pass) {
        PipelineState t = opsSceneState(scene, pass);
        t.texture.enabled = false;
        t.fog.enabled = false;
        t.depthTest = depthTest;
        const int parts = scene == OpsScene::PolygonLines ? 3 : 1;
        for (std::size_t i = 0; i + per <= g.indices.size(); i += per)
            for (int part = 0; part < parts; ++part) {
                VertexArrays arrays{g.positions, {}, {}};
                if (parts == 3) arrays.edgeFlags = flags[part];
                r.clear(fb, kClearColor, {0, 0, 0, 0});
                drawOpsPrimitives(r, fb, scene, t, arrays,
                                  std::span<const std::uint32_t>(g.indices).subspan(i, per));
                r.finish();
                for (std::size_t p = 0; p < fb.color.size(); ++p) counts[p] += fb.color[p] != 0;
            }
    }
    return counts;
}

// Every fragment-producing element of the scene (as opsFragmentCounts), in drawing order, drawn
// alone into a framebuffer cleared to colour 0 and stencil 0 with the scene's state (after
// setState) plus stencil ALWAYS / INCR, so that stencil != 0 marks its fragments and the colour
// there is each fragment's (blending must be off in setState's state). visit(fb) sees each.
inline void forEachOpsElement(OpsScene scene, const OpsStateFunction& setState,
                              const std::function<void(const Framebuffer&)>& visit,
                              int count = 400) {
    Renderer r(1);
    Framebuffer fb;
    fb.resize(kOpsWidth, kOpsHeight);
    const int per = opsVerticesPerPrimitive(scene);
    const OpsGeometry g = opsGeometry(per, count);
    std::vector<std::vector<std::uint8_t>> flags(3, std::vector<std::uint8_t>(g.positions.size()));
    for (std::size_t v = 0; v < g.positions.size(); ++v)
        for (int k = 0; k < 3; ++k) flags[k][v] = v % 3 == std::size_t(k);
    for (int pass = 0; pass < 2; ++pass) {
        PipelineState t = opsSceneState(scene, pass);
        setState(t, pass);
        t.stencil = {true,           CompareFunc::Always, 0, 0xff, StencilOp::Keep, StencilOp::Incr,
                     StencilOp::Incr};
        const int parts = scene == OpsScene::PolygonLines ? 3 : 1;
        for (std::size_t i = 0; i + per <= g.indices.size(); i += per)
            for (int part = 0; part < parts; ++part) {
                VertexArrays arrays{g.positions, {}, g.colors};
                arrays.texCoords = g.texCoords;
                if (parts == 3) arrays.edgeFlags = flags[part];
                r.clear(fb, kClearColor | kClearDepth | kClearStencil, ClearValues{{0, 0, 0, 0}},
                        PipelineState{});
                drawOpsPrimitives(r, fb, scene, t, arrays,
                                  std::span<const std::uint32_t>(g.indices).subspan(i, per));
                r.finish();
                visit(fb);
            }
    }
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
