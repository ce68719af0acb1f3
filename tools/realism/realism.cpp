#include "realism.h"

#include "projection/cylinder.h"
#include "projection/cylinder_raster.h"
#include "projection/view_projection.h"
#include "calibration/calibrate.h"
#include "gpu/context.h"
#include "gpu/sampler.h"
#include "gpu/upload.h"
#include "image/image_io.h"
#include "mesh/mesh_ops.h"
#include "image/colour.h"
#include "pipeline/head_builder.h"
#include "pipeline/playable_head.h"
#include "pipeline/project_init.h"
#include "render/head_preview.h"
#include "project/project.h"
#include "gpu/gpu_mesh.h"
#include "render/mesh_pipeline.h"
#include "render/offscreen_target.h"
#include "segment/person_mask.h"

#include <glm/gtc/matrix_transform.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

namespace facestyler::bench {
namespace {

constexpr int kPhotoSize = 1024;
constexpr int kViewSize = 384;
constexpr float kTau = 2.0f * std::numbers::pi_v<float>;

// The person photographed: other proportions than the generic head (a
// narrower, longer, deeper face; nose, chin and mouth moved), plus a ±3 mm
// shape change between the feature points that no FDP pins down.
struct Person {
  GenericHead head;
  TriangleMesh textured;  // uv = its own cylinder map
  Image8 texture;
  FeaturePointSet truth;  // where its feature points are
};

// Skin-like: a skin tone with broad and fine variation. Green stays above 140,
// so a texel that took a share of a green-free background shows it.
Image8 skinTexture(int size) {
  Image8 img(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float u = float(x) / float(size), v = float(y) / float(size);
      const float broad = std::sin(kTau * (3.0f * u + 2.0f * v)), fine = std::sin(kTau * (37.0f * u - 23.0f * v));
      const float mid = std::sin(kTau * (11.0f * u + 13.0f * v) + 1.0f);
      uint8_t* p = img.at(x, y);
      p[0] = uint8_t(205.0f + 16.0f * broad + 12.0f * fine + 8.0f * mid);
      p[1] = uint8_t(168.0f + 10.0f * broad + 9.0f * fine + 6.0f * mid);
      p[2] = uint8_t(140.0f + 8.0f * broad + 10.0f * fine - 8.0f * mid);
      p[3] = 255;
    }
  return img;
}

Person makePerson(const GenericHead& generic) {
  const glm::vec3 c = boundsOf(generic.skin).center();
  FeaturePointSet pts;
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    glm::vec3 p = c + (generic.fdp[i] - c) * glm::vec3(0.94f, 1.04f, 1.03f);
    const FdpId id = faceFdps()[i].id;
    if (id == FdpId{9, 3}) p.z += 0.003f;                        // a longer nose
    if (id == FdpId{2, 1} || id == FdpId{2, 10}) p.y -= 0.003f;  // a longer chin
    if (id == FdpId{8, 3}) p.x += 0.002f;                        // a wider mouth
    if (id == FdpId{8, 4}) p.x -= 0.002f;
    pts.face[i] = p;
  }
  Person person;
  person.head = calibrate(generic, pts).head;
  for (Vertex& v : person.head.skin.vertices) {
    const glm::vec3 q = v.position - c;
    v.position += glm::normalize(v.normal) * (0.003f * std::sin(25.0f * q.y + 1.0f) * std::cos(18.0f * q.x));
  }
  computeNormals(person.head.skin);
  for (size_t i = 0; i < kFaceFdpCount; ++i)
    person.truth.face[i] = person.head.fdpVertex[i] >= 0
                               ? person.head.skin.vertices[size_t(person.head.fdpVertex[i])].position
                               : person.head.fdp[i];
  person.textured = withCylinderUvs(person.head.skin, CylinderProjection::fit(person.head.skin));
  person.texture = skinTexture(1024);
  return person;
}

// A background that is busy and coloured, with no green.
void paintBackground(Image8& photo) {
  for (int y = 0; y < photo.height; ++y)
    for (int x = 0; x < photo.width; ++x) {
      uint8_t* p = photo.at(x, y);
      if (p[3] != 0) {
        p[3] = 255;
        continue;
      }
      const bool check = ((x / 40) + (y / 40)) % 2 == 0;
      p[0] = check ? 230 : uint8_t(90 + (x * 3 + y) % 80);
      p[1] = 0;
      p[2] = check ? uint8_t(60 + (y * 5) % 120) : 220;
      p[3] = 255;
    }
}

// Renders `mesh` with `texture`, unlit, as `view` sees it; background magenta.
class Renderer {
public:
  explicit Renderer(gpu::Context& ctx) : ctx_(ctx), pipeline_(ctx, options()) {
    sampler_ = gpu::createLinearSampler(ctx.vkDevice(), VK_SAMPLER_ADDRESS_MODE_REPEAT);
  }
  // `light`: xyz towards the light (model space), w = ambient; (0, 0, 1, 1): unlit.
  Image8 render(const TriangleMesh& mesh, const Image8& texture, const ViewProjection& vp, const glm::vec3& centre,
                float radius, int size, glm::vec4 clear, glm::vec4 light = glm::vec4(0, 0, 1, 1)) {
    const gpu::GpuMesh gpuMesh(ctx_, mesh);
    const gpu::GpuImage image = gpu::uploadTexture(ctx_, texture);
    const VkDescriptorSet set = pipeline_.textureSet(image.view(), sampler_.get());
    OffscreenTarget target(ctx_, uint32_t(size), uint32_t(size));
    ctx_.immediate([&](VkCommandBuffer cmd) {
      target.begin(cmd, clear);
      pipeline_.bind(cmd, set);
      shader_abi::MeshPush push{};
      push.mvp = glm::scale(glm::mat4(1.0f), glm::vec3(1, -1, 1)) * vp.depthClipFromModel(centre, radius);
      push.lightDir = light;
      push.tint = glm::vec4(1.0f);
      pipeline_.push(cmd, push);
      gpuMesh.draw(cmd);
      target.end(cmd);
    });
    return target.readColor(ctx_);
  }

private:
  static MeshPipelineOptions options() {
    MeshPipelineOptions o;
    o.cullMode = VK_CULL_MODE_NONE;
    o.maxTextures = 64;
    return o;
  }
  gpu::Context& ctx_;
  MeshPipeline pipeline_;
  gpu::Sampler sampler_;
};

bool isBackground(const uint8_t* p) { return p[0] == 255 && p[1] == 0 && p[2] == 255; }

Image8 sideBySide(const Image8& a, const Image8& b) {
  Image8 out(a.width + b.width, a.height);
  for (int y = 0; y < a.height; ++y) {
    std::copy_n(a.at(0, y), size_t(a.width) * 4, out.at(0, y));
    std::copy_n(b.at(0, y), size_t(b.width) * 4, out.at(a.width, y));
  }
  return out;
}

// Where the skin covers the map (its texels of a surface, not the eye openings').
std::vector<uint8_t> surfaceMask(const TriangleMesh& skin, const CylinderProjection& cylinder, int size) {
  const CylinderRaster raster = rasterizeOnCylinder(skin, cylinder, size);
  std::vector<uint8_t> m(raster.triangle.size());
  for (size_t i = 0; i < m.size(); ++i) m[i] = raster.triangle[i] >= 0 ? 1 : 0;
  return m;
}

}  // namespace

