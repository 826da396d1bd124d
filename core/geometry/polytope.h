// A convex polytope with the features the separating-axis and GJK kernels need.
#pragma once

#include "core/base/math.h"
#include "core/base/result.h"

#include <vector>

namespace mw {

// Cross-product separating axes with |e x f|^2 below this (relative to |e|^2 |f|^2) are skipped; see
// signed_distance.cpp. Here because Polytope precomputes some of those axes.
constexpr double kParallelAxis2 = 1e-16;

struct Polytope {
  std::vector<Vec3> vertices;
  std::vector<Vec3> faceNormals;   // outward unit normals, one per distinct face plane
  std::vector<double> faceOffsets; // faceNormals[k] . x <= faceOffsets[k] inside
  std::vector<Vec3> edgeDirs;      // unit directions of the distinct edge lines (u and -u count once)
  Aabb bounds;
  bool isAabb = false; // true when it equals `bounds`: kernels take the box fast path
  // The edges themselves (not only their directions): direction index into edgeDirs, end vertices,
  // and the two faces joined, whose normals bound the edge's arc on the Gauss map. An edge pair
  // gives a facet of the Minkowski difference only where the arcs cross; the kernels skip the other
  // cross-product axes. Empty for a polytope assembled by hand: the kernels then test them all.
  struct Edge {
    int dir, v0, v1, face0, face1;
  };
  std::vector<Edge> edges;
  // The axes edgeDirs[i] x e_k whose arcs cross the great circle normal to e_k: the only edge-edge
  // facets against any axis-aligned box (or box (+) segments, whose e_k edges cover that circle).
  // With the polytope's extent along each, centre relative to vertices[0] (translating every vertex,
  // with faceOffsets and bounds, keeps it valid). Used when boxAxesReady (set by fromPoints / fromAabb /
  // cacheBoxAxes(), and only with `edges`).
  struct BoxAxis {
    Vec3 u;
    double centre, halfWidth;
    int dir, k; // u = edgeDirs[dir] x e_k, normalised
  };
  std::vector<BoxAxis> boxAxes;
  bool boxAxesReady = false;

  // Convex hull of the points with its features. Fails on degenerate (flat) sets.
  static Result<Polytope> fromPoints(const std::vector<Vec3>& points);
  static Polytope fromAabb(const Aabb& box);

  // Rebuilds boxAxes from vertices, faceNormals, edgeDirs and edges.
  void cacheBoxAxes();

  double volume() const;
  // Largest violation of the face planes by p (<= 0 inside).
  double planeExcess(const Vec3& p) const;
};

} // namespace mw
