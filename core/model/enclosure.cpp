#include "core/model/enclosure.h"

#include "core/base/format.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mw {
namespace {

std::string fmtVec(const Vec3& v) {
  std::ostringstream os;
  os << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return os.str();
}

// Planes of a convex hull as two arrays, optionally shifted outward.
void planesOf(const ConvexHull& h, double shift, std::vector<Vec3>& n, std::vector<double>& d) {
  for (size_t k = 0; k < h.planeNormals.size(); ++k) {
    n.push_back(h.planeNormals[k]);
    d.push_back(h.planeOffsets[k] + shift);
  }
}

Vec3 centroidOf(const std::vector<Vec3>& v) {
  Vec3 c = Vec3::Zero();
  for (const auto& p : v) c += p;
  return v.empty() ? c : Vec3(c / double(v.size()));
}

} // namespace

Result<Keepout> Enclosure::buildKeepout(const Enclosure& e, std::vector<Vec3> points,
                                        const std::string& where) {
  if (points.size() < 4)
    return Status::badInput(where + ".hull: needs at least 4 points, got " + std::to_string(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
    if (!isFinite(points[i]))
      return Status::badInput(where + ".hull[" + std::to_string(i) + "]: coordinates must be finite numbers");
  Keepout k;
  k.points = std::move(points);
  auto hull = convexHull(k.points);
  if (!hull) return Status::badInput(where + ".hull: " + hull.message());
  k.hull = std::move(hull).value();
  // Its width along each face normal (a hull's width is at most the smallest of these, and a
  // near-flat hull's is about it): refuse near-flat keep-outs (kMinKeepoutWidth says why).
  for (const Vec3& n : k.hull.planeNormals) {
    double lo = kInf, hi = -kInf;
    for (const Vec3& v : k.hull.vertices) lo = std::min(lo, n.dot(v)), hi = std::max(hi, n.dot(v));
    if (hi - lo < kMinKeepoutWidth)
      return Status::badInput(where + ".hull: only " + formatNumber(hi - lo, 3) + " mm thick along " + "[" +
                              formatNumber(n.x(), 3) + ", " + formatNumber(n.y(), 3) + ", " +
                              formatNumber(n.z(), 3) + "]; a keep-out must be at least " +
                              formatNumber(kMinKeepoutWidth, 3) + " mm thick in every direction");
  }
  auto solid = Polytope::fromPoints(k.hull.vertices);
  if (!solid) return Status::badInput(where + ".hull: " + solid.message());
  k.solid = std::move(solid).value();

  // It must cut into the hull: hull and K share a solid piece.
  std::vector<Vec3> n;
  std::vector<double> d;
  planesOf(e.hull_, 0.0, n, d);
  planesOf(k.hull, 0.0, n, d);
  auto cut = intersectHalfspaces(n, d);
  if (!cut || cut->volume < 1e-6) return Status::badInput(where + ": does not cut into the enclosure");

  // K+: every face plane of K moved outward by the wall thickness.
  n.clear();
  d.clear();
  planesOf(k.hull, e.thickness_, n, d);
  const Vec3 ctr = centroidOf(k.hull.vertices);
  auto grown = intersectHalfspaces(n, d, &ctr);
  if (!grown) return Status::badInput(where + ": its wall is degenerate (" + grown.message() + ")");
  auto wall = Polytope::fromPoints(grown->vertices);
  if (!wall) return Status::badInput(where + ": its wall is degenerate (" + wall.message() + ")");
  k.wall = std::move(wall).value();

  // K+'s share of the inner volume.
  for (size_t f = 0; f < e.faces_.size(); ++f) {
    n.push_back(e.faces_[f].normal);
    d.push_back(e.innerOffset(f));
  }
  auto share = intersectHalfspaces(n, d);
  k.innerShare = share ? share->volume : 0.0;
  return k;
}

double Enclosure::usableVolume() const {
  double v = inner_.volume;
  for (const auto& k : keepouts_) v -= k.innerShare;
  return v;
}

double Enclosure::exitDistance(const Vec3& c, const Vec3& u) const {
  double t = kInf;
  for (const auto& f : faces_) {
    const double inside = f.normal.dot(c) - f.offset;
    if (inside > 0) return 0.0;
    const double along = f.normal.dot(u);
    if (along > 1e-12) t = std::min(t, -inside / along);
  }
  for (const auto& k : keepouts_) { // clip the ray c + s u, 0 <= s <= t, to K
    double lo = 0.0, hi = t;
    bool empty = false;
    for (size_t j = 0; j < k.hull.planeNormals.size() && !empty; ++j) {
      const double a = k.hull.planeNormals[j].dot(u),
                   b = k.hull.planeOffsets[j] - k.hull.planeNormals[j].dot(c);
      if (std::abs(a) < 1e-12)
        empty = b < 0;
      else if (a > 0)
        hi = std::min(hi, b / a);
      else
        lo = std::max(lo, b / a);
    }
    if (!empty && lo <= hi) t = std::min(t, lo);
  }
  return t;
}

Result<Enclosure> Enclosure::build(std::vector<Vec3> hullPoints, double wallThickness,
                                   std::vector<Vec3> lidNormals, std::vector<std::vector<Vec3>> keepouts) {
  if (hullPoints.size() < 4)
    return Status::badInput("enclosure.hull: needs at least 4 points, got " +
                            std::to_string(hullPoints.size()));
  for (size_t i = 0; i < hullPoints.size(); ++i)
    if (!isFinite(hullPoints[i]))
      return Status::badInput("enclosure.hull[" + std::to_string(i) +
                              "]: coordinates must be finite numbers");
  if (!std::isfinite(wallThickness) || wallThickness <= 0)
    return Status::badInput("enclosure.wall_thickness: must be a positive number of millimetres");

  Enclosure e;
  e.points_ = std::move(hullPoints);
  e.lids_ = std::move(lidNormals);
  e.thickness_ = wallThickness;

  auto hull = convexHull(e.points_);
  if (!hull) return Status::badInput("enclosure.hull: " + hull.message());
  e.hull_ = std::move(hull).value();
  auto poly = Polytope::fromPoints(e.hull_.vertices);
  if (!poly) return Status::badInput("enclosure.hull: " + poly.message());
  e.hullPoly_ = std::move(poly).value();

  const size_t nf = e.hull_.planeNormals.size();
  e.faces_.resize(nf);
  for (size_t k = 0; k < nf; ++k) e.faces_[k] = {e.hull_.planeNormals[k], e.hull_.planeOffsets[k], false};

  for (size_t i = 0; i < e.lids_.size(); ++i) {
    const Vec3& l = e.lids_[i];
    std::string where = "enclosure.lids[" + std::to_string(i) + "]";
    if (!isFinite(l)) return Status::badInput(where + ": must be 3 finite numbers");
    if (l.norm() < 1e-12) return Status::badInput(where + ": a lid normal must not be zero");
    Vec3 u = l.normalized();
    bool hit = false;
    for (auto& f : e.faces_)
      if (f.normal.dot(u) > 0.999) {
        f.isLid = true;
        hit = true;
      }
    if (!hit) return Status::badInput(where + ": no hull face has outward normal " + fmtVec(l));
  }

  // Inner volume: every face plane moved inward by the wall thickness.
  std::vector<Vec3> n(nf);
  std::vector<double> d(nf);
  for (size_t k = 0; k < nf; ++k) {
    n[k] = e.faces_[k].normal;
    d[k] = e.faces_[k].offset - wallThickness;
  }
  Vec3 centroid = Vec3::Zero();
  for (const auto& v : e.hull_.vertices) centroid += v;
  centroid /= double(e.hull_.vertices.size());
  auto inner = intersectHalfspaces(n, d, &centroid);
  if (!inner)
    return Status::badInput("enclosure.wall_thickness: " + std::to_string(wallThickness) +
                            " mm leaves no inner volume (" + inner.message() + ")");
  e.inner_ = std::move(inner).value();

  // Walls: the slab of the hull within the thickness of each solid face. Only the faces that reach
  // into the slab bound it (a face does iff one of its vertices is in it: the face is convex), so
  // the others are left out, which keeps the cost near linear in the face count on curved hulls.
  std::vector<std::vector<int>> faceVerts(nf);
  for (size_t t = 0; t < e.hull_.triangles.size(); ++t)
    for (int v : e.hull_.triangles[t]) faceVerts[size_t(e.hull_.trianglePlane[t])].push_back(v);
  const double reachTol = 1e-6 * (1.0 + e.diameter()); // generous: an extra plane is only redundant
  for (size_t f = 0; f < nf; ++f) {
    if (e.faces_[f].isLid) continue;
    std::vector<Vec3> wn;
    std::vector<double> wd;
    for (size_t k = 0; k < nf; ++k) {
      bool reaches = k == f;
      for (size_t i = 0; i < faceVerts[k].size() && !reaches; ++i)
        reaches = e.faces_[f].normal.dot(e.hull_.vertices[size_t(faceVerts[k][i])]) >=
                  e.faces_[f].offset - wallThickness - reachTol;
      if (!reaches) continue;
      wn.push_back(e.hull_.planeNormals[k]);
      wd.push_back(e.hull_.planeOffsets[k]);
    }
    wn.push_back(-e.faces_[f].normal);
    wd.push_back(-(e.faces_[f].offset - wallThickness));
    // A point inside the slab: the face's vertex centroid pushed in by half the thickness.
    Vec3 fc = Vec3::Zero();
    int cnt = 0;
    for (const auto& v : e.hull_.vertices)
      if (std::abs(e.faces_[f].normal.dot(v) - e.faces_[f].offset) < 1e-6 * (1.0 + e.diameter())) {
        fc += v;
        ++cnt;
      }
    Vec3 hint = (cnt ? fc / cnt : centroid) - 0.5 * wallThickness * e.faces_[f].normal;
    auto slab = intersectHalfspaces(wn, wd, &hint);
    if (!slab)
      return Status::badInput("enclosure: the wall of face " + std::to_string(f) + " is degenerate (" +
                              slab.message() + ")");
    auto solid = Polytope::fromPoints(slab->vertices);
    if (!solid)
      return Status::badInput("enclosure: the wall of face " + std::to_string(f) + " is degenerate (" +
                              solid.message() + ")");
    e.walls_.push_back(Wall{int(f), -1, std::move(solid).value()});
  }
  if (e.walls_.empty())
    return Status::badInput("enclosure.lids: every face is a lid; mounts need at least one solid wall");

  for (size_t i = 0; i < keepouts.size(); ++i) {
    auto k = buildKeepout(e, std::move(keepouts[i]), "enclosure.keepouts[" + std::to_string(i) + "]");
    if (!k) return k.status();
    e.keepouts_.push_back(std::move(k).value());
    e.walls_.push_back(Wall{-1, int(i), e.keepouts_.back().wall});
  }

  // Main lid: the largest lid face.
  std::vector<double> area(nf, 0.0);
  for (size_t t = 0; t < e.hull_.triangles.size(); ++t) {
    const auto& tri = e.hull_.triangles[t];
    Vec3 a = e.hull_.vertices[size_t(tri[0])], b = e.hull_.vertices[size_t(tri[1])],
         c = e.hull_.vertices[size_t(tri[2])];
    area[size_t(e.hull_.trianglePlane[t])] += 0.5 * (b - a).cross(c - a).norm();
  }
  double best = -1;
  for (size_t f = 0; f < nf; ++f)
    if (e.faces_[f].isLid && area[f] > best + 1e-9) {
      best = area[f];
      e.mainLid_ = int(f);
    }
  return e;
}

std::vector<int> Enclosure::lidFaces() const {
  std::vector<int> r;
  for (size_t f = 0; f < faces_.size(); ++f)
    if (faces_[f].isLid) r.push_back(int(f));
  return r;
}

double Enclosure::innerExcess(const Vec3& p) const {
  double worst = -kInf;
  for (size_t k = 0; k < faces_.size(); ++k)
    worst = std::max(worst, faces_[k].normal.dot(p) - innerOffset(k));
  return worst;
}

} // namespace mw