// PSNR and SSIM (luminance, Gaussian 11x11 window, sigma 1.5) over the
// pixels both images cover, the silhouettes' intersection over union, and the
// dark-rim share (`b` far darker than `a`, a pixel in from the silhouettes).
NovelView compareViews(const Image8& a, const Image8& b) {
  NovelView out;
  size_t both = 0, either = 0;
  double se = 0.0;
  cv::Mat ya(a.height, a.width, CV_32F), yb(a.height, a.width, CV_32F), mask(a.height, a.width, CV_8U, cv::Scalar(0));
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const uint8_t *p = a.at(x, y), *q = b.at(x, y);
      const bool fa = !isBackground(p), fb = !isBackground(q);
      either += fa || fb;
      ya.at<float>(y, x) = 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2];
      yb.at<float>(y, x) = 0.299f * q[0] + 0.587f * q[1] + 0.114f * q[2];
      if (!(fa && fb)) continue;
      ++both;
      mask.at<uchar>(y, x) = 255;
      for (int c = 0; c < 3; ++c) se += double((int(p[c]) - int(q[c])) * (int(p[c]) - int(q[c])));
    }
  out.overlap = either ? double(both) / double(either) : 0.0;
  const double mse = both ? se / double(3 * both) : 0.0;
  out.psnr = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
  cv::Mat ma, mb, saa, sbb, sab;
  const cv::Size win(11, 11);
  cv::GaussianBlur(ya, ma, win, 1.5);
  cv::GaussianBlur(yb, mb, win, 1.5);
  cv::GaussianBlur(ya.mul(ya), saa, win, 1.5);
  cv::GaussianBlur(yb.mul(yb), sbb, win, 1.5);
  cv::GaussianBlur(ya.mul(yb), sab, win, 1.5);
  const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
  double sum = 0.0;
  cv::Mat inner;
  cv::erode(mask, inner, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(11, 11)));  // windows inside both
  size_t n = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (!inner.at<uchar>(y, x)) continue;
      const double mua = ma.at<float>(y, x), mub = mb.at<float>(y, x);
      const double va = saa.at<float>(y, x) - mua * mua, vb = sbb.at<float>(y, x) - mub * mub;
      const double cov = sab.at<float>(y, x) - mua * mub;
      sum += ((2 * mua * mub + c1) * (2 * cov + c2)) / ((mua * mua + mub * mub + c1) * (va + vb + c2));
      ++n;
    }
  out.ssim = n ? sum / double(n) : 0.0;
  cv::Mat inside;
  cv::erode(mask, inside, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  size_t dark = 0, counted = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (!inside.at<uchar>(y, x)) continue;
      ++counted;
      dark += yb.at<float>(y, x) < 0.6f * ya.at<float>(y, x);
    }
  out.dark = counted ? double(dark) / double(counted) : 0.0;
  return out;
}

