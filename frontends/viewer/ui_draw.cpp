#include "frontends/viewer/ui_draw.h"

#include <algorithm>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <imgui.h>

namespace facet {

void uiFontTexture(ImFontAtlas& atlas, UiFontTexture& font) {
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    atlas.GetTexDataAsRGBA32(&pixels, &width, &height);
    const std::size_t bytes = static_cast<std::size_t>(width) * height * 4;
    font.texture = makeTexture(width, height, TextureFormat::Rgba, {pixels, bytes});
    atlas.SetTexID(static_cast<ImTextureID>(&font.texture));
}

TextureSampler uiTextureSampler() {
    TextureSampler s;
    s.minFilter = TextureFilter::Linear;
    s.magFilter = TextureFilter::Linear;
    return s; // wrap stays GL's initial REPEAT, as the back end leaves it
}

namespace {

// The state every command shares (the back end's ImGui_ImplOpenGL2_SetupRenderState).
PipelineState uiState(const ImDrawData& data, int fbWidth, int fbHeight) {
    PipelineState s;
    s.viewport = Viewport{0, 0, fbWidth, fbHeight};
    const float left = data.DisplayPos.x, right = data.DisplayPos.x + data.DisplaySize.x;
    const float top = data.DisplayPos.y, bottom = data.DisplayPos.y + data.DisplaySize.y;
    s.projection = glm::ortho(left, right, bottom, top, -1.0f, 1.0f);
    s.blend.enabled = true;
    s.blend.src = BlendFactor::SrcAlpha;
    s.blend.dst = BlendFactor::OneMinusSrcAlpha;
    s.cull = CullMode::None;
    s.depthTest = false;
    s.lighting = false;
    s.shadeModel = ShadeModel::Smooth;
    s.scissor.enabled = true;
    s.texture.sampler = uiTextureSampler();
    s.texture.envMode = TextureEnvMode::Modulate;
    return s;
}

void convertVertices(const ImDrawList& list, UiDrawBuffers& b) {
    const int n = list.VtxBuffer.Size;
    b.positions.resize(n);
    b.colors.resize(n);
    b.texCoords.resize(n);
    for (int i = 0; i < n; ++i) {
        const ImDrawVert& v = list.VtxBuffer.Data[i];
        b.positions[i] = glm::vec3(v.pos.x, v.pos.y, 0.0f);
        b.texCoords[i] = glm::vec2(v.uv.x, v.uv.y);
        // IM_COL32 packs R in the lowest byte: the bytes are R, G, B, A in memory.
        std::memcpy(&b.colors[i], &v.col, 4);
    }
}

} // namespace

void drawUi(Renderer& renderer, Framebuffer& fb, const ImDrawData& data, UiDrawBuffers& buffers) {
    const float scaleX = data.FramebufferScale.x, scaleY = data.FramebufferScale.y;
    const int fbWidth = static_cast<int>(data.DisplaySize.x * scaleX);
    const int fbHeight = static_cast<int>(data.DisplaySize.y * scaleY);
    if (fbWidth <= 0 || fbHeight <= 0) return;
    PipelineState state = uiState(data, fbWidth, fbHeight);
    for (int l = 0; l < data.CmdListsCount; ++l) {
        const ImDrawList& list = *data.CmdLists[l];
        convertVertices(list, buffers);
        const VertexArrays arrays{buffers.positions, {}, buffers.colors, buffers.texCoords};
        for (int c = 0; c < list.CmdBuffer.Size; ++c) {
            const ImDrawCmd& cmd = list.CmdBuffer.Data[c];
            if (cmd.UserCallback) {
                // ImDrawCallback_ResetRenderState asks for the state above, which every
                // command sets anyway.
                if (cmd.UserCallback != ImDrawCallback_ResetRenderState)
                    cmd.UserCallback(&list, &cmd);
                continue;
            }
            const float minX = (cmd.ClipRect.x - data.DisplayPos.x) * scaleX;
            const float minY = (cmd.ClipRect.y - data.DisplayPos.y) * scaleY;
            const float maxX = (cmd.ClipRect.z - data.DisplayPos.x) * scaleX;
            const float maxY = (cmd.ClipRect.w - data.DisplayPos.y) * scaleY;
            if (maxX <= minX || maxY <= minY || cmd.ElemCount == 0) continue;
            state.scissor.x = static_cast<int>(minX);
            state.scissor.y = static_cast<int>(static_cast<float>(fbHeight) - maxY);
            state.scissor.width = static_cast<int>(maxX - minX);
            state.scissor.height = static_cast<int>(maxY - minY);
            const Texture* texture = static_cast<const Texture*>(cmd.GetTexID());
            state.texture.enabled = texture != nullptr;
            state.texture.texture = texture;
            // Only the vertices this command uses go through the vertex stage: a list's
            // commands (one per clip rectangle or texture) each use a small range of it.
            const ImDrawIdx* source = list.IdxBuffer.Data + cmd.IdxOffset;
            ImDrawIdx first = source[0], last = source[0];
            for (unsigned i = 1; i < cmd.ElemCount; ++i) {
                first = std::min(first, source[i]);
                last = std::max(last, source[i]);
            }
            buffers.indices.resize(cmd.ElemCount);
            for (unsigned i = 0; i < cmd.ElemCount; ++i)
                buffers.indices[i] = static_cast<std::uint32_t>(source[i] - first);
            const std::size_t begin = std::size_t(cmd.VtxOffset) + first;
            const std::size_t count = std::size_t(last - first) + 1;
            const VertexArrays range{arrays.positions.subspan(begin, count),
                                     {},
                                     arrays.colors.subspan(begin, count),
                                     arrays.texCoords.subspan(begin, count)};
            renderer.drawTriangles(fb, state, range, buffers.indices);
        }
    }
}

} // namespace facet
