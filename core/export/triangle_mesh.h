// An indexed triangle mesh: what the export builds, writes (STL, 3MF) and measures (printability,
// ray probes). Plain C++; the definitions are in core/export/mesh_files.cpp.
#pragma once

#include "core/base/math.h"
#include "core/geometry/convex_hull.h"

#include <array>
#include <vector>

namespace mw {

// Counter-clockwise seen from outside, millimetres.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;

  bool empty() const { return triangles.empty(); }
  Aabb bounds() const;
  // Signed volume by the divergence theorem (positive for an outward-oriented closed mesh).
  double volume() const;
  // Number of edge-connected pieces (triangles sharing an edge are connected).
  int connectedPieces() const;
  // Appends `other` (its indices shifted).
  void append(const TriangleMesh& other);
};

// The mesh of a convex hull (triangles as the hull gives them, outward).
TriangleMesh meshOf(const ConvexHull& hull);

} // namespace mw
