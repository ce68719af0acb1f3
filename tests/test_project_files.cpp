#include "core/error.h"
#include "project/project.h"

#include <gtest/gtest.h>

using namespace facestyler;

namespace {
std::string formatError(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Format) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected a format error";
  return {};
}

Project sampleProject(int views) {
  Project p;
  for (int i = 0; i < views; ++i) {
    View v;
    v.name = "view " + std::to_string(i);
    v.cameraPos = {std::cos(float(i)), 0.1f * float(i), std::sin(float(i))};
    v.pan = {0.1f * float(i), -0.25f, 1.0f / 3.0f};
    v.zoom = {1.5f, 1.5f, 1.0f};
    v.fdp = "shared.fdp";
    if (i != 2) {
      v.image = "photos/p" + std::to_string(i) + ".jpg";
      v.imageTranslate = {0.0123456789f * float(i), -0.5f};
      v.imageScale = {0.3f, 0.31f};
      v.imageRotate = 2.5f * float(i);
      if (i == 1) v.mask = "photos/p1_mask.png";
      if (i == 3) v.focalLength = 1.75f;
    }
    p.views.push_back(v);
  }
  return p;
}
}  // namespace

TEST(Fsp, RoundTripsAnyNumberOfViewsWithoutLoss) {
  for (int n : {1, 3, 5, 9}) {
    const Project p = sampleProject(n);
    const Project back = parseFsp(formatFsp(p), "test.fsp");
    EXPECT_EQ(back, p) << n << " views";
  }
}

TEST(Fsp, ReadsTheThesisLayoutWithCommentsAnywhere) {
  const std::string text = R"(# Comments can be anywhere in the file.

FaceStyler 1.0
# Blank lines are ignored.
View "front" =
{
cameraPos = { 0 0 1 } # relative to origin (0, 0, 0)
pan = { 0 0 0 } # translation

zoom = { 1 1 1 } # scale
fdp = "bernie.fdp" # shared between all views
image = "front.jpg" # optional
imageTranslate = { 0.01 1.55 } # only present if image exists
imageScale = { 0.3 0.3 } # only present if image exists
imageRotate = -1.5 # only present if image exists
}
View "top" = { cameraPos = { 0 1 0 } pan = { 0 0 0 } zoom = { 1 1 1 } fdp = "bernie.fdp" }
)";
  const Project p = parseFsp(text, "bernie.fsp");
  ASSERT_EQ(p.views.size(), 2u);
  EXPECT_EQ(p.views[0].image, "front.jpg");
  EXPECT_FLOAT_EQ(p.views[0].imageRotate, -1.5f);
  EXPECT_FLOAT_EQ(p.views[0].imageTranslate.y, 1.55f);
  EXPECT_FALSE(p.views[1].image.has_value());
}

TEST(Fsp, TruncatedFileNamesTheProblem) {
  const std::string e =
      formatError([] { parseFsp("FaceStyler 1.0\nView \"front\" =\n{\ncameraPos = { 0 0 1 }\n", "t.fsp"); });
  EXPECT_NE(e.find("t.fsp:"), std::string::npos) << e;
  EXPECT_NE(e.find("not closed"), std::string::npos) << e;
}

