// The generic head derived from the MakeHuman mesh, checked anatomically.
#include "head/generic_head.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/mesh_import.h"
#include "mesh/mesh_ops.h"

#include <filesystem>
#include <unistd.h>

#include <gtest/gtest.h>

#include <set>

using namespace facestyler;

namespace {
const GenericHead& head() {
  static const GenericHead h = loadMakeHumanHead();
  return h;
}
glm::vec3 P(int g, int i) { return head().point({uint8_t(g), uint8_t(i)}); }
}  // namespace

TEST(GenericHead, IsHeadAndNeckWithinTheTriangleBudget) {
  EXPECT_LE(head().skin.triangleCount(), 10000u);
  EXPECT_GT(head().skin.triangleCount(), 4000u);
  EXPECT_EQ(head().region.size(), head().skin.vertices.size());
  EXPECT_GT(head().leftEye.vertices.size(), 100u);
  EXPECT_FALSE(head().eyeTexture.empty());
  // Open boundaries: the neck cut, the two eye openings and the mouth.
  EXPECT_EQ(boundaryLoops(head().skin).size(), 4u);
}

TEST(GenericHead, NoseTipIsTheMostForwardMidlinePoint) {
  for (const Vertex& v : head().skin.vertices)
    if (std::abs(v.position.x) < 0.01f) EXPECT_LE(v.position.z, P(9, 3).z + 1e-6f);
  EXPECT_NEAR(P(9, 3).x, 0.0f, 0.002f);
}

TEST(GenericHead, ChinBottomIsTheLowestPointOfTheFace) {
  for (const FdpInfo& f : faceFdps()) {
    if (f.id.group == 7 || f.id.group == 10 || f.id == FdpId{2, 13} || f.id == FdpId{2, 14} || f.id == FdpId{2, 1}) continue;
    EXPECT_GT(head().point(f.id).y, P(2, 1).y) << toString(f.id);
  }
  EXPECT_NEAR(P(2, 1).x, 0.0f, 0.002f);
  EXPECT_LT(P(2, 1).z, P(2, 10).z);  // under the chin boss
}

TEST(GenericHead, PupilsAreTheFrontOfTheEyes) {
  EXPECT_GT(P(3, 5).x, 0.0f);  // person's left on +x
  EXPECT_LT(P(3, 6).x, 0.0f);
  EXPECT_NEAR(P(3, 5).x, head().leftEyeCenter.x, 0.003f);
  EXPECT_NEAR(P(3, 5).y, head().leftEyeCenter.y, 0.003f);
  EXPECT_GT(P(3, 5).z, head().leftEyeCenter.z);
  // Between the eyelids and the corners.
  EXPECT_LT(P(3, 3).y, P(3, 5).y + 0.003f);
  EXPECT_GT(P(3, 1).y, P(3, 3).y);
  EXPECT_GT(P(3, 7).x, P(3, 5).x);
  EXPECT_LT(P(3, 11).x, P(3, 5).x);
}

TEST(GenericHead, EarPointsAreOnTheEars) {
  for (int i = 1; i <= 10; ++i) {
    const glm::vec3 p = P(10, i);
    EXPECT_GT(std::abs(p.x), 0.06f) << "10." << i;
    EXPECT_EQ(p.x > 0, i % 2 == 1) << "10." << i << " on the wrong side";
    EXPECT_LT(p.z, P(3, 7).z - 0.04f) << "10." << i << " should be behind the eyes";
    const Region r = head().region[size_t(head().fdpVertex[fdpIndex({10, uint8_t(i)})])];
    if (i <= 6) EXPECT_TRUE(r == Region::LeftEar || r == Region::RightEar) << "10." << i << " in " << toString(r);
  }
  EXPECT_GT(P(10, 1).y, P(10, 5).y);
}

