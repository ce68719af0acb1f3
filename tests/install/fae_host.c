/* A host program built against an installed Face Styler (pkg-config or
 * find_package): it loads a baked head through the C API, draws one frame into
 * its own command buffer and checks the head is in it. Written in C, as a
 * host of the C API may be.
 * Usage: fae_host HEAD_DIR OUT.ppm */
#include <facestyler/fae_api.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { kW = 160, kH = 120 };

static int fail(const char* what) {
  fprintf(stderr, "fae_host: %s: %s\n", what, FS_FAE_LastError());
  return 1;
}

static int frame(const FS_FAE_Vulkan* vk, VkCommandBuffer cmd, VkFence fence, int face, uint8_t* rgba) {
  VkCommandBufferBeginInfo b = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  if (vkBeginCommandBuffer(cmd, &b) != VK_SUCCESS || !FS_FAE_BeginFrame(cmd)) return 0;
  if (face) FS_FAE_DisplayFace(cmd);
  FS_FAE_DisplayHair(cmd);
  FS_FAE_EndFrame(cmd);
  if (vkEndCommandBuffer(cmd) != VK_SUCCESS) return 0;
  VkSubmitInfo s = {VK_STRUCTURE_TYPE_SUBMIT_INFO};
  s.commandBufferCount = 1;
  s.pCommandBuffers = &cmd;
  if (vkQueueSubmit(vk->queue, 1, &s, fence) != VK_SUCCESS) return 0;
  if (vkWaitForFences(vk->device, 1, &fence, VK_TRUE, 30000000000ull) != VK_SUCCESS) return 0;
  vkResetFences(vk->device, 1, &fence);
  return FS_FAE_ReadPixels(rgba);
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: fae_host HEAD_DIR OUT.ppm\n");
    return 2;
  }
  char path[4096];
  FS_FAE_Config config = {kW, kH, NULL, 1};
  if (!FS_FAE_Init(&config)) return fail("init");
  FS_FAE_Vulkan vk;
  if (!FS_FAE_GetVulkan(&vk)) return fail("vulkan");
  VkCommandPoolCreateInfo p = {VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  p.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  p.queueFamilyIndex = vk.queueFamily;
  VkCommandPool pool;
  if (vkCreateCommandPool(vk.device, &p, NULL, &pool) != VK_SUCCESS) return fail("command pool");
  VkCommandBufferAllocateInfo a = {VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  a.commandPool = pool;
  a.commandBufferCount = 1;
  VkCommandBuffer cmd;
  if (vkAllocateCommandBuffers(vk.device, &a, &cmd) != VK_SUCCESS) return fail("command buffer");
  VkFenceCreateInfo f = {VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  if (vkCreateFence(vk.device, &f, NULL, &fence) != VK_SUCCESS) return fail("fence");

  static uint8_t empty[kW * kH * 4], head[kW * kH * 4];
  if (!frame(&vk, cmd, fence, 0, empty)) return fail("empty frame");
  snprintf(path, sizeof path, "%s/face.fdp", argv[1]);
  if (!FS_FAE_LoadFdp(path)) return fail(path);
  snprintf(path, sizeof path, "%s/face.png", argv[1]);
  if (!FS_FAE_LoadFace(path)) return fail(path);
  snprintf(path, sizeof path, "%s/iris.png", argv[1]);
  if (!FS_FAE_LoadIris(path)) return fail(path);
  float faps[68] = {0};
  faps[2] = 400; /* open_jaw */
  FS_FAE_SetFaps(faps);
  if (!frame(&vk, cmd, fence, 1, head)) return fail("head frame");

  size_t changed = 0;
  for (size_t i = 0; i < sizeof head; i += 4) changed += memcmp(head + i, empty + i, 3) != 0;
  FILE* out = fopen(argv[2], "wb");
  if (out) {
    fprintf(out, "P6\n%d %d\n255\n", kW, kH);
    for (size_t i = 0; i < sizeof head; i += 4) fwrite(head + i, 1, 3, out);
    fclose(out);
  }
  const unsigned messages = FS_FAE_ValidationMessageCount();
  vkDeviceWaitIdle(vk.device);
  vkDestroyFence(vk.device, fence, NULL);
  vkDestroyCommandPool(vk.device, pool, NULL);
  FS_FAE_Shutdown();
  printf("fae_host: the head covers %zu of %d pixels; %u validation messages\n", changed, kW * kH, messages);
  if (messages) return 1;
  return changed > (size_t)(kW * kH / 20) ? 0 : 1;
}
