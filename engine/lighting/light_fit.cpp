#include "lighting/light_fit.h"

#include "image/resample.h"
#include "lighting/sh.h"
#include "sh_light.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace facestyler {
namespace {

struct Sample {
  std::array<float, 9> basis;
  glm::vec3 colour;  // linear (gamma 2, as the bake decodes)
  float weight;      // the view's weight x the mask
};

bool fitsSkin(Region r) {
  return r == Region::Forehead || r == Region::Nose || r == Region::LeftCheek || r == Region::RightCheek ||
         r == Region::Jaw;
}

float luminance(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }

std::vector<Sample> skinSamples(const GenericHead& head, const ViewProjection& view, const Image8& photo,
                                std::span<const float> visibility) {
  // Four points a triangle: its centre and halfway from it to each corner.
  static constexpr float kBary[4][3] = {{1 / 3.f, 1 / 3.f, 1 / 3.f},
                                        {2 / 3.f, 1 / 6.f, 1 / 6.f},
                                        {1 / 6.f, 2 / 3.f, 1 / 6.f},
                                        {1 / 6.f, 1 / 6.f, 2 / 3.f}};
  const TriangleMesh& skin = head.skin;
  std::vector<Sample> samples;
  for (size_t t = 0; t + 2 < skin.indices.size(); t += 3) {
    const uint32_t i[3] = {skin.indices[t], skin.indices[t + 1], skin.indices[t + 2]};
    bool usable = true;
    for (uint32_t v : i) usable = usable && v < visibility.size() && fitsSkin(head.region[v]) && visibility[v] > 0.02f;
    if (!usable) continue;
    for (const auto& b : kBary) {
      glm::vec3 p(0.0f), n(0.0f);
      float w = 0.0f;
      for (int k = 0; k < 3; ++k) {
        p += b[k] * skin.vertices[i[k]].position;
        n += b[k] * skin.vertices[i[k]].normal;
        w += b[k] * visibility[i[k]];
      }
      if (glm::length(n) < 1e-6f) continue;
      n = glm::normalize(n);
      const glm::vec2 uv = view.textureCoordinate(p);
      if (!(uv.x > 0.0f && uv.y > 0.0f && uv.x < 1.0f && uv.y < 1.0f)) continue;
      const glm::vec4 c = sampleBilinear(photo, uv * glm::vec2(photo.width, photo.height));
      if (c.a < 0.9f * 255.0f) continue;  // the mask's background or its fading edge
      Sample s{};
      for (int k = 0; k < 9; ++k) s.basis[size_t(k)] = shader_abi::shBasis(k, n);
      const glm::vec3 e = glm::vec3(c) / 255.0f;
      s.colour = e * e;
      s.weight = w * c.a / 255.0f;
      samples.push_back(s);
    }
  }
  return samples;
}

float median(std::vector<float> v) {
  if (v.empty()) return 0.0f;
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

float quantile(std::vector<float> v, float q) {
  if (v.empty()) return 0.0f;
  const auto at = v.begin() + std::ptrdiff_t(std::min(v.size() - 1, size_t(q * float(v.size()))));
  std::nth_element(v.begin(), at, v.end());
  return *at;
}

float irradianceOf(const ShLight& l, const Sample& s, int channel) {
  float e = 0.0f;
  for (size_t k = 0; k < 9; ++k) e += l.c[k][channel] * s.basis[k];
  return e;
}

LightFit notDelit(LightFit fit, const std::string& why) {
  fit.lighting.light = ShLight::flat();
  fit.lighting.delit = false;
  fit.albedoCap = glm::vec3(1.0f);
  fit.note = why;
  return fit;
}

glm::vec3 irradianceAt(const ShLight& l, const Sample& s) {
  return {irradianceOf(l, s, 0), irradianceOf(l, s, 1), irradianceOf(l, s, 2)};
}

// The light being fitted: its coefficients and each sample's robust weight and
// luminance residual.
struct RobustFit {
  ShLight light;
  std::vector<float> robust, residual;
  double weightOf(const std::vector<Sample>& samples, size_t s) const {
    return double(samples[s].weight) * double(robust[s]);
  }
};

// One weighted least-squares solve of the nine coefficients a channel, the
// samples at their robust weights and `extra` at weights of their own; false
// when the system is degenerate or the light not finite.
bool solveLight(const std::vector<Sample>& samples, const std::vector<Sample>& extra, const LightFitOptions& options,
                RobustFit& f) {
  Eigen::Matrix<double, 9, 9> m = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, 3> rhs = Eigen::Matrix<double, 9, 3>::Zero();
  auto add = [&](const Sample& sample, double w) {
    if (w <= 0.0) return;
    const Eigen::Map<const Eigen::Matrix<float, 9, 1>> a(sample.basis.data());
    const Eigen::Matrix<double, 9, 1> ad = a.cast<double>();
    m.noalias() += w * ad * ad.transpose();
    for (int ch = 0; ch < 3; ++ch) rhs.col(ch) += w * double(sample.colour[ch]) * ad;
  };
  for (size_t s = 0; s < samples.size(); ++s) add(samples[s], f.weightOf(samples, s));
  for (const Sample& e : extra) add(e, double(e.weight));
  // A mild ridge on the directional bands: one view sees half the sphere.
  const double scale = m.trace() / 9.0;
  for (int k = 1; k < 9; ++k) m(k, k) += scale * (k < 4 ? 1e-3 : 5e-3);
  // Drawn towards the prior's directional terms, at this photograph's level.
  if (options.prior && f.light.c[0].x > 0.0f) {
    for (int k = 1; k < 9; ++k) {
      const double w = scale * double(options.priorWeight);
      m(k, k) += w;
      for (int ch = 0; ch < 3; ++ch) {
        const double gain = double(f.light.c[0][ch]) / std::max(1e-6, double(options.prior->c[0][ch]));
        rhs(k, ch) += w * gain * double(options.prior->c[size_t(k)][ch]);
      }
    }
  }
  const Eigen::LDLT<Eigen::Matrix<double, 9, 9>> solver(m);
  if (solver.info() != Eigen::Success || !(scale > 0.0)) return false;
  const Eigen::Matrix<double, 9, 3> c = solver.solve(rhs);
  for (size_t k = 0; k < 9; ++k)
    f.light.c[k] = glm::vec3(float(c(int(k), 0)), float(c(int(k), 1)), float(c(int(k), 2)));
  return f.light.finite();
}

// Iteratively reweighted least squares, the three channels with one set of
// robust weights (from the luminance residual).
bool fitRobustly(const std::vector<Sample>& samples, const LightFitOptions& options, RobustFit& f) {
  f.robust.assign(samples.size(), 1.0f);
  f.residual.assign(samples.size(), 0.0f);
  for (int iteration = 0; iteration < options.iterations; ++iteration) {
    if (!solveLight(samples, {}, options, f)) return false;
    std::vector<float> magnitudes;
    magnitudes.reserve(samples.size());
    for (size_t s = 0; s < samples.size(); ++s) {
      f.residual[s] = luminance(samples[s].colour) - luminance(irradianceAt(f.light, samples[s]));
      magnitudes.push_back(std::abs(f.residual[s]));
    }
    const float sigma = std::max(1.4826f * median(magnitudes), 1e-4f);
    for (size_t s = 0; s < samples.size(); ++s) {
      // Darker than the fit (frames, brows, beard, shadows the SH cannot hold):
      // Tukey at 4.685 sigma; brighter (highlights, sheen): at 2.5 sigma.
      const float u = f.residual[s] / ((f.residual[s] > 0.0f ? 2.5f : 4.685f) * sigma);
      f.robust[s] = std::abs(u) < 1.0f ? (1.0f - u * u) * (1.0f - u * u) : 0.0f;
    }
  }
  return true;
}

// What the photograph cannot show: the directions facing away from its
// camera take the light of the silhouette's direction nearest them, so the
// light runs on round the back of the head as at its sides instead of
// wherever the fit's far side happens to go (one fit again, with them at a
// sixth of the weight).
bool continueRoundTheBack(const std::vector<Sample>& samples, const ViewProjection& view,
                          const LightFitOptions& options, RobustFit& f) {
  double total = 0.0;
  for (size_t s = 0; s < samples.size(); ++s) total += f.weightOf(samples, s);
  const glm::vec3 forward = glm::normalize(view.forward);
  std::vector<Sample> unseen;
  constexpr int kDirections = 256;
  for (int i = 0; i < kDirections; ++i) {
    const float z = 1.0f - 2.0f * (float(i) + 0.5f) / float(kDirections);
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = 2.399963f * float(i);
    const glm::vec3 d(r * std::cos(phi), z, r * std::sin(phi));
    const float facing = glm::dot(d, forward);
    if (facing > 0.1f) continue;
    const glm::vec3 side = d - facing * forward;
    if (glm::length(side) < 0.2f) continue;
    const glm::vec3 rim = glm::normalize(side);
    Sample target{};
    for (int k = 0; k < 9; ++k) target.basis[size_t(k)] = shader_abi::shBasis(k, rim);
    const glm::vec3 at = irradianceAt(f.light, target);
    Sample v{};
    for (int k = 0; k < 9; ++k) v.basis[size_t(k)] = shader_abi::shBasis(k, d);
    v.colour = glm::max(at, glm::vec3(0.0f));
    unseen.push_back(v);
  }
  for (Sample& v : unseen) v.weight = float(total / 6.0 / double(std::max<size_t>(1, unseen.size())));
  return solveLight(samples, unseen, options, f);
}

// Evidence: how much of the skin's variation (luminance, robust weights) the
// light explains beyond one flat level. A light that explains little is the
// skin's own shading read as light (an evenly lit or unlit photograph): its
// directional terms shrink towards flat, gone below a tenth explained.
// Returns the share explained.
float shrinkWhatIsNotExplained(const std::vector<Sample>& samples, RobustFit& f) {
  double sw = 0.0, mean = 0.0;
  for (size_t s = 0; s < samples.size(); ++s) {
    const double w = f.weightOf(samples, s);
    sw += w;
    mean += w * double(luminance(samples[s].colour));
  }
  if (!(sw > 0.0)) return 0.0f;
  mean /= sw;
  double flat = 0.0, fitted = 0.0;
  for (size_t s = 0; s < samples.size(); ++s) {
    const double w = f.weightOf(samples, s);
    const double y = double(luminance(samples[s].colour));
    const glm::vec3 e = irradianceAt(f.light, samples[s]);
    flat += w * (y - mean) * (y - mean);
    fitted += w * (y - double(luminance(e))) * (y - double(luminance(e)));
  }
  const float explained = flat > 0.0 ? float(std::max(0.0, 1.0 - fitted / flat)) : 0.0f;
  const float keep = std::clamp((explained - 0.1f) / 0.2f, 0.0f, 1.0f);
  for (size_t k = 1; k < 9; ++k) f.light.c[k] *= keep;
  return explained;
}

// The light scaled so E averages 1 over the skin kept, refused if it is not
// positive there; then its residual and the albedo's cap.
LightFit normalised(const std::vector<Sample>& samples, const LightFitOptions& options, RobustFit& f, LightFit fit) {
  double sumW = 0.0;
  glm::dvec3 meanE(0.0), meanI(0.0);
  size_t kept = 0, dark = 0;
  for (size_t s = 0; s < samples.size(); ++s) {
    const double w = f.weightOf(samples, s);
    if (w <= 0.0) continue;
    ++kept;
    const glm::vec3 e = irradianceAt(f.light, samples[s]);
    meanE += w * glm::dvec3(e);
    meanI += w * glm::dvec3(samples[s].colour);
    sumW += w;
    dark += luminance(e) <= 0.0f;
  }
  if (kept < options.minSamples / 2 || sumW <= 0.0)
    return notDelit(fit, std::to_string(kept) + " skin samples kept by the robust lighting fit (too few)");
  meanE /= sumW;
  meanI /= sumW;
  if (!(meanE.x > 1e-5 && meanE.y > 1e-5 && meanE.z > 1e-5) || double(dark) > 0.05 * double(kept))
    return notDelit(fit, "the lighting fit is not positive over the skin");
  for (glm::vec3& c : f.light.c) c /= glm::vec3(meanE);
  fit.lighting.light = f.light;
  fit.lighting.delit = true;
  fit.lighting.samples = kept;
  double se = 0.0;
  std::array<std::vector<float>, 3> albedo;
  for (size_t s = 0; s < samples.size(); ++s) {
    if (f.robust[s] <= 0.0f || samples[s].weight <= 0.0f) continue;
    se += f.weightOf(samples, s) * double(f.residual[s]) * double(f.residual[s]);
    if (f.robust[s] < 0.5f) continue;
    for (int ch = 0; ch < 3; ++ch)
      albedo[size_t(ch)].push_back(samples[s].colour[ch] /
                                   std::max(irradianceOf(f.light, samples[s], ch), options.shadingFloor));
  }
  const double meanLevel = std::max(double(luminance(glm::vec3(meanI))), 1e-6);
  fit.lighting.residual = float(std::sqrt(se / sumW) / meanLevel);
  for (int ch = 0; ch < 3; ++ch)
    fit.albedoCap[ch] =
        albedo[size_t(ch)].empty() ? 1.0f : std::clamp(1.3f * quantile(albedo[size_t(ch)], 0.95f), 0.05f, 1.0f);
  return fit;
}

}  // namespace

LightFit fitViewLight(const GenericHead& head, const ViewProjection& view, const Image8& photo,
                      std::span<const float> visibility, const LightFitOptions& options) {
  LightFit fit;
  fit.shadingFloor = options.shadingFloor;
  const std::vector<Sample> samples = skinSamples(head, view, photo, visibility);
  fit.lighting.samples = samples.size();
  if (samples.size() < options.minSamples)
    return notDelit(fit, std::to_string(samples.size()) + " skin samples the lighting fit can use (fewer than " +
                             std::to_string(options.minSamples) + ": the face is masked out, hidden or too small)");
  RobustFit f;
  if (!fitRobustly(samples, options, f) || !continueRoundTheBack(samples, view, options, f))
    return notDelit(fit, "the lighting fit is degenerate");
  fit.explained = shrinkWhatIsNotExplained(samples, f);
  return normalised(samples, options, f, fit);
}

glm::vec3 matchLightLevel(const GenericHead& head, LitPhoto& photo, const LitPhoto& reference) {
  std::array<std::vector<float>, 3> ratio;
  const TriangleMesh& skin = head.skin;
  for (size_t v = 0; v < skin.vertices.size(); ++v) {
    if (v >= photo.visibility.size() || v >= reference.visibility.size()) break;
    if (photo.visibility[v] < 0.15f || reference.visibility[v] < 0.15f || !fitsSkin(head.region[v])) continue;
    const glm::vec3 p = skin.vertices[v].position, n = glm::normalize(skin.vertices[v].normal);
    auto albedo = [&](const LitPhoto& l, bool& ok) {
      const glm::vec2 uv = l.view->textureCoordinate(p);
      ok = uv.x > 0.0f && uv.y > 0.0f && uv.x < 1.0f && uv.y < 1.0f;
      if (!ok) return glm::vec3(0.0f);
      const glm::vec4 c = sampleBilinear(*l.photo, uv * glm::vec2(l.photo->width, l.photo->height));
      ok = c.a >= 0.9f * 255.0f;
      const glm::vec3 e = glm::vec3(c) / 255.0f;
      return e * e / glm::max(shIrradiance(l.light, n), glm::vec3(0.05f));
    };
    bool okA = false, okB = false;
    const glm::vec3 a = albedo(photo, okA), b = albedo(reference, okB);
    if (!okA || !okB) continue;
    for (int c = 0; c < 3; ++c)
      if (a[c] > 1e-4f && b[c] > 1e-4f) ratio[size_t(c)].push_back(a[c] / b[c]);
  }
  glm::vec3 scale(1.0f);
  for (int c = 0; c < 3; ++c) {
    if (ratio[size_t(c)].size() < 50) return glm::vec3(1.0f);
    scale[c] = std::clamp(median(ratio[size_t(c)]), 0.2f, 5.0f);
  }
  for (glm::vec3& k : photo.light.c) k *= scale;  // E x s: the albedo divided by s
  return scale;
}

}  // namespace facestyler
