#include "core/io/mesh_triangles.h"

#include "core/base/format.h"

#include <algorithm>

namespace mw {

void MeshTriangles::add(const Vec3& a, const Vec3& b, const Vec3& c) {
  ++total;
  const double l2 = std::max({(b - a).squaredNorm(), (c - a).squaredNorm(), (c - b).squaredNorm()});
  // Zero area: coincident corners, or collinear ones up to rounding (sine of the spread ~1e-9).
  if (!(l2 > 0) || (b - a).cross(c - a).norm() <= 1e-9 * l2) {
    ++degenerate;
    return;
  }
  points.push_back(a);
  points.push_back(b);
  points.push_back(c);
}

Result<std::vector<Vec3>> MeshTriangles::finish(const std::string& noTriangles) {
  if (total == 0) return Status::badInput("no triangles found (" + noTriangles + ")");
  if (points.empty())
    return Status::badInput(
        "all " + (total == 1 ? std::string("1 triangle is") : std::to_string(total) + " triangles are") +
        " degenerate (zero area)");
  if (corners) *corners = points;
  auto less = [](const Vec3& a, const Vec3& b) {
    return a.x() != b.x() ? a.x() < b.x() : a.y() != b.y() ? a.y() < b.y() : a.z() < b.z();
  };
  std::sort(points.begin(), points.end(), less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return std::move(points);
}

std::string meshPointText(const Vec3& p) {
  return "(" + formatNumber(p.x(), 4) + ", " + formatNumber(p.y(), 4) + ", " + formatNumber(p.z(), 4) + ")";
}

std::string countText(uint64_t n, const std::string& word) {
  if (n == 1) return "1 " + word;
  return std::to_string(n) + " " + (word == "vertex" ? "vertices" : word == "mesh" ? "meshes" : word + "s");
}

} // namespace mw
