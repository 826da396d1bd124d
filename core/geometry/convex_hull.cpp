#include "core/geometry/convex_hull.h"

#include "core/base/lp_solver.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>

namespace mw {
namespace {

// ---------------------------------------------------------------- incremental hull

struct HullFace {
  int v[3];
  int nb[3]; // neighbour across edge v[i] -> v[(i + 1) % 3]
  Vec3 n = Vec3::Zero();
  double d = 0.0;
  int mark = 0;
  bool alive = true;
  std::vector<int> outside; // conflict list: points beyond this face (each point in one list)
  int farthest = -1;
  double farDist = 0.0;
};

// Beneath-beyond with conflict lists (the Quickhull order: the farthest conflict point of a face is
// inserted next). Points within eps of a face plane count as beneath it, which makes coplanar and
// duplicate points fall away instead of creating slivers.
class HullBuilder {
public:
  HullBuilder(const std::vector<Vec3>& pts, double eps) : p_(pts), eps_(eps) {}

  Status build(int i0, int i1, int i2, int i3);
  const std::vector<HullFace>& faces() const { return faces_; }

private:
  void setPlane(HullFace& f) {
    const Vec3& a = p_[f.v[0]];
    const Vec3& b = p_[f.v[1]];
    const Vec3& c = p_[f.v[2]];
    Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    f.n = len > 0 ? Vec3(n / len) : Vec3::Zero();
    f.d = f.n.dot(a + b + c) / 3.0;
  }
  double dist(const HullFace& f, int i) const { return f.n.dot(p_[i]) - f.d; }
  // Puts point i in the conflict list of the new face it is farthest beyond; drops it when inside.
  void assign(int i, const std::vector<int>& candidates) {
    int best = -1;
    double bestD = eps_;
    for (int f : candidates) {
      const double dd = dist(faces_[f], i);
      if (dd > bestD) {
        bestD = dd;
        best = f;
      }
    }
    if (best < 0) return;
    HullFace& f = faces_[best];
    if (f.outside.empty()) pending_.push_back(best);
    f.outside.push_back(i);
    if (f.farthest < 0 || bestD > f.farDist) {
      f.farthest = i;
      f.farDist = bestD;
    }
  }
  bool addPoint(int faceIndex);

  const std::vector<Vec3>& p_;
  double eps_;
  std::vector<HullFace> faces_;
  std::vector<int> pending_; // faces that may hold conflict points
  int stamp_ = 0;
  // scratch
  std::vector<int> visible_, stack_, newFaces_, orphans_;
  struct HorizonEdge {
    int a, b, outer, outerEdge;
  };
  std::vector<HorizonEdge> horizon_;
  std::vector<int> startOf_, startStamp_;
};

Status HullBuilder::build(int i0, int i1, int i2, int i3) {
  // Orient so that i3 lies beneath face (i0, i1, i2).
  if ((p_[i1] - p_[i0]).cross(p_[i2] - p_[i0]).dot(p_[i3] - p_[i0]) > 0) std::swap(i1, i2);
  const int A = i0, B = i1, C = i2, D = i3;
  const int tri[4][3] = {{A, B, C}, {A, D, B}, {B, D, C}, {C, D, A}};
  for (auto& t : tri) {
    HullFace f;
    for (int k = 0; k < 3; ++k) f.v[k] = t[k];
    setPlane(f);
    faces_.push_back(std::move(f));
  }
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 3; ++k) {
      const int a = faces_[i].v[k], b = faces_[i].v[(k + 1) % 3];
      for (int j = 0; j < 4; ++j)
        for (int m = 0; m < 3; ++m)
          if (faces_[j].v[m] == b && faces_[j].v[(m + 1) % 3] == a) faces_[i].nb[k] = j;
    }
  const int n = int(p_.size());
  startOf_.assign(n, -1);
  startStamp_.assign(n, -1);
  const std::vector<int> first = {0, 1, 2, 3};
  for (int i = 0; i < n; ++i)
    if (i != A && i != B && i != C && i != D) assign(i, first);

