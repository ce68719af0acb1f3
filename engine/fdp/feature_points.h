// The MPEG-4 Facial Definition Parameter catalogue (ISO/IEC 14496-2 Annex C,
// thesis Appendix A), and Face Styler's 101 hair points. One table, used by
// every stage. "Left" is the person's left: +x in model space (y up, the face
// looking along +z).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace facestyler {

struct FdpId {
  std::uint8_t group = 0;  // 2..11 for the face, 20..26 for hair slices
  std::uint8_t index = 0;  // 1-based within the group (hair: strip 1..20)
  friend bool operator==(FdpId, FdpId) = default;
  friend auto operator<=>(FdpId, FdpId) = default;
};

enum class FdpSource {
  Placed,   // placed by the user (or the landmark detector) on the photographs
  Derived,  // teeth (9.8-9.11) and tongue (6.x): computed from the other points
};

struct FdpInfo {
  FdpId id;
  std::string_view description;
  std::string_view constraint;  // recommended location constraint, as in the standard
  FdpSource source;
};

inline constexpr size_t kFaceFdpCount = 84;
inline constexpr size_t kPlacedFdpCount = 76;
inline constexpr size_t kHairPointCount = 101;

// The 84 face FDPs in standard order (2.1 ... 11.6).
std::span<const FdpInfo, kFaceFdpCount> faceFdps();
// Position of `id` in faceFdps(), or nullopt.
std::optional<size_t> faceFdpIndex(FdpId id);
// Same, throwing for an unknown id (use for literals in code).
size_t fdpIndex(FdpId id);

// The 101 hair points, slice by slice (20.1 ... 26.1).
std::span<const FdpId, kHairPointCount> hairPoints();
std::optional<size_t> hairPointIndex(FdpId id);
// Strips present in `slice` (20..26), ascending; numbering keeps its gaps.
std::span<const std::uint8_t> hairStrips(int slice);

// "9.3" <-> FdpId.
std::string toString(FdpId id);
std::optional<FdpId> parseFdpId(std::string_view text);

// Mirror partner across the midline (3.5 <-> 3.6; midline points map to themselves).
FdpId mirrorFdp(FdpId id);

}  // namespace facestyler
