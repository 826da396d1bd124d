// Internal to core/export: the concave-import geometry evaluated by CGAL in
// core/export/cgal_decomposition.cpp (Nef polyhedra; the second and last translation unit that
// includes CGAL). Plain types in and out; core/export/concave_import.h is the public side.
#pragma once

#include "core/base/math.h"
#include "core/base/result.h"

#include <vector>

namespace mw::exportdetail {

// The region between a closed mesh and its convex hull, cut into convex pieces.
struct HullMinusMesh {
  double hullVolume = 0;                 // mm^3, the exact convex hull of the mesh's points
  double meshVolume = 0;                 // mm^3, enclosed by the mesh
  std::vector<std::vector<Vec3>> pieces; // vertices of each convex piece (rounded to doubles)
  std::vector<double> pieceVolumes;      // mm^3, of each piece (exact, then rounded)
};

// `corners`: triangles, three corners each, that must form a closed, consistently oriented
// 2-manifold surface once equal corners are merged (either orientation). Fails with a message when
// they do not, or when CGAL throws. Exact (Epeck) Nef polyhedra: hull minus mesh, regularized, then
// CGAL::convex_decomposition_3; the pieces are its marked volumes.
Result<HullMinusMesh> convexPiecesOfHullMinusMesh(const std::vector<Vec3>& corners);

// How well the convex regions `keepouts` (each the hull of its points) cover the hull minus the
// mesh: `meshCovered` is the mesh's volume inside their union (given away: the device is smaller
// than the mesh there), `notchUncovered` the hull-minus-mesh volume outside it (kept: the device is
// larger than the mesh there). Same input rules as above.
struct CoverVolumes {
  double meshCovered = 0;    // mm^3
  double notchUncovered = 0; // mm^3
};
Result<CoverVolumes> coverOfHullMinusMesh(const std::vector<Vec3>& corners,
                                          const std::vector<std::vector<Vec3>>& keepouts);

} // namespace mw::exportdetail
