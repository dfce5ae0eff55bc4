// tests/reference/test_scenes.h: deterministic meshes and draw lists shared by the conformance
// tests and the benchmarks, plus the glue that draws such a list with facet::Renderer.
//
// Contract
// - Every generator is a pure function of its arguments (no randomness, no globals), so a test
//   and a benchmark that ask for the same mesh get the same bytes.
// - Meshes are indexed triangle lists, counter-clockwise seen from outside, with unit normals.
// - A ReferenceDraw does not own its arrays: it points at a Mesh (or any arrays) that the caller
//   keeps alive while the draw list is rendered, exactly like facet::VertexArrays.
// - A ReferenceScene is what both renderers get: the facet one (renderWithFacet, here) and the
//   Mesa one (tests/reference/osmesa_renderer.h). Clear, then the draws in order.
#pragma once

#include "raster/framebuffer.h"
#include "raster/renderer.h"
#include "raster/state.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace facet::test {

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;     // empty or one per position, unit length
    std::vector<glm::u8vec4> colors;    // empty or one per position
    std::vector<glm::vec2> texCoords;   // empty or one per position
    std::vector<std::uint32_t> indices; // 3 per triangle

    std::size_t triangleCount() const { return indices.size() / 3; }
    VertexArrays arrays() const { return {positions, normals, colors, texCoords}; }
};

// A UV sphere (poles on the y axis) of radius `radius` centred at `center` with close to
// `triangles` triangles (at least 16; triangleCount() gives the exact figure, within 1 % of the
// request above 10k). Normals are the exact unit radial directions. The seam column and the
// pole rows have their own vertices, so no triangle is degenerate. Texture coordinates: s runs
// 0..1 with longitude (the seam column has s = 1), t from 0 at the south pole to 1 at the north.
Mesh makeSphere(int triangles, float radius = 1.0f, glm::vec3 center = glm::vec3(0.0f));

// The same sphere with per-vertex colours: a smooth hue ramp over longitude and latitude.
Mesh makeColoredSphere(int triangles, float radius = 1.0f, glm::vec3 center = glm::vec3(0.0f));

// An axis-aligned box with flat faces (4 vertices per face, face normals), CCW from outside.
Mesh makeBox(glm::vec3 minCorner, glm::vec3 maxCorner);

// A flat grid of (cells x cells) quads in the z = 0 plane over [-halfSize, halfSize]^2,
// normal +z, CCW seen from +z; texture coordinates (s, t) = (x, y) mapped from [-halfSize,
// halfSize] to [0, 1].
Mesh makeGrid(int cells, float halfSize);

// `layers` quads each covering the whole NDC square [-1.02, 1.02]^2 (a little over the edge so
// the screen is covered whatever the rounding), for identity modelview and projection. Layer 0
// is the farthest (z_ndc = +0.9) and layer layers-1 the nearest, so drawing the indices in
// order is back to front: with GL_LESS each layer overwrites the previous one (depth
// complexity `layers`). Each layer has its own per-vertex colours (two colours per quad).
Mesh makeScreenQuads(int layers);

// What a draw's indices are: glDrawElements(GL_TRIANGLES / GL_LINES / GL_POINTS), i.e.
// Renderer::drawTriangles / drawLines / drawPoints.
enum class ReferencePrimitive { Triangles, Lines, Points };
// A width x height texture of `format`: a checkerboard of `cells` x `cells` squares with a smooth
// colour ramp over it (so nearest, linear and mipmap filtering all show), alpha varying too.
Texture makeCheckerTexture(int width, int height, int cells,
                           TextureFormat format = TextureFormat::Rgba);

// One draw of a scene.
struct ReferenceDraw {
    PipelineState state;
    VertexArrays vertices;
    std::span<const std::uint32_t> indices;
    ReferencePrimitive primitive = ReferencePrimitive::Triangles;
    // ClearBits cleared just before this draw (glClear, 4.2.3), with the scene's clear colour and
    // depth, through this draw's state.colorMask and inside its state.scissor when enabled: e.g.
    // kClearDepth between an anaglyph's eyes.
    unsigned clearBefore = 0;
};

struct ReferenceScene {
    std::string name;
    int width = 0;
    int height = 0;
    glm::vec4 clearColor{0, 0, 0, 1};
    float clearDepth = 1.0f;
    int clearStencil = 0; // the stencil plane is cleared to it first when a draw uses stencil
    std::vector<ReferenceDraw> draws;

    std::uint64_t triangleCount() const; // of the Triangles draws
};

// A draw of `mesh` with `state` (the mesh must outlive the scene).
ReferenceDraw drawOf(const Mesh& mesh, const PipelineState& state);

// The edges of a triangle mesh as a GL_LINES index list (each triangle's three edges, shared
// edges once), for line draws of a mesh's vertices.
std::vector<std::uint32_t> edgeIndices(const Mesh& mesh);

// makeGrid(cells, halfSize)'s vertices (positions, normals, texture coordinates) with a colour
// ramp over them, and as indices the grid's lines (no diagonals) as a GL_LINES list: the floor of
// the fogged and textured line scenes.
Mesh makeLineGrid(int cells, float halfSize);

// Every vertex of `mesh` once, in order, as a GL_POINTS index list.
std::vector<std::uint32_t> vertexIndices(const Mesh& mesh);

// The product's default viewing state for an object inside the sphere (center, radius), at a
// width x height viewport: perspective camera (fovy 30 degrees, gluPerspective/gluLookAt
// conventions through glm::perspective/glm::lookAt) looking at the centre from +z with the
// object fitting the view, light 0 as the default headlight (eye-space (0, 0, 1, 0), white
// diffuse and specular), lighting and GL_NORMALIZE on, the brass preset (GL shininess 27.9),
// depth test GL_LESS, smooth shading, no culling.
PipelineState makeStandardState(int width, int height, glm::vec3 center = glm::vec3(0.0f),
                                float radius = 1.0f);

// The same camera as makeStandardState but from an arbitrary eye position (gluLookAt), with a
// given near and far distance; everything else as makeStandardState.
PipelineState makeLookAtState(int width, int height, glm::vec3 eye, glm::vec3 target, glm::vec3 up,
                              float fovyDegrees, float zNear, float zFar);

// A classic material preset from shared/docs/MATERIALS.tsv (ambient, diffuse, specular, GL
// shininess = preset value * 128): frontends/viewer/materials.h's table, by name ("emerald",
// "red-plastic", ...; not "default"). Throws std::invalid_argument for other names.
Material materialPreset(const std::string& name);

// Clear + every draw + finish with facet::Renderer into fb (resized to the scene).
void renderWithFacet(Renderer& renderer, Framebuffer& fb, const ReferenceScene& scene);

} // namespace facet::test
