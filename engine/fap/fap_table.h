// The 68 MPEG-4 Facial Animation Parameters (ISO/IEC 14496-2 Annex C): for
// each low-level FAP its feature point, unit, direction of positive motion and
// whether it moves both ways. One table, used by the parser, the animation
// rules and the tests.
#pragma once

#include "fdp/feature_points.h"

#include <glm/glm.hpp>

#include <array>
#include <string_view>

namespace facestyler {

inline constexpr size_t kFapCount = 68;

// FAP units: fractions of neutral-face distances (/1024), or angular units.
enum class FapUnit { None, MNS, MW, ENS, ES, IRISD, AU };

enum class FapMotion {
  Translate,  // moves its feature point along `direction`
  Rotate,     // turns about `direction` as axis (AU, 1e-5 rad)
  Scale,      // pupil dilation: grows
  HighLevel,  // FAP 1 viseme, FAP 2 expression
};

struct FapInfo {
  int number;  // 1..68
  std::string_view name;
  FapUnit unit;
  bool bidirectional;
  FapMotion motion;
  glm::vec3 direction;  // positive motion in model space (+x = the person's left, +y up, +z forward)
  FdpId point;          // the feature point it acts on ({0,0} for FAP 1 and 2)
};

const std::array<FapInfo, kFapCount>& faps();
inline const FapInfo& fap(int number) { return faps()[size_t(number - 1)]; }

std::string_view toString(FapUnit u);

}  // namespace facestyler