std::vector<RealismCondition> standardConditions() {
  std::vector<RealismCondition> c(7);
  c[0].name = "a_three_views";
  c[1].name = "b_one_front_view";
  c[1].views = 1;
  c[2].name = "c_background_masked";
  c[2].background = true;
  c[3].name = "c_background_unmasked";
  c[3].background = true;
  c[3].masks = false;
  c[4].name = "d_perspective_0.5m";
  c[4].distance = 0.5f;
  c[5].name = "d_perspective_1.0m";
  c[5].distance = 1.0f;
  c[6].name = "e_noise_1.5mm";
  c[6].noiseMm = 1.5f;
  RealismCondition f3;
  f3.name = "f_world_light_three_views";
  f3.directional = 0.55f;
  RealismCondition f1 = f3;
  f1.name = "f_world_light_one_view";
  f1.views = 1;
  RealismCondition g;
  g.name = "g_turned_25_one_view";
  g.views = 1;
  g.cameraYaw = 25.0f;
  c.push_back(f3);
  c.push_back(f1);
  c.push_back(g);
  return c;
}

RealismResult evaluateRealism(gpu::Context& ctx, const GenericHead& generic, const RealismCondition& condition,
                              const std::filesystem::path& workDir, uint32_t mapSize) {
  namespace fs = std::filesystem;
  fs::create_directories(workDir);
  RealismResult result;
  result.condition = condition;
  const Person person = makePerson(generic);  // the same person for every condition (deterministic)
  const Bounds bounds = boundsOf(person.head.skin);
  const glm::vec3 centre = bounds.center();
  const float radius = 0.5f * glm::length(bounds.size()) * 1.1f;
  const float height = std::max(bounds.size().x, std::max(bounds.size().y, bounds.size().z)) * 1.15f;
  Renderer renderer(ctx);

  // The feature points as given: the person's, with noise.
  FdpFile fdp;
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0f, condition.noiseMm * 1e-3f);
  for (size_t i = 0; i < kFaceFdpCount; ++i) {
    glm::vec3 p = *person.truth.face[i];
    if (condition.noiseMm > 0.0f && faceFdps()[i].source == FdpSource::Placed)
      p += glm::vec3(noise(rng), noise(rng), noise(rng));
    fdp.points.face[i] = p;
  }
  writeFdpFile(workDir / "person.fdp", fdp);
  const CalibratedHead seededHead = calibrate(generic, fdp.points);  // what segmentation is seeded with, as in init

  // The photographs.
  Project project;
  const float turn = glm::radians(condition.cameraYaw);
  const glm::vec3 frontDir(std::sin(turn), 0.0f, std::cos(turn));
  const std::vector<std::pair<std::string, glm::vec3>> cameras =
      condition.views == 1 ? std::vector<std::pair<std::string, glm::vec3>>{{"front", frontDir}}
                           : std::vector<std::pair<std::string, glm::vec3>>{
                                 {"front", frontDir}, {"left", {1, 0, 0}}, {"right", {-1, 0, 0}}};
  const glm::vec4 light = condition.directional > 0.0f
                              ? glm::vec4(glm::normalize(condition.lightDirection), 1.0f - condition.directional)
                              : glm::vec4(0, 0, 1, 1);
  for (const auto& [name, dir] : cameras) {
    View v = viewCenteredOn(centre, dir, height);
    v.name = name;
    v.fdp = "person.fdp";
    v.image = name + ".png";
    if (condition.distance > 0.0f) v.focalLength = (condition.distance + glm::dot(centre, dir)) / v.imageScale.y;
    const ViewProjection vp = makeViewProjection(v, kPhotoSize, kPhotoSize);
    Image8 photo =
        renderer.render(person.textured, person.texture, vp, centre, radius, kPhotoSize, glm::vec4(0.0f), light);
    if (condition.background) paintBackground(photo);
    for (size_t i = 0; i < photo.pixels.size(); i += 4)  // photographs are opaque; a plain background is dark grey
      if (photo.pixels[i + 3] == 0) photo.pixels[i] = photo.pixels[i + 1] = photo.pixels[i + 2] = 24;
      else
        photo.pixels[i + 3] = 255;
    saveImage(workDir / *v.image, photo);
    if (condition.masks) {
      SegmentationSeeds seeds;
      seeds.view = vp;
      seeds.head = &seededHead.head.skin;
      savePersonMask(workDir / (name + "_mask.png"), segmentPerson(photo, seeds, (workDir / *v.image).string()));
      v.mask = name + "_mask.png";
    }
    project.views.push_back(v);
  }
  writeFsp(workDir / "person.fsp", project);

  // The reconstruction, as `facestyler bake` runs it.
  BuildOptions options;
  options.faceMapSize = mapSize;
  options.hairMapSize = 512;
  options.previews = false;
  const auto t0 = std::chrono::steady_clock::now();
  const HeadBuild build = bakeHead(ctx, generic, {.project = workDir / "person.fsp", .options = options}).build;
  result.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  size_t seen = 0, leaked = 0, anywhere = 0;
  const Image8& map = build.assets.faceMap;
  for (size_t i = 0; i < map.pixels.size(); i += 4) {
    const bool background = map.pixels[i + 1] < 120;  // the person's green never drops below 140
    anywhere += background;
    if (map.pixels[i + 3] != 255) continue;
    ++seen;
    leaked += background;
  }
  result.seenFraction = double(seen) / (double(map.pixels.size()) / 4.0);
  result.leakedFraction = seen ? double(leaked) / double(seen) : 0.0;
  result.leakedAnywhere = double(anywhere) / (double(map.pixels.size()) / 4.0);

  result.seams = measureSeams(build.assets.faceMap,
                              surfaceMask(build.shape.head.skin, build.shape.cylinder, build.assets.faceMap.width));
  // New angles, skin only: the person under the photographs' light (attached
  // to the world), the reconstruction as the player shows it (its albedo under
  // the front photograph's fitted light: the shaded map, for a head at rest).
  const glm::vec4 magenta(1.0f, 0.0f, 1.0f, 1.0f);
  for (const auto& [yaw, pitch] : std::vector<std::pair<float, float>>{
           {0, 0}, {-30, 0}, {30, 0}, {-45, 0}, {45, 0}, {-60, 0}, {60, 0}, {0, -20}, {0, 20}}) {
    const float y = glm::radians(yaw), p = glm::radians(pitch);
    const View v = viewCenteredOn(centre, {std::sin(y) * std::cos(p), std::sin(p), std::cos(y) * std::cos(p)}, height);
    const ViewProjection vp = makeViewProjection(v, kViewSize, kViewSize);
    const Image8 want = renderer.render(person.textured, person.texture, vp, centre, radius, kViewSize, magenta, light);
    const Image8 got =
        renderer.render(build.assets.skin, build.maps.shadedFaceMap, vp, centre, radius, kViewSize, magenta);
    NovelView nv = compareViews(want, got);
    nv.yaw = yaw;
    nv.pitch = pitch;
    result.views.push_back(nv);
    result.darkMax = std::max(result.darkMax, nv.dark);
    char name[64];
    std::snprintf(name, sizeof name, "view_yaw%+.0f_pitch%+.0f.png", yaw, pitch);
    saveImage(workDir / name, sideBySide(want, got));
  }
  result.psnrAt30 = 0.5 * (result.views[1].psnr + result.views[2].psnr);
  result.ssimAt30 = 0.5 * (result.views[1].ssim + result.views[2].ssim);
  result.psnrAt45 = 0.5 * (result.views[3].psnr + result.views[4].psnr);
  result.psnrAt60 = 0.5 * (result.views[5].psnr + result.views[6].psnr);
  return result;
}

