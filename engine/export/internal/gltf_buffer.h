// Building a glTF document's one binary buffer: typed accessors over aligned
// buffer views, with the min/max the format requires where it requires them.
#pragma once

#include <glm/glm.hpp>
#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace facestyler::gltf {

class BufferBuilder {
public:
  explicit BufferBuilder(tinygltf::Model& model);

  int view(std::span<const std::byte> bytes, int target = 0);  // a buffer view, 4-byte aligned
  int vec3(std::span<const glm::vec3> values, int target = TINYGLTF_TARGET_ARRAY_BUFFER, bool minMax = false);
  // A morph target's offsets: sparse where fewer than half the vertices move.
  int offsets(std::span<const glm::vec3> values);
  int vec2(std::span<const glm::vec2> values);
  int vec4(std::span<const glm::vec4> values, int target = TINYGLTF_TARGET_ARRAY_BUFFER);
  int joints(std::span<const glm::u8vec4> values);
  int indices(std::span<const uint32_t> values);
  int scalars(std::span<const float> values, bool minMax = false);  // animation inputs and weight outputs
  int mat4(std::span<const glm::mat4> values);
  size_t size() const;

private:
  int accessor(int view, int componentType, size_t count, int type);
  tinygltf::Model& model_;
};

}  // namespace facestyler::gltf
