// A convex polytope with the features the separating-axis and GJK kernels need.
#pragma once

#include "core/base/math.h"
#include "core/base/result.h"

#include <cstdint>
#include <vector>

namespace mw {

// Cross-product separating axes with |e x f|^2 below this (relative to |e|^2 |f|^2) are skipped; see
// signed_distance.cpp. Here because Polytope precomputes some of those axes.
constexpr double kParallelAxis2 = 1e-16;
// Largest distance of a vertex from the fitted box's corner, relative to the box's diagonal, for
// Polytope::isOrientedBox.
constexpr double kOrientedBoxFit = 1e-13;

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
  // with faceOffsets and bounds, keeps it valid). Used when boxAxesReady (set by fromPoints and
  // cacheBoxAxes(), and only with `edges`; fromAabb leaves them out, as boxes take the box path).
  struct BoxAxis {
    Vec3 u;
    double centre, halfWidth;
    int dir, k; // u = edgeDirs[dir] x e_k, normalised
  };
  std::vector<BoxAxis> boxAxes;
  bool boxAxesReady = false;
  // The same planes and box axes as one structure-of-arrays block for the kernels' loops (they
  // vectorise, and one block is one stream of cache lines): for F faces nx[F] ny[F] nz[F] and the
  // offset relative to vertices[0], o - n . vertices[0]; then for A box axes ux[A] uy[A] uz[A]
  // centre[A] halfWidth[A]. Relative, like the box axes, so that translating keeps it valid.
  std::vector<double> satTable;
  // Face/edge adjacency: bit i of faceEdgeMask[f] is set when edges[i] joins face f (built with the
  // tables; empty when there are more than 64 edges). Lets the kernels find the edges whose faces
  // lie on both sides of a plane from one pass over the faces.
  std::vector<uint64_t> faceEdgeMask;
  // When the polytope is a box in an orthonormal frame (the mount builder's pillars for screws that
  // are not axis-aligned: core/model/mount_motion.h), that box: its centre relative to vertices[0]
  // (translating keeps it valid, as above), unit axes (rows of obAxes) and half sizes. Set by
  // cacheBoxAxes when every vertex lies within kOrientedBoxFit (relative to the size) of the fitted
  // box's corner, so the kernels' closed forms for it differ from the hull by less than that.
  bool isOrientedBox = false;
  Vec3 obCentreRel = Vec3::Zero(), obHalf = Vec3::Zero();
  Mat3 obAxes = Mat3::Identity();

  // Convex hull of the points with its features. Fails on degenerate (flat) sets.
  static Result<Polytope> fromPoints(const std::vector<Vec3>& points);
  static Polytope fromAabb(const Aabb& box);
  // Becomes fromAabb(box), reusing this polytope's buffers (the optimizer rebuilds mounts per move).
  void assignAabb(const Aabb& box);

  // Rebuilds boxAxes, satTable and faceEdgeMask from vertices, faceNormals, faceOffsets, edgeDirs and edges.
  void cacheBoxAxes();

  double volume() const;
  // Largest violation of the face planes by p (<= 0 inside).
  double planeExcess(const Vec3& p) const;
};

} // namespace mw
