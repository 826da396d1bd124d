// 3-D convex hull of a point set, and the intersection of half-spaces (its dual).
#pragma once

#include "core/base/math.h"
#include "core/base/result.h"

#include <array>
#include <vector>

namespace mw {

// A closed convex polyhedron as a triangle mesh plus its merged face planes.
struct ConvexHull {
  std::vector<Vec3> vertices;                // hull vertices only (interior and duplicate points dropped)
  std::vector<std::array<int, 3>> triangles; // outward (counter-clockwise seen from outside)
  std::vector<Vec3> planeNormals;            // one outward unit normal per distinct face plane
  std::vector<double> planeOffsets;          // plane k: planeNormals[k] . x <= planeOffsets[k]
  std::vector<int> trianglePlane;            // plane index of each triangle
  double volume = 0.0;
};

struct ConvexHullOptions {
  double relativeTolerance =
      1e-9; // points within this fraction of the bounding diagonal of a plane count as on it
  double planeMergeCos =
      1.0 - 1e-9; // triangles whose normals agree this closely (and share a plane) merge into one face
};

// Fails with a message for fewer than 4 points, non-finite points, or a flat/collinear set.
// O(n h) (incremental, beneath-beyond), deterministic.
Result<ConvexHull> convexHull(const std::vector<Vec3>& points, const ConvexHullOptions& opt = {});

// The polytope { x : normals[i] . x <= offsets[i] } (bounded), as a hull of its vertices, via
// duality about an interior point. `interiorHint`, when given and strictly inside, is used as that
// point; otherwise one is found (the Chebyshev centre). Redundant planes are allowed.
// Fails when the set is empty, flat (no interior) or unbounded.
Result<ConvexHull> intersectHalfspaces(const std::vector<Vec3>& normals, const std::vector<double>& offsets,
                                       const Vec3* interiorHint = nullptr, const ConvexHullOptions& opt = {});

} // namespace mw
