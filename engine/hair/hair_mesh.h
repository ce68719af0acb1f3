// Hair (thesis 4.4): 101 hair points, slices 20-26 (latitude) by strips 1-20
// (longitude), start on a hemisphere fitted to the calibrated skull and can be
// moved like any FDP; the hair mesh is generated from them ring by ring.
#pragma once

#include "projection/cylinder.h"
#include "fdp/feature_points.h"
#include "head/generic_head.h"

#include <array>
#include <vector>

namespace facestyler {

struct HairMesh {
  std::array<glm::vec3, kHairPointCount> points{};  // in hairPoints() order
  std::vector<uint32_t> indices;                    // triangles over `points`, counter-clockwise from outside
  size_t triangleCount() const { return indices.size() / 3; }
};

// Hair points on a hemisphere over the calibrated skull: its base follows the
// hairline (11.1-11.3 in front, the ear tops at the sides), its top is 11.5
// (hair thickness over the top of the skull); no point lies inside the skin.
std::array<glm::vec3, kHairPointCount> fitHairHemisphere(const GenericHead& head);

// The skull's centre the hair is built around: between the ear tops (10.1,
// 10.2) across and in height, halfway from the hairline (11.1) to the back of
// the head (11.6) in depth.
glm::vec3 skullCentre(const GenericHead& head);

// How far the skin reaches along the unit `ray` from `centre` (its vertices
// within a 12 mm tube round the ray): hair placed along the ray stays beyond it.
float skinExtentAlong(const TriangleMesh& skin, const glm::vec3& centre, const glm::vec3& ray);

// The ring-by-ring triangulation of the hair points: between two slices, a
// zipper over the strips both keep (strip numbers line up); a fan to 26.1.
// 180 triangles for the standard set.
HairMesh buildHairMesh(const std::array<glm::vec3, kHairPointCount>& points);

// The hair ready to texture and draw: uv from the hair's cylinder map, normals
// outward; vertices on the cylinder seam (strip 1, at the back) and the pole
// are duplicated so no triangle's texture wraps.
TriangleMesh hairRenderMesh(const HairMesh& hair, const CylinderProjection& cylinder);

// The cylinder of the hair map: the head's axis, spanning the hair's height.
CylinderProjection hairCylinder(const HairMesh& hair, const CylinderProjection& headCylinder);

}  // namespace facestyler
