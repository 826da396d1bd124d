// Fewer vertices for a convex hull: a dense scan or a finely tessellated CAD mesh has a hull of
// thousands of vertices, and every query on the enclosure (walls, inner volume, the cost J_b, the
// checker) grows with its faces. OpenMesh's Decimater (quadric error metric, Garland-Heckbert)
// collapses the hull's triangle mesh edge by edge onto existing vertices, flattest regions first,
// until maxVertices are left; their hull is the result. It keeps only original vertices, so the
// simplified hull lies inside the original one: it never grows past the mesh, it loses volume,
// which is reported (volume below).
//
// The hull is simplified, not the mesh: decimating the mesh would spend the budget on concave
// detail the hull drops anyway, and costs more than the hull of all its points.
#pragma once

#include "core/base/result.h"
#include "core/geometry/convex_hull.h"

#include <cstddef>

namespace mw {

struct HullSimplificationOptions {
  size_t maxVertices = 2000; // the result has at most this many vertices (at least 4)
  ConvexHullOptions hull;    // tolerances of the hull of the kept vertices
};

// `hull` itself when it has no more than maxVertices; otherwise the hull of the maxVertices
// vertices the decimation keeps. Fails only when the kept vertices are flat (maxVertices too small
// for a thin shape).
Result<ConvexHull> simplifyHull(const ConvexHull& hull, const HullSimplificationOptions& opt = {});

} // namespace mw
