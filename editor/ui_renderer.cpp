#include "ui_renderer.h"

#include "core/error.h"
#include "embedded_shaders.h"
#include "gpu/context.h"
#include "gpu/upload.h"
#include "shader_abi.h"

#include <algorithm>
#include <cstring>

namespace facestyler::editor {
namespace {

bool isSrgb(VkFormat f) {
  return f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_R8G8B8A8_SRGB || f == VK_FORMAT_A8B8G8R8_SRGB_PACK32;
}

// The atlas ImGui rasterised (white glyphs, coverage in alpha), as a texture.
gpu::GpuImage uploadFontAtlas(gpu::Context& ctx) {
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  Image8 atlas(width, height);
  std::memcpy(atlas.pixels.data(), pixels, atlas.pixels.size());
  return gpu::uploadTexture(ctx, atlas, VK_FORMAT_R8G8B8A8_UNORM);
}

}  // namespace

static_assert(sizeof(shader_abi::UiPush) == 32);
static_assert(sizeof(ImDrawVert) == 20 && sizeof(ImDrawIdx) == 2);

UiRenderer::UiRenderer(gpu::Context& ctx, VkFormat colorFormat, uint32_t framesInFlight)
    : ctx_(ctx), srgbTarget_(isSrgb(colorFormat)), slots_(framesInFlight) {
  const VkDevice device = ctx.vkDevice();
  setLayout_ = gpu::createDescriptorSetLayout(
      device, {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}});
  pool_ = gpu::createDescriptorPool(device, kMaxTextures, {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kMaxTextures}});
  const VkDescriptorSetLayout sets[] = {setLayout_.get()};
  layout_ = gpu::createPipelineLayout(device, sets, sizeof(shader_abi::UiPush), VK_SHADER_STAGE_VERTEX_BIT);
  gpu::GraphicsPipelineDesc desc;
  desc.vertexSpirv = shaders::ui_vert;
  desc.fragmentSpirv = shaders::ui_frag;
  desc.layout = layout_.get();
  desc.vertexBindings = {{0, sizeof(ImDrawVert), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.vertexAttributes = {
      {0, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(ImDrawVert, pos))},
      {1, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(ImDrawVert, uv))},
      {2, 0, VK_FORMAT_R8G8B8A8_UNORM, uint32_t(offsetof(ImDrawVert, col))},
  };
  desc.colorFormats = {colorFormat};
  desc.depthTest = false;
  desc.depthWrite = false;
  desc.blend = gpu::Blend::Alpha;
  desc.cache = ctx.pipelineCache();
  pipeline_ = gpu::createGraphicsPipeline(device, desc);
  sampler_ = gpu::createLinearSampler(device);
  font_ = uploadFontAtlas(ctx);
  ImGui::GetIO().Fonts->SetTexID(addTexture(font_.view()));
}

UiRenderer::~UiRenderer() { ImGui::GetIO().Fonts->SetTexID(nullptr); }

ImTextureID UiRenderer::addTexture(VkImageView view) {
  if (texturesMade_ == kMaxTextures)
    throw Error(ErrorKind::Limit, "editor: more than " + std::to_string(kMaxTextures) + " images shown");
  VkDescriptorSet set = gpu::allocateDescriptorSet(ctx_.vkDevice(), pool_.get(), setLayout_.get());
  gpu::writeCombinedImageSampler(ctx_.vkDevice(), set, 0, view, sampler_.get());
  ++texturesMade_;
  return reinterpret_cast<ImTextureID>(set);  // NOLINT: ImGui's texture id is the set's handle
}

