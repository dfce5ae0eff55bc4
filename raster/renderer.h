// raster/renderer.h: the multithreaded pipeline of triangles, lines and points (OpenGL 2.1 spec,
// chapters 2-4).
//
// Contract
// - drawTriangles(), drawLines() and drawPoints() share one vertex stage (transform, lighting)
//   and one binning: their primitives reach each tile in submission order, interleaved as they
//   were drawn. drawTriangles() runs the vertex stage (transform, per-vertex lighting, clipping,
//   setup) at once, in parallel, and bins the result into 64x64 screen tiles in submission order;
//   it reads the caller's arrays only during the call. clear() is deferred too (each tile clears
//   itself just before its primitives). Pixels reach the Framebuffer at finish(), at the next
//   clear() after a draw, or when a draw targets another Framebuffer; do not resize a
//   Framebuffer between a call and finish().
// - The image is a pure function of the calls: bit-identical for every thread count (tiles
//   have one owner; within a tile primitives run in submission order).
// - Rasterisation (3.5): vertices snapped to 1/256 pixel, pixel centres at +0.5, top-left fill
//   rule in GL window coordinates (y up: a "top" edge is a horizontal edge with the triangle
//   below it, a "left" edge one with the triangle to its right), colours perspective-correct,
//   depth linear in window space.
// - Lines (3.4, raster/line_raster.h) and points (3.3, raster/point_raster.h): lit like
//   triangles but always with the front colour (2.14.1); flat shading takes the colour of the
//   segment's second vertex (2.14.7). Segments are clipped in clip space against near/far, the
//   user planes and the guard band (2.12); points are dropped when their vertex is outside the
//   clip volume. A triangle whose facing selects PolygonMode::Line or ::Point (3.6.4; culling
//   first, facing from the window area of the clipped polygon; zero area counts as clockwise)
//   draws its three edges (a->b, b->c, c->a) or its vertices, with the colour of its facing
//   and, when flat, of its provoking (third) vertex. Only the edges (Line) or vertices (Point)
//   whose starting vertex has its edge flag set are drawn (2.6.2; VertexArrays::edgeFlags), so
//   a quad split in two triangles shows four edges.
// - An incomplete last primitive (indices.size() not a multiple of 3 or 2) is ignored, as
//   glDrawElements does.
// - Texturing and fog (3.8, 3.10): a draw whose PipelineState enables them also computes
//   per-vertex texture and fog coordinates (raster/varyings.h) and rasterises through
//   raster/textured_triangle.h, rasterizeLineVaryings() and rasterizePointVaryings() (lines,
//   points and polygon-mode edges and vertices are textured and fogged like triangles); other
//   draws never touch that path. PipelineState::texture.texture
//   is read at finish() time: keep the Texture alive and unchanged until then.
// - A Renderer is not thread-safe: call it from one thread. It owns its worker threads and
//   keeps its per-frame buffers between frames, so a steady frame loop does not allocate.
#pragma once

#include "raster/framebuffer.h"
#include "raster/state.h"

#include <cstdint>
#include <memory>
#include <span>

namespace facet {

// The arrays of one draw, as glVertexPointer/glNormalPointer/glColorPointer/glEdgeFlagPointer/
// glTexCoordPointer give them. normals, colors, edgeFlags and texCoords are either empty
// (PipelineState::currentNormal/currentColor/currentTexCoord are used; every edge flag is TRUE)
// or exactly as long as positions. edgeFlags (2.6.2): a triangle's edge from its vertex k to
// vertex k + 1 is a boundary edge when the flag of vertex k is non-zero; only polygon modes Line
// and Point read them (3.6.4). texCoords (s, t) are read only when texturing is enabled; they
// become (s, t, 0, 1) before the texture matrix.
struct VertexArrays {
    std::span<const glm::vec3> positions;
    std::span<const glm::vec3> normals;
    std::span<const glm::u8vec4> colors;
    std::span<const glm::vec2> texCoords{}; // {} so three-member initialisers stay valid
    std::span<const std::uint8_t> edgeFlags = {};
};

enum ClearBits : unsigned { kClearColor = 1u, kClearDepth = 2u, kClearStencil = 4u };

// glClearColor, glClearDepth and glClearStencil (4.2.3): what Renderer::clear writes. The colour
// is quantised like a fragment's (packRgba8), the depth clamped to [0, 1], the stencil value
// masked to its 8 bits.
struct ClearValues {
    glm::vec4 color{0, 0, 0, 0};
    float depth = 1.0f;
    int stencil = 0;
};

// Counters of the last frame (since the last finish()), for benchmarks and tests.
struct RenderStats {
    std::uint64_t trianglesSubmitted = 0;
    std::uint64_t trianglesCulled = 0;  // by face culling or zero area
    std::uint64_t trianglesClipped = 0; // went through the polygon clipper
    std::uint64_t trianglesBinned = 0;  // reached the rasteriser (after clipping)
    // Line segments and points, with the edges and vertices of polygons in Line / Point mode.
    std::uint64_t linesSubmitted = 0;
    std::uint64_t linesBinned = 0; // survived clipping and the scissor
    std::uint64_t pointsSubmitted = 0;
    std::uint64_t pointsBinned = 0;
    // Wall time of the three stages, for profiling (the image never depends on them).
    double vertexMilliseconds = 0;
    double binningMilliseconds = 0;
    double rasterMilliseconds = 0;
};

class Renderer {
public:
    // threads = 0: one per hardware thread.
    explicit Renderer(int threads = 0);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    int threadCount() const;

    // glClear (4.2.3) of the whole framebuffer; bits is a mask of ClearBits. Takes effect in
    // order with the draws, by finish() at the latest. The colour is written through colorMask
    // (glColorMask, 4.2.2: masked channels keep their bytes; all masked clears no colour), as
    // GL's Clear does; the mask is an argument, not a PipelineState, because a clear reads no
    // other pipeline state. Depth is cleared whatever the colour mask.
    void clear(Framebuffer& fb, unsigned bits, glm::vec4 color, float depth = 1.0f,
               ColorMask colorMask = {});
    // glClear (4.2.3) as GL does it under the current state: the colour through
    // state.colorMask, the stencil plane (kClearStencil; allocated by the first such clear)
    // through state.stencil.writeMask, and every buffer only inside state.scissor when it is
    // enabled (4.1.2; an empty box clears nothing). No other member of `state` is read. A scissored
    // or masked clear costs its own pass over the tiles it touches; the full clear stays the
    // streaming fill.
    void clear(Framebuffer& fb, unsigned bits, const ClearValues& values,
               const PipelineState& state);

    // glDrawElements(GL_TRIANGLES) with `indices` (3 per triangle) into `vertices`.
    // Throws std::out_of_range if an index is not below positions.size().
    void drawTriangles(Framebuffer& fb, const PipelineState& state, const VertexArrays& vertices,
                       std::span<const std::uint32_t> indices);

    // glDrawElements(GL_LINES) with `indices` (2 per segment), width state.lineWidth.
    // Throws like drawTriangles.
    void drawLines(Framebuffer& fb, const PipelineState& state, const VertexArrays& vertices,
                   std::span<const std::uint32_t> indices);

    // glDrawElements(GL_POINTS) with `indices` (1 per point), size state.pointSize.
    // Throws like drawTriangles.
    void drawPoints(Framebuffer& fb, const PipelineState& state, const VertexArrays& vertices,
                    std::span<const std::uint32_t> indices);

    // Rasterises everything queued; afterwards the Framebuffer holds the picture.
    void finish();

    RenderStats lastFrameStats() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

} // namespace facet
