// Fixture for every test that touches the GPU: one validated Context per test
// process (VK_LAYER_KHRONOS_validation always on; synchronization validation
// when FACESTYLER_SYNC_VALIDATION=1). Any validation message logged during a
// test fails that test. No GPU path is ever skipped: without a device the
// suite fails.
#pragma once

#include "gpu/context.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace facestyler::test {

class GpuTest : public ::testing::Test {
protected:
  static gpu::Context& ctx();
  void SetUp() override;
  void TearDown() override;
};

// Where tests write their failure artifacts (actual + diff images).
std::filesystem::path artifactDir();
std::filesystem::path goldenDir();

}  // namespace facestyler::test