  while (!pending_.empty()) {
    const int f = pending_.back();
    pending_.pop_back();
    if (!faces_[f].alive || faces_[f].outside.empty()) continue;
    pending_.push_back(f); // it may still hold points after this insertion
    addPoint(f);
  }
  return Status::ok();
}

bool HullBuilder::addPoint(int f0) {
  const int q = faces_[f0].farthest;
  const Vec3& pq = p_[q];
  ++stamp_;
  visible_.clear();
  horizon_.clear();
  stack_.assign(1, f0);
  faces_[f0].mark = stamp_;
  // Visible region by depth-first search from the face that owns q; its boundary is the horizon.
  while (!stack_.empty()) {
    const int f = stack_.back();
    stack_.pop_back();
    visible_.push_back(f);
    for (int k = 0; k < 3; ++k) {
      const int g = faces_[f].nb[k];
      if (faces_[g].mark == stamp_) continue;
      if (faces_[g].n.dot(pq) - faces_[g].d > eps_) {
        faces_[g].mark = stamp_;
        stack_.push_back(g);
      }
    }
  }
  for (int f : visible_)
    for (int k = 0; k < 3; ++k) {
      const int g = faces_[f].nb[k];
      if (faces_[g].mark == stamp_) continue;
      const int a = faces_[f].v[k], b = faces_[f].v[(k + 1) % 3];
      int ge = 0;
      while (ge < 3 && !(faces_[g].v[ge] == b && faces_[g].nb[ge] == f)) ++ge;
      MW_ASSERT(ge < 3, "hull adjacency is inconsistent");
      horizon_.push_back({a, b, g, ge});
    }
  // The horizon must be one simple cycle. With exact arithmetic it always is; when rounding makes
  // the visible region non-simple, q lies within a few eps of the hull and is dropped.
  const int H = int(horizon_.size());
  bool ok = H >= 3;
  for (int i = 0; ok && i < H; ++i) {
    const int a = horizon_[i].a;
    if (startStamp_[a] == stamp_) ok = false;
    startStamp_[a] = stamp_;
    startOf_[a] = i;
  }
  if (ok) {
    int e = 0;
    for (int step = 0; step < H; ++step) {
      const int b = horizon_[e].b;
      if (startStamp_[b] != stamp_) {
        ok = false;
        break;
      }
      e = startOf_[b];
      if (e == 0 && step != H - 1) {
        ok = false;
        break;
      }
    }
    ok = ok && e == 0;
  }
  HullFace& owner = faces_[f0];
  if (!ok) {
    // Drop q from its conflict list; recompute the farthest point of the owner.
    auto& out = owner.outside;
    out.erase(std::find(out.begin(), out.end(), q));
    owner.farthest = -1;
    owner.farDist = 0;
    for (int i : out) {
      const double dd = dist(owner, i);
      if (owner.farthest < 0 || dd > owner.farDist) {
        owner.farthest = i;
        owner.farDist = dd;
      }
    }
    return false;
  }
  // Collect orphaned conflict points before the visible faces die.
  orphans_.clear();
  for (int f : visible_) {
    for (int i : faces_[f].outside)
      if (i != q) orphans_.push_back(i);
    faces_[f].outside.clear();
    faces_[f].outside.shrink_to_fit();
    faces_[f].alive = false;
  }
  // New faces (a, b, q), one per horizon edge, in cycle order.
  newFaces_.clear();
  const int base = int(faces_.size());
  int e = 0;
  for (int step = 0; step < H; ++step) {
    const HorizonEdge& he = horizon_[e];
    HullFace nf;
    nf.v[0] = he.a;
    nf.v[1] = he.b;
    nf.v[2] = q;
    nf.nb[0] = he.outer;
    nf.nb[1] = base + (step + 1) % H;
    nf.nb[2] = base + (step + H - 1) % H;
    setPlane(nf);
    faces_[he.outer].nb[he.outerEdge] = base + step;
    faces_.push_back(std::move(nf));
    newFaces_.push_back(base + step);
    e = startOf_[he.b];
  }
  for (int i : orphans_) assign(i, newFaces_);
  return true;
}

// ---------------------------------------------------------------- post-processing

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

struct RawHull {
  std::vector<int> vertexIds;                 // input indices of the hull vertices (sorted)
  std::vector<std::array<int, 3>> triangles;  // input indices
  std::vector<std::array<int, 3>> neighbours; // triangle indices
  std::vector<Vec3> normals;
  std::vector<double> offsets;
};

Status initialSimplex(const std::vector<Vec3>& p, double eps, int out[4]) {
  const int n = int(p.size());
  // The lexicographic minimum is an extreme point; ties go to the lowest index (determinism).
  int i0 = 0;
  for (int i = 1; i < n; ++i)
    if (std::lexicographical_compare(p[i].data(), p[i].data() + 3, p[i0].data(), p[i0].data() + 3)) i0 = i;
  int i1 = -1;
  double best = 0;
  for (int i = 0; i < n; ++i) {
    const double d = (p[i] - p[i0]).norm();
    if (d > best) best = d, i1 = i;
  }
  if (i1 < 0 || best <= eps) return Status::badInput("convex hull: all points coincide");
  const Vec3 u = (p[i1] - p[i0]).normalized();
  int i2 = -1;
  best = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3 r = p[i] - p[i0];
    const double d = (r - r.dot(u) * u).norm();
    if (d > best) best = d, i2 = i;
  }
  if (i2 < 0 || best <= eps) return Status::badInput("convex hull: the points are collinear");
  const Vec3 nrm = (p[i1] - p[i0]).cross(p[i2] - p[i0]).normalized();
  int i3 = -1;
  best = 0;
  for (int i = 0; i < n; ++i) {
    const double d = std::abs(nrm.dot(p[i] - p[i0]));
    if (d > best) best = d, i3 = i;
  }
  if (i3 < 0 || best <= eps)
    return Status::badInput("convex hull: the points are coplanar (the hull is flat)");
  out[0] = i0, out[1] = i1, out[2] = i2, out[3] = i3;
  return Status::ok();
}

