#include "fdp/feature_points.h"

#include "core/error.h"

#include <algorithm>
#include <charconv>
#include <vector>

namespace facestyler {
namespace {

constexpr FdpSource P = FdpSource::Placed;
constexpr FdpSource D = FdpSource::Derived;

constexpr std::array<FdpInfo, kFaceFdpCount> kFace{{
    {{2, 1}, "Bottom of the chin", "x = 7.1.x", P},
    {{2, 2}, "Middle point of inner upper lip contour", "x = 7.1.x", P},
    {{2, 3}, "Middle point of inner lower lip contour", "x = 7.1.x", P},
    {{2, 4}, "Left corner of inner lip contour", "", P},
    {{2, 5}, "Right corner of inner lip contour", "", P},
    {{2, 6}, "Midpoint between 2.2 and 2.4 in the inner upper lip contour", "x = (2.2.x + 2.4.x) / 2", P},
    {{2, 7}, "Midpoint between 2.2 and 2.5 in the inner upper lip contour", "x = (2.2.x + 2.5.x) / 2", P},
    {{2, 8}, "Midpoint between 2.3 and 2.4 in the inner lower lip contour", "x = (2.3.x + 2.4.x) / 2", P},
    {{2, 9}, "Midpoint between 2.3 and 2.5 in the inner lower lip contour", "x = (2.3.x + 2.5.x) / 2", P},
    {{2, 10}, "Chin boss", "x = 7.1.x", P},
    {{2, 11}, "Chin left corner", "8.7.x < x < 8.3.x", P},
    {{2, 12}, "Chin right corner", "8.4.x < x < 8.8.x", P},
    {{2, 13}, "Left corner of jaw bone", "", P},
    {{2, 14}, "Right corner of jaw bone", "", P},
    {{3, 1}, "Center of upper inner left eyelid", "x = (3.7.x + 3.11.x) / 2", P},
    {{3, 2}, "Center of upper inner right eyelid", "x = (3.8.x + 3.12.x) / 2", P},
    {{3, 3}, "Center of lower inner left eyelid", "x = (3.7.x + 3.11.x) / 2", P},
    {{3, 4}, "Center of lower inner right eyelid", "x = (3.8.x + 3.12.x) / 2", P},
    {{3, 5}, "Center of the pupil of left eye", "", P},
    {{3, 6}, "Center of the pupil of right eye", "", P},
    {{3, 7}, "Left corner of left eye", "", P},
    {{3, 8}, "Left corner of right eye", "", P},
    {{3, 9}, "Center of lower outer left eyelid", "x = (3.7.x + 3.11.x) / 2", P},
    {{3, 10}, "Center of lower outer right eyelid", "x = (3.8.x + 3.12.x) / 2", P},
    {{3, 11}, "Right corner of left eye", "", P},
    {{3, 12}, "Right corner of right eye", "", P},
    {{3, 13}, "Center of upper outer left eyelid", "x = (3.7.x + 3.11.x) / 2", P},
    {{3, 14}, "Center of upper outer right eyelid", "x = (3.8.x + 3.12.x) / 2", P},
    {{4, 1}, "Right corner of left eyebrow", "", P},
    {{4, 2}, "Left corner of right eyebrow", "", P},
    {{4, 3}, "Uppermost point of the left eyebrow", "x = (4.1.x + 4.5.x) / 2 or the contour's uppermost point", P},
    {{4, 4}, "Uppermost point of the right eyebrow", "x = (4.2.x + 4.6.x) / 2 or the contour's uppermost point", P},
    {{4, 5}, "Left corner of left eyebrow", "", P},
    {{4, 6}, "Right corner of right eyebrow", "", P},
    {{5, 1}, "Center of the left cheek", "y = 8.3.y", P},
    {{5, 2}, "Center of the right cheek", "y = 8.4.y", P},
    {{5, 3}, "Left cheek bone", "3.5.x < x < 3.7.x, 9.15.y < y < 9.12.y", P},
    {{5, 4}, "Right cheek bone", "3.6.x < x < 3.12.x, 9.15.y < y < 9.12.y", P},
    {{6, 1}, "Tip of the tongue", "x = 7.1.x", D},
    {{6, 2}, "Center of the tongue body", "x = 7.1.x", D},
    {{6, 3}, "Left border of the tongue", "z = 6.2.z", D},
    {{6, 4}, "Right border of the tongue", "z = 6.2.z", D},
    {{7, 1}, "Top of spine (center of head rotation)", "", P},
    {{8, 1}, "Middle point of outer upper lip contour", "x = 7.1.x", P},
    {{8, 2}, "Middle point of outer lower lip contour", "x = 7.1.x", P},
    {{8, 3}, "Left corner of outer lip contour", "", P},
    {{8, 4}, "Right corner of outer lip contour", "", P},
    {{8, 5}, "Midpoint between 8.3 and 8.1 in outer upper lip contour", "x = (8.3.x + 8.1.x) / 2", P},
    {{8, 6}, "Midpoint between 8.4 and 8.1 in outer upper lip contour", "x = (8.4.x + 8.1.x) / 2", P},
    {{8, 7}, "Midpoint between 8.3 and 8.2 in outer lower lip contour", "x = (8.3.x + 8.2.x) / 2", P},
    {{8, 8}, "Midpoint between 8.4 and 8.2 in outer lower lip contour", "x = (8.4.x + 8.2.x) / 2", P},
    {{8, 9}, "Right high point of Cupid's bow", "", P},
    {{8, 10}, "Left high point of Cupid's bow", "", P},
    {{9, 1}, "Left nostril border", "", P},
    {{9, 2}, "Right nostril border", "", P},
    {{9, 3}, "Nose tip", "x = 7.1.x", P},
    {{9, 4}, "Bottom right edge of nose", "", P},
    {{9, 5}, "Bottom left edge of nose", "", P},
    {{9, 6}, "Right upper edge of nose bone", "", P},
    {{9, 7}, "Left upper edge of nose bone", "", P},
    {{9, 8}, "Top of the upper teeth", "x = 7.1.x", D},
    {{9, 9}, "Bottom of the lower teeth", "x = 7.1.x", D},
    {{9, 10}, "Bottom of the upper teeth", "x = 7.1.x", D},
    {{9, 11}, "Top of the lower teeth", "x = 7.1.x", D},
    {{9, 12}, "Middle lower edge of nose bone (or nose bump)", "x = 7.1.x, y = (9.6.y + 9.3.y) / 2 or nose bump", P},
    {{9, 13}, "Left lower edge of nose bone", "y = (9.6.y + 9.3.y) / 2", P},
    {{9, 14}, "Right lower edge of nose bone", "y = (9.6.y + 9.3.y) / 2", P},
    {{9, 15}, "Bottom middle edge of nose", "x = 7.1.x", P},
    {{10, 1}, "Top of left ear", "", P},
    {{10, 2}, "Top of right ear", "", P},
    {{10, 3}, "Back of left ear", "y = (10.1.y + 10.5.y) / 2", P},
    {{10, 4}, "Back of right ear", "y = (10.2.y + 10.6.y) / 2", P},
    {{10, 5}, "Bottom of left ear lobe", "", P},
    {{10, 6}, "Bottom of right ear lobe", "", P},
    {{10, 7}, "Lower contact point between left lobe and face", "", P},
    {{10, 8}, "Lower contact point between right lobe and face", "", P},
    {{10, 9}, "Upper contact point between left ear and face", "", P},
    {{10, 10}, "Upper contact point between right ear and face", "", P},
    {{11, 1}, "Middle border between hair and forehead", "x = 7.1.x", P},
    {{11, 2}, "Right border between hair and forehead", "x < 4.4.x", P},
    {{11, 3}, "Left border between hair and forehead", "x > 4.3.x", P},
    {{11, 4}, "Top of skull", "x = 7.1.x, z > 10.4.z and 10.2.z", P},
    {{11, 5}, "Hair thickness over 11.4", "x = 11.4.x, z = 11.4.z", P},
    {{11, 6}, "Back of skull", "x = 7.1.x, y = 3.5.y", P},
}};

// Hair slices 20..26: the strips each keeps (thesis Table 2).
constexpr std::array<std::uint8_t, 20> kAll{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20};
constexpr std::array<std::uint8_t, 18> kSlice23{1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 13, 14, 15, 16, 17, 18, 19, 20};
constexpr std::array<std::uint8_t, 14> kSlice24{1, 2, 3, 5, 6, 8, 9, 11, 13, 14, 16, 17, 19, 20};
constexpr std::array<std::uint8_t, 8> kSlice25{1, 2, 5, 8, 11, 14, 17, 20};
constexpr std::array<std::uint8_t, 1> kSlice26{1};

const std::array<FdpId, kHairPointCount>& hairTable() {
  static const std::array<FdpId, kHairPointCount> table = [] {
    std::array<FdpId, kHairPointCount> t{};
    size_t n = 0;
    for (int slice = 20; slice <= 26; ++slice)
      for (std::uint8_t strip : hairStrips(slice)) t[n++] = {std::uint8_t(slice), strip};
    if (n != kHairPointCount) throw Error(ErrorKind::InvalidInput, "hair table is inconsistent");
    return t;
  }();
  return table;
}

}  // namespace

std::span<const FdpInfo, kFaceFdpCount> faceFdps() { return kFace; }

std::optional<size_t> faceFdpIndex(FdpId id) {
  for (size_t i = 0; i < kFace.size(); ++i)
    if (kFace[i].id == id) return i;
  return std::nullopt;
}

size_t fdpIndex(FdpId id) {
  if (auto i = faceFdpIndex(id)) return *i;
  throw Error(ErrorKind::InvalidInput, "unknown feature point " + toString(id));
}

std::span<const std::uint8_t> hairStrips(int slice) {
  switch (slice) {
    case 20:
    case 21:
    case 22: return kAll;
    case 23: return kSlice23;
    case 24: return kSlice24;
    case 25: return kSlice25;
    case 26: return kSlice26;
    default: return {};
  }
}

std::span<const FdpId, kHairPointCount> hairPoints() { return hairTable(); }

std::optional<size_t> hairPointIndex(FdpId id) {
  const auto& t = hairTable();
  const auto it = std::find(t.begin(), t.end(), id);
  if (it == t.end()) return std::nullopt;
  return size_t(it - t.begin());
}

std::string toString(FdpId id) { return std::to_string(id.group) + "." + std::to_string(id.index); }

std::optional<FdpId> parseFdpId(std::string_view text) {
  const size_t dot = text.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 >= text.size()) return std::nullopt;
  int g = 0, i = 0;
  const auto r1 = std::from_chars(text.data(), text.data() + dot, g);
  const auto r2 = std::from_chars(text.data() + dot + 1, text.data() + text.size(), i);
  if (r1.ec != std::errc() || r1.ptr != text.data() + dot || r2.ec != std::errc() ||
      r2.ptr != text.data() + text.size())
    return std::nullopt;
  if (g < 0 || g > 255 || i < 0 || i > 255) return std::nullopt;
  const FdpId id{std::uint8_t(g), std::uint8_t(i)};
  if (faceFdpIndex(id) || hairPointIndex(id)) return id;
  return std::nullopt;
}

