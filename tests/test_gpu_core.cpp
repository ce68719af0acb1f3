#include "core/error.h"
#include "embedded_shaders.h"
#include "gpu/descriptors.h"
#include "gpu/frame_ring.h"
#include "gpu/pipeline.h"
#include "gpu/pipeline_cache.h"
#include "gpu/query_pool.h"
#include "gpu/readback.h"
#include "gpu/upload.h"
#include "gpu/check.h"
#include "gpu_test.h"

#include <cstring>
#include <filesystem>
#include <fstream>

using namespace facestyler;
using namespace facestyler::gpu;
using facestyler::test::GpuTest;

class GpuCore : public GpuTest {};

TEST_F(GpuCore, DeviceHasTheFeaturesTheEngineNeeds) {
  const PhysicalDeviceInfo& info = ctx().device().info();
  EXPECT_GE(info.properties.apiVersion, VK_API_VERSION_1_3);
  EXPECT_TRUE(info.unsuitable.empty());
  EXPECT_GE(info.properties.limits.maxImageDimension2D, 4096u);
  EXPECT_TRUE(ctx().instance().validationEnabled());
}

TEST_F(GpuCore, SelectsDevicesByNameAndIndex) {
  const std::string name = ctx().device().info().properties.deviceName;
  const PhysicalDeviceInfo byName = selectPhysicalDevice(ctx().instance().get(), name.substr(0, 4), {});
  EXPECT_EQ(std::string(byName.properties.deviceName).substr(0, 4), name.substr(0, 4));
  const PhysicalDeviceInfo byIndex = selectPhysicalDevice(ctx().instance().get(), "0", {});
  EXPECT_EQ(byIndex.index, 0u);
  try {
    selectPhysicalDevice(ctx().instance().get(), "no-such-gpu-anywhere", {});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::NoVulkan);
    EXPECT_NE(std::string(e.what()).find("no-such-gpu-anywhere"), std::string::npos);
  }
}

TEST_F(GpuCore, MissingExtensionMakesADeviceUnsuitable) {
  try {
    selectPhysicalDevice(ctx().instance().get(), "", {"VK_FAKE_not_an_extension"});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::MissingFeature);
    EXPECT_NE(std::string(e.what()).find("VK_FAKE_not_an_extension"), std::string::npos);
  }
}

TEST_F(GpuCore, TextureUploadReadsBackIdentically) {
  Image8 img(67, 45);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = uint8_t((i * 2654435761u) >> 24);
  GpuImage tex = uploadTexture(ctx(), img, VK_FORMAT_R8G8B8A8_UNORM);
  const Image8 back = readbackImage8(ctx(), tex, state::ShaderRead);
  EXPECT_EQ(back.width, 67);
  EXPECT_EQ(back.pixels, img.pixels);
}

TEST_F(GpuCore, FloatTextureRoundTrips) {
  ImageF img(5, 3, 0.0f);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = float(i) * 1.5f - 7.0f;
  GpuImage tex = uploadTexture(ctx(), img);
  const ImageF back = readbackImageF(ctx(), tex, state::ShaderRead);
  EXPECT_EQ(back.pixels, img.pixels);
}

