#include "core/cost/cost_gradient.h"

#include "core/cost/cost_terms.h"
#include "core/geometry/distance_witness.h"
#include "core/geometry/signed_distance.h"
#include "core/model/mount_motion.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace mw {
namespace {

using Jac = Eigen::Matrix<double, 3, 5>; // d point / d (x, y, z, alpha, beta)
using Row = Eigen::Matrix<double, 1, 5>;

constexpr double kTie = 1e-9;

Jac translation() {
  Jac j = Jac::Zero();
  j.leftCols<3>().setIdentity();
  return j;
}

// The Jacobians of buildPath's points (design.cpp; keep the two in step). The start point is
// S = q - r u with q = x - slide, u = u(alpha, beta), r = max(0, max_i (u . c_i + |u| . h_i) -
// min_v u . v) + clearance; the other points translate with x. `kink` reports a tie of the
// supporting box or hull vertex, r's max at zero, or a zero component of u (|u| is not smooth there).
std::vector<Jac> pathJacobian(const Device& device, int component, const ComponentState& cs,
                              const PathOptions& opt, bool& kink) {
  const Component& comp = device.components[size_t(component)];
  const AxisRotation& R = axisRotation(cs.rotation);
  Vec3 slide = Vec3::Zero();
  if (comp.slide) slide = R.apply(comp.slide->dir) * comp.slide->length;
  const Vec3 q = cs.position - slide;
  const Vec3 u = approachDirection(cs.alpha, cs.beta);
  const double ca = std::cos(cs.alpha), sa = std::sin(cs.alpha), cb = std::cos(cs.beta),
               sb = std::sin(cs.beta);
  const Vec3 du[2] = {Vec3(-sa * cb, -sa * sb, ca), Vec3(-ca * sb, ca * cb, 0.0)};
  double boxMax = -kInf, boxSecond = -kInf;
  Vec3 boxGrad = Vec3::Zero(); // d(u . c + |u| . h) / du of the supporting box
  for (const auto& b : comp.boxes) {
    Aabb w = R.apply(b.box).translated(q);
    Vec3 c = w.center(), h = 0.5 * w.size();
    const double v = u.dot(c) + std::abs(u.x()) * h.x() + std::abs(u.y()) * h.y() + std::abs(u.z()) * h.z();
    for (int k = 0; k < 3; ++k)
      if (h[k] > 0 && std::abs(u[k]) < kTie) kink = true;
    if (v > boxMax) {
      boxSecond = boxMax;
      boxMax = v;
      boxGrad =
          c + Vec3(u.x() >= 0 ? h.x() : -h.x(), u.y() >= 0 ? h.y() : -h.y(), u.z() >= 0 ? h.z() : -h.z());
    } else {
      boxSecond = std::max(boxSecond, v);
    }
  }
  double hullMin = kInf, hullSecond = kInf;
  Vec3 hullVertex = Vec3::Zero();
  for (const auto& v : device.enclosure.hull().vertices) {
    const double d = u.dot(v);
    if (d < hullMin) {
      hullSecond = hullMin;
      hullMin = d;
      hullVertex = v;
    } else {
      hullSecond = std::min(hullSecond, d);
    }
  }
  const double scale = 1.0 + std::abs(boxMax) + std::abs(hullMin);
  if (boxSecond >= boxMax - kTie * scale || hullSecond <= hullMin + kTie * scale) kink = true;
  const double gap = boxMax - hullMin;
  if (std::abs(gap) < kTie * scale) kink = true;
  const double r = std::max(0.0, gap) + opt.startClearance;
  Vec3 drdq = Vec3::Zero(), drdu = Vec3::Zero();
  if (gap > 0) {
    drdq = u;
    drdu = boxGrad - hullVertex;
  }
  Jac start;
  start.leftCols<3>() = Mat3::Identity() - u * drdq.transpose();
  const Mat3 dSdu = -r * Mat3::Identity() - u * drdu.transpose();
  start.col(3) = dSdu * du[0];
  start.col(4) = dSdu * du[1];
  std::vector<Jac> path{start};
  if (comp.slide) path.push_back(translation());
  path.push_back(translation());
  return path;
}

// d exit distance / d c of Enclosure::exitDistance(c, u) (keep the two in step): the ray leaves
// through the nearest face g, t = (offset_g - n_g . c) / (n_g . u), or enters a keep-out K first
// through its plane j, t = (offset_j - n_j . c) / (n_j . u); zero when c is outside the hull or
// inside K. Piecewise linear in c; `kink` reports a tie of the nearest face or plane, or a ray that
// grazes K.
Vec3 exitGradient(const Enclosure& enc, const Vec3& c, const Vec3& u, double expected, bool& kink) {
  double t = kInf, second = kInf;
  Vec3 g = Vec3::Zero();
  for (const auto& f : enc.faces()) {
    const double inside = f.normal.dot(c) - f.offset;
    if (inside > 0) return Vec3::Zero();
    if (inside > -kTie) kink = true;
    const double along = f.normal.dot(u);
    if (along > 1e-12) {
      const double tf = -inside / along;
      if (tf < t) {
        second = t;
        t = tf;
        g = -f.normal / along;
      } else {
        second = std::min(second, tf);
      }
    }
  }
  for (const auto& k : enc.keepouts()) {
    double lo = 0.0, hi = t, loSecond = -kInf;
    Vec3 loGrad = Vec3::Zero();
    bool empty = false;
    for (size_t j = 0; j < k.hull.planeNormals.size() && !empty; ++j) {
      const Vec3& nj = k.hull.planeNormals[j];
      const double a = nj.dot(u), b = k.hull.planeOffsets[j] - nj.dot(c);
      if (std::abs(a) < 1e-12) {
        empty = b < 0;
      } else if (a > 0) {
        hi = std::min(hi, b / a);
      } else if (b / a > lo) {
        loSecond = lo;
        lo = b / a;
        loGrad = -nj / a;
      } else {
        loSecond = std::max(loSecond, b / a);
      }
    }
    if (empty || !(lo <= hi)) continue;
    if (std::abs(hi - lo) < kTie * (1.0 + std::abs(lo))) kink = true; // grazes K
    if (lo - loSecond < kTie * (1.0 + std::abs(lo))) kink = true;
    if (lo < t) {
      second = t;
      t = lo;
      g = loGrad;
    } else {
      second = std::min(second, lo);
    }
  }
  if (second - t < kTie * (1.0 + std::abs(t))) kink = true;
  MW_ASSERT(t == expected || std::abs(t - expected) <= 1e-9 * (1.0 + std::abs(t)),
            "exitGradient out of step with Enclosure::exitDistance");
  return g;
}

// Directions that span the support set of s along d (radius aside): none when it is a vertex.
void supportSpan(const Shape& s, const Vec3& d, std::vector<Vec3>& out) {
  auto boxAxes = [&](const Aabb& b) {
    const Vec3 size = b.size();
    for (int k = 0; k < 3; ++k)
      if (size[k] > 0 && std::abs(d[k]) < kTie) out.push_back(size[k] * Vec3::Unit(k));
  };
  auto segment = [&](const Vec3& g) {
    const double gn = g.norm();
    if (gn > 0 && std::abs(d.dot(g)) <= kTie * gn) out.push_back(g);
  };
  switch (s.kind) {
  case ShapeKind::Box:
    boxAxes(s.box);
    break;
  case ShapeKind::SweptBox:
    boxAxes(s.box);
    segment(s.sweep);
    break;
  case ShapeKind::Capsule:
    segment(s.b - s.a);
    break;
  case ShapeKind::Polytope: {
    double best = -kInf;
    for (const auto& v : s.poly->vertices) best = std::max(best, d.dot(v));
    const double tol = kTie * (1.0 + std::abs(best));
    const Vec3* first = nullptr;
    for (const auto& v : s.poly->vertices)
      if (d.dot(v) >= best - tol) {
        if (!first)
          first = &v;
        else
          out.push_back(v - *first);
      }
    break;
  }
  }
}

// Which share of a swept box's support moves with its far end. A normal across the sweep (a face or
// edge axis of the zonotope that contains the segment: the usual axis of a deep overlap) is
// supported along the whole segment; the face then turns about the end that stays, so the share is
// the segment parameter s of the contact: the point of s's support set nearest to the other shape's
// support set (both spans solved in least squares). `other`, `otherPoint`, `otherDir`: the other
// shape, its witness point and its support direction. `tied` reports a contact that is not unique.
double sweepShare(const Shape& s, const Vec3& d, double end, const Shape& other, const Vec3& otherPoint,
                  const Vec3& otherDir, bool& tied) {
  if (s.kind != ShapeKind::SweptBox) return end;
  const Vec3& g = s.sweep;
  const double gn = g.norm();
  if (!(gn > 0) || std::abs(d.dot(g)) > kTie * gn) return end;
  std::vector<Vec3> cols{g}, free;
  supportSpan(Shape::makeBox(s.box), d, free);
  cols.insert(cols.end(), free.begin(), free.end());
  free.clear();
  supportSpan(other, otherDir, free);
  for (const auto& f : free) cols.push_back(-f);
  Eigen::MatrixXd m(3, Eigen::Index(cols.size()));
  for (size_t k = 0; k < cols.size(); ++k) m.col(Eigen::Index(k)) = cols[k];
  const Vec3 p0 = Shape::makeBox(s.box).support(d);
  const auto cod = m.completeOrthogonalDecomposition();
  if (cod.rank() < Eigen::Index(std::min<size_t>(cols.size(), 2))) tied = true; // the contact slides
  const Eigen::VectorXd x = cod.solve(Eigen::Vector3d(otherPoint - p0));
  const double t = x[0];
  if (t < -kTie || t > 1 + kTie) tied = true; // beyond an end: the support is at that end's edge
  return std::clamp(t, 0.0, 1.0);
}

// Per component whose variables are asked for: how its shapes move, and d J / d (x, alpha, beta).
struct Motion {
  std::vector<Jac> path;
  std::vector<Vec3> exitGrad; // per access port: d exit distance / d x
  Row grad = Row::Zero();
  bool kink = false; // the path's Jacobian is one-sided (see pathJacobian)
  bool nonSmooth = false;
  bool mountNear = false; // some term with its own mount is within the margin + mountNear
  int comp = -1;
  bool wantPosition = false;
  bool piecesBuilt = false;
  std::vector<PieceMotion> pieces; // how each own mount piece moves with the position (built lazily)
};

struct GradientVisitor {
  const CostModel& model;
  const DesignState& state;
  const OverlapCost& cost;
  const GradientOptions& opt;
  std::vector<int>& slotOf; // component -> index into motions, -1 when not asked for
  std::vector<Motion>& motions;
  uint64_t witnesses = 0;
  uint64_t mountBuilds = 0;
  ComponentMount scratch{};

