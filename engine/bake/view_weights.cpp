#include "bake/view_weights.h"

#include "view_weight.h"

#include <algorithm>
#include <cmath>

namespace facestyler {

float DepthMap::depthAt(glm::vec2 clip) const {
  const glm::vec2 t = clip * 0.5f + 0.5f;
  if (t.x < 0.0f || t.y < 0.0f || t.x >= 1.0f || t.y >= 1.0f || size == 0) return 1.0f;
  const auto x = uint32_t(t.x * float(size)), y = uint32_t(t.y * float(size));
  return depth[size_t(y) * size + x];
}

float rawViewWeight(const ViewProjection& view, const glm::vec3& p, const glm::vec3& n, float edgeFalloff) {
  return shader_abi::viewWeight(glm::dot(n, view.towardsCamera(p)), view.textureCoordinate(p), edgeFalloff);
}

VertexWeights computeVertexWeights(const TriangleMesh& mesh, std::span<const ViewProjection> views,
                                   std::span<const DepthMap> depthMaps, float edgeFalloff, float depthBias) {
  VertexWeights w;
  w.views = views.size();
  w.weight.assign(mesh.vertices.size() * views.size(), 0.0f);
  w.total.assign(mesh.vertices.size(), 0.0f);
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const glm::vec3& p = mesh.vertices[v].position;
    const glm::vec3 n = glm::normalize(mesh.vertices[v].normal);
    float sum = 0.0f;
    for (size_t i = 0; i < views.size(); ++i) {
      float raw = rawViewWeight(views[i], p, n, edgeFalloff);
      if (raw > 0.0f) {
        const glm::vec4 clip = depthMaps[i].clipFromModel * glm::vec4(p, 1.0f);
        // Hidden if the view's depth map holds a surface nearer than the vertex.
        const float nearest = depthMaps[i].depthAt(glm::vec2(clip) / clip.w);
        if (clip.z / clip.w > nearest + depthBias) raw = 0.0f;
      }
      w.weight[v * w.views + i] = raw;
      sum += raw;
    }
    w.total[v] = sum;
    if (sum > 0.0f)
      for (size_t i = 0; i < views.size(); ++i) w.weight[v * w.views + i] /= sum;
  }
  return w;
}

}  // namespace facestyler
