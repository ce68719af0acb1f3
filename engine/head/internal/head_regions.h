// Region labels of the skin, from the head's feature points: which vertices a
// lip, eyelid, jaw or ear FAP may move, and which the calibration treats as a unit.
#pragma once

#include "head/generic_head.h"

#include <vector>

namespace facestyler {

std::vector<Region> labelRegions(const GenericHead& head);

}  // namespace facestyler