  const PieceMotion& pieceMotion(Motion& m, int piece) {
    if (!m.piecesBuilt) {
      const ComponentState& cs = state.components[size_t(m.comp)];
      buildMountWithMotion(model.device(), m.comp, cs.position, cs.rotation, cs.mountChoice,
                           model.options().mount, scratch, m.pieces);
      ++mountBuilds;
      m.piecesBuilt = true;
    }
    MW_ASSERT(piece >= 0 && size_t(piece) < m.pieces.size(), "mount piece out of step with its motion");
    return m.pieces[size_t(piece)];
  }

  Motion* motionOf(const ShapeRef& r) const {
    if (!r.owner) return nullptr;
    const int s = slotOf[size_t(r.owner->component)];
    return s < 0 ? nullptr : &motions[size_t(s)];
  }

  // A pair with an own mount piece: flag its owner when the pair is near enough to matter.
  void noteMount(const ShapeRef& r, double d, double limit) {
    if (r.role != ShapeRole::Mount) return;
    if (Motion* m = motionOf(r))
      if (d < limit) m->mountNear = true;
  }

  void shapes(const Shape& a, const Aabb& aBounds, const ShapeRef& ra, const Shape& b, const Aabb& bBounds,
              const ShapeRef& rb) {
    const double eps = cost.margin();
    const bool mount =
        opt.ownMountDifferences && (ra.role == ShapeRole::Mount || rb.role == ShapeRole::Mount);
    const double cap = mount ? eps + opt.mountNear : eps;
    if (aBounds.gap(bBounds) >= cap) return;
    if (!motionOf(ra) && !motionOf(rb)) return;
    const double d = signedDistanceBelow(a, b, cap);
    noteMount(ra, d, cap);
    noteMount(rb, d, cap);
    if (d >= eps) return;
    differentiate(a, ra, b, rb, 0.0);
  }

