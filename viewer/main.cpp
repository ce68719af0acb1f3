// facestyler-viewer: the realtime window. GLFW + Vulkan swapchain; the engine
// records the scene into each swapchain image.
#include "core/error.h"
#include "gpu/context.h"
#include "gpu/frame_ring.h"
#include "gpu/gpu_image.h"
#include "gpu/sampler.h"
#include "gpu/upload.h"
#include "render/gpu_mesh.h"
#include "render/mesh_pipeline.h"
#include "render/render_pass.h"
#include "swapchain.h"
#include "window.h"

#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace facestyler::viewer {
namespace {

struct Options {
  int width = 1280;
  int height = 720;
  long frames = 0;        // 0 = run until closed
  int resizeEvery = 0;    // frames between synthetic resizes (tests)
  std::string device;
  bool validation = false;
};

Image8 demoTexture() {
  Image8 img(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const bool on = ((x / 8) + (y / 8)) % 2 == 0;
      uint8_t* p = img.at(x, y);
      p[0] = on ? 230 : 40;
      p[1] = on ? 200 : 90;
      p[2] = on ? 60 : 160;
      p[3] = 255;
    }
  return img;
}

int run(const Options& options) {
  Window window(options.width, options.height, "Face Styler");
  gpu::ContextOptions ctxOptions;
  ctxOptions.instance = gpu::instanceOptionsFromEnvironment({options.validation, false, Window::requiredInstanceExtensions()});
  ctxOptions.device = options.device;
  ctxOptions.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
  ctxOptions.createSurface = [&](VkInstance instance) { return window.createSurface(instance); };
  gpu::Context ctx(ctxOptions);
  ctx.validationLog().setEcho(true);

  auto swapchain = std::make_unique<Swapchain>(ctx, window.framebufferSize());
  gpu::FrameRing frames(ctx.device(), 2);
  std::vector<gpu::Semaphore> imageAvailable;
  for (uint32_t i = 0; i < frames.framesInFlight(); ++i) imageAvailable.push_back(gpu::createSemaphore(ctx.vkDevice()));

  auto makeDepth = [&] {
    return gpu::GpuImage(ctx.device(), {swapchain->extent().width, swapchain->extent().height, VK_FORMAT_D32_SFLOAT,
                                        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT});
  };
  gpu::GpuImage depth = makeDepth();

  MeshPipelineOptions pipelineOptions;
  pipelineOptions.colorFormat = swapchain->format();
  MeshPipeline pipeline(ctx, pipelineOptions);
  const GpuMesh cube(ctx, makeCube(1.0f));
  const gpu::GpuImage texture = gpu::uploadTexture(ctx, demoTexture());
  const gpu::Sampler sampler = gpu::createLinearSampler(ctx.vkDevice());
  const VkDescriptorSet set = pipeline.textureSet(texture.view(), sampler.get());

  const auto start = std::chrono::steady_clock::now();
  auto lastTitle = start;
  long frame = 0, framesSinceTitle = 0;
  while (!window.shouldClose() && (options.frames == 0 || frame < options.frames)) {
    window.poll();
    if (options.resizeEvery && frame % options.resizeEvery == options.resizeEvery - 1)
      window.requestSize(frame / options.resizeEvery % 2 ? options.width : options.width / 2 + 37,
                         frame / options.resizeEvery % 2 ? options.height : options.height / 2 + 11);
    if (window.consumeResized()) {
      window.waitWhileMinimized();
      swapchain->recreate(window.framebufferSize());
      depth = makeDepth();
    }
    VkCommandBuffer cmd = frames.begin();
    const VkSemaphore available = imageAvailable[frames.slot()].get();
    const std::optional<uint32_t> image = swapchain->acquire(available);
    if (!image) {
      gpu::end(cmd);  // nothing recorded; the slot is reused next frame
      frames.waitAll();
      window.waitWhileMinimized();
      swapchain->recreate(window.framebufferSize());
      depth = makeDepth();
      continue;
    }
    gpu::ImageState colorState = gpu::state::Undefined;
    gpu::ImageState depthState = gpu::state::Undefined;
    const VkExtent2D extent = swapchain->extent();
    beginPass(cmd, extent, {swapchain->image(*image), swapchain->view(*image), &colorState},
              {depth.get(), depth.view(), &depthState}, glm::vec4(0.08f, 0.1f, 0.16f, 1.0f));
    const float t = std::chrono::duration<float>(std::chrono::steady_clock::now() - start).count();
    const glm::mat4 proj = glm::perspective(glm::radians(45.0f), float(extent.width) / float(extent.height), 0.1f, 20.0f);
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 0.8f, 3.5f), glm::vec3(0), glm::vec3(0, 1, 0));
    const glm::mat4 model = glm::rotate(glm::mat4(1), t, glm::vec3(0.3f, 1, 0.1f));
    shader_abi::MeshPush push{};
    push.mvp = proj * view * model;
    push.lightDir = glm::vec4(glm::transpose(glm::mat3(model)) * glm::normalize(glm::vec3(0.4f, 0.7f, 0.6f)), 0.25f);
    push.tint = glm::vec4(1.0f);
    pipeline.bind(cmd, set);
    pipeline.push(cmd, push);
    cube.draw(cmd);
    vkCmdEndRendering(cmd);
    gpu::imageBarrier(cmd, swapchain->image(*image), VK_IMAGE_ASPECT_COLOR_BIT, colorState, gpu::state::Present);
    frames.submit(available, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, swapchain->renderFinished(*image));
    if (!swapchain->present(*image)) {
      frames.waitAll();
      swapchain->recreate(window.framebufferSize());
      depth = makeDepth();
    }
    ++frame;
    ++framesSinceTitle;
    const auto now = std::chrono::steady_clock::now();
    if (now - lastTitle > std::chrono::milliseconds(500)) {
      const double fps = double(framesSinceTitle) / std::chrono::duration<double>(now - lastTitle).count();
      glfwSetWindowTitle(window.handle(), ("Face Styler - " + std::to_string(int(fps + 0.5)) + " fps").c_str());
      lastTitle = now;
      framesSinceTitle = 0;
    }
  }
  frames.waitAll();
  ctx.device().waitIdle();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%ld frames in %.2f s (%.1f fps) on %s\n", frame, seconds, double(frame) / seconds,
              ctx.device().info().properties.deviceName);
  return ctx.validationLog().count() ? 2 : 0;
}

}  // namespace
}  // namespace facestyler::viewer

int main(int argc, char** argv) {
  facestyler::viewer::Options options;
  CLI::App app{"Face Styler viewer"};
  app.add_option("--width", options.width, "Window width")->check(CLI::Range(64, 16384));
  app.add_option("--height", options.height, "Window height")->check(CLI::Range(64, 16384));
  app.add_option("--frames", options.frames, "Quit after this many frames (0 = run until closed)");
  app.add_option("--resize-every", options.resizeEvery, "Resize the window every N frames (testing)");
  app.add_option("--device", options.device, "Vulkan device: index or part of its name");
  app.add_flag("--validate", options.validation, "Enable the Vulkan validation layer");
  CLI11_PARSE(app, argc, argv);
  try {
    return facestyler::viewer::run(options);
  } catch (const facestyler::Error& e) {
    std::fprintf(stderr, "facestyler-viewer: %s\n", e.what());
    return 1;
  }
}