SeamStats measureSeams(const Image8& map, const std::vector<uint8_t>& surface) {
  SeamStats st;
  const int w = map.width, h = map.height;
  if (map.empty()) return st;
  cv::Mat seen(h, w, CV_8U), unseen(h, w, CV_8U);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool s = map.at(x, y)[3] == 255;
      const bool there = surface.empty() || surface[size_t(y) * size_t(w) + size_t(x)] != 0;
      seen.at<uchar>(y, x) = s ? 255 : 0;
      unseen.at<uchar>(y, x) = !s && there ? 255 : 0;
    }
  // The unseen regions that count: half a percent of the map or more.
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(unseen, labels, stats, centroids, 4, CV_32S);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int l = labels.at<int>(y, x);
      if (l > 0 && l < n && stats.at<int>(l, cv::CC_STAT_AREA) < w * h / 200) unseen.at<uchar>(y, x) = 0;
    }
  // Bands a few texels wide each side of the boundary (in texels of a 1024 map).
  const int band = std::max(2, w / 256);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * band + 1, 2 * band + 1));
  cv::Mat nearSeen, nearUnseen;
  cv::dilate(seen, nearSeen, kernel);
  cv::dilate(unseen, nearUnseen, kernel);
  const cv::Mat inside = seen & nearUnseen, outside = unseen & nearSeen;
  auto lab = [&](int x, int y) {
    const uint8_t* p = map.at(x, y);
    return glm::dvec3(p[0], p[1], p[2]) / 255.0;
  };
  const int win = std::max(8, w / 64);
  std::vector<double> d;
  for (int y0 = 0; y0 < h; y0 += win)
    for (int x0 = 0; x0 < w; x0 += win) {
      glm::dvec3 a(0.0), b(0.0);
      int na = 0, nb = 0;
      for (int y = y0; y < std::min(h, y0 + win); ++y)
        for (int x = x0; x < std::min(w, x0 + win); ++x) {
          if (inside.at<uchar>(y, x)) a += lab(x, y), ++na;
          if (outside.at<uchar>(y, x)) b += lab(x, y), ++nb;
        }
      if (na < win / 2 || nb < win / 2) continue;
      d.push_back(deltaE2000(srgbToLab(glm::vec3(a / double(na))), srgbToLab(glm::vec3(b / double(nb)))));
    }
  auto quantile = [](std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
  };
  st.windows = d.size();
  st.median = quantile(d, 0.5);
  st.p95 = quantile(d, 0.95);
  // The wrap-around: the map's last columns against its first, row window by row window.
  std::vector<double> wrap;
  for (int y0 = 0; y0 < h; y0 += win) {
    glm::dvec3 a(0.0), b(0.0);
    int count = 0;
    for (int y = y0; y < std::min(h, y0 + win); ++y)
      for (int k = 0; k < band; ++k) {
        a += lab(w - 1 - k, y);
        b += lab(k, y);
        ++count;
      }
    wrap.push_back(deltaE2000(srgbToLab(glm::vec3(a / double(count))), srgbToLab(glm::vec3(b / double(count)))));
  }
  st.wrapMedian = quantile(wrap, 0.5);
  st.wrapP95 = quantile(wrap, 0.95);
  return st;
}

