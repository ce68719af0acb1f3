// Which points the editor shows and selects together: the face's named groups
// (eyes, brows, nose, mouth, jaw, ears, cheeks, ...), each hair slice (20-26)
// and strip (1-20), and a search over the FDP catalogue's names and
// descriptions.
#pragma once

#include "fdp/feature_points.h"

#include <string>
#include <string_view>
#include <vector>

namespace facestyler::editor {

struct PointGroup {
  std::string name;           // "eyes", "hair slice 22", "hair strip 7"
  std::vector<FdpId> points;  // in catalogue order
};

// The face's groups, then the hair's slices, then its strips.
const std::vector<PointGroup>& pointGroups();
const PointGroup* findGroup(std::string_view name);

// Face FDPs (placed and derived) and hair points, catalogue order.
std::vector<FdpId> allPoints();
bool isHairPoint(FdpId id);

// The catalogue's description ("Nose tip"); hair points get "hair slice S, strip N".
std::string describe(FdpId id);

// Points where each word of `query` begins a word of the point's number or
// description ("9.3", "9.", "nose", "left eye", "strip 7"), case-insensitive;
// all points for an empty query.
std::vector<FdpId> searchPoints(std::string_view query);

// The mirror partner of a point across the midline: the catalogue's pairs for
// the face; for hair, strip s and strip 22 - s (strip 1 at the back, 11 at the
// front, numbered round the head) of the same slice. Midline points are their own.
FdpId mirrorPoint(FdpId id);

}  // namespace facestyler::editor