Result<ConvexHull> hullOf(const std::vector<Vec3>& points, const ConvexHullOptions& opt, bool mayRebuild) {
  if (points.size() < 4)
    return Status::badInput("convex hull needs at least 4 points (got " + std::to_string(points.size()) +
                            ")");
  Aabb box;
  for (size_t i = 0; i < points.size(); ++i) {
    if (!isFinite(points[i]))
      return Status::badInput("convex hull: point " + std::to_string(i) + " is not finite");
    box.extend(points[i]);
  }
  const double diag = box.size().norm();
  const double eps = std::max(opt.relativeTolerance * diag, 1e-300);
  int s[4];
  Status st = initialSimplex(points, eps, s);
  if (!st) return st;
  HullBuilder hb(points, eps);
  st = hb.build(s[0], s[1], s[2], s[3]);
  if (!st) return st;

  // Alive triangles, renumbered.
  const auto& F = hb.faces();
  std::vector<int> triOf(F.size(), -1);
  RawHull raw;
  for (size_t f = 0; f < F.size(); ++f)
    if (F[f].alive) {
      triOf[f] = int(raw.triangles.size());
      raw.triangles.push_back({F[f].v[0], F[f].v[1], F[f].v[2]});
      raw.normals.push_back(F[f].n);
      raw.offsets.push_back(F[f].d);
    }
  const int T = int(raw.triangles.size());
  raw.neighbours.resize(T);
  for (size_t f = 0; f < F.size(); ++f)
    if (F[f].alive)
      for (int k = 0; k < 3; ++k) raw.neighbours[triOf[f]][k] = triOf[F[f].nb[k]];

  // Merge adjacent triangles that share a plane (within eps) into one face.
  std::vector<int> parent(T);
  for (int t = 0; t < T; ++t) parent[t] = t;
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < 3; ++k) {
      const int u = raw.neighbours[t][k];
      if (u < t) continue;
      const double c = raw.normals[t].dot(raw.normals[u]);
      if (c < opt.planeMergeCos) continue;
      // opposite vertices
      int ot = raw.triangles[t][(k + 2) % 3];
      int ou = -1;
      for (int m = 0; m < 3; ++m) {
        const int x = raw.triangles[u][m];
        if (x != raw.triangles[t][k] && x != raw.triangles[t][(k + 1) % 3]) ou = x;
      }
      if (std::abs(raw.normals[t].dot(points[ou]) - raw.offsets[t]) > eps) continue;
      if (std::abs(raw.normals[u].dot(points[ot]) - raw.offsets[u]) > eps) continue;
      parent[findRoot(parent, t)] = findRoot(parent, u);
    }
  std::vector<int> planeOfRoot(T, -1);
  ConvexHull out;
  out.trianglePlane.resize(T);
  std::vector<Vec3> sumN;
  for (int t = 0; t < T; ++t) {
    const int r = findRoot(parent, t);
    if (planeOfRoot[r] < 0) {
      planeOfRoot[r] = int(sumN.size());
      sumN.push_back(Vec3::Zero());
    }
    const int pl = planeOfRoot[r];
    out.trianglePlane[t] = pl;
    const auto& tr = raw.triangles[t];
    sumN[pl] += (points[tr[1]] - points[tr[0]]).cross(points[tr[2]] - points[tr[0]]); // area-weighted
  }
  const int P = int(sumN.size());
  out.planeNormals.resize(P);
  out.planeOffsets.assign(P, -kInf);
  for (int pl = 0; pl < P; ++pl) out.planeNormals[pl] = sumN[pl].normalized();
  for (int t = 0; t < T; ++t) {
    const int pl = out.trianglePlane[t];
    for (int v : raw.triangles[t])
      out.planeOffsets[pl] = std::max(out.planeOffsets[pl], out.planeNormals[pl].dot(points[v]));
  }

  // A true vertex of a polytope lies on at least three faces. Points that became vertices before
  // a larger face swallowed them (inside a face or an edge) are removed by hulling the rest again.
  std::unordered_map<int, std::array<int, 3>> planesAt; // first three distinct planes per vertex
  std::vector<int> order;
  for (int t = 0; t < T; ++t)
    for (int v : raw.triangles[t]) {
      auto it = planesAt.find(v);
      if (it == planesAt.end()) {
        planesAt.emplace(v, std::array<int, 3>{out.trianglePlane[t], -1, -1});
        order.push_back(v);
        continue;
      }
      auto& a = it->second;
      const int pl = out.trianglePlane[t];
      if (a[0] == pl || a[1] == pl || a[2] == pl) continue;
      if (a[1] < 0)
        a[1] = pl;
      else if (a[2] < 0)
        a[2] = pl;
    }
  std::sort(order.begin(), order.end());
  std::vector<int> trueVerts;
  for (int v : order)
    if (planesAt[v][2] >= 0) trueVerts.push_back(v);
  if (mayRebuild && trueVerts.size() < order.size() && trueVerts.size() >= 4) {
    std::vector<Vec3> sub;
    sub.reserve(trueVerts.size());
    for (int v : trueVerts) sub.push_back(points[v]);
    auto again = hullOf(sub, opt, false);
    if (again) return again;
  }

  std::vector<int> newIndex(points.size(), -1);
  for (int v : order) {
    newIndex[v] = int(out.vertices.size());
    out.vertices.push_back(points[v]);
  }
  out.triangles.resize(T);
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < 3; ++k) out.triangles[t][k] = newIndex[raw.triangles[t][k]];
  Vec3 ctr = Vec3::Zero();
  for (const Vec3& v : out.vertices) ctr += v;
  ctr /= double(out.vertices.size());
  double vol = 0;
  for (const auto& t : out.triangles)
    vol += (out.vertices[t[0]] - ctr).dot((out.vertices[t[1]] - ctr).cross(out.vertices[t[2]] - ctr));
  out.volume = vol / 6.0;
  return out;
}

