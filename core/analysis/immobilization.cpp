#include "core/analysis/immobilization.h"

#include "core/base/lp_solver.h"
#include "core/geometry/signed_distance.h"
#include "core/model/panel_seat.h"
#include "core/model/placed_geometry.h"
#include "core/optim/cancel_token.h"

#include <Eigen/QR>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace mw {

bool ImmobilizationReport::immobilized() const {
  if (!available) return false;
  for (const auto& p : parts)
    if (p.movable) return false;
  return true;
}

std::vector<int> ImmobilizationReport::movableParts() const {
  std::vector<int> r;
  for (const auto& p : parts)
    if (p.movable) r.push_back(p.component);
  return r;
}

namespace {

// ---- Planar contact polygons --------------------------------------------------------------------

struct P2 {
  double x, y;
};

double cross(const P2& o, const P2& a, const P2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Convex hull, counter-clockwise, without repeated or collinear points (1 or 2 points for
// degenerate sets).
std::vector<P2> hull2(std::vector<P2> p, double eps) {
  std::sort(p.begin(), p.end(),
            [](const P2& a, const P2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<P2> u;
  for (const auto& q : p)
    if (u.empty() || std::hypot(q.x - u.back().x, q.y - u.back().y) > eps) u.push_back(q);
  // Remove near duplicates that sorting did not make adjacent.
  std::vector<P2> pts;
  for (const auto& q : u) {
    bool dup = false;
    for (const auto& r : pts) dup |= std::hypot(q.x - r.x, q.y - r.y) <= eps;
    if (!dup) pts.push_back(q);
  }
  if (pts.size() <= 2) return pts;
  std::vector<P2> h(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= eps * eps) --k;
    h[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= eps * eps) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  if (h.size() < 2) {
    // All collinear: the two extreme points.
    return {pts.front(), pts.back()};
  }
  return h;
}

// Sutherland-Hodgman clipping of a convex subject (1, 2 or more points) by a convex CCW polygon,
// with `slack` of tolerance outward.
std::vector<P2> clip(const std::vector<P2>& subject, const std::vector<P2>& poly, double slack) {
  std::vector<P2> out = subject;
  for (size_t e = 0; e < poly.size() && !out.empty(); ++e) {
    const P2 &A = poly[e], &B = poly[(e + 1) % poly.size()];
    const double len = std::hypot(B.x - A.x, B.y - A.y);
    if (len <= 0) continue;
    auto dist = [&](const P2& p) { return cross(A, B, p) / len + slack; };
    std::vector<P2> in = out;
    out.clear();
    if (in.size() == 1) {
      if (dist(in[0]) >= 0) out = in;
      continue;
    }
    for (size_t i = 0; i < in.size(); ++i) {
      const P2 &P = in[i], &Q = in[(i + 1) % in.size()];
      double dp = dist(P), dq = dist(Q);
      auto cut = [&]() {
        double t = dp / (dp - dq);
        return P2{P.x + t * (Q.x - P.x), P.y + t * (Q.y - P.y)};
      };
      if (dq >= 0) {
        if (dp < 0) out.push_back(cut());
        out.push_back(Q);
      } else if (dp >= 0) {
        out.push_back(cut());
      }
    }
  }
  return out;
}

struct RawContact {
  Vec3 point, normal; // normal from X into Y
};

// Contacts where a face of X touches Y (Y lies beyond the face plane within tol).
void faceContacts(const Polytope& X, const Polytope& Y, double tol, bool flip, std::vector<RawContact>& out) {
  const double planeEps = 1e-7 * (1.0 + X.bounds.size().norm());
  for (size_t f = 0; f < X.faceNormals.size(); ++f) {
    const Vec3& n = X.faceNormals[f];
    const double o = X.faceOffsets[f];
    double minY = kInf;
    for (const auto& v : Y.vertices) minY = std::min(minY, n.dot(v));
    if (minY < o - tol || minY > o + tol) continue;
    Vec3 e1, e2;
    orthonormalBasis(n, e1, e2);
    std::vector<P2> xf, yf;
    for (const auto& v : X.vertices)
      if (n.dot(v) >= o - planeEps) xf.push_back({e1.dot(v), e2.dot(v)});
    for (const auto& v : Y.vertices)
      if (n.dot(v) <= o + tol) yf.push_back({e1.dot(v), e2.dot(v)});
    std::vector<P2> face = hull2(xf, 1e-9);
    if (face.size() < 3) continue;
    std::vector<P2> feat = hull2(yf, 1e-9);
    std::vector<P2> c = hull2(clip(feat, face, tol), 1e-6);
    for (const auto& p : c) out.push_back({o * n + p.x * e1 + p.y * e2, flip ? Vec3(-n) : n});
  }
}

std::vector<RawContact> polytopeContacts(const Polytope& X, const Polytope& Y, double tol) {
  std::vector<RawContact> out;
  if (X.bounds.gap(Y.bounds) > tol) return out;
  faceContacts(X, Y, tol, false, out);
  faceContacts(Y, X, tol, true, out);
  // The same point from both sides (face against face): keep one.
  std::vector<RawContact> uniq;
  for (const auto& c : out) {
    bool dup = false;
    for (const auto& u : uniq)
      dup |= (u.point - c.point).norm() < 1e-6 && (u.normal - c.normal).norm() < 1e-6;
    if (!dup) uniq.push_back(c);
  }
  return uniq;
}

struct Layout {
  std::vector<PlacedComponent> parts; // by component
  std::vector<char> placed;
};

Layout place(const Device& device, const Design& design) {
  Layout L;
  const size_t n = device.components.size();
  L.parts.resize(n);
  L.placed.assign(n, 0);
  for (const auto& p : design.placements) {
    if (p.component < 0 || size_t(p.component) >= n || p.rotation < 0) continue;
    ComponentMount m =
        size_t(p.component) < design.mounts.size() ? design.mounts[size_t(p.component)] : ComponentMount();
    placeComponent(device, p.component, p.position, p.rotation, {p.position}, std::move(m),
                   L.parts[size_t(p.component)]);
    L.placed[size_t(p.component)] = 1;
  }
  return L;
}

std::vector<ContactSample> contactsOf(const Device& device, const Layout& L, double tol) {
  std::vector<ContactSample> out;
  const size_t n = device.components.size();
  const Enclosure& enc = device.enclosure;
  auto id = [&](int c) { return device.components[size_t(c)].id; };
  // Part against part.
  for (size_t c = 0; c < n; ++c)
    for (size_t d = c + 1; d < n; ++d) {
      if (!L.placed[c] || !L.placed[d] || L.parts[c].boxBounds.gap(L.parts[d].boxBounds) > tol) continue;
      for (const auto& bc : L.parts[c].boxes)
        for (const auto& bd : L.parts[d].boxes)
          for (const auto& r : polytopeContacts(Polytope::fromAabb(bc), Polytope::fromAabb(bd), tol))
            out.push_back({int(c), int(d), r.point, r.normal, id(int(c)) + " / " + id(int(d))});
    }
  // Mounts (fixed) against parts.
  for (size_t o = 0; o < n; ++o) {
    if (!L.placed[o]) continue;
    for (const auto& piece : L.parts[o].mount.pieces)
      for (size_t c = 0; c < n; ++c) {
        if (!L.placed[c] || piece.solid.bounds.gap(L.parts[c].boxBounds) > tol) continue;
        for (const auto& b : L.parts[c].boxes)
          for (const auto& r : polytopeContacts(piece.solid, Polytope::fromAabb(b), tol))
            out.push_back({-1, int(c), r.point, r.normal, "mount of " + id(int(o)) + " / " + id(int(c))});
      }
  }
  // Keep-out walls K+ (solid walls too) against parts.
  for (size_t q = 0; q < enc.keepouts().size(); ++q) {
    const Polytope& wall = enc.keepouts()[q].wall;
    for (size_t c = 0; c < n; ++c) {
      if (!L.placed[c] || wall.bounds.gap(L.parts[c].boxBounds) > tol) continue;
      for (const auto& b : L.parts[c].boxes)
        for (const auto& r : polytopeContacts(wall, Polytope::fromAabb(b), tol))
          out.push_back(
              {-1, int(c), r.point, r.normal, "keep-out " + std::to_string(q) + "'s wall / " + id(int(c))});
    }
  }
  // Walls and closed lids: the planes of the inner volume.
  const auto& faces = enc.faces();
  for (size_t c = 0; c < n; ++c) {
    if (!L.placed[c]) continue;
    for (const auto& b : L.parts[c].boxes) {
      Polytope box = Polytope::fromAabb(b);
      for (size_t f = 0; f < faces.size(); ++f) {
        const Vec3& nf = faces[f].normal;
        const double d = enc.innerOffset(f);
        double mx = -kInf;
        for (const auto& v : box.vertices) mx = std::max(mx, nf.dot(v));
        if (mx < d - tol || mx > d + tol) continue; // apart, or a port through the wall
        for (const auto& v : box.vertices)
          if (nf.dot(v) >= d - tol)
            out.push_back({-1, int(c), v - (nf.dot(v) - d) * nf, -nf,
                           std::string(faces[f].isLid ? "lid" : "wall") + " (face " + std::to_string(f) +
                               ") / " + id(int(c))});
      }
    }
  }
  return out;
}

std::string fmt(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", v.x() + 0.0, v.y() + 0.0, v.z() + 0.0);
  return buf;
}

using LpTerms = std::vector<std::pair<int, double>>;

// ---- The twist program: 6 variables per placed part, (t, w') with w = w' / len so that both are
// of unit scale; rows for the contacts and the fasteners.
struct TwistProgram {
  LinearProgram lp;
  std::vector<int> slot;    // by component: its first variable, -1 when not placed
  std::vector<Vec3> centre; // by component: the point o its twist turns about
  double len = 1.0;

  // Velocity of point p on body c along direction e: e . t + w' . ((p - o) x e) / len.
  void addVelocity(LpTerms& terms, int c, const Vec3& p, const Vec3& e, double sign) const {
    if (c < 0) return;
    const int s = slot[size_t(c)];
    Vec3 m = (p - centre[size_t(c)]).cross(e) / len;
    for (int k = 0; k < 3; ++k) {
      terms.push_back({s + k, sign * e[k]});
      terms.push_back({s + 3 + k, sign * m[k]});
    }
  }
  // Part c's motion in the solution x (translation of its centre, angular velocity).
  void setMotion(PartMobility& pm, int c, const std::vector<double>& x) const {
    const int s = slot[size_t(c)];
    pm.translation = Vec3(x[size_t(s)], x[size_t(s + 1)], x[size_t(s + 2)]);
    pm.rotation = Vec3(x[size_t(s + 3)], x[size_t(s + 4)], x[size_t(s + 5)]) / len;
  }
  // The largest component of part c's twist in the solution x.
  double magnitude(int c, const std::vector<double>& x) const {
    double m = 0;
    for (int k = 0; k < 6; ++k) m = std::max(m, std::abs(x[size_t(slot[size_t(c)] + k)]));
    return m;
  }
};

TwistProgram twistVariables(const Device& device, const Layout& L) {
  const size_t n = device.components.size();
  TwistProgram P;
  P.len = std::max(1.0, device.enclosure.diameter());
  P.slot.assign(n, -1);
  P.centre.assign(n, Vec3::Zero());
  for (size_t c = 0; c < n; ++c)
    if (L.placed[c]) {
      P.slot[c] = P.lp.variableCount();
      for (int k = 0; k < 6; ++k) P.lp.addVariable(-1.0, 1.0);
      P.centre[c] = L.parts[c].boxBounds.center();
    }
  return P;
}

// Non-penetration at every contact sample: n . (v_b(p) - v_a(p)) >= 0.
void addContactRows(TwistProgram& P, const std::vector<ContactSample>& contacts,
                    std::vector<PartMobility>& parts) {
  for (const auto& ct : contacts) {
    LpTerms terms;
    P.addVelocity(terms, ct.b, ct.point, ct.normal, 1.0);
    P.addVelocity(terms, ct.a, ct.point, ct.normal, -1.0);
    if (terms.empty()) continue;
    P.lp.addRow(std::move(terms), 0.0, kLpInf);
    if (ct.a >= 0) parts[size_t(ct.a)].contacts++;
    if (ct.b >= 0) parts[size_t(ct.b)].contacts++;
  }
}

// Fasteners bind their part to its mount: head and tip do not move (bilateral), and a clamped
// screw stops the rotation about its axis. Returns, by component, whether its screws alone fix
// it (its variables are then pinned to zero and it needs no program of its own).
std::vector<char> addFastenerRows(TwistProgram& P, const Layout& L, const ImmobilizationOptions& opt,
                                  std::vector<PartMobility>& parts) {
  const size_t n = L.parts.size();
  std::vector<char> screwedFast(n, 0);
  for (size_t c = 0; c < n && opt.fastenersBind; ++c) {
    if (!L.placed[c]) continue;
    std::vector<std::pair<Vec3, Vec3>> axes;
    const PlacedComponent& part = L.parts[c];
    for (const auto& f : part.fasteners) {
      bool held = false;
      for (size_t q = 0; q < part.mount.pieces.size() && !held; ++q)
        held = signedDistance(f.tip, part.mountShape(q)) <= opt.tipTolerance;
      if (!held) continue;
      parts[c].bindingFasteners++;
      axes.push_back({f.head, f.dir});
      for (const Vec3& p : {f.head, f.tip})
        for (int k = 0; k < 3; ++k) {
          LpTerms terms;
          P.addVelocity(terms, int(c), p, Vec3::Unit(k), 1.0);
          P.lp.addRow(std::move(terms), 0.0, 0.0);
        }
      if (opt.screwClampsRotation) {
        LpTerms terms;
        for (int k = 0; k < 3; ++k) terms.push_back({P.slot[c] + 3 + k, f.dir[k]});
        P.lp.addRow(std::move(terms), 0.0, 0.0);
      }
    }
    // One clamped screw, or two on different lines, leave the part no motion at all.
    bool fixedNow = !axes.empty() && opt.screwClampsRotation;
    for (size_t i = 0; i < axes.size() && !fixedNow; ++i)
      for (size_t j = i + 1; j < axes.size() && !fixedNow; ++j) {
        const Vec3 d = axes[i].second.normalized();
        const Vec3 r = axes[j].first - axes[i].first;
        fixedNow = d.cross(axes[j].second.normalized()).norm() > 1e-6 || (r - r.dot(d) * d).norm() > 1e-6;
      }
    if (fixedNow) {
      screwedFast[c] = 1;
      for (int k = 0; k < 6; ++k)
        P.lp.colLower[size_t(P.slot[c] + k)] = P.lp.colUpper[size_t(P.slot[c] + k)] = 0.0;
    }
  }
  return screwedFast;
}

// A clip grips its part: among the part's own mount pieces touching its box bounds, two lie on
// opposite sides along one axis (the cheeks) and one on a side of another axis (the cradle). Judged
// from the geometry, so that a design read from a file is judged like a freshly built one.
bool clipGrips(const PlacedComponent& part, double tol) {
  Aabb B; // the body, as the builder sizes the clip
  for (size_t i = 0; i < part.boxes.size(); ++i)
    if (!part.isPort[i]) B.extend(part.boxes[i]);
  int sides = 0; // bit 2a: -a side, bit 2a+1: +a side
  for (const auto& piece : part.mount.pieces) {
    const Aabb& Pb = piece.solid.bounds;
    if (Pb.gap(B) > tol) continue;
    for (int a = 0; a < 3; ++a) {
      const int b1 = (a + 1) % 3, b2 = (a + 2) % 3; // the piece must face the part across axis a
      if (Pb.lo[b1] >= B.hi[b1] || Pb.hi[b1] <= B.lo[b1] || Pb.lo[b2] >= B.hi[b2] || Pb.hi[b2] <= B.lo[b2])
        continue;
      if (Pb.lo[a] >= B.hi[a] - tol) sides |= 1 << (2 * a + 1);
      if (Pb.hi[a] <= B.lo[a] + tol) sides |= 1 << (2 * a);
    }
  }
  for (int a = 0; a < 3; ++a) {
    if ((sides >> (2 * a) & 3) != 3) continue;
    for (int b = 0; b < 3; ++b)
      if (b != a && (sides >> (2 * b) & 3)) return true;
  }
  return false;
}

// Holdings other than screws (core/model/component.h): a seated panel part is clamped to its wall
// by the nut, a part in a sound clip is gripped by its cheeks and held on the cradle by their snap
// lips. Either fixes the part: its variables are pinned like a screwed part's.
void addHoldingPins(const Device& device, TwistProgram& P, const Layout& L, const ImmobilizationOptions& opt,
                    std::vector<PartMobility>& parts, std::vector<char>& fixed) {
  if (!opt.holdingsBind) return;
  for (size_t c = 0; c < L.parts.size(); ++c) {
    if (!L.placed[c] || fixed[c]) continue;
    const Holding h = device.components[c].effectiveHolding();
    if (h == Holding::Panel) {
      const PanelSeat seat = panelSeat(device, L.parts[c]);
      if (!seat.seated) continue;
      parts[c].heldBy = "its panel nut in face " + std::to_string(seat.face);
    } else if (h == Holding::Clip) {
      if (!clipGrips(L.parts[c], opt.contactTolerance)) continue;
      parts[c].heldBy = "its printed clip";
    } else {
      continue;
    }
    fixed[c] = 1;
    for (int k = 0; k < 6; ++k)
      P.lp.colLower[size_t(P.slot[c] + k)] = P.lp.colUpper[size_t(P.slot[c] + k)] = 0.0;
  }
}

// [B; E] restricted to the free variables has full column rank: no motion keeps every contact
// and every bond exactly (thesis §3.5, the rank test after a zero separation).
bool fullColumnRank(const LinearProgram& lp) {
  std::vector<int> freeCols;
  for (int j = 0; j < lp.variableCount(); ++j)
    if (lp.colUpper[size_t(j)] > lp.colLower[size_t(j)]) freeCols.push_back(j);
  if (freeCols.empty()) return true;
  if (size_t(lp.rowCount()) < freeCols.size()) return false;
  std::vector<int> colOf(size_t(lp.variableCount()), -1);
  for (size_t j = 0; j < freeCols.size(); ++j) colOf[size_t(freeCols[j])] = int(j);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(Eigen::Index(lp.rowCount()), Eigen::Index(freeCols.size()));
  for (size_t i = 0; i < lp.rows.size(); ++i)
    for (const auto& [j, a] : lp.rows[i].terms)
      if (colOf[size_t(j)] >= 0) M(Eigen::Index(i), colOf[size_t(j)]) += a;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(M.rows(), M.cols());
  qr.setThreshold(1e-9);
  qr.compute(M);
  return qr.rank() == Eigen::Index(freeCols.size());
}

// ---- Global test first (thesis eq. 3.19 and its rank test): maximize the total separation
// sum t_k, 0 <= t_k <= 1, B v >= t. Zero separation and a full-rank [B; E] on the free variables
// mean no motion at all: returns true, every part is held and no per-part program is needed. A
// separating motion marks every part it moves as movable.
bool globalTestHoldsAll(const TwistProgram& P, const Layout& L, const std::vector<char>& screwedFast,
                        double eps, std::vector<PartMobility>& parts, ImmobilizationReport& rep) {
  const LinearProgram& lp = P.lp;
  LinearProgram sep = lp;
  std::vector<double> sobj(size_t(lp.variableCount()), 0.0);
  for (auto& row : sep.rows)
    if (row.upper >= kLpInf && row.lower == 0.0) {
      int t = sep.addVariable(0.0, 1.0);
      row.terms.push_back({t, -1.0});
      sobj.push_back(1.0);
    }
  sobj.resize(size_t(sep.variableCount()), 0.0);
  auto ss = createLpSolver(sep);
  LpSolution r = ss->maximize(sobj);
  rep.lpSolves++;
  if (r.status == LpStatus::Optimal && r.objective <= 100 * eps) return fullColumnRank(lp);
  if (r.status == LpStatus::Optimal) {
    std::vector<double> x(r.x.begin(), r.x.begin() + lp.variableCount());
    for (size_t d = 0; d < L.parts.size(); ++d)
      if (L.placed[d] && !screwedFast[d] && P.magnitude(int(d), x) > 100 * eps) {
        parts[d].movable = true;
        P.setMotion(parts[d], int(d), x);
      }
  }
  return false;
}

// ---- Per part not yet known to move: maximize each of the 12 signed components of its twist;
// a positive optimum is a motion, and every other part it clearly moves is movable too.
void findPartMotions(const Device& device, const TwistProgram& P, LpSolver& solver, const Layout& L,
                     const std::vector<char>& screwedFast, const ImmobilizationOptions& opt,
                     std::vector<PartMobility>& parts, ImmobilizationReport& rep) {
  const size_t n = L.parts.size();
  const double eps = opt.motionEpsilon;
  std::vector<double> obj(size_t(P.lp.variableCount()), 0.0);
  for (size_t c = 0; c < n; ++c) {
    if (opt.cancel && opt.cancel->cancelled()) {
      rep.cancelled = true;
      return;
    }
    if (!L.placed[c] || parts[c].movable || screwedFast[c]) continue;
    for (int k = 0; k < 12 && !parts[c].movable; ++k) {
      std::fill(obj.begin(), obj.end(), 0.0);
      obj[size_t(P.slot[c] + k / 2)] = k % 2 ? -1.0 : 1.0;
      LpSolution s = solver.maximize(obj);
      rep.lpSolves++;
      if (s.status != LpStatus::Optimal) {
        rep.message = "the LP solver failed on " + device.components[c].id;
        continue;
      }
      if (s.objective <= eps) continue;
      parts[c].movable = true;
      P.setMotion(parts[c], int(c), s.x);
      for (size_t d = 0; d < n; ++d)
        if (L.placed[d] && !parts[d].movable && P.magnitude(int(d), s.x) > 100 * eps) {
          parts[d].movable = true;
          P.setMotion(parts[d], int(d), s.x);
        }
    }
  }
}

// ---- What each placed part does: held, or its free motion in words and whether it can drop
// (a downward translation is feasible).
void describeParts(const TwistProgram& P, LpSolver& solver, const Layout& L, double eps,
                   std::vector<PartMobility>& parts, ImmobilizationReport& rep) {
  std::vector<double> obj(size_t(P.lp.variableCount()), 0.0);
  for (size_t c = 0; c < L.parts.size(); ++c) {
    if (!L.placed[c]) continue;
    PartMobility& pm = parts[c];
    if (pm.movable) {
      std::fill(obj.begin(), obj.end(), 0.0);
      obj[size_t(P.slot[c] + 2)] = -1.0;
      LpSolution s = solver.maximize(obj);
      rep.lpSolves++;
      pm.canDrop = s.status == LpStatus::Optimal && s.objective > eps;
      const bool rotates = pm.rotation.norm() * P.len > eps * 10;
      if (!rotates)
        pm.description = "free to translate along " + fmt(pm.translation.normalized());
      else
        pm.description = "free to rotate about " + fmt(pm.rotation.normalized()) +
                         (pm.translation.norm() > eps * 10
                              ? " while its centre moves along " + fmt(pm.translation.normalized())
                              : std::string());
      if (pm.canDrop) pm.description += "; can drop under gravity";
    } else {
      pm.description = !pm.heldBy.empty()    ? "held by " + pm.heldBy
                       : pm.bindingFasteners ? "held (screwed to its mount)"
                                             : "held by its contacts";
    }
    rep.parts.push_back(pm);
  }
}

} // namespace

std::vector<ContactSample> sampleContacts(const Device& device, const Design& design, double tolerance) {
  return contactsOf(device, place(device, design), tolerance);
}

ImmobilizationReport analyzeImmobilization(const Device& device, const Design& design,
                                           const ImmobilizationOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  ImmobilizationReport rep;
  rep.backend = lpBackendName();
  const Layout L = place(device, design);
  rep.contacts = contactsOf(device, L, opt.contactTolerance);

  std::vector<PartMobility> parts(device.components.size());
  for (size_t c = 0; c < parts.size(); ++c) parts[c].component = int(c);
  TwistProgram P = twistVariables(device, L);
  addContactRows(P, rep.contacts, parts);
  std::vector<char> screwedFast = addFastenerRows(P, L, opt, parts);
  addHoldingPins(device, P, L, opt, parts, screwedFast);
  rep.variables = P.lp.variableCount();
  rep.constraints = P.lp.rowCount();

  auto solver = createLpSolver(P.lp);
  if (!solver) {
    rep.available = false;
    rep.message = "no LP solver in this build (install coinor-libclp-dev and rebuild)";
    return rep;
  }
  rep.available = true;
  auto cancelled = [&] { return rep.cancelled = rep.cancelled || (opt.cancel && opt.cancel->cancelled()); };
  if (cancelled()) return rep;
  if (!globalTestHoldsAll(P, L, screwedFast, opt.motionEpsilon, parts, rep))
    findPartMotions(device, P, *solver, L, screwedFast, opt, parts, rep);
  if (cancelled()) return rep;
  describeParts(P, *solver, L, opt.motionEpsilon, parts, rep);
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rep;
}

} // namespace mw
