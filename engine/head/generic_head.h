// The generic head the photographs are fitted to: skin mesh (head + neck),
// eyes, and its semantics: where each FDP lies on it and which region each
// vertex belongs to (calibration and animation both need that).
#pragma once

#include "fdp/feature_points.h"
#include "image/image.h"
#include "mesh/triangle_mesh.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace facestyler {

enum class Region : std::uint8_t {
  Skull,
  Forehead,
  LeftEyebrow,
  RightEyebrow,
  LeftUpperEyelid,
  LeftLowerEyelid,
  RightUpperEyelid,
  RightLowerEyelid,
  Nose,
  LeftCheek,
  RightCheek,
  UpperLip,
  LowerLip,
  Jaw,  // chin and lower face below the mouth: moves with the jaw
  LeftEar,
  RightEar,
  Neck,
  Count
};
inline constexpr size_t kRegionCount = size_t(Region::Count);
std::string_view toString(Region r);

inline constexpr int32_t kOffSurface = -1;  // an FDP with no skin vertex (pupil, teeth, tongue, 7.1, 11.5)

struct GenericHead {
  TriangleMesh skin;                                    // welded, head and neck, <= 10,000 triangles
  std::vector<Region> region;                           // per skin vertex
  TriangleMesh leftEye, rightEye;                       // person's left (+x) and right eyeballs, with their UVs
  Image8 eyeTexture;                                    // the default eyeball texture
  std::array<glm::vec3, kFaceFdpCount> fdp{};           // model space (metres; y up, face towards +z)
  std::array<int32_t, kFaceFdpCount> fdpVertex{};       // skin vertex, or kOffSurface
  glm::vec3 leftEyeCenter{0.0f}, rightEyeCenter{0.0f};  // eyeball rotation centres
  // Neck and shoulders below the skin's neck ring (head/bust.h), not yet
  // joined to it; empty for a head that comes without a body.
  TriangleMesh bust;

  const glm::vec3& point(FdpId id) const { return fdp[fdpIndex(id)]; }
};

// The MakeHuman base mesh shipped in Debian's assimp-testmodels.
inline constexpr std::string_view kMakeHumanPath = "/usr/share/assimp/models/Collada/human.zae";

// Loads the MakeHuman base mesh and derives the head, eyes and semantics from
// its geometry (deterministic: the same file gives the same head).
GenericHead loadMakeHumanHead(const std::filesystem::path& path = kMakeHumanPath);

// Where the MakeHuman body is cut: the head above `eye height - this`
// within kHeadCutHalfWidth of the midline; the bust below it (head/bust.h).
inline constexpr float kNeckCutBelowEyes = 0.13f, kHeadCutHalfWidth = 0.2f;
inline constexpr float kBustDepth = 0.26f, kBustHalfWidth = 0.19f;

// The rest of the generic body, for a full-body avatar: what neither the head
// nor the bust holds (arms, hands, hips, legs, feet), meeting the bust's cut
// on its vertices; metres, y up, facing +z, standing on y = 0.
struct GenericBody {
  TriangleMesh body;
  float cutY = 0.0f;    // the head's cut (the bust spans cutY - kBustDepth .. cutY)
  float height = 0.0f;  // the whole body's, head included
};
GenericBody loadMakeHumanBody(const std::filesystem::path& path = kMakeHumanPath);

// Any other head: a mesh file assimp reads plus a semantic JSON file
// (see docs/guide/reconstruct.md, "Generic heads"). Eyes come from meshes named *eye*, if any.
GenericHead loadGenericHead(const std::filesystem::path& meshPath, const std::filesystem::path& semanticsPath);
// Writes the semantics of `head` as that JSON (for inspection or editing).
void writeSemantics(const std::filesystem::path& path, const GenericHead& head);

}  // namespace facestyler