PortraitResult evaluatePortrait(gpu::Context& ctx, const GenericHead& generic, const std::string& name,
                                const std::filesystem::path& photo, const std::filesystem::path& workDir,
                                uint32_t mapSize) {
  namespace fs = std::filesystem;
  PortraitResult r;
  r.name = name;
  fs::remove_all(workDir);
  InitRequest init;
  init.front = photo;
  init.output = workDir / "project" / "p.fsp";
  initProject(generic, init);
  BuildOptions options;
  options.faceMapSize = mapSize;
  options.hairMapSize = mapSize / 2;
  options.previews = false;
  const auto t0 = std::chrono::steady_clock::now();
  const HeadBuild build = bakeHead(ctx, generic, {.project = init.output, .options = options}).build;
  r.buildMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  saveImage(workDir / "face_map.png", build.assets.faceMap);  // the albedo, alpha 255 where seen
  r.seams = measureSeams(build.assets.faceMap,
                         surfaceMask(build.shape.head.skin, build.shape.cylinder, build.assets.faceMap.width));
  r.hairStyle = build.shape.hairStyle.hair ? std::string(toString(build.shape.hairStyle.length)) : "none (bald)";
  r.hairEvidence = build.shape.hairStyle.evidence;
  // From behind: the head's silhouette, and where the hair covers it (the
  // pixels that change when the hair is drawn), with the skin in one flat
  // colour no hair has (the face map under the hair is the hair's colour).
  AnimationRig rig = headRig(build);
  HeadAssets whole = build.assets, bare = build.assets;
  whole.bust.reset();
  bare.bust.reset();
  bare.hair.reset();
  for (HeadAssets* a : {&whole, &bare})
    for (size_t i = 0; i < a->faceMap.pixels.size(); i += 4) {
      a->faceMap.pixels[i] = 0;
      a->faceMap.pixels[i + 1] = 255;
      a->faceMap.pixels[i + 2] = 0;
    }
  const Image8 withHair = renderHeadPreview(ctx, whole, rig, 180.0f, 384);
  const Image8 without = renderHeadPreview(ctx, bare, rig, 180.0f, 384);
  saveImage(workDir / "back_with_hair.png", withHair);
  saveImage(workDir / "back_without_hair.png", without);
  const uint8_t* bg = withHair.at(0, 0);
  size_t head = 0, covered = 0;
  for (int y = 0; y < withHair.height; ++y)
    for (int x = 0; x < withHair.width; ++x) {
      const uint8_t *a = withHair.at(x, y), *b = without.at(x, y);
      const bool inA =
          std::abs(int(a[0]) - int(bg[0])) + std::abs(int(a[1]) - int(bg[1])) + std::abs(int(a[2]) - int(bg[2])) > 6;
      if (!inA) continue;
      ++head;
      covered +=
          std::abs(int(a[0]) - int(b[0])) + std::abs(int(a[1]) - int(b[1])) + std::abs(int(a[2]) - int(b[2])) > 12;
    }
  r.hairCoverBack = head ? double(covered) / double(head) : 0.0;
  return r;
}

}  // namespace facestyler::bench
