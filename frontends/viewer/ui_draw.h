// frontends/viewer/ui_draw.h: Dear ImGui's user interface drawn by Facet's own rasteriser, so
// that a window's menus and panels need no GL either.
//
// Contract
// - uiFontTexture() builds the ImFontAtlas as RGBA32 and makes it a facet::Texture (row 0 = the
//   atlas's top row = t 0, so ImGui's (u, v) are GL's (s, t) unchanged), sampled LINEAR for
//   minification and magnification with wrap REPEAT, as Dear ImGui's own OpenGL 2 back end
//   (imgui_impl_opengl2.cpp) uploads it. It stores the Texture's address as the atlas's
//   TexID: the UiFontTexture must outlive every frame drawn with it and must not move.
// - drawUi() issues the ImDrawData as that back end does with GL 1.x: viewport the whole
//   framebuffer, glOrtho(L, R, B, T, -1, 1) over DisplayPos / DisplaySize (y down, as ImGui),
//   blending SRC_ALPHA / ONE_MINUS_SRC_ALPHA (4.1.8), no culling, no depth or stencil test, no
//   lighting, smooth shading, texturing with MODULATE (3.8.13) of the vertex colour, and per
//   draw command the scissor box (4.1.2) x = (int) clip_min.x, y = (int) (fb_height -
//   clip_max.y), width and height (int) of the clip rectangle's size; commands with an empty
//   clip rectangle or no elements are skipped, user callbacks are called. Each command's
//   vertex stage runs over only the range of vertices its indices use. Every ImTextureID must
//   be the address of a facet::Texture (null: untextured) that lives until Renderer::finish().
//   The picture lands in `fb` at finish(), over what was drawn before (menus over the model).
// - UiDrawBuffers keeps the converted vertex arrays between frames: a steady UI allocates
//   nothing per frame. Not thread-safe (one Renderer, one thread), like the Renderer.
// - tests/conformance compares the result with Dear ImGui's OpenGL 2 back end running on Mesa.
#pragma once

#include "raster/renderer.h"
#include "raster/texture.h"

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

struct ImDrawData;
struct ImFontAtlas;

namespace facet {

struct UiFontTexture {
    Texture texture;
};

// Builds `atlas` (ImFontAtlas::GetTexDataAsRGBA32) into `font` and sets the atlas's TexID.
void uiFontTexture(ImFontAtlas& atlas, UiFontTexture& font);

struct UiDrawBuffers {
    std::vector<glm::vec3> positions;
    std::vector<glm::u8vec4> colors;
    std::vector<glm::vec2> texCoords;
    std::vector<std::uint32_t> indices;
};

// The sampler of ImGui's textures: LINEAR / LINEAR, REPEAT (the OpenGL 2 back end's).
TextureSampler uiTextureSampler();

void drawUi(Renderer& renderer, Framebuffer& fb, const ImDrawData& data, UiDrawBuffers& buffers);

} // namespace facet
