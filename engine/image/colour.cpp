#include "image/colour.h"

#include <cmath>
#include <numbers>

namespace facestyler {
namespace {

float toLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

float labF(float t) {
  constexpr float d = 6.0f / 29.0f;
  return t > d * d * d ? std::cbrt(t) : t / (3.0f * d * d) + 4.0f / 29.0f;
}

}  // namespace

glm::vec3 linearToLab(const glm::vec3& c) {
  const float x = 0.4124564f * c.r + 0.3575761f * c.g + 0.1804375f * c.b;
  const float y = 0.2126729f * c.r + 0.7151522f * c.g + 0.0721750f * c.b;
  const float z = 0.0193339f * c.r + 0.1191920f * c.g + 0.9503041f * c.b;
  const float fx = labF(x / 0.95047f), fy = labF(y), fz = labF(z / 1.08883f);
  return {116.0f * fy - 16.0f, 500.0f * (fx - fy), 200.0f * (fy - fz)};
}

glm::vec3 srgbToLab(const glm::vec3& s) { return linearToLab({toLinear(s.r), toLinear(s.g), toLinear(s.b)}); }

float deltaE2000(const glm::vec3& lab1, const glm::vec3& lab2) {
  constexpr double pi = std::numbers::pi;
  const double L1 = lab1.x, a1 = lab1.y, b1 = lab1.z, L2 = lab2.x, a2 = lab2.y, b2 = lab2.z;
  const double C1 = std::hypot(a1, b1), C2 = std::hypot(a2, b2), Cm = 0.5 * (C1 + C2);
  const double G = 0.5 * (1.0 - std::sqrt(std::pow(Cm, 7) / (std::pow(Cm, 7) + std::pow(25.0, 7))));
  const double a1p = (1.0 + G) * a1, a2p = (1.0 + G) * a2;
  const double C1p = std::hypot(a1p, b1), C2p = std::hypot(a2p, b2);
  auto hueOf = [&](double b, double ap) {
    if (b == 0.0 && ap == 0.0) return 0.0;
    const double h = std::atan2(b, ap) * 180.0 / pi;
    return h < 0.0 ? h + 360.0 : h;
  };
  const double h1p = hueOf(b1, a1p), h2p = hueOf(b2, a2p);
  const double dLp = L2 - L1, dCp = C2p - C1p;
  double dhp = 0.0;
  if (C1p * C2p != 0.0) {
    dhp = h2p - h1p;
    if (dhp > 180.0) dhp -= 360.0;
    else if (dhp < -180.0)
      dhp += 360.0;
  }
  const double dHp = 2.0 * std::sqrt(C1p * C2p) * std::sin(dhp * pi / 360.0);
  const double Lpm = 0.5 * (L1 + L2), Cpm = 0.5 * (C1p + C2p);
  double hpm = h1p + h2p;
  if (C1p * C2p != 0.0) {
    if (std::abs(h1p - h2p) <= 180.0) hpm *= 0.5;
    else
      hpm = h1p + h2p < 360.0 ? 0.5 * (hpm + 360.0) : 0.5 * (hpm - 360.0);
  }
  const double T = 1.0 - 0.17 * std::cos((hpm - 30.0) * pi / 180.0) + 0.24 * std::cos(2.0 * hpm * pi / 180.0) +
                   0.32 * std::cos((3.0 * hpm + 6.0) * pi / 180.0) - 0.20 * std::cos((4.0 * hpm - 63.0) * pi / 180.0);
  const double dTheta = 30.0 * std::exp(-std::pow((hpm - 275.0) / 25.0, 2.0));
  const double Rc = 2.0 * std::sqrt(std::pow(Cpm, 7) / (std::pow(Cpm, 7) + std::pow(25.0, 7)));
  const double Sl = 1.0 + 0.015 * std::pow(Lpm - 50.0, 2.0) / std::sqrt(20.0 + std::pow(Lpm - 50.0, 2.0));
  const double Sc = 1.0 + 0.045 * Cpm, Sh = 1.0 + 0.015 * Cpm * T;
  const double Rt = -std::sin(2.0 * dTheta * pi / 180.0) * Rc;
  const double l = dLp / Sl, c = dCp / Sc, h = dHp / Sh;
  return float(std::sqrt(l * l + c * c + h * h + Rt * c * h));
}

}  // namespace facestyler
