// A TriangleMesh uploaded once into device-local vertex and index buffers.
#pragma once

#include "gpu/buffer.h"
#include "mesh/triangle_mesh.h"

#include <vector>

namespace facestyler::gpu {

class Context;

class GpuMesh {
public:
  GpuMesh() = default;
  GpuMesh(Context& ctx, const TriangleMesh& mesh);

  void bind(VkCommandBuffer cmd) const;
  void draw(VkCommandBuffer cmd) const;                                            // bind + drawIndexed
  void draw(VkCommandBuffer cmd, uint32_t firstIndex, uint32_t indexCount) const;  // bind + a range of the indices
  uint32_t indexCount() const { return indexCount_; }
  explicit operator bool() const { return bool(vertices_); }

  // Vertex layout of mesh.vert (position, normal, uv).
  static std::vector<VkVertexInputBindingDescription> bindings();
  static std::vector<VkVertexInputAttributeDescription> attributes();

private:
  Buffer vertices_;
  Buffer indices_;
  uint32_t indexCount_ = 0;
};

}  // namespace facestyler::gpu
