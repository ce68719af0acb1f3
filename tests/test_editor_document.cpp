// The editor's document model: undo/redo, drags as one step, edits in a view
// keeping one 3D position per point, mirroring, groups and search, and saving.
#include "document.h"
#include "point_groups.h"
#include "view_edit.h"

#include "calibration/calibrate.h"
#include "core/error.h"
#include "hair/hair_mesh.h"
#include "head/generic_head.h"

#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include <filesystem>
#include <fstream>
#include <set>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace facestyler;
using namespace facestyler::editor;

namespace {

constexpr int kSize = 512;  // every test view's photograph, pixels

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("facestyler_editor_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A front and a left view of a head 0.25 units high, orthographic; points on a
// grid so every one is distinct.
DocumentState twoViews() {
  DocumentState s;
  View front = viewCenteredOn(glm::vec3(0.0f), glm::vec3(0, 0, 1), 0.3f);
  front.name = "front";
  front.fdp = "points.fdp";
  front.image = "photos/front.png";
  View left = viewCenteredOn(glm::vec3(0.0f), glm::vec3(1, 0, 0), 0.3f);
  left.name = "left";
  left.fdp = "points.fdp";
  left.image = "photos/left.png";
  s.project.views = {front, left};
  int n = 0;
  for (auto& p : s.fdp.points.face) {
    const int column = n % 9, row = n / 9;
    p = glm::vec3(0.01f * float(column - 4), 0.01f * float(row - 4), 0.05f + 0.001f * float(n));
    ++n;
  }
  for (auto& p : s.fdp.points.hair) {
    p = glm::vec3(0.02f * float(n % 7 - 3), 0.1f + 0.001f * float(n), -0.01f * float(n % 5));
    ++n;
  }
  // Mirror pairs where the tests need them: 3.5 on the left, 3.6 its image.
  s.fdp.points[FdpId{3, 5}] = glm::vec3(0.035f, 0.025f, 0.08f);  // off the grid
  s.fdp.points[FdpId{3, 6}] = glm::vec3(-0.035f, 0.025f, 0.08f);
  return s;
}

ViewCamera camera(const DocumentState& s, size_t view) { return makeViewCamera(s.project.views[view], kSize, kSize); }

void movePoint(DocumentState& s, size_t view, FdpId id, glm::vec2 pixels, bool mirror = false) {
  ImageTransform t;
  t.translate = pixels;
  const FdpId ids[] = {id};
  transformPoints(s.fdp.points, ids, camera(s, view), t, mirror);
}

constexpr FdpId kNoseTip{9, 3};

}  // namespace

TEST(EditorDocument, UndoesAndRedoesMoreThanAHundredSteps) {
  Document doc(scratch("undo") / "p.fsp", twoViews());
  const DocumentState original = doc.state();
  for (int i = 0; i < 150; ++i) doc.edit("move 9.3", [](DocumentState& s) { movePoint(s, 0, kNoseTip, {1.0f, 0.0f}); });
  ASSERT_EQ(doc.history().size(), 150u);
  const DocumentState last = doc.state();
  EXPECT_NEAR(camera(last, 0).pixelOf(last.fdp.points.at(kNoseTip)).x -
                  camera(original, 0).pixelOf(original.fdp.points.at(kNoseTip)).x,
              150.0f, 1e-2f);
  int undone = 0;
  while (doc.undo()) ++undone;
  EXPECT_EQ(undone, 150);
  EXPECT_TRUE(doc.state() == original);
  EXPECT_FALSE(doc.dirty());
  int redone = 0;
  while (doc.redo()) ++redone;
  EXPECT_EQ(redone, 150);
  EXPECT_TRUE(doc.state() == last);
  // An edit after an undo drops what was undone.
  ASSERT_TRUE(doc.undo());
  doc.edit("rename", [](DocumentState& s) { s.project.views[1].name = "profile"; });
  EXPECT_FALSE(doc.history().canRedo());
  EXPECT_EQ(doc.history().undoLabel(), "rename");
  // An edit that changes nothing is not a step.
  doc.edit("nothing", [](DocumentState&) {});
  EXPECT_EQ(doc.history().undoLabel(), "rename");
}

TEST(EditorDocument, ADragIsOneStepAndAppliesItsTotal) {
  Document doc(scratch("drag") / "p.fsp", twoViews());
  const DocumentState start = doc.state();
  doc.beginGesture("drag 9.3");
  for (int i = 1; i <= 40; ++i)
    doc.updateGesture([&](DocumentState& s) { movePoint(s, 0, kNoseTip, {0.25f * float(i), -0.5f * float(i)}); });
  doc.endGesture();
  EXPECT_EQ(doc.history().size(), 1u);
  const glm::vec2 moved = camera(doc.state(), 0).pixelOf(doc.fdp().points.at(kNoseTip)) -
                          camera(start, 0).pixelOf(start.fdp.points.at(kNoseTip));
  EXPECT_NEAR(moved.x, 10.0f, 1e-3f);
  EXPECT_NEAR(moved.y, -20.0f, 1e-3f);
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(doc.state() == start);
  // A cancelled drag leaves nothing.
  doc.beginGesture("drag");
  doc.updateGesture([&](DocumentState& s) { movePoint(s, 0, kNoseTip, {5.0f, 5.0f}); });
  doc.cancelGesture();
  EXPECT_TRUE(doc.state() == start);
  EXPECT_FALSE(doc.history().canUndo());
}

TEST(EditorDocument, AMoveInTheSideViewChangesOnlyTheDepthTheFrontSees) {
  DocumentState s = twoViews();
  const glm::vec3 before = s.fdp.points.at(kNoseTip);
  const glm::vec2 frontBefore = camera(s, 0).pixelOf(before);
  const glm::vec2 sideBefore = camera(s, 1).pixelOf(before);
  movePoint(s, 1, kNoseTip, {12.0f, 0.0f});
  const glm::vec3 after = s.fdp.points.at(kNoseTip);
  // Where the side view was told to put it...
  EXPECT_NEAR(glm::length(camera(s, 1).pixelOf(after) - (sideBefore + glm::vec2(12.0f, 0.0f))), 0.0f, 1e-3f);
  // ...the front view still sees it where it was, and its depth changed by 12 px of the side's scale.
  EXPECT_NEAR(glm::length(camera(s, 0).pixelOf(after) - frontBefore), 0.0f, 1e-3f);
  EXPECT_NEAR(std::abs(after.z - before.z), 12.0f * 0.3f / float(kSize), 1e-5f);
  EXPECT_NEAR(after.x, before.x, 1e-6f);
  EXPECT_NEAR(after.y, before.y, 1e-6f);
}

TEST(EditorDocument, PerspectiveViewsMoveAlongTheirRaysAtTheSameDepth) {
  DocumentState s = twoViews();
  s.project.views[0].focalLength = 1.6f;
  const ViewCamera cam = camera(s, 0);
  const glm::vec3 before = s.fdp.points.at(kNoseTip);
  const glm::vec2 target = cam.pixelOf(before) + glm::vec2(-30.0f, 17.0f);
  const glm::vec3 after = cam.moveTo(before, target);
  EXPECT_NEAR(glm::length(cam.pixelOf(after) - target), 0.0f, 1e-2f);
  EXPECT_NEAR(after.z, before.z, 1e-6f);  // the front camera's depth is z
}

TEST(EditorDocument, MirroringMovesThePartnerToTheMirrorImage) {
  DocumentState s = twoViews();
  const FdpId left{3, 5}, right{3, 6};
  movePoint(s, 0, left, {8.0f, -6.0f}, true);
  const glm::vec3 l = s.fdp.points.at(left), r = s.fdp.points.at(right);
  EXPECT_NEAR(r.x, -l.x, 1e-6f);
  EXPECT_NEAR(r.y, l.y, 1e-6f);
  EXPECT_NEAR(r.z, l.z, 1e-6f);
  // Without mirroring the partner stays.
  const glm::vec3 rBefore = r;
  movePoint(s, 0, left, {3.0f, 0.0f}, false);
  EXPECT_EQ(s.fdp.points.at(right), rBefore);
  // A midline point is its own partner and simply moves.
  const glm::vec3 nose = s.fdp.points.at(kNoseTip);
  movePoint(s, 0, kNoseTip, {4.0f, 0.0f}, true);
  EXPECT_GT(s.fdp.points.at(kNoseTip).x, nose.x);
}

TEST(EditorDocument, SelectionsScaleAndRotateAboutTheirCentre) {
  DocumentState s = twoViews();
  const std::vector<FdpId> ids = findGroup("brows")->points;
  const ViewCamera cam = camera(s, 0);
  const glm::vec2 centre = *selectionCentre(s.fdp.points, ids, cam);
  std::vector<glm::vec2> before;
  before.reserve(ids.size());
  for (FdpId id : ids) before.push_back(cam.pixelOf(s.fdp.points.at(id)));
  ImageTransform t;
  t.pivot = centre;
  t.scale = 2.0f;
  t.rotate = glm::half_pi<float>();  // anticlockwise as seen: right -> up (pixel y decreases)
  transformPoints(s.fdp.points, ids, cam, t, false);
  for (size_t i = 0; i < ids.size(); ++i) {
    const glm::vec2 d0 = before[i] - centre, d1 = cam.pixelOf(s.fdp.points.at(ids[i])) - centre;
    EXPECT_NEAR(d1.x, 2.0f * d0.y, 1e-2f) << toString(ids[i]);
    EXPECT_NEAR(d1.y, -2.0f * d0.x, 1e-2f) << toString(ids[i]);
  }
  EXPECT_NEAR(glm::length(*selectionCentre(s.fdp.points, ids, cam) - centre), 0.0f, 1e-2f);
}

TEST(EditorDocument, PicksByClickAndByBox) {
  const DocumentState s = twoViews();
  const ViewCamera cam = camera(s, 0);
  const std::vector<FdpId> all = allPoints();
  const glm::vec2 at = cam.pixelOf(s.fdp.points.at(kNoseTip));
  EXPECT_EQ(pick(s.fdp.points, all, cam, at + glm::vec2(1.0f, -1.0f), 3.0f), kNoseTip);
  EXPECT_FALSE(pick(s.fdp.points, all, cam, glm::vec2(-100.0f), 5.0f).has_value());
  const std::vector<FdpId> boxed = pickBox(s.fdp.points, all, cam, at - glm::vec2(0.5f), at + glm::vec2(0.5f));
  ASSERT_EQ(boxed.size(), 1u);
  EXPECT_EQ(boxed[0], kNoseTip);
  EXPECT_EQ(pickBox(s.fdp.points, all, cam, glm::vec2(-1e4f), glm::vec2(1e4f)).size(), all.size());
}

TEST(EditorDocument, GroupsCoverEveryPointAndSearchReadsTheCatalogue) {
  std::set<std::string> face, hairBySlice, hairByStrip;  // by name ("9.3")
  for (const PointGroup& g : pointGroups()) {
    EXPECT_FALSE(g.points.empty()) << g.name;
    for (FdpId id : g.points) {
      const std::string name = toString(id);
      if (g.name.starts_with("hair slice")) {
        hairBySlice.insert(name);
      } else if (g.name.starts_with("hair strip")) {
        hairByStrip.insert(name);
      } else {
        EXPECT_TRUE(face.insert(name).second) << name << " in two face groups";
      }
    }
  }
  EXPECT_EQ(face.size(), kFaceFdpCount);
  EXPECT_EQ(hairBySlice.size(), kHairPointCount);
  EXPECT_EQ(hairByStrip.size(), kHairPointCount);
  EXPECT_EQ(findGroup("eyes")->points.size(), 14u);
  EXPECT_EQ(findGroup("hair slice 26")->points.size(), 1u);
  EXPECT_EQ(findGroup("nowhere"), nullptr);

  EXPECT_EQ(searchPoints("nose tip"), std::vector<FdpId>{kNoseTip});
  EXPECT_EQ(searchPoints("Nose TIP"), std::vector<FdpId>{kNoseTip});
  const std::vector<FdpId> pupils = searchPoints("pupil");
  EXPECT_EQ(pupils, (std::vector<FdpId>{{3, 5}, {3, 6}}));
  EXPECT_EQ(searchPoints("").size(), kFaceFdpCount + kHairPointCount);
  EXPECT_TRUE(searchPoints("xyzzy").empty());
  const std::vector<FdpId> strip7 = searchPoints("strip 7");
  EXPECT_FALSE(strip7.empty());
  for (FdpId id : strip7) EXPECT_TRUE(isHairPoint(id) && id.index == 7) << toString(id);
}

TEST(EditorDocument, HairMirrorPairsAreMirrorImagesOnTheGenericHead) {
  static const GenericHead generic = loadMakeHumanHead();
  const auto hair = fitHairHemisphere(generic);
  const float size = headSize(generic);
  for (size_t i = 0; i < kHairPointCount; ++i) {
    const FdpId id = hairPoints()[i];
    const FdpId partner = mirrorPoint(id);
    ASSERT_TRUE(hairPointIndex(partner).has_value()) << toString(id) << " -> " << toString(partner);
    EXPECT_EQ(mirrorPoint(partner), id);
    const glm::vec3 p = hair[i], q = hair[*hairPointIndex(partner)];
    EXPECT_LT(glm::length(glm::vec3(-p.x, p.y, p.z) - q), 0.02f * size) << toString(id) << " / " << toString(partner);
  }
}

TEST(EditorDocument, SavesBothFilesAndSaveAsKeepsThePhotographsFound) {
  const fs::path dir = scratch("save");
  fs::create_directories(dir / "photos");
  std::ofstream(dir / "photos" / "front.png") << "not read here";
  Document doc(dir / "p.fsp", twoViews());
  doc.save();
  EXPECT_FALSE(doc.dirty());
  Document reopened = Document::open(dir / "p.fsp");
  EXPECT_TRUE(reopened.state() == doc.state());

  doc.edit("move", [](DocumentState& s) { movePoint(s, 0, kNoseTip, {3.0f, 0.0f}); });
  EXPECT_TRUE(doc.dirty());
  const fs::path other = scratch("save_as") / "deeper" / "q.fsp";
  fs::create_directories(other.parent_path());
  doc.saveAs(other);
  EXPECT_EQ(doc.path(), fs::absolute(other));
  EXPECT_TRUE(fs::exists(other.parent_path() / "q.fdp"));
  const Document copy = Document::open(other);
  EXPECT_TRUE(copy.state() == doc.state());
  EXPECT_TRUE(fs::equivalent(copy.resolve(*copy.project().views[0].image), dir / "photos" / "front.png"));
  // Undo after Save As: the photographs are still found from the new place.
  ASSERT_TRUE(doc.undo());
  EXPECT_TRUE(fs::equivalent(doc.resolve(*doc.project().views[0].image), dir / "photos" / "front.png"));
  // The old project is as it was saved.
  EXPECT_TRUE(Document::open(dir / "p.fsp").state() == reopened.state());
}

// Every write step of a save fails in turn (core/fault_injection.h, in a forked
// child): each failure names a file, leaves both files as they were and the
// document unsaved; past the last step the save succeeds.
TEST(EditorDocument, AFailedSaveChangesNoFileAndNamesIt) {
  const fs::path dir = scratch("fault");
  Document doc(dir / "p.fsp", twoViews());
  doc.save();
  const auto read = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string fspBefore = read(dir / "p.fsp"), fdpBefore = read(dir / "points.fdp");
  doc.edit("move", [](DocumentState& s) { movePoint(s, 0, kNoseTip, {3.0f, 0.0f}); });
  int failures = 0;
  for (int n = 1; n < 100; ++n) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::setenv("FACESTYLER_TEST_FAULT", ("fail@" + std::to_string(n)).c_str(), 1);
      int rc = 1;
      try {
        doc.save();
        rc = 0;
      } catch (const Error& e) {
        const std::string what = e.what();
        const bool named = what.find("p.fsp") != std::string::npos || what.find("points.fdp") != std::string::npos;
        const bool unchanged = read(dir / "p.fsp") == fspBefore && read(dir / "points.fdp") == fdpBefore;
        rc = named && unchanged && doc.dirty() ? 10 : 11;
        if (rc != 10) std::fprintf(stderr, "fail@%d: %s\n", n, e.what());
      }
      ::_exit(rc);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    if (WEXITSTATUS(status) == 0) break;
    ASSERT_EQ(WEXITSTATUS(status), 10) << "fault point " << n;
    ++failures;
  }
  EXPECT_GE(failures, 4);  // at least a write and a rename for each of the two files
  EXPECT_TRUE(Document::open(dir / "p.fsp").state() == doc.state());  // the last child's save, whole
}
