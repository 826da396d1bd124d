// `mountwise check`: every infeasibility of a design, with the parts involved and the reason.
// It applies exactly the rules 1-6 of ../shared/spec/device-format.md ("What makes a design valid")
// with exact convex geometry; the GUI draws the same verdict in red.
#pragma once

#include "core/model/design.h"
#include "core/model/device.h"

#include <string>
#include <vector>

namespace mw {

enum class IssueKind {
  Identity,  // a component missing or placed twice
  Rotation,  // not a proper rotation, or not in the allowed set
  Lock,      // a locked value moved
  Path,      // the path does not end at the position, or does not start outside
  Slide,     // the last segment is not the component's slide
  Outside,   // a part leaves the inner volume or enters a keep-out wall; a mount leaves the hull or
             // enters a keep-out
  Layout,    // two parts overlap in the final placement
  Mount,     // missing mount, a tip outside its mount, a piece not attached to a solid wall
  Insertion, // the swept volume of a component hits something on its way in
  Fastener,  // a screw's insertion is blocked
  Access,    // a port with access is too deep, or its access corridor is blocked (rule 6)
};

const char* issueKindName(IssueKind k);

struct Infeasibility {
  IssueKind kind = IssueKind::Layout;
  int component = -1;  // the part that is infeasible
  int other = -1;      // the part it conflicts with; -1 for walls, the enclosure or none
  double amount = 0;   // penetration depth or excess in mm, when it applies
  std::string message; // the full line, as `check` prints it
  std::string reason;  // short, for a tooltip: "blocked during insertion by battery"
  // Where an Insertion or Fastener issue collides, so the GUI can draw the very shape the checker
  // tested (PlacedComponent::sweep(segment, box), PlacedFastener::sweep); -1 when not applicable.
  int segment = -1;        // Insertion: path segment, 0 = path[0] -> path[1]
  int box = -1;            // Insertion: the box of `component` swept along it; Access: the port box
  int fastener = -1;       // Fastener: the screw of `component` whose insertion sweep collides
  bool otherMount = false; // Insertion / Fastener / Access: it hits the mount of `other` (not its parts)
};

struct CheckOptions {
  double tolerance = 0.05; // mm of penetration that still counts as touching (the spec's)
};

struct CheckReport {
  std::vector<Infeasibility> issues;
  double fillRatio = 0.0;
  bool valid() const { return issues.empty(); }
  // Every component named by an issue (as component or other), sorted, unique.
  std::vector<int> componentsInConflict() const;
};

CheckReport checkDesign(const Device& device, const Design& design, const CheckOptions& opt = {});

} // namespace mw