  void contact(const Shape& a, const ShapeRef& ra, const Shape& b, const ShapeRef& rb) {
    const double cap = opt.ownMountDifferences ? opt.mountNear : 0.0;
    if (a.bounds().gap(b.bounds()) >= cap) return;
    if (!motionOf(ra) && !motionOf(rb)) return;
    const double d = signedDistanceBelow(a, b, cap);
    noteMount(ra, d, cap);
    noteMount(rb, d, cap);
    if (d >= 0.0) return;
    differentiate(a, ra, b, rb, cost.margin());
  }

  void slack(double s, const SlackRef& r) {
    const int slot = slotOf[size_t(r.owner->component)];
    if (slot < 0) return;
    Motion& m = motions[size_t(slot)];
    const Vec3 ds = r.access < 0 ? Vec3(-r.normal) : Vec3(-m.exitGrad[size_t(r.access)]);
    m.grad.leftCols<3>() += cost.derivative(s) * ds.transpose();
  }

  // A constant where the mount stays unbuildable; its changes are jumps, not slopes.
  void mountFailure(const PlacedComponent&) {}

  // o(delta + shift) of the pair: o' times d(delta) on both sides.
  void differentiate(const Shape& a, const ShapeRef& ra, const Shape& b, const ShapeRef& rb, double shift) {
    const DistanceWitness w = signedDistanceWitness(a, b);
    ++witnesses;
    const double slope = cost.derivative(w.delta + shift);
    if (slope == 0.0) return;
    // With ownMountDifferences, the position part of a pair with an own mount piece is left to the
    // mount differences.
    const bool differences = opt.ownMountDifferences;
    const PlacedComponent* mountOwnerA = differences && ra.role == ShapeRole::Mount ? ra.owner : nullptr;
    const PlacedComponent* mountOwnerB = differences && rb.role == ShapeRole::Mount ? rb.owner : nullptr;
    auto side = [&](const ShapeRef& r, const Vec3& n, double end, const Shape& self, const Shape& other,
                    const Vec3& otherPoint) {
      Motion* m = motionOf(r);
      if (!m || r.role == ShapeRole::Fixed) return;
      if (r.role == ShapeRole::Mount) {
        // delta falls as the piece's support along -n grows: d delta / dx = -d h(-n) / dx.
        if (differences || !m->wantPosition) return;
        const PieceMotion& pm = pieceMotion(*m, r.index);
        if (pm.kink || !w.smooth) m->nonSmooth = true;
        m->grad.leftCols<3>() -= slope * pm.supportGradient(Vec3(-n)).transpose();
        return;
      }
      bool tied = false;
      end = sweepShare(self, Vec3(-n), end, other, otherPoint, n, tied);
      if (tied) m->nonSmooth = true;
      Row row = Row::Zero();
      switch (r.role) {
      case ShapeRole::Rigid:
        row.leftCols<3>() = n.transpose();
        break;
      case ShapeRole::Sweep: {
        const size_t g = size_t(r.index);
        row = n.transpose() * ((1.0 - end) * m->path[g] + end * m->path[g + 1]);
        if (m->kink && g == 0 && end < 1.0) m->nonSmooth = true;
        break;
      }
      case ShapeRole::Corridor: {
        const auto& x = r.owner->access[size_t(r.index)];
        Mat3 far = Mat3::Identity() + x.dir * m->exitGrad[size_t(r.index)].transpose();
        row.leftCols<3>() = n.transpose() * ((1.0 - end) * Mat3::Identity() + end * far);
        break;
      }
      default:
        break;
      }
      if (r.owner == mountOwnerA || r.owner == mountOwnerB) row.leftCols<3>().setZero();
      if (!w.smooth) m->nonSmooth = true;
      m->grad += slope * row;
    };
    side(ra, -w.normal, w.endA, a, b, w.pointB);
    side(rb, w.normal, w.endB, b, a, w.pointA);
  }
};

// The terms of component c (placed as `p`, the others as cached) that involve its own mount pieces.
struct OwnMountVisitor {
  const OverlapCost& cost;
  const PlacedComponent* own;
  double failurePenalty;
  double total = 0.0;

