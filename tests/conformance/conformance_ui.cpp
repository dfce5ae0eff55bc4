// The user interface drawn by Facet (frontends/viewer/ui_draw.h) against Dear ImGui's own
// OpenGL 2 back end (imgui_impl_opengl2.cpp from libimgui-dev) running on Mesa: the same
// ImDrawData, the reference's GL calls written by ImGui's authors, not by us. The back end
// uploads its own copy of the font atlas; the draw commands are pointed at it.
#include "frontends/viewer/ui_draw.h"
#include "raster/renderer.h"
#include "tests/reference/osmesa_renderer.h"
#include "tests/support/image_compare.h"
#include "tests/support/ui_frame.h"

#include <backends/imgui_impl_opengl2.h>
#include <cstdio>
#include <gtest/gtest.h>
#include <imgui.h>

namespace facet {
namespace {

constexpr int kWidth = 480, kHeight = 320;
constexpr int kTolerance = 2;
constexpr double kRequiredWithin = 99.5;
const glm::vec4 kBackground(0.2f, 0.3f, 0.4f, 1.0f);

// The percentage of pixels within kTolerance of each other; writes both pictures.
double within(const Framebuffer& facetFb, const Framebuffer& mesaFb, const char* name,
              test::ImageDiff& diff) {
    const Image facetImage = test::toImage(facetFb);
    const Image mesaImage = test::toImage(mesaFb);
    writePng(test::testOutputPath(std::string("conformance_ui_") + name + ".facet.png"),
             facetImage);
    writePng(test::testOutputPath(std::string("conformance_ui_") + name + ".mesa.png"), mesaImage);
    diff = test::compareImages(facetImage, mesaImage, kTolerance);
    const double pixels = double(facetFb.width) * facetFb.height;
    const double percent = 100.0 * (pixels - double(diff.differingPixels)) / pixels;
    if (percent < kRequiredWithin)
        writePng(test::testOutputPath(std::string("conformance_ui_") + name + ".diff.png"),
                 test::diffImage(facetImage, mesaImage, kTolerance));
    return percent;
}

Framebuffer drawWithImGuiOpenGl2(ImDrawData& data, const Texture& facetFont) {
    test::MesaContext mesa; // its own context: the back end leaves its GL state behind
    Framebuffer fb;
    mesa.renderCalls(
        kWidth, kHeight, kBackground,
        [&] {
            ImGui_ImplOpenGL2_Init();
            ImGui_ImplOpenGL2_NewFrame(); // uploads the font atlas, sets its TexID to the GL name
            const ImTextureID glFont = ImGui::GetIO().Fonts->TexID;
            for (int l = 0; l < data.CmdListsCount; ++l)
                for (ImDrawCmd& cmd : data.CmdLists[l]->CmdBuffer)
                    if (cmd.TextureId == static_cast<ImTextureID>(const_cast<Texture*>(&facetFont)))
                        cmd.TextureId = glFont;
            ImGui_ImplOpenGL2_RenderDrawData(&data);
            ImGui_ImplOpenGL2_Shutdown();
        },
        fb);
    return fb;
}

TEST(ConformanceUi, ImGuiFrameMatchesItsOpenGl2BackEndOnMesa) {
    test::UiTestFrame ui;
    ImDrawData& data = ui.build(kWidth, kHeight);
    ASSERT_GT(data.TotalVtxCount, 500) << "the frame should carry text and widgets";
    const Framebuffer facetFb = test::drawUiFrame(data, 2, kBackground);
    const Framebuffer mesaFb = drawWithImGuiOpenGl2(data, ui.font().texture);
    test::ImageDiff diff;
    const double percent = within(facetFb, mesaFb, "panel", diff);
    // The UI must really be there: the background (Mesa's clear, read at the bottom right
    // corner, which the frame leaves empty) covers well under all the pixels.
    const std::uint32_t background = mesaFb.colorAt(kWidth - 1, 0);
    std::size_t drawn = 0;
    for (std::uint32_t p : mesaFb.color) drawn += p != background;
    std::printf("[ ui panel ] %.3f %% of pixels within %d/255 (max difference %d), %.1f %% of "
                "the pixels drawn by the UI, %d vertices\n",
                percent, kTolerance, diff.maxChannelDifference,
                100.0 * double(drawn) / mesaFb.color.size(), data.TotalVtxCount);
    EXPECT_GE(percent, kRequiredWithin) << diff.firstDifferences;
    EXPECT_GT(double(drawn) / mesaFb.color.size(), 0.15);
}

// The negative control: the comparison must see a wrong picture, here the same frame drawn
// without its textures (every glyph a solid box).
TEST(ConformanceUi, ComparisonSeesMissingTextures) {
    test::UiTestFrame ui;
    ImDrawData& data = ui.build(kWidth, kHeight);
    const Framebuffer mesaFb = drawWithImGuiOpenGl2(data, ui.font().texture);
    for (int l = 0; l < data.CmdListsCount; ++l)
        for (ImDrawCmd& cmd : data.CmdLists[l]->CmdBuffer) cmd.TextureId = nullptr;
    const Framebuffer facetFb = test::drawUiFrame(data, 2, kBackground);
    test::ImageDiff diff;
    const double percent = within(facetFb, mesaFb, "control_untextured", diff);
    std::printf("[ ui control ] untextured: %.3f %% within %d/255\n", percent, kTolerance);
    EXPECT_LT(percent, kRequiredWithin);
}

} // namespace
} // namespace facet
