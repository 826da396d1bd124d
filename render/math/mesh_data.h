// Triangle mesh on the CPU side: what the builders make and Mesh uploads. Pure data (no GL).
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace mw::render {

struct MeshData {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals; // one per position, unit
  std::vector<glm::vec4> colors;  // empty, or one per position (then it overrides the draw colour)
  std::vector<uint32_t> indices;  // triangles, counter-clockwise seen from outside

  size_t triangleCount() const { return indices.size() / 3; }
  bool empty() const { return indices.empty(); }
  // Appends `other` (its indices shifted); both must agree on having colours or not.
  void append(const MeshData& other);
  // Bounds of the positions; lo > hi when empty.
  void bounds(glm::vec3& lo, glm::vec3& hi) const;
};

} // namespace mw::render
