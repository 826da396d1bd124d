// The centre of mass of a design (the seed paper's future work: "a desired center of mass for
// Clumsy"), and its weighted distance to the device's balance goal.
//
// The mass model, stated so that a maker can judge it (docs/balance.md):
// - a part weighs its "mass_g"; without one, its body-box volume times `estimateDensity`, and the
//   report lists it as estimated. The mass sits at the volume-weighted centroid of its body boxes
//   (ports are shafts and sockets: small and partly outside);
// - each screw is a steel cylinder of its radius and length;
// - printed mounts and the enclosure shell (the hull less the inner volume, lids included) are
//   PLA at `printDensity` times `printFill`; mount pieces at their exact convex centroids.
#pragma once

#include "core/model/design.h"
#include "core/model/device.h"

#include <optional>
#include <string>
#include <vector>

namespace mw {

struct MassOptions {
  // g/cm^3 for a part without "mass_g": the median of mass_g over body-box volume across the 32
  // parts of assets/components (0.67 for an Uno to 3.0 for an N20 motor).
  double estimateDensity = 1.4;
  double printDensity = 1.24;    // g/cm^3: PLA
  double printFill = 1.0;        // plastic share of printed volume: 2 mm walls and pillars print solid
  double fastenerDensity = 7.85; // g/cm^3: steel screws
  bool fasteners = true;
  bool mounts = true;
  // The shell is fixed: it moves the centre of mass toward its own centroid, and no layout moves it.
  bool enclosure = true;
};

// A mass and its first moment: contributions add.
struct MassSum {
  double mass = 0.0;          // g
  Vec3 moment = Vec3::Zero(); // g mm
  void add(double m, const Vec3& at) {
    mass += m;
    moment += m * at;
  }
  void add(const MassSum& o) {
    mass += o.mass;
    moment += o.moment;
  }
  Vec3 center() const { return mass > 0 ? Vec3(moment / mass) : Vec3::Zero(); }
};

struct MassProperties {
  double mass = 0.0;          // g, everything counted
  Vec3 center = Vec3::Zero(); // world, mm
  double partsMass = 0.0, fastenersMass = 0.0, mountsMass = 0.0, enclosureMass = 0.0;
  std::vector<int> estimated;            // components without "mass_g" (mass from estimateDensity)
  std::vector<int> unplaced;             // components the design does not place (left out of the sum)
  std::optional<double> balanceDistance; // BalanceGoal::distance(center), when the device has a goal
};

// The part's mass in grams: mass_g, or its body volume times opt.estimateDensity (`estimated` set).
double partMass(const Component& c, const MassOptions& opt = {}, bool* estimated = nullptr);
// The volume-weighted centroid of the body boxes (of all boxes when none is a body), component frame.
Vec3 partCentroid(const Component& c);
// Volume (mm^3) and centroid of the convex hull of `points` as a MassSum at `density` g/cm^3;
// empty for a flat or degenerate set.
MassSum convexSolidMass(const std::vector<Vec3>& points, double density);

// The per-device constants, for callers that evaluate many layouts (core/optim/balance_refiner.h).
class MassModel {
public:
  explicit MassModel(const Device& device, const MassOptions& opt = {});

  // Part c (with its screws) at a pose, world.
  MassSum component(int c, const Vec3& position, const Mat3& rotation) const;
  MassSum component(int c, const Vec3& position, int rotation) const;
  // A mount's printed pieces (zero when opt.mounts is off).
  MassSum mount(const ComponentMount& m) const;
  const MassSum& enclosure() const { return enclosure_; } // zero when opt.enclosure is off
  const std::vector<int>& estimated() const { return estimated_; }
  const MassOptions& options() const { return opt_; }

  struct Part {
    double mass = 0.0;            // g, part only
    Vec3 centroid = Vec3::Zero(); // component frame
    MassSum fasteners;            // component frame
  };
  const Part& part(int c) const { return parts_[size_t(c)]; }

private:
  MassOptions opt_;
  std::vector<Part> parts_;
  std::vector<int> estimated_;
  MassSum enclosure_;
};

// One line for the command line: "centre of mass (x, y, z) mm, M g (...)", the estimated parts and
// the balance goal's distance.
std::string massSummary(const Device& device, const MassProperties& m, const MassOptions& opt = {});

// The whole design: every placed part, its screws and mount, and the shell. The GUI's marker
// draws `center`.
MassProperties centerOfMass(const Device& device, const Design& design, const MassOptions& opt = {});

} // namespace mw