TEST(GenericHead, FaceIsOrderedTopToBottom) {
  EXPECT_GT(P(11, 4).y, P(11, 1).y);
  EXPECT_GT(P(11, 1).y, P(4, 3).y);
  EXPECT_GT(P(4, 3).y, P(3, 5).y);
  EXPECT_GT(P(3, 5).y, P(9, 3).y);
  EXPECT_GT(P(9, 3).y, P(9, 15).y);
  EXPECT_GT(P(9, 15).y, P(8, 1).y);
  EXPECT_GT(P(8, 1).y, P(2, 2).y);
  EXPECT_GE(P(2, 2).y, P(2, 3).y);
  EXPECT_GT(P(2, 3).y, P(8, 2).y);
  EXPECT_GT(P(8, 2).y, P(2, 10).y);
  EXPECT_GT(P(8, 3).x, P(2, 4).x);
  EXPECT_LT(P(11, 6).z, P(10, 3).z);  // back of skull behind the ears
}

TEST(GenericHead, MirroredPointsAreSymmetric) {
  for (const FdpInfo& f : faceFdps()) {
    const glm::vec3 a = head().point(f.id), b = head().point(mirrorFdp(f.id));
    EXPECT_NEAR(a.x, -b.x, 0.004f) << toString(f.id);
    EXPECT_NEAR(a.y, b.y, 0.004f) << toString(f.id);
    EXPECT_NEAR(a.z, b.z, 0.004f) << toString(f.id);
  }
}

TEST(GenericHead, PlacedPointsAreDistinct) {
  std::set<std::tuple<float, float, float>> seen;
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    const glm::vec3 p = head().fdp[i];
    EXPECT_TRUE(seen.insert({p.x, p.y, p.z}).second) << toString(faceFdps()[i].id) << " shares a position";
  }
}

TEST(GenericHead, EveryRegionIsLabelledAndLipsAreOrdered) {
  std::array<size_t, kRegionCount> count{};
  std::array<float, kRegionCount> meanY{};
  for (size_t i = 0; i < head().region.size(); ++i) {
    count[size_t(head().region[i])]++;
    meanY[size_t(head().region[i])] += head().skin.vertices[i].position.y;
  }
  for (size_t r = 0; r < kRegionCount; ++r) {
    EXPECT_GT(count[r], 5u) << toString(Region(r));
    meanY[r] /= float(std::max<size_t>(count[r], 1));
  }
  EXPECT_GT(meanY[size_t(Region::UpperLip)], meanY[size_t(Region::LowerLip)]);
  EXPECT_GT(meanY[size_t(Region::LowerLip)], meanY[size_t(Region::Jaw)]);
  EXPECT_GT(meanY[size_t(Region::LeftUpperEyelid)], meanY[size_t(Region::LeftLowerEyelid)]);
  EXPECT_GT(meanY[size_t(Region::Skull)], meanY[size_t(Region::Neck)]);
}

TEST(GenericHead, MissingFileIsAClearError) {
  EXPECT_THROW(loadMakeHumanHead("/nonexistent/human.zae"), std::exception);
}

TEST(GenericHead, AnotherHeadLoadsFromAMeshAndASemanticFile) {
  // The MakeHuman head written out as OBJ + semantics, then read back like any other head.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("facestyler_head_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  writeObj(dir / "head.obj", {{"skin", &head().skin}, {"left_eye", &head().leftEye}, {"right_eye", &head().rightEye}});
  writeSemantics(dir / "head.semantics.json", head());
  const GenericHead other = loadGenericHead(dir / "head.obj", dir / "head.semantics.json");
  EXPECT_EQ(other.skin.triangleCount(), head().skin.triangleCount());
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    EXPECT_LT(glm::length(other.fdp[i] - head().fdp[i]), 1e-5f) << toString(faceFdps()[i].id);
    EXPECT_EQ(other.fdpVertex[i] >= 0, head().fdpVertex[i] >= 0) << toString(faceFdps()[i].id);
  }
  EXPECT_LT(glm::length(other.leftEyeCenter - head().leftEyeCenter), 1e-5f);
  size_t jaw = 0;
  for (Region r : other.region) jaw += r == Region::Jaw;
  EXPECT_GT(jaw, 50u);
  // A broken semantic file names itself.
  writeFileAtomically(dir / "bad.json", "{\"format\": \"facestyler-head-semantics\", \"version\": 1, \"fdp\": {}}");
  try {
    loadGenericHead(dir / "head.obj", dir / "bad.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json:1: feature point 2.1 is missing"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}
