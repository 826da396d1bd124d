// Printability (issue 14): the surface of a body that needs support in a print orientation (faces
// looking down and tilted more than 45 degrees from vertical, except those resting on the bed), and
// the orientation, among candidates, that needs the least. Plain C++ on the exported mesh.
#pragma once

#include "core/base/math.h"
#include "core/export/triangle_mesh.h"

#include <cstddef>
#include <string>
#include <vector>

namespace mw {

struct OverhangOptions {
  double maxOverhangDeg = 45.0; // a downward face tilted further than this from vertical needs support
  double bedTolerance = 0.05;   // faces this close to the lowest point (mm), facing down, lie on the bed
};

struct OverhangArea {
  double support = 0.0; // mm^2 of faces needing support
  double bed = 0.0;     // mm^2 of faces lying on the bed
  double height = 0.0;  // mm, the body's extent along the down direction
};

// `down` is the unit world direction that points at the bed.
OverhangArea overhangArea(const TriangleMesh& mesh, const Vec3& down, const OverhangOptions& opt = {});

// Whether triangle t needs support; `lowest` is the largest v . down over the mesh (the bed).
bool needsSupport(const TriangleMesh& mesh, size_t t, const Vec3& down, double lowest,
                  const OverhangOptions& opt = {});
double lowestAlong(const TriangleMesh& mesh, const Vec3& down);
double triangleArea(const TriangleMesh& mesh, size_t t);

struct PrintOrientation {
  Vec3 down = Vec3(0, 0, -1); // world direction pointing at the bed
  std::string label;          // "open side up (lid_0 up)", "outer face down", "+x side down"
  OverhangArea area;          // filled by chooseOrientation
};

struct OrientationOptions {
  OverhangOptions overhang;
  // Support areas within max(tieArea, tieShare * least) of the least count as equal; among those the
  // one with most area on the bed wins (it sticks and stands best), then the earliest candidate.
  double tieArea = 1.0;   // mm^2
  double tieShare = 0.01; // of the least area
};

// Measures every candidate (in place) and returns the index of the chosen one. Needs at least one.
size_t chooseOrientation(const TriangleMesh& mesh, std::vector<PrintOrientation>& candidates,
                         const OrientationOptions& opt = {});

// The six world axis directions as candidates ("-z side down", "+z side down", ...), after `first`,
// skipping directions already there.
std::vector<PrintOrientation> withAxisCandidates(std::vector<PrintOrientation> first);

// The rotation taking `down` to -z (the bed's frame); a half turn about x when down is +z.
Mat3 printRotation(const Vec3& down);

} // namespace mw
