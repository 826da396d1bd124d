#include "core/export/printability.h"

#include "core/base/assert.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace mw {

namespace {

Vec3 unitNormal(const TriangleMesh& m, size_t t) {
  const auto& tri = m.triangles[t];
  const Vec3& a = m.vertices[size_t(tri[0])];
  Vec3 n = (m.vertices[size_t(tri[1])] - a).cross(m.vertices[size_t(tri[2])] - a);
  double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

bool onBed(const TriangleMesh& m, size_t t, const Vec3& down, double lowest, const OverhangOptions& opt) {
  for (int k = 0; k < 3; ++k)
    if (m.vertices[size_t(m.triangles[t][size_t(k)])].dot(down) < lowest - opt.bedTolerance) return false;
  return unitNormal(m, t).dot(down) > 0.999;
}

} // namespace

double triangleArea(const TriangleMesh& m, size_t t) {
  const auto& tri = m.triangles[t];
  const Vec3& a = m.vertices[size_t(tri[0])];
  return 0.5 * (m.vertices[size_t(tri[1])] - a).cross(m.vertices[size_t(tri[2])] - a).norm();
}

double lowestAlong(const TriangleMesh& mesh, const Vec3& down) {
  double lowest = -kInf;
  for (const auto& v : mesh.vertices) lowest = std::max(lowest, v.dot(down));
  return lowest;
}

bool needsSupport(const TriangleMesh& mesh, size_t t, const Vec3& down, double lowest,
                  const OverhangOptions& opt) {
  // A face tilted theta from vertical has n . down = sin(theta) when it looks down.
  if (!(unitNormal(mesh, t).dot(down) > std::sin(opt.maxOverhangDeg * kPi / 180.0))) return false;
  return !onBed(mesh, t, down, lowest, opt);
}

OverhangArea overhangArea(const TriangleMesh& mesh, const Vec3& down, const OverhangOptions& opt) {
  OverhangArea a;
  if (mesh.empty()) return a;
  const double lowest = lowestAlong(mesh, down);
  double highest = kInf;
  for (const auto& v : mesh.vertices) highest = std::min(highest, v.dot(down));
  a.height = lowest - highest;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (onBed(mesh, t, down, lowest, opt))
      a.bed += triangleArea(mesh, t);
    else if (needsSupport(mesh, t, down, lowest, opt))
      a.support += triangleArea(mesh, t);
  }
  return a;
}

size_t chooseOrientation(const TriangleMesh& mesh, std::vector<PrintOrientation>& candidates,
                         const OrientationOptions& opt) {
  MW_ASSERT(!candidates.empty(), "chooseOrientation needs at least one candidate");
  double least = kInf;
  for (auto& c : candidates) {
    c.area = overhangArea(mesh, c.down, opt.overhang);
    least = std::min(least, c.area.support);
  }
  const double tie = std::max(opt.tieArea, opt.tieShare * least);
  size_t best = candidates.size();
  for (size_t i = 0; i < candidates.size(); ++i) {
    if (candidates[i].area.support > least + tie) continue;
    if (best == candidates.size() || candidates[i].area.bed > candidates[best].area.bed + opt.tieArea)
      best = i;
  }
  return best;
}

std::vector<PrintOrientation> withAxisCandidates(std::vector<PrintOrientation> first) {
  static const char* kNames[6] = {"-z side down", "+z side down", "-x side down",
                                  "+x side down", "-y side down", "+y side down"};
  const Vec3 dirs[6] = {Vec3(0, 0, -1), Vec3(0, 0, 1),  Vec3(-1, 0, 0),
                        Vec3(1, 0, 0),  Vec3(0, -1, 0), Vec3(0, 1, 0)};
  for (int i = 0; i < 6; ++i) {
    bool seen = false;
    for (const auto& c : first) seen = seen || c.down.dot(dirs[i]) > 1.0 - 1e-9;
    if (!seen) first.push_back(PrintOrientation{dirs[i], kNames[i], {}});
  }
  return first;
}

Mat3 printRotation(const Vec3& down) {
  const Vec3 bed(0, 0, -1);
  if (down.dot(bed) < -1.0 + 1e-12) return Vec3(1, -1, -1).asDiagonal();
  return Eigen::Quaterniond::FromTwoVectors(down, bed).toRotationMatrix();
}

} // namespace mw