// ---------------------------------------------------------------- Chebyshev centre (Clp)

// max t s.t. n_i . x + t <= d_i (unit n_i), t <= tCap: the centre of the largest ball inside, on the
// project's one LP solver (core/base/lp_solver.h, Clp). It replaced a dense tableau simplex of our
// own: that one was faster on the few planes of a box or a mount piece (1 us against Clp's 0.13 ms
// at 6 planes) but quadratic per pivot, 0.9 s against Clp's 0.17 s at 2000 planes (the hull of a
// dense imported mesh). The enclosure passes an interior hint; the export's pieces often do not,
// yet its CPU time did not change measurably (crusher: 0.12-0.14 s before, 0.11-0.13 s after).
// Returns false if Clp did not find an optimum.
bool chebyshevCentre(const std::vector<Vec3>& n, const std::vector<double>& d, double tCap, Vec3& x,
                     double& t) {
  LinearProgram lp;
  for (int k = 0; k < 3; ++k) lp.addVariable(-kLpInf, kLpInf);
  lp.addVariable(-kLpInf, tCap);
  for (size_t i = 0; i < n.size(); ++i)
    lp.addRow({{0, n[i].x()}, {1, n[i].y()}, {2, n[i].z()}, {3, 1.0}}, -kLpInf, d[i]);
  auto solver = createLpSolver(lp);
  MW_ASSERT(solver != nullptr, "Clp is a required dependency");
  const LpSolution s = solver->maximize({0, 0, 0, 1});
  if (s.status != LpStatus::Optimal) return false;
  x = Vec3(s.x[0], s.x[1], s.x[2]);
  t = s.x[3];
  return true;
}