  bool involves(const ShapeRef& a, const ShapeRef& b) const {
    return (a.role == ShapeRole::Mount && a.owner == own) || (b.role == ShapeRole::Mount && b.owner == own);
  }
  void shapes(const Shape& a, const Aabb& aBounds, const ShapeRef& ra, const Shape& b, const Aabb& bBounds,
              const ShapeRef& rb) {
    const double eps = cost.margin();
    if (!involves(ra, rb) || aBounds.gap(bBounds) >= eps) return;
    const double d = signedDistanceBelow(a, b, eps);
    if (d < eps) total += cost(d);
  }
  void contact(const Shape& a, const ShapeRef& ra, const Shape& b, const ShapeRef& rb) {
    if (!involves(ra, rb) || a.bounds().gap(b.bounds()) >= 0.0) return;
    const double d = signedDistanceBelow(a, b, 0.0);
    if (d < 0.0) total += cost(d + cost.margin());
  }
  void slack(double, const SlackRef&) {}
  void mountFailure(const PlacedComponent& p) {
    if (&p == own) total += failurePenalty;
  }
};

double ownMountTerms(const CostCache& cache, int c, const PlacedComponent& p) {
  const CostModel& model = cache.model();
  const OverlapCost& o = model.overlap();
  OwnMountVisitor v{o, &p, model.options().mountFailurePenalty * std::max(o.atContact(), 1.0)};
  model.visitSelf(p, v);
  const int n = int(model.device().components.size());
  for (int k = 0; k < n; ++k) {
    if (k == c || !cache.isActive(k)) continue;
    if (cache.before(k, c))
      model.visitPair(cache.placed(k), p, v);
    else
      model.visitPair(p, cache.placed(k), v);
  }
  return v.total;
}

} // namespace

