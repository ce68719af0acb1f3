// Per-vertex, per-view weights from GPU depth maps, and the view projection.
#include "bake/baker.h"
#include "projection/view_projection.h"
#include "bake/view_weights.h"
#include "view_weight.h"
#include "core/error.h"
#include "gpu/upload.h"
#include "gpu_test.h"
#include "head/generic_head.h"
#include "mesh/mesh_ops.h"

using namespace facestyler;
using facestyler::test::GpuTest;

namespace {
View sideView(const std::string& name, glm::vec3 cameraPos, const Bounds& b) {
  View v = viewCenteredOn(b.center(), cameraPos, b.size().y * 1.1f);
  v.name = name;
  return v;
}
}  // namespace

TEST(ViewProjection, FrontViewMapsModelToImage) {
  View v;
  v.cameraPos = {0, 0, 5};
  v.imageScale = {0.5f, 0.5f};                               // the image is 0.5 model units high
  v.imageTranslate = {0.1f, 1.5f};                           // its centre lies at x = 0.1, y = 1.5
  const ViewProjection p = makeViewProjection(v, 200, 100);  // aspect 2: 1.0 wide
  EXPECT_LT(glm::length(p.textureCoordinate({0.1f, 1.5f, 0.3f}) - glm::vec2(0.5f, 0.5f)), 1e-6f);
  EXPECT_LT(glm::length(p.textureCoordinate({0.6f, 1.75f, -2.0f}) - glm::vec2(1.0f, 0.0f)), 1e-6f);  // top right
  EXPECT_NEAR(p.depth({0, 0, 0.3f}) - p.depth({0, 0, 0.1f}), 0.2f, 1e-6f);  // nearer the camera = larger
  const glm::mat4 identity = p.modelFromImage * p.imageFromModel;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(identity[c][r], c == r ? 1.0f : 0.0f, 1e-6f);
}

TEST(ViewProjection, RotationAndSideViews) {
  View v;
  v.cameraPos = {1, 0, 0};  // the person's left: image right is the back of the head (-z)
  v.imageScale = {1.0f, 1.0f};
  const ViewProjection p = makeViewProjection(v, 100, 100);
  EXPECT_GT(p.textureCoordinate({0, 0, -0.2f}).x, 0.5f);
  v.imageRotate = 90.0f;
  const ViewProjection q = makeViewProjection(v, 100, 100);
  // Rotated 90 degrees anticlockwise, the image's right edge points up the head.
  EXPECT_LT(glm::length(q.textureCoordinate({0, 0.2f, 0}) - glm::vec2(0.7f, 0.5f)), 1e-5f);
  v.imageScale = {0.0f, 1.0f};
  EXPECT_THROW(makeViewProjection(v, 100, 100), Error);
}

class Weights : public GpuTest {};

TEST_F(Weights, FacingVisibilityAndBoundsDecideTheWeights) {
  const GenericHead head = loadMakeHumanHead();
  const Bounds b = boundsOf(head.skin);
  const std::vector<View> views = {sideView("front", {0, 0, 1}, b), sideView("left", {1, 0, 0}, b),
                                   sideView("right", {-1, 0, 0}, b)};
  std::vector<ViewProjection> projections;
  std::vector<BakeView> bakeViews;
  for (const View& v : views) {
    projections.push_back(makeViewProjection(v, 512, 512));
    bakeViews.push_back({projections.back(), nullptr});
  }
  Baker baker(ctx());
  const std::vector<DepthMap> maps = baker.renderDepthMaps(head.skin, bakeViews, 1024);
  ASSERT_EQ(maps.size(), 3u);
  const VertexWeights w = computeVertexWeights(head.skin, projections, maps, 0.02f, 0.004f);
  ASSERT_EQ(w.weight.size(), head.skin.vertices.size() * 3);

  // Every row sums to one (or is zero).
  for (size_t v = 0; v < head.skin.vertices.size(); ++v) {
    const float s = w.at(v, 0) + w.at(v, 1) + w.at(v, 2);
    EXPECT_TRUE(std::abs(s - 1.0f) < 1e-5f || (s == 0.0f && w.total[v] == 0.0f)) << v;
  }
  // The nose tip belongs to the front view.
  const size_t tip = size_t(head.fdpVertex[fdpIndex({9, 3})]);
  EXPECT_GT(w.at(tip, 0), 0.9f);
  // The side of the left nostril wing faces the left camera; the right camera cannot see it.
  const size_t wing = size_t(head.fdpVertex[fdpIndex({9, 1})]);
  EXPECT_EQ(w.at(wing, 2), 0.0f);
  // Left ear: the left view; never the right one (hidden behind the head).
  const size_t ear = size_t(head.fdpVertex[fdpIndex({10, 3})]);
  EXPECT_GT(w.at(ear, 1), 0.5f);
  EXPECT_EQ(w.at(ear, 2), 0.0f);
  // A vertex on the left cheek that faces the right camera a little is still hidden from it.
  size_t hiddenButFacing = 0;
  for (size_t v = 0; v < head.skin.vertices.size(); ++v) {
    const Vertex& x = head.skin.vertices[v];
    if (x.position.x > 0.02f && glm::dot(x.normal, glm::vec3(-1, 0, 0)) > 0.3f && x.position.z > 0.08f &&
        rawViewWeight(projections[2], x.position, x.normal, 0.02f) > 0.0f)
      hiddenButFacing += w.at(v, 2) == 0.0f;
  }
  EXPECT_GT(hiddenButFacing, 0u) << "visibility never removed a weight";
  // Outside the image: no weight.
  View narrow = views[0];
  narrow.imageScale = glm::vec2(0.02f);
  const ViewProjection np = makeViewProjection(narrow, 512, 512);
  EXPECT_EQ(rawViewWeight(np, head.point({11, 4}), glm::vec3(0, 0, 1), 0.02f), 0.0f);
}

