#include "head/eye_texture.h"

#include "core/error.h"
#include "image/resample.h"
#include "mesh/mesh_ops.h"

#include <algorithm>
#include <cmath>

namespace facestyler {

void mapEyeball(TriangleMesh& eye, const glm::vec3& center) {
  float radius = 0.0f;
  for (const Vertex& v : eye.vertices) radius = std::max(radius, glm::length(glm::vec2(v.position - center)));
  if (radius <= 0.0f) throw Error(ErrorKind::InvalidInput, "eyeball mesh is degenerate");
  for (Vertex& v : eye.vertices) {
    glm::vec2 d = glm::vec2(v.position - center) / radius;
    if (v.position.z < center.z) d = glm::length(d) > 0.0f ? glm::normalize(d) : glm::vec2(1, 0);  // back: the rim
    v.uv = glm::vec2(0.5f + 0.5f * d.x, 0.5f - 0.5f * d.y);
  }
}

Image8 eyeballFromMakeHuman(const Image8& texture, int size) {
  if (texture.empty()) throw Error(ErrorKind::InvalidInput, "no eye texture");
  // The pupil of the upper eyeball image: the centroid of the dark, opaque pixels in the top half.
  glm::dvec2 sum(0.0);
  size_t n = 0;
  for (int y = 0; y < texture.height / 2; ++y)
    for (int x = 0; x < texture.width; ++x) {
      const uint8_t* p = texture.at(x, y);
      if (p[3] > 200 && p[0] < 25 && p[1] < 25 && p[2] < 25) {
        sum += glm::dvec2(x, y);
        ++n;
      }
    }
  if (n == 0) throw Error(ErrorKind::InvalidInput, "eye texture has no pupil to centre on");
  const glm::vec2 pupil = glm::vec2(sum / double(n));
  const float radius = 0.245f * float(texture.width);  // the eyeball disc in that image
  Image8 out(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::vec2 d((float(x) + 0.5f) / float(size) * 2.0f - 1.0f, (float(y) + 0.5f) / float(size) * 2.0f - 1.0f);
      const glm::vec4 c = sampleBilinear(texture, pupil + d * radius);
      uint8_t* o = out.at(x, y);
      for (int k = 0; k < 3; ++k) o[k] = uint8_t(std::clamp(c[k] + 0.5f, 0.0f, 255.0f));
      o[3] = 255;
    }
  return out;
}

Image8 composeEye(const Image8& eyeball, const Image8& iris) {
  if (iris.empty()) return eyeball;
  Image8 out = eyeball;
  const float w = float(out.width);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const glm::vec2 uv((float(x) + 0.5f) / w, (float(y) + 0.5f) / float(out.height));
      const glm::vec2 d = (uv - 0.5f) / kIrisRadius;  // -1..1 over the iris disc
      const float r = glm::length(d);
      if (r > 1.08f) continue;
      const float blend = std::clamp((1.08f - r) / 0.08f, 0.0f, 1.0f);  // soft limbus
      const glm::vec4 c = sampleBilinear(iris, (d * 0.5f + 0.5f) * glm::vec2(iris.width, iris.height));
      uint8_t* o = out.at(x, y);
      for (int k = 0; k < 3; ++k) o[k] = uint8_t(std::clamp(o[k] * (1.0f - blend) + c[k] * blend + 0.5f, 0.0f, 255.0f));
    }
  return out;
}

}  // namespace facestyler
