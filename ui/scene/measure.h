// The Measure tool: two points picked on parts or on the enclosure and the distance between
// them in mm; when both lie on parallel faces, also the gap between those faces (the distance
// along their normal, what a caliper reads). Pure logic: picks come from ui/scene/scene.h, the
// view draws the line and the label.
#pragma once

#include "ui/scene/scene.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace mw::ui {

struct MeasurePoint {
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f}; // of the face picked (world, unit)
  int item = -1;                      // scene item picked
};

struct MeasureOptions {
  float parallelDegrees = 2.0f; // faces within this angle count as parallel
};

struct Measurement {
  std::vector<MeasurePoint> points; // 0, 1 or 2; a third pick starts a new measurement

  bool complete() const { return points.size() == 2; }
  glm::vec3 delta() const; // second minus first (0 until complete)
  float distance() const;  // |delta|, mm
  // Both points on parallel faces (either way round): their gap along the first face's normal.
  bool facesParallel(const MeasureOptions& options = {}) const;
  float faceGap() const;
  // "42.0 mm (dx 40.0, dy -12.0, dz 0.0); faces 40.0 mm apart"; "" until complete.
  std::string text() const;
};

// Adds a picked point (a miss does nothing and returns false). After two points the next pick
// starts a new measurement.
bool addMeasurePoint(Measurement& m, const PickHit& hit);

} // namespace mw::ui
