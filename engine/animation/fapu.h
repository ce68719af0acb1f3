// FAP units from a neutral face (MPEG-4): distances between feature points,
// each divided by 1024, in model units; the angular unit is 1e-5 rad.
#pragma once

#include "head/generic_head.h"
#include "fap/fap_table.h"

namespace facestyler {

struct Fapu {
  float IRISD = 0, ES = 0, ENS = 0, MNS = 0, MW = 0;  // model units per FAP unit
  static constexpr float AU = 1e-5f;                  // radians per unit

  float of(FapUnit u) const;
};

// IRISD0 = 3.1.y - 3.3.y, ES0 = 3.5.x - 3.6.x, ENS0 = 3.5.y - 9.15.y,
// MNS0 = 9.15.y - 2.2.y, MW0 = 8.3.x - 8.4.x. Throws for a degenerate face.
Fapu computeFapu(const GenericHead& neutral);

}  // namespace facestyler
