// Golden-image checks: rendered image vs a checked-in PNG, no channel off by
// more than 2/255 on at least 99.9% of pixels. On failure the actual and diff
// images are written to the build's test_artifacts/. With
// FACESTYLER_UPDATE_GOLDEN=1 the golden is (re)written instead: the approve
// step is to rerun the failing tests so, then review the new PNGs in `git diff`
// before committing them.
//
// Goldens are a driver's pixels: tests/golden/ holds lavapipe's (llvmpipe, the
// device CI and this project's machines have); another driver compares against
// its own set, tests/golden/<driver>/ (its device name's first word: nvidia,
// amd, intel, ...), made the same way, and where it has none, the image is not
// compared and the test says why (never against lavapipe's pixels).
#pragma once

#include "image/internal/compare.h"

#include <gtest/gtest.h>

#include <string>

namespace facestyler::test {

inline constexpr int kGoldenTolerance = 2;
inline constexpr double kGoldenFraction = 0.999;

// The device whose pixels are checked (the GPU tests set it as their context starts).
void setGoldenDevice(const std::string& deviceName);
// "llvmpipe", "nvidia", ...: the set a device's images are compared against.
std::string goldenDriver(const std::string& deviceName);

::testing::AssertionResult matchesGoldenFile(const Image8& actual, const std::string& name);

}  // namespace facestyler::test
