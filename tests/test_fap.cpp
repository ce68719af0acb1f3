#include "animation/animation_rig.h"
#include "core/error.h"
#include "fap/fap_file.h"
#include "animation/fapu.h"
#include "fap/high_level.h"
#include "head/mouth.h"
#include "mesh/mesh_ops.h"
#include "project/text_reader.h"
#include "projection/cylinder.h"
#include "render/head_assets.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace facestyler;
namespace fs = std::filesystem;

namespace {
const fs::path kXface = fs::path(FACESTYLER_SHARED_DIR) / "data/fap/xface";

std::string formatError(const std::string& text, const FapLimits& limits = {}) {
  try {
    parseFap(text, "t.fap", limits);
  } catch (const Error& e) {
    EXPECT_TRUE(e.kind() == ErrorKind::Format || e.kind() == ErrorKind::Limit) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected an error for:\n" << text.substr(0, 200);
  return {};
}

std::string mask(std::initializer_list<int> set) {
  std::string m;
  for (int k = 1; k <= 68; ++k)
    m += std::string(std::find(set.begin(), set.end(), k) != set.end() ? "1" : "0") + (k < 68 ? " " : "\n");
  return m;
}

const GenericHead& generic() {
  static const GenericHead h = loadMakeHumanHead();
  return h;
}
}  // namespace

TEST(FapFile, EveryXfaceFileLoadsWithItsStatedFrameCount) {
  size_t files = 0;
  for (const auto& entry : fs::directory_iterator(kXface)) {
    if (entry.path().extension() != ".fap") continue;
    ++files;
    const std::string text = readTextFile(entry.path().string());
    const std::string header = text.substr(0, text.find('\n'));
    const size_t stated = std::stoul(header.substr(header.find_last_of(' ') + 1));
    const FapStream s = readFap(entry.path());
    EXPECT_EQ(s.frames.size(), stated) << entry.path();
    EXPECT_DOUBLE_EQ(s.fps, 25.0);
    EXPECT_EQ(s.frames.front().number, 0);
    EXPECT_TRUE(s.frames[10].mask[2]) << "open_jaw is animated";
  }
  EXPECT_EQ(files, 8u);
}

TEST(FapFile, WritesWhatItReads) {
  const FapStream joy = readFap(kXface / "joy.fap");
  const FapStream back = parseFap(formatFap(joy), "joy2.fap");
  ASSERT_EQ(back.frames.size(), joy.frames.size());
  for (size_t i = 0; i < joy.frames.size(); ++i) {
    EXPECT_EQ(back.frames[i].mask, joy.frames[i].mask);
    EXPECT_EQ(back.frames[i].value, joy.frames[i].value);
  }
}

TEST(FapFile, HighLevelFapsRoundTrip) {
  FapStream s;
  FapFrame f;
  f.mask[0] = f.mask[1] = f.mask[2] = true;
  f.viseme = {10, 1, 40, true};
  f.expression = {1, 63, 6, 20, false, true};
  f.value[2] = 120;
  s.frames = {f, f};
  s.frames[1].number = 1;
  const FapStream back = parseFap(formatFap(s), "hl.fap");
  EXPECT_EQ(back.frames[1].viseme.select1, 10);
  EXPECT_EQ(back.frames[1].viseme.blend, 40);
  EXPECT_EQ(back.frames[1].expression.select2, 6);
  EXPECT_EQ(back.frames[1].expression.intensity2, 20);
  EXPECT_EQ(back.frames[1].value[2], 120);
}

TEST(FapFile, AcceptsWhatIsUnambiguous) {
  // Tabs, comments, blank lines, CRLF, frame numbers from 1, a value line with all 68 FAPs.
  std::string text = "# made elsewhere\r\n2.1\tother producer\t30\t2\r\n\r\n";
  text += mask({3, 19});
  text += "1\t100\t-20\r\n# comment between frames\n";
  text += mask({3});
  text += "2";
  for (int k = 0; k < 76; ++k)
    text += " " + std::to_string(k == 2 + 8 ? 55 : 0);  // FAP 3 sits after FAP 1's 4 and FAP 2's 6
  text += "\n";
  const FapStream s = parseFap(text, "other.fap");
  ASSERT_EQ(s.frames.size(), 2u);
  EXPECT_EQ(s.name, "other producer");
  EXPECT_DOUBLE_EQ(s.fps, 30.0);
  EXPECT_EQ(s.frames[0].value[18], -20);
  EXPECT_EQ(s.frames[1].value[2], 55);
}

// A header whose name is a long sentence (1000 fields) reads, the name whole;
// past 4096 fields the line is refused, saying so.
TEST(FapFile, AHeaderWithALongNameReads) {
  std::string name;
  for (int i = 0; i < 997; ++i) name += (i ? " " : "") + std::string("word") + std::to_string(i);
  const FapStream s = parseFap("2.1 " + name + " 25 1\n" + mask({3}) + "0 100\n", "long.fap");
  EXPECT_EQ(s.name, name);
  ASSERT_EQ(s.frames.size(), 1u);
  std::string huge = "2.1";
  for (int i = 0; i < 5000; ++i) huge += " w";
  EXPECT_NE(formatError(huge + " 25 1\n").find("more than 4096 fields"), std::string::npos);
}

// FAP files from other systems (docs/formats.md, "FAP files"): each rule read the one
// way it can be, and what two readings fit refused with the file and line.
namespace {
// A 69-flag mask line: the 68 standard flags, then the extra flag.
std::string mask69(std::initializer_list<int> set, const char* extra = "0") {
  std::string m = mask(set);
  m.back() = ' ';
  return m + extra + "\n";
}
}  // namespace

TEST(FapFile, A69FlagMaskLineIsTheStandardFlagsThenAnExtraOne) {
  const std::string standard = "2.1 t 25 2\n" + mask({3, 19}) + "0 100 -20\n" + mask({3}) + "1 40\n";
  const std::string wide = "2.1 t 25 2\n" + mask69({3, 19}) + "0 100 -20\n" + mask69({3}) + "1 40\n";
  const FapStream s = parseFap(wide, "wide.fap");
  EXPECT_EQ(formatFap(s), formatFap(parseFap(standard, "std.fap")));
  EXPECT_EQ(s.frames[0].value[18], -20);
  EXPECT_TRUE(s.notes.empty());  // the leading-slot reading (FAPs 2 and 18) needs other counts: one reading

  // A mouth action-unit frame of the producer that writes 69 flags: jaw, inner
  // lips, lip pushes, cheek lifts, outer lips and nose, 28 values in matching
  // left/right pairs. (Read with a FAP 0 slot first it would be an expression
  // FAP 2 needing 6 values and ear FAPs: 34 numbers, not 29.)
  const std::vector<std::pair<int, int>> unit = {
      {3, 420},  {4, -90},  {5, -70},  {6, 80},  {7, 80},  {8, -60},  {9, -60},  {10, -40}, {11, -40}, {12, 50},
      {13, 50},  {16, 30},  {17, 30},  {41, 60}, {42, 60}, {51, -90}, {52, -70}, {53, 80},  {54, 80},  {55, -60},
      {56, -60}, {57, -40}, {58, -40}, {59, 50}, {60, 50}, {61, 20},  {62, 20},  {63, 10}};
  ASSERT_EQ(unit.size(), 28u);
  std::string flags(68 * 2, ' ');
  for (size_t k = 0; k < 68; ++k) flags[2 * k] = '0';
  std::string values = "0";
  for (const auto& [fap, value] : unit) {
    flags[2 * size_t(fap - 1)] = '1';
    values += " " + std::to_string(value);
  }
  const std::string au = "2.1 au 25 1\n" + flags + "0\n" + values + "\n";
  const FapStream mouth = parseFap(au, "au.fap");
  ASSERT_EQ(mouth.frames.size(), 1u);
  EXPECT_FALSE(mouth.frames[0].mask[0]);
  EXPECT_FALSE(mouth.frames[0].mask[1]);
  for (const auto& [fap, value] : unit) {
    EXPECT_TRUE(mouth.frames[0].mask[size_t(fap - 1)]) << "FAP " << fap;
    EXPECT_EQ(mouth.frames[0].value[size_t(fap - 1)], value) << "FAP " << fap;
  }
  EXPECT_EQ(std::count(mouth.frames[0].mask.begin(), mouth.frames[0].mask.end(), true), 28);
  // ... and it moves the jaw and both lips of the generic head.
  const AnimationRig rig = buildAnimationRig(generic());
  FapValues state{};
  const std::vector<glm::vec3> p = deformSkin(generic(), rig, expandFrame(mouth.frames[0], state));
  auto moved = [&](FdpId id) {
    const auto v = size_t(generic().fdpVertex[fdpIndex(id)]);
    return p[v] - generic().skin.vertices[v].position;
  };
  EXPECT_NEAR(-moved({2, 1}).y, 420.0f * rig.fapu.MNS, 0.3f * 420.0f * rig.fapu.MNS) << "the chin drops with open_jaw";
  EXPECT_GT(glm::length(moved({8, 1})), 0.3f * 90.0f * rig.fapu.MNS) << "the upper lip's middle";
  EXPECT_GT(glm::length(moved({8, 2})), 0.3f * 420.0f * rig.fapu.MNS) << "the lower lip's middle, with the jaw";
  EXPECT_GT(glm::length(moved({8, 3})), 0.3f * 80.0f * rig.fapu.MW) << "the left lip corner";
  EXPECT_NEAR(moved({8, 3}).x, -moved({8, 4}).x, 0.1f * std::abs(moved({8, 3}).x))
      << "the pairs move the corners alike";

  // A one-frame file setting FAP 1 alone, with one value: the neutral viseme, whole.
  const FapStream one = parseFap("2.1 one 25 1\n" + mask69({1}) + "0 0\n", "one.fap");
  ASSERT_EQ(one.frames.size(), 1u);
  EXPECT_TRUE(one.frames[0].mask[0]);
  EXPECT_EQ(std::count(one.frames[0].mask.begin(), one.frames[0].mask.end(), true), 1);
  EXPECT_TRUE(one.frames[0].viseme.defined);
  EXPECT_EQ(one.frames[0].viseme.select1, 0);
  EXPECT_EQ(one.frames[0].viseme.blend, 63);

  // The extra flag set: refused, naming the line.
  EXPECT_NE(formatError("2.1 t 25 1\n" + mask69({3}, "1") + "0 100\n").find("t.fap:2: a 69-flag mask line's last flag"),
            std::string::npos);
  // One width a file: 69 then 68, and 68 then 69, refused at the line that changes.
  EXPECT_NE(
      formatError("2.1 t 25 2\n" + mask69({3}) + "0 1\n" + mask({3}) + "1 2\n").find("t.fap:4: mask line has 68 flags"),
      std::string::npos);
  EXPECT_NE(formatError("2.1 t 25 3\n" + mask({3}) + "0 1\n" + mask({3}) + "1 2\n" + mask69({3}) + "2 3\n")
                .find("t.fap:6: mask line has 69 flags, the first mask line 68"),
            std::string::npos);
  // A line that only the leading-slot reading would fit is refused, and the error says so.
  const std::string leadingOnly = formatError("2.1 t 25 1\n0 " + mask({2}) + "0 3 60\n");
  EXPECT_NE(leadingOnly.find("t.fap:3: expected 2 numbers"), std::string::npos) << leadingOnly;
  EXPECT_NE(leadingOnly.find("unused FAP 0 slot"), std::string::npos) << leadingOnly;
  // Where both readings fit (FAPs 19, 21 or, shifted, 18, 20: same counts), the
  // standard-then-extra reading is taken and said once a file.
  const FapStream both =
      parseFap("2.1 t 25 2\n" + mask69({19, 21}) + "0 5 6\n" + mask69({19, 21}) + "1 7 8\n", "both.fap");
  EXPECT_EQ(both.frames[1].value[18], 7);
  EXPECT_EQ(both.frames[1].value[20], 8);
  ASSERT_EQ(both.notes.size(), 1u);
  EXPECT_NE(both.notes[0].find("both.fap:2: a 69-flag mask line read as FAPs 1-68, then one extra flag"),
            std::string::npos)
      << both.notes[0];
}

TEST(FapFile, ShortenedVisemesAndExpressionsReadTheOneWayTheyCan) {
  const std::string head = "2.1 t 25 1\n";
  // FAP 1 as select1 select2 blend (no def), and as select1 alone (that viseme, whole).
  FapStream s = parseFap(head + mask({1, 3}) + "0 10 2 40 77\n", "v3.fap");
  EXPECT_EQ(s.frames[0].viseme.select1, 10);
  EXPECT_EQ(s.frames[0].viseme.select2, 2);
  EXPECT_EQ(s.frames[0].viseme.blend, 40);
  EXPECT_EQ(s.frames[0].value[2], 77);
  s = parseFap(head + mask({1}) + "0 7\n", "v1.fap");
  EXPECT_EQ(s.frames[0].viseme.select1, 7);
  EXPECT_EQ(s.frames[0].viseme.blend, 63);
  // FAP 2 as 5 (no def), 4 (no init, def) and 2 (the first expression alone).
  s = parseFap(head + mask({2}) + "0 1 50 4 20 1\n", "e5.fap");
  EXPECT_EQ(s.frames[0].expression.intensity2, 20);
  EXPECT_TRUE(s.frames[0].expression.initFace);
  s = parseFap(head + mask({2, 3}) + "0 1 50 4 20 -30\n", "e4.fap");
  EXPECT_EQ(s.frames[0].expression.select2, 4);
  EXPECT_EQ(s.frames[0].value[2], -30);
  s = parseFap(head + mask({2}) + "0 3 60\n", "e2.fap");
  EXPECT_EQ(s.frames[0].expression.select1, 3);
  EXPECT_EQ(s.frames[0].expression.intensity1, 60);
  EXPECT_EQ(s.frames[0].expression.intensity2, 0);
  // Both shortened to their least (1 + 2 values): one reading.
  s = parseFap(head + mask({1, 2}) + "0 4 2 55\n", "both.fap");
  EXPECT_EQ(s.frames[0].viseme.select1, 4);
  EXPECT_EQ(s.frames[0].expression.select1, 2);
  EXPECT_EQ(s.frames[0].expression.intensity1, 55);
  // The standard reading wins where it fits.
  s = parseFap(head + mask({1, 2}) + "0 1 2 30 0 3 40 5 10 0 0\n", "full.fap");
  EXPECT_EQ(s.frames[0].expression.intensity2, 10);
  // 5 values for both: FAP 1 with 1 and FAP 2 with 4, or 3 and 2 — refused, naming the line.
  const std::string ambiguous = formatError(head + mask({1, 2}) + "0 1 2 3 4 5\n");
  EXPECT_NE(ambiguous.find("t.fap:3:"), std::string::npos) << ambiguous;
  EXPECT_NE(ambiguous.find("ambiguous"), std::string::npos) << ambiguous;
  // A count no reading fits (FAP 1 with 2 values).
  EXPECT_NE(formatError(head + mask({1}) + "0 1 2\n").find("t.fap:3: expected 5 numbers"), std::string::npos);
  // Values out of their range stay refused in every reading.
  EXPECT_NE(formatError(head + mask({1}) + "0 1 2 99\n").find("viseme blend must be 0..63"), std::string::npos);
  EXPECT_NE(formatError(head + mask({2}) + "0 1 70\n").find("expression intensity must be 0..63"), std::string::npos);
}

TEST(FapFile, MalformedFilesAreClearErrors) {
  const std::string head = "2.1 t 25 2\n";
  EXPECT_NE(formatError(head + mask({3}) + "0 10\n" + mask({3})).find("truncated"), std::string::npos);
  EXPECT_NE(formatError(head + mask({3}) + "0 10\n").find("declares 2 frames"), std::string::npos);
  EXPECT_NE(formatError(head + mask({3, 4}) + "0 10\n" + mask({3}) + "1 5\n").find("t.fap:3:"), std::string::npos);
  EXPECT_NE(formatError(head + mask({3}) + "0 ten\n" + mask({3}) + "1 5\n").find("'ten'"), std::string::npos);
  EXPECT_NE(formatError(head + "0 1 2\n0\n").find("68 flags"), std::string::npos);
  formatError("2.1 t 25 99999999999\n");          // huge frame count: refused up front
  formatError("2.1 t 0 1\n" + mask({}) + "0\n");  // zero fps
  formatError("2.1 t 25 1.5\n");                  // fractional frame count
  formatError("2.1 25 1\n");                      // header too short
  formatError(head + std::string(67 * 2, '0') + "2\n0\n");
  formatError(head + mask({3}) + "0 1e300\n" + mask({3}) + "1 0\n");  // out of range
  formatError(head + mask({1}) + "0 15 0 0 0\n" + mask({}) + "1\n");  // viseme 15 does not exist
  formatError("");
  formatError("# only comments\n");
  FapLimits small;
  small.maxFrames = 1;
  EXPECT_NE(formatError(head, small).find("limit"), std::string::npos);
}

TEST(FapFile, MutatedFilesNeverCrash) {
  const std::string base = readTextFile((kXface / "pride.fap").string());
  std::mt19937 rng(11);
  const std::string alphabet = "0123456789 -\n\t#.x";
  size_t parsed = 0, rejected = 0;
  for (int i = 0; i < 300; ++i) {
    std::string text = base;
    for (int k = 0; k < 1 + int(rng() % 8); ++k) {
      const size_t at = rng() % text.size();
      switch (rng() % 3) {
        case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
        case 1: text.erase(at, 1 + rng() % 40); break;
        default: text.insert(at, std::string(1 + rng() % 5, alphabet[rng() % alphabet.size()])); break;
      }
    }
    try {
      parseFap(text, "m.fap");
      ++parsed;
    } catch (const Error&) {
      ++rejected;
    }
  }
  EXPECT_EQ(parsed + rejected, 300u);
  EXPECT_GT(rejected, 200u);
}

TEST(Fapu, ComesFromTheNeutralFace) {
  const Fapu u = computeFapu(generic());
  EXPECT_FLOAT_EQ(u.IRISD * 1024.0f, generic().point({3, 1}).y - generic().point({3, 3}).y);
  EXPECT_FLOAT_EQ(u.ES * 1024.0f, generic().point({3, 5}).x - generic().point({3, 6}).x);
  EXPECT_FLOAT_EQ(u.MW * 1024.0f, generic().point({8, 3}).x - generic().point({8, 4}).x);
  EXPECT_GT(u.ENS, u.MNS);  // eyes to nose is longer than nose to mouth
  EXPECT_FLOAT_EQ(Fapu::AU, 1e-5f);
  EXPECT_GT(u.ES * 1024.0f, 0.04f);  // ~6 cm between the pupils
  EXPECT_LT(u.ES * 1024.0f, 0.08f);
}

TEST(HighLevel, VisemesAndExpressionsExpandWithBlendAndIntensity) {
  FapFrame f;
  f.mask[0] = true;
  f.viseme = {10, 14, 63, true};  // all A:
  FapValues state{};
  EXPECT_FLOAT_EQ(expandFrame(f, state)[2], visemeFaps(10)[2]);
  f.viseme.blend = 0;  // all U
  EXPECT_FLOAT_EQ(expandFrame(f, state)[5], visemeFaps(14)[5]);
  f.mask[0] = false;
  f.mask[1] = true;
  f.expression = {1, 63, 0, 0, false, true};
  EXPECT_FLOAT_EQ(expandFrame(f, state)[11], expressionFaps(1)[11]);  // joy raises the corner (FAP 12)
  f.expression.intensity1 = 21;
  EXPECT_NEAR(expandFrame(f, state)[11], expressionFaps(1)[11] / 3.0f, 1e-3f);
  EXPECT_GT(expressionFaps(1)[11], 0.0f);
  EXPECT_LT(expressionFaps(2)[11], 0.0f);  // sadness lowers it
  EXPECT_GT(expressionFaps(6)[2], 0.0f);   // surprise opens the jaw
  // Unmasked low-level FAPs keep their last value.
  FapFrame a, b;
  a.mask[18] = true;
  a.value[18] = 500;
  FapValues s{};
  expandFrame(a, s);
  EXPECT_FLOAT_EQ(expandFrame(b, s)[18], 500.0f);
}

TEST(AnimationRig, JawEyelidsAndHeadMoveTheRightVertices) {
  const AnimationRig rig = buildAnimationRig(generic());
  auto vertexOf = [&](FdpId id) { return size_t(generic().fdpVertex[fdpIndex(id)]); };
  const size_t chin = vertexOf({2, 1}), brow = vertexOf({4, 3}), lid = vertexOf({3, 1}), nose = vertexOf({9, 3});
  FapValues v{};
  v[2] = 512;  // open_jaw
  std::vector<glm::vec3> p = deformSkin(generic(), rig, v);
  const float expected = 512.0f * rig.fapu.MNS;
  EXPECT_NEAR(generic().skin.vertices[chin].position.y - p[chin].y, expected, 0.25f * expected);
  EXPECT_LT(glm::length(p[brow] - generic().skin.vertices[brow].position), 1e-6f);
  // A blink: the upper lid comes down by IRISD0, over the eyeball (same distance from its centre).
  v = {};
  v[18] = 1024;
  p = deformSkin(generic(), rig, v);
  const glm::vec3 before = generic().skin.vertices[lid].position;
  EXPECT_NEAR(before.y - p[lid].y, rig.fapu.IRISD * 1024.0f, 0.3f * rig.fapu.IRISD * 1024.0f);
  EXPECT_NEAR(glm::length(p[lid] - generic().leftEyeCenter), glm::length(before - generic().leftEyeCenter), 1e-5f);
  EXPECT_LT(glm::length(p[nose] - generic().skin.vertices[nose].position), 1e-6f);
  // Head yaw turns the nose to the person's left about 7.1; the bottom of the neck stays.
  v = {};
  v[48] = 20000;  // 0.2 rad
  p = deformSkin(generic(), rig, v);
  EXPECT_GT(p[nose].x, generic().skin.vertices[nose].position.x + 0.01f);
  size_t lowest = 0;
  for (size_t i = 0; i < p.size(); ++i)
    if (generic().skin.vertices[i].position.y < generic().skin.vertices[lowest].position.y) lowest = i;
  EXPECT_LT(glm::length(p[lowest] - generic().skin.vertices[lowest].position), 1e-4f);
  // Every rig influence points at a real FAP.
  for (const auto& inf : rig.influences)
    for (int k = 0; k < 8; ++k) EXPECT_LE(inf.fap[k / 4][k % 4], 68u);
}

#include "pipeline/fap_clock.h"

TEST(FapClock, PlaysAtTheStreamRateWithSpeedPauseStepAndLoop) {
  FapClock c(25.0, 100);
  c.advance(1.0);
  EXPECT_EQ(c.frame(), 25u);
  c.setSpeed(2.0);
  c.advance(0.5);
  EXPECT_EQ(c.frame(), 50u);
  c.setPaused(true);
  c.advance(10.0);
  EXPECT_EQ(c.frame(), 50u);
  c.step(-51);
  EXPECT_EQ(c.frame(), 99u);  // stepping wraps
  c.setPaused(false);
  c.setSpeed(1.0);
  c.advance(0.2);
  EXPECT_EQ(c.frame(), 4u);  // looped past the end
  c.setLoop(false);
  c.advance(100.0);
  EXPECT_EQ(c.frame(), 99u);  // without looping it stays on the last frame
  EXPECT_TRUE(c.finished());
}

// The mouth interior: teeth, cavity and tongue inside the lips; the jaw takes
// the lower teeth and the tongue down, not the upper teeth; the tongue FAPs
// move the tongue only.
TEST(AnimationRig, MouthInteriorFollowsJawAndTongue) {
  const GenericHead& head = generic();
  const MouthInterior mouth = buildMouthInterior(head);
  const AnimationRig rig = buildAnimationRig(head);
  ASSERT_EQ(rig.mouthInfluences.size(), mouth.mesh.vertices.size());
  ASSERT_EQ(mouth.part.size(), mouth.mesh.vertices.size());
  size_t counts[4] = {};
  const glm::vec3 l = head.point({8, 3}), r = head.point({8, 4});
  const float lipZ = std::max(head.point({8, 1}).z, head.point({8, 2}).z);
  for (size_t v = 0; v < mouth.mesh.vertices.size(); ++v) {
    ++counts[size_t(mouth.part[v])];
    const glm::vec3& p = mouth.mesh.vertices[v].position;
    // Inside the mouth: behind the lips, within a little of the corners, near the lip line.
    EXPECT_LT(p.z, lipZ) << v;
    EXPECT_LT(std::abs(p.x), 1.3f * std::abs(l.x - r.x)) << v;
    EXPECT_LT(std::abs(p.y - l.y), 0.04f) << v;
  }
  for (size_t k = 0; k < 4; ++k) EXPECT_GT(counts[k], 20u) << k;
  auto centroid = [&](const std::vector<glm::vec3>& p, MouthPart part) {
    glm::vec3 c(0.0f);
    size_t n = 0;
    for (size_t v = 0; v < p.size(); ++v)
      if (mouth.part[v] == part) c += p[v], ++n;
    return c / float(n);
  };
  std::vector<glm::vec3> rest;
  for (const Vertex& vx : mouth.mesh.vertices) rest.push_back(vx.position);
  FapValues v{};
  v[2] = 1024;  // open_jaw
  const std::vector<glm::vec3> open = deformMouth(mouth, rig, v);
  const std::vector<glm::vec3> skin = deformSkin(head, rig, v);
  const size_t chin = size_t(head.fdpVertex[fdpIndex({2, 1})]);
  const float chinDrop = head.skin.vertices[chin].position.y - skin[chin].y;
  EXPECT_GT(chinDrop, 0.01f);
  EXPECT_NEAR(centroid(rest, MouthPart::LowerTeeth).y - centroid(open, MouthPart::LowerTeeth).y, chinDrop,
              0.5f * chinDrop);  // the lower teeth ride on the jaw
  EXPECT_GT(centroid(rest, MouthPart::Tongue).y - centroid(open, MouthPart::Tongue).y, 0.3f * chinDrop);
  EXPECT_LT(glm::length(centroid(rest, MouthPart::UpperTeeth) - centroid(open, MouthPart::UpperTeeth)), 1e-6f);
  // Raising the tongue tip lifts the front of the tongue more than its root, and nothing else.
  v = {};
  v[43] = 400;  // raise_tongue_tip
  const std::vector<glm::vec3> raised = deformMouth(mouth, rig, v);
  float tipLift = 0.0f, rootLift = 1.0f;
  for (size_t i = 0; i < raised.size(); ++i) {
    const float lift = raised[i].y - rest[i].y;
    if (mouth.part[i] != MouthPart::Tongue) {
      EXPECT_LT(std::abs(lift), 1e-7f) << i;
    } else if (mouth.tongueTip[i] > 0.9f) {
      tipLift = std::max(tipLift, lift);
    } else if (mouth.tongueTip[i] < 0.05f) {
      rootLift = std::min(rootLift, lift);
    }
  }
  EXPECT_GT(tipLift, 0.5f * 400.0f * rig.fapu.MNS);
  EXPECT_LT(rootLift, 0.1f * tipLift);
  // Head yaw turns the mouth with the head.
  v = {};
  v[48] = 20000;
  const std::vector<glm::vec3> turned = deformMouth(mouth, rig, v);
  EXPECT_GT(centroid(turned, MouthPart::UpperTeeth).x, centroid(rest, MouthPart::UpperTeeth).x + 0.005f);
}

// The base mesh's lips are a slit whose two sides coincide (and a closed bag
// behind them); the generic head keeps the sides apart and drops the bag, so
// the mouth is one opening from corner to corner, and opening the jaw
// stretches no skin across it.
TEST(GenericHeadMouth, LipsOpenFromCornerToCorner) {
  const GenericHead& head = generic();
  const glm::vec3 l = head.point({8, 3}), r = head.point({8, 4});
  const float lineY = 0.5f * (head.point({2, 2}).y + head.point({2, 3}).y);
  size_t mouthLoops = 0;
  for (const auto& loop : boundaryLoops(head.skin)) {
    Bounds b;
    for (uint32_t v : loop) b.add(head.skin.vertices[v].position);
    if (std::abs(b.center().y - lineY) < 0.005f && b.size().x > 0.9f * std::abs(l.x - r.x)) ++mouthLoops;
  }
  EXPECT_EQ(mouthLoops, 1u);
  const AnimationRig rig = buildAnimationRig(head);
  FapValues v{};
  v[2] = 1024;  // open_jaw
  const std::vector<glm::vec3> open = deformSkin(head, rig, v);
  float worst = 0.0f;
  for (size_t t = 0; t < head.skin.indices.size(); t += 3) {
    glm::vec3 m(0.0f);
    for (size_t c = 0; c < 3; ++c) m += head.skin.vertices[head.skin.indices[t + c]].position / 3.0f;
    if (std::abs(m.x) > std::abs(l.x - r.x) || std::abs(m.y - lineY) > 0.01f) continue;
    for (size_t c = 0; c < 3; ++c) {
      const uint32_t a = head.skin.indices[t + c], b = head.skin.indices[t + (c + 1) % 3];
      const float rest = glm::length(head.skin.vertices[a].position - head.skin.vertices[b].position);
      worst = std::max(worst, glm::length(open[a] - open[b]) - rest);
    }
  }
  const size_t chin = size_t(head.fdpVertex[fdpIndex({2, 1})]);
  const float drop = head.skin.vertices[chin].position.y - open[chin].y;
  EXPECT_GT(drop, 0.01f);
  // Skin across a sealed mouth stretches by the whole opening (more than the chin drops); the
  // open mouth only stretches the lips towards their corners, as lips do.
  EXPECT_LT(worst, 0.9f * drop) << "skin stretched across the mouth";
}

// Rounded visemes (O, U) round and push the lips; the nose and the cheeks
// above the nostrils stay where they are (the lip FAPs' reach is confined by
// the head's regions).
TEST(AnimationRig, RoundedVisemesLeaveTheNoseAndUpperCheeksStill) {
  const AnimationRig rig = buildAnimationRig(generic());
  const float noseBase = generic().point({9, 15}).y;
  for (int viseme : {13, 14}) {
    const std::vector<glm::vec3> p = deformSkin(generic(), rig, visemeFaps(viseme));
    float nose = 0.0f, cheeks = 0.0f;
    size_t counted = 0;
    for (size_t v = 0; v < p.size(); ++v) {
      const float moved = glm::length(p[v] - generic().skin.vertices[v].position);
      const Region r = generic().region[v];
      if (r == Region::Nose) nose = std::max(nose, moved), ++counted;
      if ((r == Region::LeftCheek || r == Region::RightCheek) && generic().skin.vertices[v].position.y > noseBase)
        cheeks = std::max(cheeks, moved);
    }
    EXPECT_GT(counted, 50u);
    EXPECT_LE(nose, 0.0005f) << "viseme " << viseme;
    EXPECT_LE(cheeks, 0.0005f) << "viseme " << viseme;
    const auto lip = size_t(generic().fdpVertex[fdpIndex({8, 1})]);
    EXPECT_GT(glm::length(p[lip] - generic().skin.vertices[lip].position), 0.001f) << "the lips must move";
  }
}

// The mouth interior is built once per head: the assets make it and the rig
// (and through it the glTF export) animates that same one.
TEST(AnimationRig, SharesTheHeadsMouthInteriorWithItsAssets) {
  const HeadAssets assets = headAssetsFor(generic(), CylinderProjection::fit(generic().skin));
  ASSERT_TRUE(assets.mouthInterior);
  ASSERT_TRUE(assets.mouth);
  EXPECT_EQ(assets.mouth->vertices.size(), assets.mouthInterior->mesh.vertices.size());
  const AnimationRig rig = buildAnimationRig(generic(), assets.mouthInterior);
  EXPECT_EQ(rig.mouth.get(), assets.mouthInterior.get());
  EXPECT_EQ(rig.mouthInfluences.size(), assets.mouth->vertices.size());
  // Without one given, the rig builds its own, the same shape.
  const AnimationRig own = buildAnimationRig(generic());
  ASSERT_TRUE(own.mouth);
  EXPECT_NE(own.mouth.get(), assets.mouthInterior.get());
  EXPECT_EQ(own.mouth->mesh.vertices.size(), assets.mouth->vertices.size());
}