TEST(Fsp, BadNumberNamesTheLine) {
  const std::string e = formatError([] {
    parseFsp("FaceStyler 1.0\nView \"front\" = {\n  cameraPos = { 0 0 1x }\n  fdp = \"a.fdp\"\n}\n", "bad.fsp");
  });
  EXPECT_NE(e.find("bad.fsp:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("1x"), std::string::npos) << e;
}

TEST(Fsp, UnknownViewKeyNamesTheLine) {
  const std::string e = formatError(
      [] { parseFsp("FaceStyler 1.0\nView \"front\" = {\n  fdp = \"a.fdp\"\n  exposure = 3\n}\n", "k.fsp"); });
  EXPECT_NE(e.find("k.fsp:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("exposure"), std::string::npos) << e;
}

TEST(Fsp, RejectsWrongHeaderEmptyProjectAndDuplicates) {
  formatError([] { parseFsp("FaceStyler 2.0\n", "v.fsp"); });
  formatError([] { parseFsp("FaceStyler 1.0\n", "e.fsp"); });
  formatError([] { parseFsp("", "empty.fsp"); });
  formatError(
      [] { parseFsp("FaceStyler 1.0\nView \"a\" = { fdp = \"x\" }\nView \"a\" = { fdp = \"x\" }\n", "d.fsp"); });
  formatError([] { parseFsp("FaceStyler 1.0\nView \"a\" = { fdp = \"x\" fdp = \"y\" }\n", "dk.fsp"); });
  formatError([] { parseFsp("FaceStyler 1.0\nView \"a\" = { cameraPos = { 0 0 0 } fdp = \"x\" }\n", "z.fsp"); });
  formatError([] { parseFsp("FaceStyler 1.0\nView \"a\" = { image = \"unterminated }\n", "s.fsp"); });
}

TEST(Fsp, MissingFileIsAnIoError) {
  try {
    readFsp("/nonexistent/project.fsp");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Io);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/project.fsp"), std::string::npos);
  }
}

TEST(FdpFile, RoundTripsPositionsAndTextureCoordinates) {
  FdpFile f;
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    f.points.face[i] = glm::vec3(0.001f * float(i), 1.5f + 0.0001f * float(i), -0.02f * float(i));
    if (i % 3) f.faceUv[i] = glm::vec2(float(i) / 84.0f, 0.25f);
  }
  for (size_t i = 0; i < kHairPointCount; i += 2) {
    f.points.hair[i] = glm::vec3(1.0f / float(i + 1), 2.0f, 3.0f);
    f.hairUv[i] = glm::vec2(0.5f, float(i) / 101.0f);
  }
  const FdpFile back = parseFdpFile(formatFdpFile(f), "x.fdp");
  EXPECT_EQ(back.points.face, f.points.face);
  EXPECT_EQ(back.points.hair, f.points.hair);
  EXPECT_EQ(back.faceUv, f.faceUv);
  EXPECT_EQ(back.hairUv, f.hairUv);
}

TEST(FdpFile, MalformedLinesNameFileAndLine) {
  EXPECT_NE(formatError([] { parseFdpFile("FDP 1.0\n9.3 0 1\n", "a.fdp"); }).find("a.fdp:2:"), std::string::npos);
  EXPECT_NE(formatError([] { parseFdpFile("FDP 1.0\n9.3 0 1 2\n\n99.1 0 0 0\n", "b.fdp"); }).find("b.fdp:4:"),
            std::string::npos);
  EXPECT_NE(formatError([] { parseFdpFile("FDP 1.0\n9.3 0 1 2\n9.3 0 1 2\n", "c.fdp"); }).find("twice"),
            std::string::npos);
  EXPECT_NE(formatError([] { parseFdpFile("FDP 1.0\n9.3 0 one 2\n", "d.fdp"); }).find("'one'"), std::string::npos);
  EXPECT_NE(formatError([] { parseFdpFile("9.3 0 1 2\n", "e.fdp"); }).find("header"), std::string::npos);
  EXPECT_NE(formatError([] { parseFdpFile("# only a comment\n", "f.fdp"); }).find("empty"), std::string::npos);
  formatError([] { parseFdpFile("FDP 1.0\n9.3 0 1e999 2\n", "g.fdp"); });
}

TEST(Fsp, MaskAndFocalLengthAreOptionalKeys) {
  const std::string base = "FaceStyler 1.0\nView \"front\" = {\n fdp = \"a.fdp\"\n image = \"a.jpg\"\n";
  const Project plain = parseFsp(base + "}\n", "plain.fsp");
  EXPECT_FALSE(plain.views[0].mask);
  EXPECT_FALSE(plain.views[0].focalLength);  // orthographic, as the thesis's projects
  const Project both = parseFsp(base + " mask = \"a_mask.png\"\n focalLength = 2.5\n}\n", "both.fsp");
  EXPECT_EQ(both.views[0].mask, "a_mask.png");
  EXPECT_EQ(both.views[0].focalLength, 2.5f);
  for (const char* bad : {"0", "-1.5"}) {
    const std::string e = formatError([&] { parseFsp(base + " focalLength = " + bad + "\n}\n", "f.fsp"); });
    EXPECT_NE(e.find("f.fsp:5:"), std::string::npos) << e;
    EXPECT_NE(e.find("focalLength must be a positive"), std::string::npos) << e;
  }
}

// A view's role: recorded in the project (init writes it), else inferred from
// its camera; one front, which init, the bake and the editor all mean.
TEST(Fsp, ViewRolesAreRecordedOrInferredAndThereIsOneFront) {
  const auto view = [](const std::string& name, const std::string& camera, const std::string& role) {
    return "View \"" + name + "\" = {\n fdp = \"a.fdp\"\n cameraPos = { " + camera + " }\n" +
           (role.empty() ? "" : " role = \"" + role + "\"\n") + "}\n";
  };
  // A thesis project: no roles; the camera says which is which.
  const Project thesis = parseFsp("FaceStyler 1.0\n" + view("a", "1 0 0", "") + view("b", "0 0.2 1", "") +
                                      view("c", "-1 0 0.1", "") + view("d", "0 1 0", ""),
                                  "t.fsp");
  EXPECT_EQ(frontViewIndex(thesis.views), 1u);
  EXPECT_EQ(viewRole(thesis.views, 0), ViewRole::Left);
  EXPECT_EQ(viewRole(thesis.views, 1), ViewRole::Front);
  EXPECT_EQ(viewRole(thesis.views, 2), ViewRole::Right);
  EXPECT_EQ(viewRole(thesis.views, 3), ViewRole::Extra);
  // A recorded front wins over the camera, and the roles survive a round trip.
  const Project recorded =
      parseFsp("FaceStyler 1.0\n" + view("a", "0 0 1", "extra") + view("b", "0.5 0 1", "front"), "r.fsp");
  EXPECT_EQ(frontViewIndex(recorded.views), 1u);
  EXPECT_EQ(viewRole(recorded.views, 0), ViewRole::Extra);
  EXPECT_EQ(parseFsp(formatFsp(recorded), "again.fsp"), recorded);
  // Refused, with the line: an unknown role, and a second front.
  std::string e = formatError([&] { parseFsp("FaceStyler 1.0\n" + view("a", "0 0 1", "top"), "u.fsp"); });
  EXPECT_NE(e.find("u.fsp:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("not one of front, left, right, extra"), std::string::npos) << e;
  e = formatError(
      [&] { parseFsp("FaceStyler 1.0\n" + view("a", "0 0 1", "front") + view("b", "1 0 0", "front"), "two.fsp"); });
  EXPECT_NE(e.find("two.fsp:10:"), std::string::npos) << e;
  EXPECT_NE(e.find("a second front view (\"a\" is the front)"), std::string::npos) << e;
}

// Every view with a role and none the front (the editor can leave a project
// so): the camera nearest +z is the front, and its role says so.
TEST(Fsp, AProjectWithoutARecordedFrontStillHasOne) {
  View side, face;
  side.cameraPos = {1, 0, 0};
  side.role = ViewRole::Left;
  face.cameraPos = {0.1f, 0, 1};
  face.role = ViewRole::Extra;
  const std::vector<View> views{side, face};
  EXPECT_EQ(frontViewIndex(views), 1u);
  EXPECT_EQ(viewRole(views, 1), ViewRole::Front);
  EXPECT_EQ(viewRole(views, 0), ViewRole::Left);
}
