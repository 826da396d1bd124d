// An electromechanical component (seed paper eq. 6, 9): boxes with body/port roles, capsule
// fasteners, a mount flag, an optional final slide, the allowed rotations and locks.
#pragma once

#include "core/base/math.h"
#include "core/model/rotation.h"

#include <optional>
#include <string>
#include <vector>

namespace mw {

enum class BoxRole { Body, Port };

// Spec rule 6: a port that must be reachable from outside once the device is closed (a socket a
// cable plugs into, a switch a finger moves, a sensor that must see out).
struct Access {
  Vec3 dir = Vec3(1, 0, 0);    // one of the component frame's six axis directions (unit)
  double clearance = 0.0;      // the port box grows by this on its four sides across dir (mm)
  std::optional<double> reach; // how far inside the outer surface its face may sit (mm); unset: the
                               // spec's default, wall_thickness + 2
  double reachFor(double wallThickness) const { return reach ? *reach : wallThickness + 2.0; }
};

struct ComponentBox {
  Aabb box; // component frame, max > min on every axis
  BoxRole role = BoxRole::Body;
  std::string name;             // optional ("USB-B socket"): messages say it; an extension key
  std::optional<Access> access; // port boxes only
};

// A screw or rivet: a capsule from `head` to `tip()` with `radius`, inserted along `dir` from
// outside the enclosure right after its component.
struct Fastener {
  Vec3 head = Vec3::Zero();
  Vec3 dir = Vec3(0, 0, -1); // unit
  double length = 1.0;       // > 0
  double radius = 1.5;       // > 0
  Vec3 tip() const { return head + length * dir; }
};

// The last, fixed straight segment of the assembly path (P^2 of the paper), component frame.
struct Slide {
  Vec3 dir = Vec3(0, 0, -1); // unit
  double length = 0.0;       // > 0
};

// How the real part is held once the device is closed (our extension key "holding" on a component;
// the shared format ignores it). Immobilization and the mount builder read it; docs/components.md
// lists which library part uses which.
enum class Holding {
  Auto,   // not given: Screws when it has fasteners, Cradle when "mount" is set, Panel when it has
          // neither screws nor a mount but a port box with access (a switch, a jack), else Wedge
  Screws, // its fasteners bite into printed pillars (the spec's mount)
  Panel,  // a panel part (pushbutton, switch, jack, LED clip): a nut or clip holds it in the wall
          // or lid its access port passes through; needs no printed piece
  Clip,   // a screwless part in a printed clip: the cradle plus two cheeks gripping opposite sides,
          // whose snap lips hold it on the cradle
  Cradle, // rests on a printed block; held only when walls or other parts close it in
  Wedge,  // no printed piece: held only by walls and other parts
};
const char* holdingName(Holding h); // "auto", "screws", "panel", "clip", "cradle", "wedge"
bool parseHolding(const std::string& s, Holding& out);

struct Lock {
  std::optional<double> x, y, z; // world coordinates of the component origin
  std::optional<int> rotation;   // axis rotation index
  bool locksPosition(int axis) const { return (axis == 0 ? x : axis == 1 ? y : z).has_value(); }
  double value(int axis) const { return *(axis == 0 ? x : axis == 1 ? y : z); }
  bool any() const { return x || y || z || rotation; }
  bool fullyLocked() const { return x && y && z && rotation; }
};

struct Component {
  std::string id;
  std::vector<ComponentBox> boxes;
  std::vector<Fastener> fasteners;
  bool mount = false;
  std::optional<Slide> slide;
  RotationSet rotations = RotationSet::Axis24;
  Lock lock;
  // "mass_g" (an extension key, grams, > 0); absent: core/analysis/center_of_mass.h estimates it
  // from the body volume.
  std::optional<double> massGrams;
  Holding holding = Holding::Auto; // as given in the file (Auto when absent)

  // Library metadata: optional in the interchange format (unknown keys there), kept by the app.
  std::string name;     // "Arduino Uno R3"
  std::string category; // "board", "motor", ...
  std::string source;   // where the dimensions come from (datasheet, reference layout)

  // Sum of body-box volumes (the fill-ratio numerator of the checker).
  double bodyVolume() const;
  // Bounds of all boxes and fastener capsules, component frame.
  Aabb localBounds() const;
  // Bounds of body boxes and fasteners only: what must fit in the inner volume.
  Aabb insideBounds() const;
  // Allowed rotation indices, or just the locked one.
  std::vector<int> rotationChoices() const;
  bool hasAccess() const;
  // The holding Auto stands for (never Auto).
  Holding effectiveHolding() const;
  // How messages name box i: its name when the file gives one, else "port box 1" / "box 1".
  std::string boxLabel(size_t i) const;
};

} // namespace mw
