// The points the mesh importer takes from a file: the vertices of its non-degenerate triangles.
// Shared by the readers of core/io/mesh_import.cpp (glTF) and core/io/openmesh_reader.cpp (STL,
// OBJ, OFF, PLY); internal to core/io.
#pragma once

#include "core/base/math.h"
#include "core/base/result.h"

#include <string>
#include <vector>

namespace mw {

struct MeshTriangles {
  std::vector<Vec3> points;
  size_t total = 0, degenerate = 0; // triangles seen, and those of zero area among them
  // When set, finish() also stores the kept triangles there, three corners each, in file order
  // (the concave import needs the surface, not only its points).
  std::vector<Vec3>* corners = nullptr;

  // Keeps the corners of a triangle of non-zero area (up to rounding); counts the others.
  void add(const Vec3& a, const Vec3& b, const Vec3& c);
  // Sorted distinct points (so the result does not depend on the triangle order). Fails without any
  // triangle (`noTriangles` says why there are none) or when every triangle is degenerate.
  Result<std::vector<Vec3>> finish(const std::string& noTriangles);
};

} // namespace mw
