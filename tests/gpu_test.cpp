#include "gpu_test.h"

#include "golden.h"

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace facestyler::test {
namespace {

std::unique_ptr<gpu::Context>& sharedContext() {
  static std::unique_ptr<gpu::Context> context;
  return context;
}

class GpuEnvironment : public ::testing::Environment {
public:
  void TearDown() override {
    auto& context = sharedContext();
    if (!context) return;
    context->device().waitIdle();
    const auto messages = context->validationLog().messages();
    for (const std::string& m : messages) ADD_FAILURE() << "validation message after the last test: " << m;
    context.reset();
  }
};

const auto* const environment = ::testing::AddGlobalTestEnvironment(new GpuEnvironment);

}  // namespace

gpu::Context& GpuTest::ctx() {
  auto& context = sharedContext();
  if (!context) {
    gpu::ContextOptions options;
    options.instance = gpu::instanceOptionsFromEnvironment({true, false, {}});
    options.instance.validation = true;
    options.diskPipelineCache = false;  // tests of the disk cache make their own (test_gpu_core.cpp)
    context = std::make_unique<gpu::Context>(options);
    setGoldenDevice(context->device().info().properties.deviceName);
    std::printf("GPU tests on %s, validation on%s\n", context->device().info().properties.deviceName,
                options.instance.syncValidation ? " with synchronization validation" : "");
  }
  return *context;
}

void GpuTest::SetUp() {
  ASSERT_NO_THROW(ctx()) << "no usable Vulkan device: GPU tests cannot run";
  ctx().validationLog().clear();
}

void GpuTest::TearDown() {
  ctx().device().waitIdle();
  for (const std::string& m : ctx().validationLog().messages()) ADD_FAILURE() << "validation: " << m;
  ctx().validationLog().clear();
}

// FACESTYLER_TEST_ARTIFACT_DIR: a folder of its own for a whole-suite run,
// which ctest may run beside the single tests (they write the same files).
std::filesystem::path artifactDir() {
  const char* own = std::getenv("FACESTYLER_TEST_ARTIFACT_DIR");
  if (!own || !*own) return FACESTYLER_ARTIFACT_DIR;
  std::filesystem::create_directories(own);
  return own;
}
std::filesystem::path goldenDir() { return FACESTYLER_GOLDEN_DIR; }

}  // namespace facestyler::test
