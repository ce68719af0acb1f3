#include "gpu/gpu_mesh.h"

#include "core/error.h"
#include "gpu/upload.h"

#include <cstddef>
#include <span>

namespace facestyler::gpu {

GpuMesh::GpuMesh(gpu::Context& ctx, const TriangleMesh& mesh) : indexCount_(uint32_t(mesh.indices.size())) {
  if (mesh.vertices.empty() || mesh.indices.empty())
    throw Error(ErrorKind::InvalidInput, "cannot upload an empty mesh");
  vertices_ = gpu::uploadBuffer(ctx, std::as_bytes(std::span(mesh.vertices)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  indices_ = gpu::uploadBuffer(ctx, std::as_bytes(std::span(mesh.indices)), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
}

void GpuMesh::bind(VkCommandBuffer cmd) const {
  const VkBuffer vb = vertices_.get();
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
  vkCmdBindIndexBuffer(cmd, indices_.get(), 0, VK_INDEX_TYPE_UINT32);
}

void GpuMesh::draw(VkCommandBuffer cmd) const {
  bind(cmd);
  vkCmdDrawIndexed(cmd, indexCount_, 1, 0, 0, 0);
}

void GpuMesh::draw(VkCommandBuffer cmd, uint32_t firstIndex, uint32_t indexCount) const {
  if (indexCount == 0) return;
  bind(cmd);
  vkCmdDrawIndexed(cmd, indexCount, 1, firstIndex, 0, 0);
}

std::vector<VkVertexInputBindingDescription> GpuMesh::bindings() {
  return {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
}

std::vector<VkVertexInputAttributeDescription> GpuMesh::attributes() {
  return {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, normal))},
      {2, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv))},
  };
}

}  // namespace facestyler::gpu