void UiRenderer::record(VkCommandBuffer cmd, const ImDrawData& data, uint32_t slot) {
  const float fbWidth = data.DisplaySize.x * data.FramebufferScale.x;
  const float fbHeight = data.DisplaySize.y * data.FramebufferScale.y;
  if (fbWidth <= 0 || fbHeight <= 0 || data.TotalVtxCount == 0) return;
  SlotBuffers& b = slots_.at(slot);
  const VkDeviceSize vertexBytes = VkDeviceSize(data.TotalVtxCount) * sizeof(ImDrawVert);
  const VkDeviceSize indexBytes = VkDeviceSize(data.TotalIdxCount) * sizeof(ImDrawIdx);
  // Grown by half again when short: this slot's last frame is done, so its buffers may go.
  if (!b.vertices || b.vertices.size() < vertexBytes)
    b.vertices =
        gpu::Buffer(ctx_.device(), vertexBytes * 3 / 2, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUsage::Upload);
  if (!b.indices || b.indices.size() < indexBytes)
    b.indices = gpu::Buffer(ctx_.device(), std::max<VkDeviceSize>(indexBytes * 3 / 2, 4),
                            VK_BUFFER_USAGE_INDEX_BUFFER_BIT, gpu::MemoryUsage::Upload);
  VkDeviceSize vOffset = 0, iOffset = 0;
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& list = *data.CmdLists[n];
    const auto vBytes = std::as_bytes(std::span(list.VtxBuffer.Data, size_t(list.VtxBuffer.Size)));
    const auto iBytes = std::as_bytes(std::span(list.IdxBuffer.Data, size_t(list.IdxBuffer.Size)));
    b.vertices.write(vBytes, vOffset);
    b.indices.write(iBytes, iOffset);
    vOffset += vBytes.size();
    iOffset += iBytes.size();
  }

  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
  const VkBuffer vb = b.vertices.get();
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
  vkCmdBindIndexBuffer(cmd, b.indices.get(), 0, VK_INDEX_TYPE_UINT16);
  const VkViewport viewport{0, 0, fbWidth, fbHeight, 0.0f, 1.0f};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  shader_abi::UiPush push{};
  push.scale = glm::vec2(2.0f / data.DisplaySize.x, 2.0f / data.DisplaySize.y);
  push.translate = glm::vec2(-1.0f) - glm::vec2(data.DisplayPos.x, data.DisplayPos.y) * push.scale;
  push.options = glm::vec4(srgbTarget_ ? 1.0f : 0.0f, 0, 0, 0);
  vkCmdPushConstants(cmd, layout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);

  const ImVec2 origin = data.DisplayPos, scale = data.FramebufferScale;
  int32_t vertexBase = 0;
  uint32_t indexBase = 0;
  VkDescriptorSet bound = VK_NULL_HANDLE;
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& list = *data.CmdLists[n];
    for (const ImDrawCmd& c : list.CmdBuffer) {
      if (c.UserCallback) continue;  // the panels use none
      const float x0 = std::max((c.ClipRect.x - origin.x) * scale.x, 0.0f);
      const float y0 = std::max((c.ClipRect.y - origin.y) * scale.y, 0.0f);
      const float x1 = std::min((c.ClipRect.z - origin.x) * scale.x, fbWidth);
      const float y1 = std::min((c.ClipRect.w - origin.y) * scale.y, fbHeight);
      if (x1 <= x0 || y1 <= y0 || c.ElemCount == 0) continue;
      const VkRect2D scissor{{int32_t(x0), int32_t(y0)}, {uint32_t(x1 - x0), uint32_t(y1 - y0)}};
      vkCmdSetScissor(cmd, 0, 1, &scissor);
      auto* set = reinterpret_cast<VkDescriptorSet>(c.TextureId);  // NOLINT: see addTexture
      if (set != bound) {
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_.get(), 0, 1, &set, 0, nullptr);
        bound = set;
      }
      vkCmdDrawIndexed(cmd, c.ElemCount, 1, indexBase + c.IdxOffset, vertexBase + int32_t(c.VtxOffset), 0);
    }
    vertexBase += list.VtxBuffer.Size;
    indexBase += uint32_t(list.IdxBuffer.Size);
  }
}

}  // namespace facestyler::editor
