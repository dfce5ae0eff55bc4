// frontends/viewer/ui_draw.h: Dear ImGui's draw lists through Facet's rasteriser.
#include "frontends/viewer/ui_draw.h"
#include "raster/renderer.h"
#include "tests/support/image_compare.h"
#include "tests/support/ui_frame.h"

#include <gtest/gtest.h>
#include <imgui.h>

namespace facet {
namespace {

const glm::vec4 kBackground(0.2f, 0.3f, 0.4f, 1.0f);

// tests/golden/ui/ holds the pictures of UI frames: they are no command lines, so they are not
// in the golden-scene list that tests/golden/*.png must match.
TEST(UiDraw, PanelMatchesItsGolden) {
    test::UiTestFrame ui;
    const ImDrawData& data = ui.build(480, 320);
    EXPECT_TRUE(
        test::matchesGolden(test::toImage(test::drawUiFrame(data, 2, kBackground)), "ui/panel"));
}

TEST(UiDraw, SameBytesForOneAndEightThreads) {
    test::UiTestFrame ui;
    const ImDrawData& data = ui.build(480, 320);
    EXPECT_EQ(test::drawUiFrame(data, 1, kBackground).color,
              test::drawUiFrame(data, 8, kBackground).color);
}

TEST(UiDraw, FontAtlasIsTheTextureAndTheSamplerIsTheBackEndsOne) {
    test::UiTestFrame ui;
    const Texture& t = ui.font().texture;
    ASSERT_EQ(t.levels.size(), 1u); // LINEAR minification: no mip chain
    EXPECT_EQ(ImGui::GetIO().Fonts->TexID, static_cast<ImTextureID>(const_cast<Texture*>(&t)));
    EXPECT_EQ(t.levels[0].width, ImGui::GetIO().Fonts->TexWidth);
    EXPECT_EQ(t.levels[0].height, ImGui::GetIO().Fonts->TexHeight);
    const TextureSampler s = uiTextureSampler();
    EXPECT_EQ(s.minFilter, TextureFilter::Linear);
    EXPECT_EQ(s.magFilter, TextureFilter::Linear);
    EXPECT_EQ(s.wrapS, TextureWrap::Repeat);
    // ImGui's white pixel, where solid shapes sample, is opaque white in the texture: (u, v)
    // are (s, t) with row 0 the atlas's top row.
    const ImVec2 uv = ImGui::GetIO().Fonts->TexUvWhitePixel;
    const int x = static_cast<int>(uv.x * t.levels[0].width);
    const int y = static_cast<int>(uv.y * t.levels[0].height);
    EXPECT_EQ(t.levels[0].texels[static_cast<std::size_t>(y) * t.levels[0].width + x],
              glm::u8vec4(255, 255, 255, 255));
}

// One rectangle, half of it outside its command's clip rectangle: the scissor box of the
// command (y flipped to GL's window coordinates) keeps exactly the clipped half; the rest is
// blended with SRC_ALPHA / ONE_MINUS_SRC_ALPHA over the background.
TEST(UiDraw, ClipRectangleIsTheScissorBoxAndColoursBlend) {
    test::UiTestFrame ui;
    ui.build(40, 30); // a frame sets the shared data's white-pixel uv that solid shapes use
    ImDrawList list(ImGui::GetDrawListSharedData());
    list._ResetForNewFrame();
    list.PushClipRect(ImVec2(10, 4), ImVec2(30, 14));
    list.PushTextureID(ImGui::GetIO().Fonts->TexID);
    list.AddRectFilled(ImVec2(0, 0), ImVec2(40, 30), IM_COL32(255, 0, 0, 255));
    list.AddRectFilled(ImVec2(0, 0), ImVec2(40, 30), IM_COL32(0, 0, 255, 102)); // alpha 0.4
    ImDrawList* lists[] = {&list};
    ImDrawData data;
    data.Valid = true;
    data.CmdLists = lists;
    data.CmdListsCount = 1;
    data.TotalVtxCount = list.VtxBuffer.Size;
    data.TotalIdxCount = list.IdxBuffer.Size;
    data.DisplayPos = ImVec2(0, 0);
    data.DisplaySize = ImVec2(40, 30);
    data.FramebufferScale = ImVec2(1, 1);
    const Framebuffer fb = test::drawUiFrame(data, 2, kBackground);
    const std::uint32_t background = packRgba8(kBackground);
    // Red, then 40 % blue over it: r = 255 * 0.6, b = 255 * 0.4, within GL's rounding.
    const std::uint32_t insideColor = fb.colorAt(10, 16);
    const glm::u8vec4 inside = unpackRgba8(insideColor);
    EXPECT_NEAR(inside.r, 153, 1);
    EXPECT_EQ(inside.g, 0);
    EXPECT_NEAR(inside.b, 102, 1);
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 40; ++x) {
            // ImGui's y runs down: clip rows 4..13 from the top are rows 30 - 14 .. 30 - 5,
            // i.e. 16..25, from the bottom (GL's window y) of the 30-row picture.
            const bool clipped = x >= 10 && x < 30 && y >= 16 && y < 26;
            EXPECT_EQ(fb.colorAt(x, y), clipped ? insideColor : background) << x << "," << y;
        }
}

} // namespace
} // namespace facet
