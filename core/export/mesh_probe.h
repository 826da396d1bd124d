// Ray probes of exported meshes (issue 11): which triangles a ray along a world axis meets, and
// whether a point is inside the solid (crossing parity). The export casts rays from every access
// port's face through its own bodies with it (castAccessRays); the tests use it to compare the
// meshes with the printed solid the spec defines. Plain C++, no CGAL.
#pragma once

#include "core/base/math.h"
#include "core/export/triangle_mesh.h"

#include <string>
#include <vector>

namespace mw {

struct Design;
struct Device;

class MeshProbe {
public:
  // The triangles of every mesh, bucketed per axis on a grid of `cell` mm across that axis.
  explicit MeshProbe(const std::vector<const TriangleMesh*>& meshes, double cell = 2.0);

  // Number of triangles the ray origin + s * sign * e_axis (s > minS) crosses. Triangles parallel
  // to the ray are not crossed.
  int hits(const Vec3& origin, int axis, int sign, double minS = 0.0) const;
  // Inside the union of the meshes: the parity of crossings along +x, +y and +z, by majority (a ray
  // through an edge or a vertex miscounts on one axis at most for points off the surface).
  bool inside(const Vec3& p) const;

private:
  struct Tri {
    Vec3 a, b, c;
  };
  struct AxisGrid {
    double lo[2] = {0, 0};
    int n[2] = {1, 1};
    std::vector<std::vector<int>> cells;
  };
  std::vector<Tri> tris_;
  AxisGrid grid_[3];
  double cell_;
};

// Whether triangle (a, b, c) and the open box `box` share a point (separating axes: the box's three
// axes, the triangle's normal, the nine edge-axis cross products; touching is no overlap).
bool triangleCrossesBox(const Vec3& a, const Vec3& b, const Vec3& c, const Aabb& box);

// The number of triangles of the meshes that cross the open box (issue 11: an access corridor
// crossed by no triangle, part of it outside the print, is empty of material).
int trianglesCrossing(const std::vector<const TriangleMesh*>& meshes, const Aabb& box);

struct AccessRayOptions {
  double spacing = 1.0; // rays at most this far apart over each port face (mm)
  int minPerSide = 5;   // at least this many rays across each side of the face
};

// One port with access: a grid of rays over the face of B (the port box grown by the clearance)
// whose normal is d, cast outward along d from that face; a ray is blocked when it crosses a
// triangle of any exported body.
struct AccessRays {
  std::string port; // "controller: USB port"
  int rays = 0;
  int blocked = 0;
  int insideHull = 0; // rays that start strictly inside the hull (the closed hull would block them)
};

std::vector<AccessRays> castAccessRays(const Device& device, const Design& design,
                                       const std::vector<const TriangleMesh*>& bodies,
                                       const AccessRayOptions& opt = {});

} // namespace mw
