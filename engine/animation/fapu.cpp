#include "animation/fapu.h"

#include "core/error.h"

#include <cmath>

namespace facestyler {

float Fapu::of(FapUnit u) const {
  switch (u) {
    case FapUnit::MNS: return MNS;
    case FapUnit::MW: return MW;
    case FapUnit::ENS: return ENS;
    case FapUnit::ES: return ES;
    case FapUnit::IRISD: return IRISD;
    case FapUnit::AU: return AU;
    case FapUnit::None: return 0.0f;
  }
  return 0.0f;
}

Fapu computeFapu(const GenericHead& h) {
  auto P = [&](int g, int i) { return h.point({uint8_t(g), uint8_t(i)}); };
  Fapu u;
  u.IRISD = (P(3, 1).y - P(3, 3).y) / 1024.0f;
  u.ES = (P(3, 5).x - P(3, 6).x) / 1024.0f;
  u.ENS = (P(3, 5).y - P(9, 15).y) / 1024.0f;
  u.MNS = (P(9, 15).y - P(2, 2).y) / 1024.0f;
  u.MW = (P(8, 3).x - P(8, 4).x) / 1024.0f;
  for (float v : {u.IRISD, u.ES, u.ENS, u.MNS, u.MW})
    if (!(v > 0.0f) || !std::isfinite(v))
      throw Error(ErrorKind::InvalidInput, "the neutral face's feature points give a zero or negative FAP unit");
  return u;
}

}  // namespace facestyler