Eigen::VectorXd costGradient(const CostCache& cache, const DesignState& state,
                             const std::vector<StateVar>& vars, const GradientOptions& opt,
                             GradientReport* report) {
  const CostModel& model = cache.model();
  const Device& device = model.device();
  const int n = int(device.components.size());
  std::vector<int> slotOf(size_t(n), -1), comps;
  std::vector<uint8_t> wantPosition(size_t(n), 0);
  for (const auto& v : vars) {
    MW_ASSERT(v.comp >= 0 && v.comp < n && v.which >= 0 && v.which < 5, "gradient variable out of range");
    MW_ASSERT(cache.isActive(v.comp), "gradient of an inactive component");
    if (slotOf[size_t(v.comp)] < 0) {
      slotOf[size_t(v.comp)] = int(comps.size());
      comps.push_back(v.comp);
    }
    if (v.which < 3) wantPosition[size_t(v.comp)] = 1;
  }
  std::vector<Motion> motions(comps.size());
  const Enclosure& enc = device.enclosure;
  for (size_t s = 0; s < comps.size(); ++s) {
    const int c = comps[s];
    Motion& m = motions[s];
    m.comp = c;
    m.wantPosition = wantPosition[size_t(c)] != 0;
    m.path = pathJacobian(device, c, state.components[size_t(c)], model.options().path, m.kink);
    for (const auto& a : cache.placed(c).access) {
      Vec3 g;
      if (opt.exitDifferences) {
        for (int k = 0; k < 3; ++k) {
          Vec3 e = Vec3::Zero();
          e[k] = opt.exitStep;
          g[k] = (enc.exitDistance(a.face + e, a.dir) - enc.exitDistance(a.face - e, a.dir)) /
                 (2 * opt.exitStep);
        }
      } else {
        bool kink = false;
        g = exitGradient(enc, a.face, a.dir, a.exit, kink);
        if (kink) m.nonSmooth = true;
      }
      m.exitGrad.push_back(g);
    }
  }
  GradientVisitor v{model, state, model.overlap(), opt, slotOf, motions};
  for (int c : comps) {
    model.visitSelf(cache.placed(c), v);
    for (int k = 0; k < n; ++k) {
      if (k == c || !cache.isActive(k)) continue;
      if (slotOf[size_t(k)] >= 0 && k < c) continue; // visited from k
      if (cache.before(k, c))
        model.visitPair(cache.placed(k), cache.placed(c), v);
      else
        model.visitPair(cache.placed(c), cache.placed(k), v);
    }
  }
  GradientReport local;
  local.witnesses = v.witnesses;
  local.mountBuilds = v.mountBuilds;
  // With ownMountDifferences: the own-mount terms in the position, by central differences.
  PlacedComponent scratch;
  for (size_t s = 0; s < comps.size() && opt.ownMountDifferences; ++s) {
    const int c = comps[s];
    Motion& m = motions[s];
    if (!wantPosition[size_t(c)] || !device.components[size_t(c)].mount || !m.mountNear) continue;
    for (int a = 0; a < 3; ++a) {
      ComponentState t = state.components[size_t(c)];
      const double x0 = t.position[a];
      t.position[a] = x0 + opt.mountStep;
      model.place(c, t, scratch);
      const double fp = ownMountTerms(cache, c, scratch);
      t.position[a] = x0 - opt.mountStep;
      model.place(c, t, scratch);
      const double fm = ownMountTerms(cache, c, scratch);
      local.mountPlacements += 2;
      m.grad[a] += (fp - fm) / (2 * opt.mountStep);
    }
  }
  Eigen::VectorXd g(Eigen::Index(vars.size()));
  for (size_t i = 0; i < vars.size(); ++i)
    g[Eigen::Index(i)] = motions[size_t(slotOf[size_t(vars[i].comp)])].grad[vars[i].which];
  if (report) {
    for (size_t s = 0; s < comps.size(); ++s)
      if (motions[s].nonSmooth) local.nonSmooth.push_back(comps[s]);
    *report = std::move(local);
  }
  return g;
}

Eigen::VectorXd numericCostGradient(const CostCache& cache, const DesignState& state,
                                    const std::vector<StateVar>& vars, double positionStep,
                                    double angleStep) {
  Eigen::VectorXd g(Eigen::Index(vars.size()));
  PlacedComponent scratch;
  for (size_t i = 0; i < vars.size(); ++i) {
    const StateVar& v = vars[i];
    ComponentState cs = state.components[size_t(v.comp)];
    const double h = v.which < 3 ? positionStep : angleStep;
    double& x = v.which < 3 ? cs.position[v.which] : (v.which == 3 ? cs.alpha : cs.beta);
    const double x0 = x;
    x = x0 + h;
    const double fp = cache.trialComponentCost(v.comp, cs, scratch);
    x = x0 - h;
    const double fm = cache.trialComponentCost(v.comp, cs, scratch);
    g[Eigen::Index(i)] = (fp - fm) / (2 * h);
  }
  return g;
}

} // namespace mw