FdpId mirrorFdp(FdpId id) {
  // Pairs are (odd, even) with the person's left first, except where the
  // standard numbers them otherwise.
  static const std::vector<std::pair<FdpId, FdpId>> pairs = [] {
    std::vector<std::pair<FdpId, FdpId>> p{
        {{2, 4}, {2, 5}},  {{2, 6}, {2, 7}},   {{2, 8}, {2, 9}},   {{2, 11}, {2, 12}}, {{2, 13}, {2, 14}},
        {{3, 1}, {3, 2}},  {{3, 3}, {3, 4}},   {{3, 5}, {3, 6}},   {{3, 7}, {3, 12}},  {{3, 11}, {3, 8}},
        {{3, 9}, {3, 10}}, {{3, 13}, {3, 14}}, {{4, 1}, {4, 2}},   {{4, 3}, {4, 4}},   {{4, 5}, {4, 6}},
        {{5, 1}, {5, 2}},  {{5, 3}, {5, 4}},   {{6, 3}, {6, 4}},   {{8, 3}, {8, 4}},   {{8, 5}, {8, 6}},
        {{8, 7}, {8, 8}},  {{8, 10}, {8, 9}},  {{9, 1}, {9, 2}},   {{9, 5}, {9, 4}},   {{9, 7}, {9, 6}},
        {{9, 13}, {9, 14}}, {{11, 3}, {11, 2}},
    };
    for (int i = 1; i <= 9; i += 2) p.push_back({{10, std::uint8_t(i)}, {10, std::uint8_t(i + 1)}});
    return p;
  }();
  for (const auto& [a, b] : pairs) {
    if (id == a) return b;
    if (id == b) return a;
  }
  return id;
}

}  // namespace facestyler