TEST_F(GpuCore, BufferUploadCopiesBytes) {
  std::vector<uint32_t> data(1000);
  for (uint32_t i = 0; i < data.size(); ++i) data[i] = i * 3 + 1;
  Buffer device = uploadBuffer(ctx(), std::as_bytes(std::span(data)), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  Buffer host(ctx().device(), device.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
  ctx().immediate([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, 0, device.size()};
    vkCmdCopyBuffer(cmd, device.get(), host.get(), 1, &region);
    bufferBarrier(cmd, host.get(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  });
  host.invalidate();
  EXPECT_EQ(std::memcmp(host.mapped(), data.data(), device.size()), 0);
}

TEST_F(GpuCore, ComputePipelineWritesStorageImage) {
  const VkDevice dev = ctx().vkDevice();
  GpuImage target(ctx().device(),
                  {40, 24, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
  DescriptorSetLayout setLayout =
      createDescriptorSetLayout(dev, {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  DescriptorPool pool = createDescriptorPool(dev, 1, {{VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1}});
  VkDescriptorSet set = allocateDescriptorSet(dev, pool.get(), setLayout.get());
  writeStorageImage(dev, set, 0, target.view());
  const VkDescriptorSetLayout layouts[] = {setLayout.get()};
  PipelineLayout layout = createPipelineLayout(dev, layouts, 12, VK_SHADER_STAGE_COMPUTE_BIT);
  Pipeline pipeline = createComputePipeline(dev, layout.get(), shaders::pattern_comp);
  struct {
    uint32_t w, h, seed;
  } push{40, 24, 9};
  ctx().immediate([&](VkCommandBuffer cmd) {
    imageBarrier(cmd, target.get(), VK_IMAGE_ASPECT_COLOR_BIT, state::Undefined, state::ComputeWrite);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout.get(), 0, 1, &set, 0, nullptr);
    vkCmdPushConstants(cmd, layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
    vkCmdDispatch(cmd, 5, 3, 1);
  });
  const Image8 out = readbackImage8(ctx(), target, state::ComputeWrite);
  for (int y = 0; y < 24; y += 5) {
    for (int x = 0; x < 40; x += 7) {
      EXPECT_EQ(out.at(x, y)[0], x);
      EXPECT_EQ(out.at(x, y)[1], y);
      EXPECT_EQ(out.at(x, y)[2], (x * 7 + y * 13 + 9) & 255);
    }
  }
}

TEST_F(GpuCore, FrameRingReusesASlotOnlyAfterItsFrameIsDone) {
  // Each frame writes its number into its slot's buffer on the GPU; when begin()
  // hands the slot back, the GPU must have finished that write.
  FrameRing ring(ctx().device(), 2);
  std::vector<Buffer> slots;
  slots.reserve(2);
  for (int i = 0; i < 2; ++i)
    slots.emplace_back(ctx().device(), 4096, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback);
  std::vector<int> written(2, -1);
  for (int frame = 0; frame < 7; ++frame) {
    VkCommandBuffer cmd = ring.begin();
    const uint32_t slot = ring.slot();
    if (written[slot] >= 0) {
      slots[slot].invalidate();
      uint32_t first = 0, last = 0;
      std::memcpy(&first, slots[slot].mapped(), sizeof first);
      std::memcpy(&last, slots[slot].mapped() + 4092, sizeof last);
      EXPECT_EQ(first, uint32_t(written[slot])) << "slot " << slot << " handed back before its frame finished";
      EXPECT_EQ(last, uint32_t(written[slot]));
    }
    vkCmdFillBuffer(cmd, slots[slot].get(), 0, VK_WHOLE_SIZE, uint32_t(frame));
    bufferBarrier(cmd, slots[slot].get(), VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    written[slot] = frame;
    ring.submit();
  }
  ring.waitAll();
  EXPECT_EQ(ring.frameNumber(), 7u);
}

TEST_F(GpuCore, TimestampsMeasureWork) {
  if (!ctx().device().timestampsSupported()) {
    EXPECT_FALSE(TimestampPool(ctx().device(), 2).supported());
    return;
  }
  TimestampPool timer(ctx().device(), 2);
  GpuImage img(ctx().device(), {256, 256, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_TRANSFER_DST_BIT});
  ctx().immediate([&](VkCommandBuffer cmd) {
    timer.reset(cmd);
    timer.write(cmd, 0, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT);
    imageBarrier(cmd, img.get(), VK_IMAGE_ASPECT_COLOR_BIT, state::Undefined, state::TransferDst);
    VkClearColorValue color{{1, 0, 0, 1}};
    VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, img.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &color, 1, &range);
    timer.write(cmd, 1, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT);
  });
  const auto ms = timer.elapsedMs(0, 1);
  ASSERT_TRUE(ms.has_value());
  EXPECT_GE(*ms, 0.0);
  EXPECT_LT(*ms, 10'000.0);
}

TEST_F(GpuCore, OversizedImageIsALimitError) {
  const uint32_t tooBig = ctx().device().limits().maxImageDimension2D + 1;
  try {
    GpuImage img(ctx().device(), {tooBig, 4, VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_SAMPLED_BIT});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Limit);
  }
}

TEST_F(GpuCore, ValidationLayerReportsMisuse) {
  // Proves the messenger is wired: a deliberately invalid call must be reported.
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = VK_FILTER_LINEAR;
  info.minFilter = VK_FILTER_LINEAR;
  info.maxLod = -1.0f;  // VUID-VkSamplerCreateInfo-maxLod-01973: maxLod must be >= minLod
  info.minLod = 0.0f;
  VkSampler sampler = VK_NULL_HANDLE;
  if (vkCreateSampler(ctx().vkDevice(), &info, nullptr, &sampler) == VK_SUCCESS)
    vkDestroySampler(ctx().vkDevice(), sampler, nullptr);
  EXPECT_GE(ctx().validationLog().count(), 1u);
  ctx().validationLog().clear();  // expected; must not fail this test
}

// The pipeline cache on disk: written when its owner is done, read back on the
// next start when its header is this device's; a corrupt or foreign file, or
// an unwritable folder, is a note and an empty cache, never a failure.
TEST_F(GpuCore, PipelineCacheIsKeptOnDiskAndBadFilesAreNotes) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("facestyler_pcache_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  ::setenv("FACESTYLER_CACHE_DIR", dir.c_str(), 1);
  std::vector<std::string> notes;
  const CacheNote note = [&](const std::string& n) { notes.push_back(n); };
  const VkDevice dev = ctx().vkDevice();
  const std::filesystem::path file = dir / PipelineCache::fileName(ctx().device().info().properties);
  DescriptorSetLayout setLayout =
      createDescriptorSetLayout(dev, {{0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, VK_SHADER_STAGE_COMPUTE_BIT}});
  const VkDescriptorSetLayout layouts[] = {setLayout.get()};
  PipelineLayout layout = createPipelineLayout(dev, layouts, 12, VK_SHADER_STAGE_COMPUTE_BIT);
  {
    PipelineCache cache(ctx().device(), true, note);
    EXPECT_EQ(cache.loadedBytes(), 0u);
    Pipeline p = createComputePipeline(dev, layout.get(), shaders::pattern_comp, cache.get());
    EXPECT_NE(p.get(), VK_NULL_HANDLE);
  }
  ASSERT_TRUE(std::filesystem::is_regular_file(file)) << "the cache was not written";
  const auto size = std::filesystem::file_size(file);
  EXPECT_GE(size, sizeof(VkPipelineCacheHeaderVersionOne));
  {
    PipelineCache cache(ctx().device(), true, note);
    EXPECT_EQ(cache.loadedBytes(), size) << "the cache written last time was not used";
  }
  EXPECT_TRUE(notes.empty()) << notes.front();

  // Corrupt, then foreign (another driver build's UUID): ignored with a note.
  { std::ofstream(file, std::ios::binary | std::ios::trunc) << "not a pipeline cache"; }
  {
    PipelineCache cache(ctx().device(), true, note);
    EXPECT_EQ(cache.loadedBytes(), 0u);
  }
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("shorter than a pipeline cache header"), std::string::npos) << notes[0];
  VkPipelineCacheHeaderVersionOne header{};
  {
    std::ifstream in(file, std::ios::binary);
    in.read(reinterpret_cast<char*>(&header), sizeof header);
  }
  ASSERT_EQ(header.headerVersion, VK_PIPELINE_CACHE_HEADER_VERSION_ONE)
      << "the note did not leave a fresh cache behind";
  header.pipelineCacheUUID[0] ^= 0xff;
  {
    std::ofstream(file, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(&header), sizeof header);
  }
  notes.clear();
  {
    PipelineCache cache(ctx().device(), true, note);
    EXPECT_EQ(cache.loadedBytes(), 0u);
  }
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("made by another driver build"), std::string::npos) << notes[0];

  // A folder that cannot be made: a note, and pipelines as before.
  ::setenv("FACESTYLER_CACHE_DIR", (file / "sub").c_str(), 1);
  notes.clear();
  {
    PipelineCache cache(ctx().device(), true, note);
    Pipeline p = createComputePipeline(dev, layout.get(), shaders::pattern_comp, cache.get());
    EXPECT_NE(p.get(), VK_NULL_HANDLE);
  }
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("cannot keep a cache"), std::string::npos) << notes[0];
  ::unsetenv("FACESTYLER_CACHE_DIR");
  std::filesystem::remove_all(dir);
}

// Every VkResult of the headers has its name in messages; a newer one its number.
TEST(VulkanResults, NamesEveryCodeOfTheHeaders) {
  EXPECT_STREQ(gpu::resultName(VK_ERROR_DEVICE_LOST), "VK_ERROR_DEVICE_LOST");
  EXPECT_STREQ(gpu::resultName(VK_ERROR_UNKNOWN), "VK_ERROR_UNKNOWN");
  EXPECT_STREQ(gpu::resultName(VK_PIPELINE_COMPILE_REQUIRED), "VK_PIPELINE_COMPILE_REQUIRED");
  EXPECT_STREQ(gpu::resultName(VK_ERROR_COMPRESSION_EXHAUSTED_EXT), "VK_ERROR_COMPRESSION_EXHAUSTED_EXT");
  EXPECT_EQ(gpu::resultName(VkResult(-1234567)), nullptr);
  EXPECT_EQ(gpu::resultText(VkResult(-1234567)), "VkResult -1234567");
  EXPECT_EQ(gpu::resultText(VK_TIMEOUT), "VK_TIMEOUT");
}
