// The arrangement of blocked directions on the sphere (the non-directional blocking graph of
// Wilson and Latombe, thesis §3.5.2, for finite straight translations), used where the sampled
// candidate directions leave a part stuck.
//
// A part's straight approach along u is blocked by an obstacle O when the ray of offsets s*w
// (w = -u, s > 0) from its final pose meets the Minkowski difference O (-) part: a convex set
// whose central projection on the sphere is a convex spherical polygon. The free directions are
// the complement of the union of these polygons; every connected free region touches a vertex of
// the arrangement (a polygon corner or the crossing of two polygon edges) that is covered by no
// polygon. So the vertices left uncovered, and points a fraction of a degree around them, are the
// directions worth trying; each is then verified with the exact sweep.
//
// Obstacles are used as boxes: part boxes and box-shaped walls and mounts exactly, fastener
// capsules and other mount pieces by their bounding boxes; walls that are not boxes (slanted hull
// faces) are left to the verification. The arrangement proposes, the sweep decides.
#pragma once

#include "core/plan/insertion_world.h"

#include <vector>

namespace mw {

struct ArrangementOptions {
  double offsetDeg = 0.3;      // how far around each vertex to try
  int offsets = 8;             // points around each vertex
  size_t maxDirections = 4000; // nearest a lid first
};

struct ArrangementStats {
  int polygons = 0, vertices = 0, uncovered = 0;
};

// Insertion directions u for component c given the present parts, nearest a lid first.
std::vector<Vec3> arrangementDirections(const InsertionWorld& world, int c, const std::vector<char>& present,
                                        const ArrangementOptions& opt = {},
                                        ArrangementStats* stats = nullptr);

} // namespace mw
