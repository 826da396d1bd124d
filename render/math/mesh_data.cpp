#include "render/math/mesh_data.h"

#include "core/base/assert.h"

#include <glm/common.hpp>

#include <limits>

namespace mw::render {

void MeshData::append(const MeshData& other) {
  MW_ASSERT(empty() || other.empty() || colors.empty() == other.colors.empty(),
            "MeshData::append mixes meshes with and without vertex colours");
  const auto base = uint32_t(positions.size());
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  colors.insert(colors.end(), other.colors.begin(), other.colors.end());
  indices.reserve(indices.size() + other.indices.size());
  for (uint32_t i : other.indices) indices.push_back(base + i);
}

void MeshData::bounds(glm::vec3& lo, glm::vec3& hi) const {
  lo = glm::vec3(std::numeric_limits<float>::infinity());
  hi = -lo;
  for (const auto& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
}

} // namespace mw::render
