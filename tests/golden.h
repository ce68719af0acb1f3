// Golden-image checks: rendered image vs a checked-in PNG under tests/golden/,
// no channel off by more than 2/255 on at least 99.9% of pixels. On failure the
// actual and diff images are written to the build's test_artifacts/. With
// FACESTYLER_UPDATE_GOLDEN=1 the golden is (re)written instead: the approve
// step is to rerun the failing tests so, then review the new PNGs in `git diff`
// before committing them.
#pragma once

#include "image/compare.h"

#include <gtest/gtest.h>

#include <string>

namespace facestyler::test {

inline constexpr int kGoldenTolerance = 2;
inline constexpr double kGoldenFraction = 0.999;

::testing::AssertionResult matchesGoldenFile(const Image8& actual, const std::string& name);

}  // namespace facestyler::test
