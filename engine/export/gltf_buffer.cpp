#include "export/internal/gltf_buffer.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace facestyler::gltf {

BufferBuilder::BufferBuilder(tinygltf::Model& model) : model_(model) {
  if (model_.buffers.empty()) model_.buffers.emplace_back();
}

size_t BufferBuilder::size() const { return model_.buffers[0].data.size(); }

int BufferBuilder::view(std::span<const std::byte> bytes, int target) {
  std::vector<unsigned char>& data = model_.buffers[0].data;
  while (data.size() % 4) data.push_back(0);
  tinygltf::BufferView v;
  v.buffer = 0;
  v.byteOffset = data.size();
  v.byteLength = bytes.size();
  v.target = target;
  data.resize(data.size() + bytes.size());
  std::memcpy(data.data() + v.byteOffset, bytes.data(), bytes.size());
  model_.bufferViews.push_back(v);
  return int(model_.bufferViews.size() - 1);
}

int BufferBuilder::accessor(int view, int componentType, size_t count, int type) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = componentType;
  a.count = count;
  a.type = type;
  model_.accessors.push_back(a);
  return int(model_.accessors.size() - 1);
}

int BufferBuilder::vec3(std::span<const glm::vec3> values, int target, bool minMax) {
  const int a =
      accessor(view(std::as_bytes(values), target), TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_VEC3);
  if (minMax) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const glm::vec3& v : values) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    model_.accessors[size_t(a)].minValues = {lo.x, lo.y, lo.z};
    model_.accessors[size_t(a)].maxValues = {hi.x, hi.y, hi.z};
  }
  return a;
}

int BufferBuilder::offsets(std::span<const glm::vec3> values) {
  std::vector<uint32_t> moved;
  std::vector<glm::vec3> by;
  glm::vec3 lo(0.0f), hi(0.0f);  // the unmoved vertices' zero counts too
  for (size_t v = 0; v < values.size(); ++v)
    if (values[v] != glm::vec3(0.0f)) {
      moved.push_back(uint32_t(v));
      by.push_back(values[v]);
      lo = glm::min(lo, values[v]);
      hi = glm::max(hi, values[v]);
    }
  if (moved.size() * 2 > values.size()) return vec3(values, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  // Sparse: no buffer view of its own (all zeros) and the moved vertices'
  // indices and offsets, as glTF 2.0 section 3.6.2.3 allows.
  const int a = accessor(-1, TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_VEC3);
  tinygltf::Accessor& acc = model_.accessors[size_t(a)];
  acc.minValues = {lo.x, lo.y, lo.z};
  acc.maxValues = {hi.x, hi.y, hi.z};
  if (moved.empty()) {  // a target that moves nothing: one zero substituted (readers need a sparse part)
    moved.push_back(0);
    by.emplace_back(0.0f);
  }
  acc.sparse.isSparse = true;
  acc.sparse.count = int(moved.size());
  acc.sparse.indices.bufferView = view(std::as_bytes(std::span(moved)));
  acc.sparse.indices.byteOffset = 0;
  acc.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  acc.sparse.values.bufferView = view(std::as_bytes(std::span(by)));
  acc.sparse.values.byteOffset = 0;
  return a;
}

int BufferBuilder::vec2(std::span<const glm::vec2> values) {
  return accessor(view(std::as_bytes(values), TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_FLOAT,
                  values.size(), TINYGLTF_TYPE_VEC2);
}

int BufferBuilder::vec4(std::span<const glm::vec4> values, int target) {
  return accessor(view(std::as_bytes(values), target), TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(),
                  TINYGLTF_TYPE_VEC4);
}

int BufferBuilder::joints(std::span<const glm::u8vec4> values) {
  return accessor(view(std::as_bytes(values), TINYGLTF_TARGET_ARRAY_BUFFER), TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                  values.size(), TINYGLTF_TYPE_VEC4);
}

int BufferBuilder::indices(std::span<const uint32_t> values) {
  return accessor(view(std::as_bytes(values), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, values.size(), TINYGLTF_TYPE_SCALAR);
}

int BufferBuilder::scalars(std::span<const float> values, bool minMax) {
  const int a =
      accessor(view(std::as_bytes(values)), TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_SCALAR);
  if (minMax && !values.empty()) {
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    model_.accessors[size_t(a)].minValues = {*lo};
    model_.accessors[size_t(a)].maxValues = {*hi};
  }
  return a;
}

int BufferBuilder::mat4(std::span<const glm::mat4> values) {
  return accessor(view(std::as_bytes(values)), TINYGLTF_COMPONENT_TYPE_FLOAT, values.size(), TINYGLTF_TYPE_MAT4);
}

}  // namespace facestyler::gltf
