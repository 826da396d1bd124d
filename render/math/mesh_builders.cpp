#include "render/math/mesh_builders.h"

#include "core/base/assert.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <cmath>

namespace mw::render {
namespace {

void addQuad(MeshData& m, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, const glm::vec3& d,
             const glm::vec3& n) {
  const auto base = uint32_t(m.positions.size());
  for (const glm::vec3& p : {a, b, c, d}) {
    m.positions.push_back(p);
    m.normals.push_back(n);
  }
  for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

// Orthonormal u, v with (u, v, w) right-handed.
void basis(const glm::vec3& w, glm::vec3& u, glm::vec3& v) {
  const glm::vec3 helper = std::abs(w.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  u = glm::normalize(glm::cross(helper, w));
  v = glm::cross(w, u);
}

} // namespace

MeshData boxMesh(const glm::vec3& lo, const glm::vec3& hi) {
  MeshData m;
  const float x0 = lo.x, y0 = lo.y, z0 = lo.z, x1 = hi.x, y1 = hi.y, z1 = hi.z;
  addQuad(m, {x0, y0, z0}, {x0, y1, z0}, {x1, y1, z0}, {x1, y0, z0}, {0, 0, -1}); // bottom
  addQuad(m, {x0, y0, z1}, {x1, y0, z1}, {x1, y1, z1}, {x0, y1, z1}, {0, 0, 1});  // top
  addQuad(m, {x0, y0, z0}, {x1, y0, z0}, {x1, y0, z1}, {x0, y0, z1}, {0, -1, 0}); // front (-y)
  addQuad(m, {x0, y1, z0}, {x0, y1, z1}, {x1, y1, z1}, {x1, y1, z0}, {0, 1, 0});  // back (+y)
  addQuad(m, {x0, y0, z0}, {x0, y0, z1}, {x0, y1, z1}, {x0, y1, z0}, {-1, 0, 0}); // left (-x)
  addQuad(m, {x1, y0, z0}, {x1, y1, z0}, {x1, y1, z1}, {x1, y0, z1}, {1, 0, 0});  // right (+x)
  return m;
}

MeshData capsuleMesh(const glm::vec3& a, const glm::vec3& b, float radius, const CapsuleMeshOptions& opt) {
  MW_ASSERT(opt.segments >= 3 && opt.rings >= 1, "capsuleMesh needs segments >= 3 and rings >= 1");
  MW_ASSERT(radius > 0.0f, "capsuleMesh needs a positive radius");
  const glm::vec3 axis = b - a;
  const float len = glm::length(axis);
  const glm::vec3 w = len > 1e-6f ? axis / len : glm::vec3(0, 0, 1);
  glm::vec3 u, v;
  basis(w, u, v);

  // Latitude rows from the pole behind `a` to the pole beyond `b`: rings+1 rows per hemisphere,
  // the two equator rows (one at a, one at b) bound the cylinder.
  MeshData m;
  const int cols = opt.segments + 1; // a seam column duplicated, keeps indexing simple
  int rows = 0;
  auto addRow = [&](const glm::vec3& centre, float phi) { // phi: -pi/2 (south pole) .. pi/2
    for (int j = 0; j < cols; ++j) {
      const float theta = 2.0f * glm::pi<float>() * float(j) / float(opt.segments);
      const glm::vec3 n = std::cos(phi) * (std::cos(theta) * u + std::sin(theta) * v) + std::sin(phi) * w;
      m.positions.push_back(centre + radius * n);
      m.normals.push_back(n);
    }
    ++rows;
  };
  const float halfPi = 0.5f * glm::pi<float>();
  for (int i = 0; i <= opt.rings; ++i) addRow(a, -halfPi + halfPi * float(i) / float(opt.rings));
  for (int i = 0; i <= opt.rings; ++i) addRow(b, halfPi * float(i) / float(opt.rings));
  for (int r = 0; r + 1 < rows; ++r) {
    for (int j = 0; j < opt.segments; ++j) {
      const auto i0 = uint32_t(r * cols + j), i1 = i0 + 1, i2 = i0 + uint32_t(cols), i3 = i2 + 1;
      // Rows go from -w to +w and columns turn u -> v: (i0, i1, i3) is counter-clockwise outside.
      for (uint32_t i : {i0, i1, i3, i0, i3, i2}) m.indices.push_back(i);
    }
  }
  return m;
}

namespace {
// Flat shading: each triangle gets its own three vertices carrying the face normal.
void appendFlatTriangle(MeshData& m, const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2,
                        const glm::vec3& n) {
  const auto base = uint32_t(m.positions.size());
  for (const glm::vec3& p : {p0, p1, p2}) {
    m.positions.push_back(p);
    m.normals.push_back(n);
  }
  for (uint32_t i : {0u, 1u, 2u}) m.indices.push_back(base + i);
}
} // namespace

MeshData polytopeMesh(const std::vector<glm::vec3>& vertices,
                      const std::vector<std::array<int, 3>>& triangles) {
  MeshData m;
  if (vertices.empty() || triangles.empty()) return m;
  glm::vec3 centroid(0.0f);
  for (const auto& p : vertices) centroid += p;
  centroid /= float(vertices.size());
  for (const auto& t : triangles) {
    for (int k : t)
      MW_ASSERT(k >= 0 && size_t(k) < vertices.size(), "polytopeMesh: triangle index out of range");
    glm::vec3 p0 = vertices[size_t(t[0])], p1 = vertices[size_t(t[1])], p2 = vertices[size_t(t[2])];
    glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
    const float len = glm::length(n);
    if (len < 1e-12f) continue; // sliver: nothing to see, and its normal is noise
    n /= len;
    if (glm::dot(n, (p0 + p1 + p2) / 3.0f - centroid) < 0.0f) { // inward: flip
      std::swap(p1, p2);
      n = -n;
    }
    appendFlatTriangle(m, p0, p1, p2, n);
  }
  return m;
}

MeshData triangleMesh(const std::vector<glm::vec3>& vertices,
                      const std::vector<std::array<int, 3>>& triangles) {
  MeshData m;
  m.positions.reserve(3 * triangles.size());
  m.normals.reserve(3 * triangles.size());
  m.indices.reserve(3 * triangles.size());
  for (const auto& t : triangles) {
    for (int k : t)
      MW_ASSERT(k >= 0 && size_t(k) < vertices.size(), "triangleMesh: triangle index out of range");
    const glm::vec3 p0 = vertices[size_t(t[0])], p1 = vertices[size_t(t[1])], p2 = vertices[size_t(t[2])];
    glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
    const float len = glm::length(n);
    if (len < 1e-12f) continue;
    n /= len;
    appendFlatTriangle(m, p0, p1, p2, n);
  }
  return m;
}

std::vector<glm::vec3> boxEdges(const glm::vec3& lo, const glm::vec3& hi) {
  std::vector<glm::vec3> e;
  e.reserve(24);
  auto corner = [&](int i) {
    return glm::vec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  };
  for (int i = 0; i < 8; ++i) {
    for (int bit : {1, 2, 4}) {
      if (i & bit) continue;
      e.push_back(corner(i));
      e.push_back(corner(i | bit));
    }
  }
  return e;
}

} // namespace mw::render
