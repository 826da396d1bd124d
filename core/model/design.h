// A design (the design file): the assembly order, each component's pose and path, and the mounts.
// And the design state the optimizer and the editor change: pose, approach angles, order.
#pragma once

#include "core/base/math.h"
#include "core/model/mount_builder.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace mw {

struct Device;

struct Placement {
  int component = -1; // index into Device::components
  Vec3 position = Vec3::Zero();
  int rotation = 0; // axis rotation index; -1 when the file's matrix is not an axis rotation
  Mat3 rotationMatrix = Mat3::Identity(); // as read (the checker judges the matrix itself)
  std::vector<Vec3> path; // world positions of the origin, from the start (outside) to the final
};

struct DesignStats {
  bool valid = false;
  double seconds = 0.0;
  double cost = 0.0;
  uint64_t seed = 0;
  // Not required by the format; written for benchmarks.
  uint64_t evaluations = 0;
  int threads = 1;
  std::string method;
  // Extension keys (the format ignores unknown keys), written when set: the centre of mass
  // (core/analysis/center_of_mass.h), its mass and the balance goal's weighted distance.
  std::optional<Vec3> centerOfMass;
  double massGrams = 0.0;
  std::optional<double> balanceDistance;
  std::optional<bool> makerReady; // set by `design --strict` (core/analysis/maker_ready.h)
  std::string makerFailed;        // "immobilization: battery can rattle (...)", when not ready
};

struct Design {
  std::string device;
  std::vector<Placement> placements;  // assembly order, first assembled first
  std::vector<ComponentMount> mounts; // indexed by component (Device order); may be empty lists
  DesignStats stats;

  const Placement* placementOf(int component) const;
};

// ---- The editable state -----------------------------------------------------------------------

// Travel direction of the approach segment (seed paper eq. 7):
// u = (cos a cos b, cos a sin b, sin a). a = -pi/2 is straight down.
Vec3 approachDirection(double alpha, double beta);
void approachAngles(const Vec3& direction, double& alpha, double& beta);

struct ComponentState {
  Vec3 position = Vec3::Zero();
  int rotation = 0;        // axis rotation index
  double alpha = -kPi / 2; // approach angles
  double beta = 0.0;
  std::vector<uint8_t> mountChoice; // per fastener: a direction or kMountAuto (empty = all auto)
};

struct DesignState {
  std::vector<ComponentState> components; // indexed by component
  std::vector<int> order;                 // assembly order of component indices
};

struct PathOptions {
  double startClearance = 1.0; // the start pose clears the hull by this much along the approach
};

// The path of a component: start outside the hull, approach along u to the point before the
// slide, then the slide (if any) to the final position.
std::vector<Vec3> buildPath(const Device& device, int component, const ComponentState& state,
                            const PathOptions& opt = {});

// The state a design file describes (approach angles from its last approach segment).
DesignState stateFromDesign(const Device& device, const Design& design);

// A state with every lock applied and the rest at the inner volume's centre, heuristic order.
DesignState initialState(const Device& device);

// Applies the component's locks to a state (positions and rotation).
void applyLocks(const Device& device, int component, ComponentState& state);

// The order that inserts parts farthest from the main lid first (seed paper, Appendix C).
std::vector<int> heuristicOrder(const Device& device, const DesignState& state);

// The design file content of a state: paths and mounts built from the poses.
Design realizeDesign(const Device& device, const DesignState& state, const MountOptions& mountOpt = {},
                     const PathOptions& pathOpt = {});

} // namespace mw
