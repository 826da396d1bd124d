// The points the mesh importer takes from a file: the vertices of its non-degenerate triangles.
// Shared by the readers of core/io/mesh_import.cpp (glTF) and core/io/openmesh_reader.cpp (STL,
// OBJ, OFF, PLY), with the two ways their messages name things; internal to core/io.
#pragma once

#include "core/base/math.h"
#include "core/base/result.h"

#include <cstdint>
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

// "(1.5, -2, 1e+09)": a point in a reader's message, four significant digits.
std::string meshPointText(const Vec3& p);
// "1 vertex", "3 vertices", "2 meshes", "0 triangles": a count and its noun.
std::string countText(uint64_t n, const std::string& word);

} // namespace mw