// All feasible intersections of three planes: the fallback for small inputs.
std::vector<Vec3> bruteForceVertices(const std::vector<Vec3>& n, const std::vector<double>& d, double tol) {
  std::vector<Vec3> out;
  const int m = int(n.size());
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j)
      for (int k = j + 1; k < m; ++k) {
        Mat3 A;
        A.row(0) = n[i];
        A.row(1) = n[j];
        A.row(2) = n[k];
        if (std::abs(A.determinant()) < 1e-9) continue;
        const Vec3 x = A.partialPivLu().solve(Vec3(d[i], d[j], d[k]));
        bool feasible = true;
        for (int l = 0; l < m && feasible; ++l) feasible = n[l].dot(x) <= d[l] + tol;
        if (feasible) out.push_back(x);
      }
  return out;
}

// Nearly identical planes give dual points a rounding error apart. A hull through such a cluster
// has sliver faces whose normals are noise, and their dual vertices land far off (or read as
// unbounded). Each point within rel * |p| of a kept point p is dropped; points are taken farthest
// from the origin first, so the kept one is the plane nearest the centre, the tighter of equals.
// Relative to |p|, the test is one of the planes (angle and offset within about rel), whatever the
// distances of the others. Deterministic.
std::vector<Vec3> mergeNearDuplicates(const std::vector<Vec3>& q, double rel) {
  const int m = int(q.size());
  std::vector<int> order(m);
  for (int i = 0; i < m; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return q[a].squaredNorm() > q[b].squaredNorm(); });
  // Points that close have directions within 2 rel: bucket the directions in cells of that side.
  const double cell = 2 * rel;
  using Cell = std::array<std::int64_t, 3>;
  auto cellOf = [&](const Vec3& u) {
    return Cell{std::int64_t(std::floor(u.x() / cell)), std::int64_t(std::floor(u.y() / cell)),
                std::int64_t(std::floor(u.z() / cell))};
  };
  std::map<Cell, std::vector<int>> grid; // kept points by direction
  std::vector<Vec3> kept;
  for (int i : order) {
    const double len = q[i].norm();
    if (!(len > 0)) continue; // cannot happen: unit normals over positive slacks
    const Cell c = cellOf(q[i] / len);
    bool near = false;
    for (int dx = -1; dx <= 1 && !near; ++dx)
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dz = -1; dz <= 1 && !near; ++dz) {
          auto it = grid.find(Cell{c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int k : it->second)
            if ((kept[k] - q[i]).norm() <= rel * kept[k].norm()) {
              near = true;
              break;
            }
        }
    if (near) continue;
    grid[c].push_back(int(kept.size()));
    kept.push_back(q[i]);
  }
  return kept;
}

} // namespace

