// The assembly animation: a timeline built from a realized design (each component moves along its
// path in assembly order, then its screws go in, then the lids close), the step list the user
// reads ("1. Insert battery from the top lid"), and the per-frame pose of the scene. Pure logic.
#pragma once

#include "core/model/design.h"
#include "core/model/device.h"
#include "ui/scene/scene.h"

#include <string>
#include <vector>

namespace mw::ui {

struct AnimStep {
  enum Kind { Insert, Screws, CloseLids } kind = Insert;
  int component = -1; // Insert, Screws
  double start = 0.0; // seconds on the timeline
  double end = 0.0;
  std::string text; // "Insert battery from the top lid"
};

struct AssemblyTimeline {
  std::vector<AnimStep> steps;
  double duration = 0.0;            // seconds at speed 1
  int stepAt(double seconds) const; // index of the step playing at that time, -1 before/after all
};

// "top", "bottom", "left", "right", "front", "back", or "lid 3" for a slanted face.
std::string faceName(const Enclosure& enclosure, int face);
// The lid face a path enters through: the lid whose outward normal opposes the first segment most.
int entryLid(const Enclosure& enclosure, const std::vector<Vec3>& path);

AssemblyTimeline buildTimeline(const Device& device, const Design& design);

struct AnimationState {
  bool active = false; // the animation panel is open and the scene is posed by it
  bool playing = false;
  double time = 0.0;    // seconds on the timeline
  float speed = 1.0f;   // 0.25 .. 4
  float explode = 0.0f; // 0: assembled, 1: parts pushed apart by their distance from the centre
  double fraction(const AssemblyTimeline& tl) const { return tl.duration > 0 ? time / tl.duration : 0.0; }
  // Advances while playing; stops at the end.
  void advance(const AssemblyTimeline& tl, double dt);
};

// Poses the scene built from `design` at `time`: parts not yet inserted are hidden, the part being
// inserted sits along its path, screws slide in along their axes, the enclosure turns opaque as the
// lids close. `explode` pushes parts outward from the enclosure's centre. Changes transforms and
// visibility only (not the geometry revision).
void poseScene(Scene& scene, const Device& device, const Design& design, const AssemblyTimeline& tl,
               double time, float explode);
// Back to the assembled pose (every item visible, identity transforms).
void resetPose(Scene& scene);

// A point at fraction u (0..1) of a polyline's length.
Vec3 alongPath(const std::vector<Vec3>& path, double u);

} // namespace mw::ui
