// The editor's ImGui renderer on lavapipe with validation: filled shapes in
// their vertex colours (sRGB target), clip rectangles as scissors, a texture
// drawn through its ImTextureID, the font atlas for text, and the per-slot
// buffers growing between frames.
#include "gpu_test.h"

#include "ui_renderer.h"

#include "gpu/render_pass.h"
#include "gpu/upload.h"
#include "render/offscreen_target.h"

#include <imgui.h>

using namespace facestyler;
using namespace facestyler::test;

namespace {

class UiRendererTest : public GpuTest {
protected:
  void SetUp() override {
    GpuTest::SetUp();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
  }
  void TearDown() override {
    ImGui::DestroyContext();
    GpuTest::TearDown();
  }
};

Image8 draw(gpu::Context& ctx, editor::UiRenderer& ui, OffscreenTarget& target, uint32_t slot) {
  ImGui::Render();
  ctx.immediate([&](VkCommandBuffer cmd) {
    gpu::Attachment color = target.colorAttachment();
    gpu::beginPass(cmd, target.extent(), color, {}, glm::vec4(0, 0, 0, 1));
    ui.record(cmd, *ImGui::GetDrawData(), slot);
    vkCmdEndRendering(cmd);
  });
  return target.readColor(ctx);
}

glm::ivec3 rgb(const Image8& img, int x, int y) {
  const uint8_t* p = img.at(x, y);
  return {p[0], p[1], p[2]};
}

}  // namespace

TEST_F(UiRendererTest, DrawsShapesClipsTexturesAndText) {
  constexpr int kW = 256, kH = 128;
  OffscreenTarget target(ctx(), kW, kH, VK_FORMAT_R8G8B8A8_SRGB);
  editor::UiRenderer ui(ctx(), VK_FORMAT_R8G8B8A8_SRGB, 2);
  Image8 halves(2, 1);
  const uint8_t blue[4] = {0, 0, 255, 255}, white[4] = {255, 255, 255, 255};
  std::copy(blue, blue + 4, halves.at(0, 0));
  std::copy(white, white + 4, halves.at(1, 0));
  const gpu::GpuImage texture = gpu::uploadTexture(ctx(), halves);
  const ImTextureID id = ui.addTexture(texture.view());

  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(kW, kH);
  io.DeltaTime = 1.0f / 60.0f;
  ImGui::NewFrame();
  ImDrawList* d = ImGui::GetForegroundDrawList();
  d->AddRectFilled(ImVec2(10, 10), ImVec2(60, 40), IM_COL32(255, 0, 0, 255));
  d->PushClipRect(ImVec2(100, 10), ImVec2(120, 40));
  d->AddRectFilled(ImVec2(80, 10), ImVec2(140, 40), IM_COL32(0, 255, 0, 255));
  d->PopClipRect();
  d->AddRectFilled(ImVec2(10, 60), ImVec2(60, 90), IM_COL32(128, 128, 128, 255));  // sRGB 128 stays 128
  d->AddImage(id, ImVec2(150, 60), ImVec2(214, 124));
  d->AddText(ImVec2(70, 100), IM_COL32(255, 255, 0, 255), "Face Styler");
  const Image8 a = draw(ctx(), ui, target, 0);

  EXPECT_EQ(rgb(a, 30, 25), glm::ivec3(255, 0, 0));
  EXPECT_EQ(rgb(a, 90, 25), glm::ivec3(0, 0, 0));  // clipped away
  EXPECT_EQ(rgb(a, 110, 25), glm::ivec3(0, 255, 0));
  EXPECT_EQ(rgb(a, 130, 25), glm::ivec3(0, 0, 0));  // clipped away
  const glm::ivec3 grey = rgb(a, 30, 75);
  EXPECT_NEAR(grey.x, 128, 2);
  EXPECT_EQ(grey.x, grey.y);
  EXPECT_EQ(rgb(a, 155, 90), glm::ivec3(0, 0, 255));      // the texture's left texel
  EXPECT_EQ(rgb(a, 209, 90), glm::ivec3(255, 255, 255));  // and its right one
  int text = 0;
  for (int y = 100; y < 116; ++y)
    for (int x = 70; x < 150; ++x) text += rgb(a, x, y) == glm::ivec3(255, 255, 0);
  EXPECT_GT(text, 40) << "the font atlas drew no glyphs";

  // A second frame in the other slot with far more vertices: its buffers grow.
  ImGui::NewFrame();
  d = ImGui::GetForegroundDrawList();
  for (int i = 0; i < 4000; ++i)
    d->AddRectFilled(ImVec2(float(i % 200), 0), ImVec2(float(i % 200 + 1), 8), IM_COL32(0, 0, 255, 255));
  const Image8 b = draw(ctx(), ui, target, 1);
  EXPECT_EQ(rgb(b, 100, 4), glm::ivec3(0, 0, 255));
  EXPECT_EQ(rgb(b, 100, 60), glm::ivec3(0, 0, 0));
}
