#include "ui/scene/measure.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <cstdio>

namespace mw::ui {

glm::vec3 Measurement::delta() const {
  return complete() ? points[1].point - points[0].point : glm::vec3(0.0f);
}

float Measurement::distance() const { return glm::length(delta()); }

bool Measurement::facesParallel(const MeasureOptions& o) const {
  if (!complete()) return false;
  return std::abs(glm::dot(points[0].normal, points[1].normal)) >= std::cos(glm::radians(o.parallelDegrees));
}

float Measurement::faceGap() const {
  return complete() ? std::abs(glm::dot(delta(), points[0].normal)) : 0.0f;
}

std::string Measurement::text() const {
  if (!complete()) return "";
  const glm::vec3 d = delta();
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.1f mm (dx %.1f, dy %.1f, dz %.1f)", double(distance()), double(d.x),
                double(d.y), double(d.z));
  std::string t = buf;
  if (facesParallel()) {
    std::snprintf(buf, sizeof buf, "; faces %.1f mm apart", double(faceGap()));
    t += buf;
  }
  return t;
}

bool addMeasurePoint(Measurement& m, const PickHit& hit) {
  if (!hit) return false;
  if (m.points.size() >= 2) m.points.clear();
  m.points.push_back(MeasurePoint{hit.point, hit.normal, hit.item});
  return true;
}

} // namespace mw::ui