Result<ConvexHull> convexHull(const std::vector<Vec3>& points, const ConvexHullOptions& opt) {
  return hullOf(points, opt, true);
}

Result<ConvexHull> intersectHalfspaces(const std::vector<Vec3>& normals, const std::vector<double>& offsets,
                                       const Vec3* interiorHint, const ConvexHullOptions& opt) {
  if (normals.size() != offsets.size())
    return Status::badInput("half-space intersection: " + std::to_string(normals.size()) + " normals but " +
                            std::to_string(offsets.size()) + " offsets");
  if (normals.size() < 4)
    return Status::badInput("half-space intersection: fewer than 4 half-spaces cannot bound a region");
  const int m = int(normals.size());
  std::vector<Vec3> n(m);
  std::vector<double> d(m);
  double scale = 1.0;
  for (int i = 0; i < m; ++i) {
    const double len = normals[i].norm();
    if (!isFinite(normals[i]) || !std::isfinite(offsets[i]) || !(len > 0))
      return Status::badInput("half-space intersection: half-space " + std::to_string(i) +
                              " has a zero or non-finite normal or offset");
    n[i] = normals[i] / len;
    d[i] = offsets[i] / len;
    scale = std::max(scale, std::abs(d[i]));
  }
  const double tol = opt.relativeTolerance * scale;
  auto slack = [&](const Vec3& c) {
    double s = kInf;
    for (int i = 0; i < m; ++i) s = std::min(s, d[i] - n[i].dot(c));
    return s;
  };

  Vec3 c;
  bool haveCentre = false;
  if (interiorHint && isFinite(*interiorHint) && slack(*interiorHint) > 1e3 * tol) {
    c = *interiorHint;
    haveCentre = true;
  } else {
    double t = 0;
    if (chebyshevCentre(n, d, 1e6 * scale, c, t)) {
      if (t < -tol)
        return Status::badInput("half-space intersection: the half-spaces have no common point (empty)");
      if (t <= tol)
        return Status::badInput("half-space intersection: the common region is flat (no interior)");
      haveCentre = slack(c) > tol;
    }
  }
  if (!haveCentre) {
    // Fallback: enumerate vertices directly (small inputs only).
    if (m > 60) return Status::error(ErrorKind::Internal, "half-space intersection: no interior point found");
    auto verts = bruteForceVertices(n, d, tol);
    if (verts.empty()) return Status::badInput("half-space intersection: empty or unbounded set");
    auto h = convexHull(verts, opt);
    if (!h) return Status::badInput("half-space intersection: the common region is flat or unbounded");
    return h;
  }

  // Duality about c: plane i becomes the point n_i / h_i; facets of their hull are the vertices.
  std::vector<Vec3> dual(m);
  for (int i = 0; i < m; ++i) dual[i] = n[i] / (d[i] - n[i].dot(c));
  Aabb dbox;
  for (const Vec3& q : dual) dbox.extend(q);
  const double dtol = opt.relativeTolerance * dbox.size().norm();
  // 1e-6: well above the near duplicates of hulls of float meshes (about 1e-7 for a dense UV
  // sphere), well below any feature worth a face.
  dual = mergeNearDuplicates(dual, std::max(1e-6, opt.relativeTolerance));
  auto dh = convexHull(dual, opt);
  // A flat dual (e.g. planes through one apex) cannot hold the origin inside: the region is open.
  if (!dh)
    return Status::badInput(
        "half-space intersection: the half-spaces do not bound a finite region (unbounded)");
  std::vector<Vec3> verts;
  verts.reserve(dh->planeNormals.size());
  for (size_t k = 0; k < dh->planeNormals.size(); ++k) {
    const double off = dh->planeOffsets[k];
    if (!(off > dtol))
      return Status::badInput(
          "half-space intersection: the half-spaces do not bound a finite region (unbounded)");
    verts.push_back(c + dh->planeNormals[k] / off);
  }
  auto h = convexHull(verts, opt);
  if (!h) return Status::badInput("half-space intersection: the common region is flat (" + h.message() + ")");
  return h;
}

} // namespace mw
