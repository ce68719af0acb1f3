#include "point_groups.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace facestyler::editor {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return out;
}

PointGroup faceGroup(std::string name, bool (*member)(FdpId)) {
  PointGroup g{std::move(name), {}};
  for (const FdpInfo& info : faceFdps())
    if (member(info.id)) g.points.push_back(info.id);
  return g;
}

bool innerLip(FdpId id) { return id.group == 2 && id.index >= 2 && id.index <= 9; }

std::vector<PointGroup> makeGroups() {
  std::vector<PointGroup> groups;
  groups.push_back(faceGroup("eyes", [](FdpId id) { return id.group == 3; }));
  groups.push_back(faceGroup("brows", [](FdpId id) { return id.group == 4; }));
  groups.push_back(faceGroup("nose", [](FdpId id) { return id.group == 9 && (id.index < 8 || id.index > 11); }));
  groups.push_back(faceGroup("mouth", [](FdpId id) { return id.group == 8 || innerLip(id); }));
  groups.push_back(faceGroup("jaw", [](FdpId id) { return id.group == 2 && !innerLip(id); }));
  groups.push_back(faceGroup("ears", [](FdpId id) { return id.group == 10; }));
  groups.push_back(faceGroup("cheeks", [](FdpId id) { return id.group == 5; }));
  groups.push_back(faceGroup("skull", [](FdpId id) { return id.group == 11 || id.group == 7; }));
  groups.push_back(faceGroup("teeth and tongue", [](FdpId id) {
    return id.group == 6 || (id.group == 9 && id.index >= 8 && id.index <= 11);
  }));
  for (int slice = 20; slice <= 26; ++slice) {
    PointGroup g{"hair slice " + std::to_string(slice), {}};
    for (std::uint8_t strip : hairStrips(slice)) g.points.push_back({std::uint8_t(slice), strip});
    groups.push_back(std::move(g));
  }
  for (int strip = 1; strip <= 20; ++strip) {
    PointGroup g{"hair strip " + std::to_string(strip), {}};
    for (FdpId id : hairPoints())
      if (id.index == strip) g.points.push_back(id);
    groups.push_back(std::move(g));
  }
  return groups;
}

}  // namespace

const std::vector<PointGroup>& pointGroups() {
  static const std::vector<PointGroup> groups = makeGroups();
  return groups;
}

const PointGroup* findGroup(std::string_view name) {
  for (const PointGroup& g : pointGroups())
    if (g.name == name) return &g;
  return nullptr;
}

std::vector<FdpId> allPoints() {
  std::vector<FdpId> ids;
  for (const FdpInfo& info : faceFdps()) ids.push_back(info.id);
  for (FdpId id : hairPoints()) ids.push_back(id);
  return ids;
}

bool isHairPoint(FdpId id) { return hairPointIndex(id).has_value(); }

std::string describe(FdpId id) {
  if (const auto i = faceFdpIndex(id)) return std::string(faceFdps()[*i].description);
  return "hair slice " + std::to_string(id.group) + ", strip " + std::to_string(id.index);
}

std::vector<FdpId> searchPoints(std::string_view query) {
  std::vector<std::string> words;
  std::istringstream in{lower(query)};
  for (std::string w; in >> w;) words.push_back(w);
  std::vector<FdpId> found;
  for (FdpId id : allPoints()) {
    std::string text = toString(id) + " " + lower(describe(id));
    std::replace(text.begin(), text.end(), ',', ' ');
    std::vector<std::string> have;
    std::istringstream t{text};
    for (std::string w; t >> w;) have.push_back(w);
    // Each word of the query begins a word of the point's: "9." finds 9.x, "strip 7" not strip 17.
    const auto begins = [&](const std::string& w) {
      return std::any_of(have.begin(), have.end(), [&](const std::string& h) { return h.starts_with(w); });
    };
    if (std::all_of(words.begin(), words.end(), begins)) found.push_back(id);
  }
  return found;
}

FdpId mirrorPoint(FdpId id) {
  if (!isHairPoint(id)) return mirrorFdp(id);
  const int strip = id.index == 1 ? 1 : 22 - id.index;
  return {id.group, std::uint8_t(strip)};
}

}  // namespace facestyler::editor
