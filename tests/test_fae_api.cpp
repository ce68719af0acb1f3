// The C embedding API, used as a host would: its own command buffer, loads that
// fail without breaking display, textures set from memory.
#include "calibration/calibrate.h"
#include "embed/fae_api.h"
#include "fap/high_level.h"
#include "gpu_test.h"
#include "project/vrml.h"
#include "image/image_io.h"
#include "project/project.h"
#include "talking_head_fixture.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <vector>

using namespace facestyler;

namespace {

constexpr uint32_t kW = 160, kH = 120;

// A host: one command pool on the engine's device; records, submits, waits.
struct Host {
  FS_FAE_Vulkan vk{};
  VkCommandPool pool = VK_NULL_HANDLE;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  Host() {
    EXPECT_EQ(FS_FAE_GetVulkan(&vk), 1);
    VkCommandPoolCreateInfo p{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    p.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    p.queueFamilyIndex = vk.queueFamily;
    EXPECT_EQ(vkCreateCommandPool(vk.device, &p, nullptr, &pool), VK_SUCCESS);
    VkCommandBufferAllocateInfo a{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    a.commandPool = pool;
    a.commandBufferCount = 1;
    EXPECT_EQ(vkAllocateCommandBuffers(vk.device, &a, &cmd), VK_SUCCESS);
    VkFenceCreateInfo f{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    EXPECT_EQ(vkCreateFence(vk.device, &f, nullptr, &fence), VK_SUCCESS);
  }
  ~Host() {
    vkDeviceWaitIdle(vk.device);
    vkDestroyFence(vk.device, fence, nullptr);
    vkDestroyCommandPool(vk.device, pool, nullptr);
  }
  std::vector<uint8_t> frame(bool environment, bool face, bool hair) {
    VkCommandBufferBeginInfo b{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    EXPECT_EQ(vkBeginCommandBuffer(cmd, &b), VK_SUCCESS);
    EXPECT_EQ(FS_FAE_BeginFrame(cmd), 1) << FS_FAE_LastError();
    if (environment) FS_FAE_DisplayEnvironment(cmd);
    if (face) FS_FAE_DisplayFace(cmd);
    if (hair) FS_FAE_DisplayHair(cmd);
    FS_FAE_EndFrame(cmd);
    EXPECT_EQ(vkEndCommandBuffer(cmd), VK_SUCCESS);
    VkSubmitInfo s{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    s.commandBufferCount = 1;
    s.pCommandBuffers = &cmd;
    EXPECT_EQ(vkQueueSubmit(vk.queue, 1, &s, fence), VK_SUCCESS);
    EXPECT_EQ(vkWaitForFences(vk.device, 1, &fence, VK_TRUE, 30'000'000'000ull), VK_SUCCESS);
    vkResetFences(vk.device, 1, &fence);
    std::vector<uint8_t> pixels(kW * kH * 4);
    EXPECT_EQ(FS_FAE_ReadPixels(pixels.data()), 1) << FS_FAE_LastError();
    return pixels;
  }
};

size_t differing(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size(); i += 4) n += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2];
  return n;
}

}  // namespace

TEST(FaeApi, LoadsDisplaysAndSurvivesFailedLoads) {
  // Files as `facestyler bake` writes them, from the generic head.
  const std::filesystem::path dir = test::artifactDir() / "fae_api";
  std::filesystem::create_directories(dir);
  const GenericHead head = loadMakeHumanHead();
  const HeadAssets assets = test::proceduralAssets(head);
  FdpFile fdp;
  fdp.points = featurePointsOf(head);
  writeFdpFile(dir / "face.fdp", fdp);
  saveImage(dir / "face.png", assets.faceMap);
  saveImage(dir / "hair.png", assets.hairMap);
  writeHairVrml(dir / "hair.wrl", {*assets.hair, "hair.png"});
  Image8 env(64, 64, 90);
  saveImage(dir / "studio.png", env);

  FS_FAE_Config config{kW, kH, nullptr, 1};
  ASSERT_EQ(FS_FAE_Init(&config), 1) << FS_FAE_LastError();
  {
    Host host;
    // Nothing loaded yet, and failed loads: every display is safe and draws nothing.
    EXPECT_EQ(FS_FAE_LoadFdp("/nonexistent/face.fdp"), 0);
    EXPECT_NE(std::string(FS_FAE_LastError()).find("/nonexistent/face.fdp"), std::string::npos);
    EXPECT_EQ(FS_FAE_LoadHair((dir / "face.png").string().c_str()), 0);  // not VRML
    EXPECT_EQ(FS_FAE_LoadEnvironment("/nonexistent/studio.jpg"), 0);
    EXPECT_EQ(FS_FAE_LoadFace(nullptr), 0);
    const std::vector<uint8_t> empty = host.frame(true, true, true);
    EXPECT_EQ(empty[2], 170);  // the solid blue background: linear 0.4, sRGB-encoded

    ASSERT_EQ(FS_FAE_LoadFdp((dir / "face.fdp").string().c_str()), 1) << FS_FAE_LastError();
    ASSERT_EQ(FS_FAE_LoadFace((dir / "face.png").string().c_str()), 1) << FS_FAE_LastError();
    ASSERT_EQ(FS_FAE_LoadHair((dir / "hair.wrl").string().c_str()), 1) << FS_FAE_LastError();
    ASSERT_EQ(FS_FAE_LoadEnvironment((dir / "studio.png").string().c_str()), 1) << FS_FAE_LastError();
    const std::vector<uint8_t> face = host.frame(false, true, false);
    EXPECT_GT(differing(face, empty), kW * kH / 20) << "no face drawn";
    const std::vector<uint8_t> full = host.frame(true, true, true);
    EXPECT_GT(differing(full, face), 100u) << "environment and hair changed nothing";
    EXPECT_EQ(full[0], full[1]);  // the grey environment in the corner

    // The iris as the bake writes it goes into both eyes (as the baked head's loader puts it).
    EXPECT_EQ(FS_FAE_LoadIris("/nonexistent/iris.png"), 0);
    EXPECT_NE(std::string(FS_FAE_LastError()).find("/nonexistent/iris.png"), std::string::npos);
    EXPECT_EQ(FS_FAE_LoadIris(nullptr), 0);
    EXPECT_EQ(differing(host.frame(false, true, false), face), 0u) << "a failed iris load changed the head";
    Image8 iris(32, 32, 0);
    for (size_t i = 0; i < iris.pixels.size(); i += 4) iris.pixels[i + 1] = iris.pixels[i + 3] = 255;  // green
    saveImage(dir / "iris.png", iris);
    ASSERT_EQ(FS_FAE_LoadIris((dir / "iris.png").string().c_str()), 1) << FS_FAE_LastError();
    const std::vector<uint8_t> green = host.frame(false, true, false);
    auto greenPixels = [](const std::vector<uint8_t>& p) {
      size_t n = 0;
      for (size_t i = 0; i < p.size(); i += 4) n += p[i + 1] > p[i] + 40 && p[i + 1] > p[i + 2] + 40;
      return n;
    };
    std::printf("green iris: %zu pixels changed, %zu green (were %zu)\n", differing(green, face), greenPixels(green),
                greenPixels(face));
    EXPECT_GE(greenPixels(green), greenPixels(face) + 20) << "no green iris in the eyes";
    EXPECT_LT(differing(green, face), kW * kH / 50) << "more than the eyes changed";

    // FAPs move it; a texture set from memory replaces the face map.
    float faps[68] = {};
    faps[2] = 600;
    FS_FAE_SetFaps(faps);
    EXPECT_GT(differing(host.frame(false, true, false), face), 20u);
    std::vector<uint8_t> white(64 * 64 * 4, 255);
    ASSERT_EQ(FS_FAE_SetTextureImage(white.data(), 64, 64), 1);
    EXPECT_EQ(FS_FAE_SetTextureImage(nullptr, 64, 64), 0);
    const std::vector<uint8_t> whiteFace = host.frame(false, true, false);
    EXPECT_GT(differing(whiteFace, face), 100u);
    FS_FAE_ResetTextures();
    host.frame(false, true, false);  // rebuilt after the reset, still safe
    EXPECT_EQ(FS_FAE_ValidationMessageCount(), 0u);
  }
  FS_FAE_Shutdown();
  EXPECT_EQ(FS_FAE_LoadFace("x.png"), 0);  // after shutdown: refused, no crash
}
