// tests/support/ui_frame.h: one fixed Dear ImGui frame (a viewer's menu bar and a settings
// panel), for the tests of frontends/viewer/ui_draw.h: the golden picture and the comparison
// with ImGui's own OpenGL 2 back end on Mesa.
//
// - A UiTestFrame owns its ImGui context (current while it lives; one at a time) and the font
//   texture; build() runs three frames of the same widgets (so that auto-sized windows have
//   settled) at width x height with no input, and returns the last frame's draw data, which
//   stays valid until the next build() or the frame's destruction.
// - drawUiFrame() is the Facet side every such test draws with.
// - The frame is a pure function of the ImGui version and the size: no clock, no ini file.
#pragma once

#include "frontends/viewer/ui_draw.h"

struct ImGuiContext;

namespace facet::test {

class UiTestFrame {
public:
    UiTestFrame();
    ~UiTestFrame();
    UiTestFrame(const UiTestFrame&) = delete;
    UiTestFrame& operator=(const UiTestFrame&) = delete;

    ImDrawData& build(int width, int height);
    const UiFontTexture& font() const { return font_; }

private:
    ImGuiContext* context_ = nullptr;
    UiFontTexture font_;
};

// The frame drawn by frontends/viewer/ui_draw.h on a Renderer of `threads` threads, over a
// framebuffer of DisplaySize cleared to `background`.
Framebuffer drawUiFrame(const ImDrawData& data, int threads, glm::vec4 background);

} // namespace facet::test
