// The world-frame shapes of one placed component: what the cost model and the checker test.
// Boxes stay axis-aligned (axis rotations only), swept boxes are box (+) segment zonotopes,
// fasteners and their insertion sweeps are capsules, mount pieces are polytopes.
#pragma once

#include "core/geometry/shape.h"
#include "core/model/device.h"
#include "core/model/mount.h"

#include <vector>

namespace mw {

struct PlacedFastener {
  Vec3 head, tip, dir;
  double radius = 0.0;
  Shape capsule; // final
  Shape sweep;   // from far outside along dir to the final position
};

// A port's access (spec rule 6) in the final pose: B, the port box grown by the clearance across d;
// the centre of B's face whose outward normal is d; how far that point is from the outside
// (Enclosure::exitDistance) against the reach allowed; and the corridor, the convex hull of B and
// B + L d with L = exit + hull diameter + 1 (wholly outside the hull, as the shared checker's).
struct PlacedAccess {
  int box = -1; // index into the component's boxes
  Aabb grown;   // B, world
  Vec3 dir = Vec3::Zero(), face = Vec3::Zero();
  double reach = 0.0, exit = 0.0;
  Shape corridor;
  double excess() const { return exit - reach; } // > 0: the port sits too deep
};

// B of rule 6: `worldBox` grown by `clearance` on its four sides across the axis direction `dir`.
// The checker, the cost model and the mount builder (which keeps a part's own corridors free) use it.
Aabb accessGrownBox(const Aabb& worldBox, const Vec3& dir, double clearance);

struct PlacedComponent {
  int component = -1;
  Vec3 position = Vec3::Zero();
  int rotation = 0;
  std::vector<Aabb> boxes; // final, world
  std::vector<uint8_t> isPort;
  std::vector<PlacedFastener> fasteners;
  std::vector<Vec3> path;    // origin positions, start .. final
  std::vector<Shape> sweeps; // segment g, box i at sweeps[g * boxes.size() + i]
  std::vector<PlacedAccess> access;
  ComponentMount mount;

  Aabb boxBounds, sweepBounds, fastenerBounds, fastenerSweepBounds, mountBounds, accessBounds;

  size_t segmentCount() const { return path.size() < 2 ? 0 : path.size() - 1; }
  const Shape& sweep(size_t segment, size_t box) const { return sweeps[segment * boxes.size() + box]; }
  Shape boxShape(size_t i) const { return Shape::makeBox(boxes[i]); }
  Shape mountShape(size_t k) const { return Shape::makePolytope(mount.pieces[k].solid); }
};

// Fills `out` (reusing its buffers). `path` must end at `position`; the mount is moved in.
// Fastener sweeps start `2 * hull diameter + length` back along their direction, as the checker's.
// Access corridors are built for every port box with access.
void placeComponent(const Device& device, int component, const Vec3& position, int rotation,
                    const std::vector<Vec3>& path, ComponentMount mount, PlacedComponent& out);
// The same with the mount already built into out.mount.
void placeComponentAroundMount(const Device& device, int component, const Vec3& position, int rotation,
                               const std::vector<Vec3>& path, PlacedComponent& out);

} // namespace mw
