#include "tests/support/ui_frame.h"

#include <cfloat>
#include <imgui.h>

namespace facet::test {

UiTestFrame::UiTestFrame() {
    context_ = ImGui::CreateContext();
    ImGui::SetCurrentContext(context_);
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    uiFontTexture(*io.Fonts, font_);
}

UiTestFrame::~UiTestFrame() {
    ImGui::DestroyContext(context_);
}

ImDrawData& UiTestFrame::build(int width, int height) {
    ImGui::SetCurrentContext(context_);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width), static_cast<float>(height));
    io.DeltaTime = 1.0f / 60.0f;
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    int mode = 3;
    bool fog = true, grid = false, capped = true;
    float separation = 0.05f;
    float edge[3] = {0.1f, 0.2f, 0.9f};
    for (int frame = 0; frame < 3; ++frame) {
        ImGui::NewFrame();
        if (ImGui::BeginMainMenuBar()) {
            for (const char* menu : {"File", "View", "Display", "Cut", "Stereo", "Help"})
                if (ImGui::BeginMenu(menu)) ImGui::EndMenu();
            ImGui::EndMainMenuBar();
        }
        ImGui::SetNextWindowPos(ImVec2(12, 30));
        ImGui::SetNextWindowSize(ImVec2(230, 250));
        ImGui::Begin("Display");
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "bracket.stl  120 x 50 x 40 mm");
        ImGui::Separator();
        const char* modes[] = {"solid", "wireframe", "points", "solid+edges", "solid+wireframe"};
        for (int i = 0; i < 5; ++i) ImGui::RadioButton(modes[i], &mode, i);
        ImGui::Checkbox("fog", &fog);
        ImGui::SameLine();
        ImGui::Checkbox("grid", &grid);
        ImGui::SameLine();
        ImGui::Checkbox("caps", &capped);
        ImGui::SliderFloat("eye sep.", &separation, 0.0f, 0.2f, "%.3f");
        ImGui::ColorEdit3("edges", edge);
        ImGui::ProgressBar(0.62f, ImVec2(-1, 0), "loading 62%");
        ImGui::Button("Reset view");
        ImGui::End();
        ImGui::Render();
    }
    return *ImGui::GetDrawData();
}

Framebuffer drawUiFrame(const ImDrawData& data, int threads, glm::vec4 background) {
    Renderer renderer(threads);
    Framebuffer fb;
    fb.resize(static_cast<int>(data.DisplaySize.x), static_cast<int>(data.DisplaySize.y));
    renderer.clear(fb, kClearColor | kClearDepth, background);
    UiDrawBuffers buffers;
    drawUi(renderer, fb, data, buffers);
    renderer.finish();
    return fb;
}

} // namespace facet::test