// A pinhole camera: points on one ray share a texture coordinate, the image
// plane through the origin keeps the orthographic alignment, nearer points
// are deeper, and the facing direction points at the pinhole.
TEST(ViewProjection, PerspectiveCameraProjectsAlongRaysThroughThePinhole) {
  View v = viewCenteredOn({0.0f, 1.5f, 0.0f}, {0.3f, 0.1f, 1.0f}, 0.3f);
  v.imageRotate = 7.0f;
  View persp = v;
  persp.focalLength = 0.5f / 0.3f;  // the pinhole half a metre from the plane
  const ViewProjection o = makeViewProjection(v, 640, 480), p = makeViewProjection(persp, 640, 480);
  ASSERT_TRUE(p.perspective);
  EXPECT_NEAR(p.cameraDistance, 0.5f, 1e-5f);
  for (const glm::vec2 uv : {glm::vec2(0.5f), glm::vec2(0.1f, 0.8f), glm::vec2(0.9f, 0.05f)}) {
    glm::vec3 origin, dir;
    p.ray(uv, origin, dir);
    EXPECT_LT(glm::length(origin - p.cameraCentre), 1e-6f);
    for (float t : {0.3f, 0.5f, 0.7f}) EXPECT_LT(glm::length(p.textureCoordinate(origin + t * dir) - uv), 1e-4f) << t;
    // On the plane through the origin both cameras agree.
    const glm::vec3 onPlane(o.modelFromImage * glm::vec4(uv, 0.0f, 1.0f));
    EXPECT_LT(glm::length(p.textureCoordinate(onPlane) - uv), 1e-4f);
    EXPECT_GT(p.depth(origin + 0.3f * dir), p.depth(origin + 0.6f * dir));  // nearer the camera = larger
  }
  const glm::vec3 x(0.05f, 1.45f, 0.1f);
  EXPECT_LT(glm::length(p.towardsCamera(x) - glm::normalize(p.cameraCentre - x)), 1e-6f);
  EXPECT_LT(glm::length(o.towardsCamera(x) - o.forward), 1e-6f);
  // Off the plane, perspective differs from orthographic: nearer points spread out.
  const glm::vec3 nose = glm::vec3(o.modelFromImage * glm::vec4(0.7f, 0.5f, 0.0f, 1.0f)) + 0.1f * o.forward;
  EXPECT_GT(p.textureCoordinate(nose).x, o.textureCoordinate(nose).x + 0.01f);
  // The depth map's clip space holds the head; a camera inside it is refused.
  const glm::vec4 clip = p.depthClipFromModel({0, 1.5f, 0}, 0.15f) * glm::vec4(0.0f, 1.5f, 0.0f, 1.0f);
  EXPECT_GT(clip.z / clip.w, 0.0f);
  EXPECT_LT(clip.z / clip.w, 1.0f);
  EXPECT_THROW(p.depthClipFromModel({0, 1.5f, 0}, 0.6f), Error);
  View bad = v;
  bad.focalLength = -1.0f;
  EXPECT_THROW(makeViewProjection(bad, 640, 480), Error);
}

// A texel seen only at a grazing angle holds a few photograph pixels stretched
// over many texels: it takes the fill (the person's colours), not the smear.
TEST(ViewWeight, GrazingTexelsTakeTheFillNotTheStretchedPhotograph) {
  const float seenWeight = BakeSettings{}.seenWeight;
  const auto confidenceAt = [&](float degrees) {
    const float facing = std::cos(glm::radians(degrees));
    return shader_abi::bakeConfidence(shader_abi::viewWeight(facing, glm::vec2(0.5f), 0.02f), seenWeight);
  };
  for (float a = 0.0f; a <= 59.5f; a += 5.0f) EXPECT_FLOAT_EQ(confidenceAt(a), 1.0f) << a << " degrees";
  EXPECT_LT(confidenceAt(70.0f), 0.11f);
  EXPECT_LT(confidenceAt(75.0f), 0.03f);  // linear in the weight, it would keep 27% of the photograph
  EXPECT_LT(confidenceAt(85.0f), 1e-3f);
  EXPECT_EQ(confidenceAt(95.0f), 0.0f);  // facing away
  for (float a = 60.0f; a < 90.0f; a += 1.0f) EXPECT_GT(confidenceAt(a), confidenceAt(a + 1.0f)) << a << " degrees";
}
