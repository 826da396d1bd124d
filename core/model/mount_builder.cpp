#include "core/model/mount_builder.h"

#include "core/model/mount_motion.h"

#include "core/geometry/signed_distance.h"
#include "core/model/placed_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace mw {
namespace {

// An orthonormal frame (u, e1, e2) around a screw. For axis-aligned screws e1, e2 are world axes,
// so every piece is an axis-aligned box and the kernels take the box fast path.
struct Frame {
  Vec3 u, e1, e2;
  bool axisAligned = false;
};

Frame screwFrame(const Vec3& u) {
  Frame f;
  f.u = u;
  for (int a = 0; a < 3; ++a)
    if (std::abs(std::abs(u[a]) - 1.0) < 1e-12) {
      f.e1 = Vec3::Unit((a + 1) % 3);
      f.e2 = Vec3::Unit((a + 2) % 3);
      f.axisAligned = true;
      return f;
    }
  orthonormalBasis(u, f.e1, f.e2);
  return f;
}

// Interval of a box's projection on axis w.
void project(const Aabb& b, const Vec3& w, double& lo, double& hi) {
  Vec3 c = b.center(), h = 0.5 * b.size();
  double m = w.dot(c), r = std::abs(w.x()) * h.x() + std::abs(w.y()) * h.y() + std::abs(w.z()) * h.z();
  lo = m - r;
  hi = m + r;
}

// The solid a pillar grown along w from p reaches first: where the ray leaves the hull (a hull
// face's wall, or a lid), or where it enters a keep-out wall K+ before that. A wall's material lies on
// the side normal . x >= inner (the hull face's inner surface, or K+'s outer surface seen from inside).
struct WallHit {
  int face = -1;    // hull face, or -1
  int keepout = -1; // keep-out whose wall K+ it enters, or -1
  bool isLid = false;
  Vec3 normal = Vec3::Zero();
  double inner = 0.0;
  double t = kInf; // ray parameter of the hit (the hull's outer surface, or K+'s)
};

bool firstWall(const Enclosure& enc, const Vec3& p, const Vec3& w, WallHit& hit) {
  hit = WallHit();
  const auto& faces = enc.faces();
  for (size_t g = 0; g < faces.size(); ++g) {
    double nu = faces[g].normal.dot(w);
    if (nu <= 1e-12) continue;
    double tg = (faces[g].offset - faces[g].normal.dot(p)) / nu;
    if (tg < hit.t) {
      hit.t = tg;
      hit.face = int(g);
      hit.isLid = faces[g].isLid;
      hit.normal = faces[g].normal;
      hit.inner = faces[g].offset - enc.wallThickness();
    }
  }
  if (hit.face < 0) return false;
  const auto& ks = enc.keepouts();
  for (size_t q = 0; q < ks.size(); ++q) {
    const Polytope& K = ks[q].wall;
    double lo = -kInf, hi = kInf; // the ray's entry into and exit from K+
    int entry = -1;
    bool empty = false;
    for (size_t j = 0; j < K.faceNormals.size() && !empty; ++j) {
      const double a = K.faceNormals[j].dot(w), b = K.faceOffsets[j] - K.faceNormals[j].dot(p);
      if (std::abs(a) < 1e-12) {
        empty = b < 0;
      } else if (a > 0) {
        hi = std::min(hi, b / a);
      } else if (b / a > lo) {
        lo = b / a;
        entry = int(j);
      }
    }
    // Entered from outside K+ (p itself inside K+ is a screw in a wall: the checker reports that).
    if (empty || entry < 0 || lo > hi || lo <= 0.0 || lo >= hit.t) continue;
    hit.t = lo;
    hit.face = -1;
    hit.keepout = int(q);
    hit.isLid = false;
    hit.normal = -K.faceNormals[size_t(entry)];
    hit.inner = -K.faceOffsets[size_t(entry)];
  }
  return true;
}

// A box in frame coordinates: [lo, hi] along (u, e1, e2).
struct FrameBox {
  Vec3 lo, hi;
};

void corners(const Frame& f, const FrameBox& b, std::array<Vec3, 8>& out) {
  for (int i = 0; i < 8; ++i)
    out[size_t(i)] = (i & 1 ? b.hi[0] : b.lo[0]) * f.u + (i & 2 ? b.hi[1] : b.lo[1]) * f.e1 +
                     (i & 4 ? b.hi[2] : b.lo[2]) * f.e2;
}

bool insideHull(const Enclosure& enc, const std::array<Vec3, 8>& pts) {
  const double tol = 1e-7;
  for (const auto& face : enc.faces())
    for (const auto& p : pts)
      if (face.normal.dot(p) > face.offset + tol) return false;
  return true;
}

// A mount piece may run into a keep-out wall K+ but never into the keep-out K (spec rule 2).
bool entersKeepout(const Enclosure& enc, const Polytope& piece) {
  for (const auto& k : enc.keepouts())
    if (piece.bounds.gap(k.solid.bounds) < 0.0 &&
        overlapsBeyond(Shape::makePolytope(piece), Shape::makePolytope(k.solid), 1e-7))
      return true;
  return false;
}

// Penetration of an axis-aligned box into another (> 0 means their interiors overlap).
double aabbOverlap(const Aabb& a, const Aabb& b) { return -a.gap(b); }

// A part's own access corridors (rule 6 (b)): no mount piece may enter them, its own included. A port
// box grown across its axis direction and swept along it is again an axis-aligned world box; this one
// runs longer than the checker's, harmlessly, since mount pieces stay in the hull.
std::vector<Aabb> ownCorridors(const Enclosure& enc, const Component& comp, const AxisRotation& R,
                               const Vec3& position) {
  std::vector<Aabb> out;
  for (const auto& b : comp.boxes) {
    if (!b.access) continue;
    const Vec3 d = R.apply(b.access->dir);
    const Aabb grown = accessGrownBox(R.apply(b.box).translated(position), d, b.access->clearance);
    Aabb corridor = grown;
    corridor.extend(grown.translated((2.0 * enc.diameter() + 1.0) * d));
    out.push_back(corridor);
  }
  return out;
}

bool blocksOwnCorridor(const Aabb& pieceBounds, const std::vector<Aabb>& corridors) {
  for (const auto& c : corridors)
    if (aabbOverlap(pieceBounds, c) > 1e-7) return true;
  return false;
}

// Most candidates lose to a shorter one: an axis-aligned piece stays a world box (no polytope, no
// allocation) until takeInto() hands out the winner; the optimizer builds mounts at every move.
struct Candidate {
  bool valid = false;
  double length = kInf;
  MountPiece piece; // its solid is empty while lazyBox
  Aabb box;         // the piece while lazyBox
  bool lazyBox = false;
  const char* problem = "";
  // How the piece moves with the position (mount_motion.h): every frame coordinate translates but
  // the far end on the wall (reachAxis, its hi end when reachHi), which moves by reachGrad.
  Frame frame{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), true};
  int reachAxis = -1;
  bool reachHi = true;
  Vec3 reachGrad = Vec3::Zero();
  int attempt = 0;
  bool kink = false;
  PieceMotion motion() const {
    PieceMotion m;
    m.axis[0] = frame.u;
    m.axis[1] = frame.e1;
    m.axis[2] = frame.e2;
    for (int j = 0; j < 3; ++j) m.dlo[j] = m.dhi[j] = m.axis[j];
    if (reachAxis >= 0) (reachHi ? m.dhi : m.dlo)[reachAxis] = reachGrad;
    m.attempt = attempt;
    m.reachAxis = reachAxis;
    m.kink = kink;
    return m;
  }
  const Aabb& bounds() const { return lazyBox ? box : piece.solid.bounds; }
  void takeInto(MountPiece& out) {
    if (lazyBox)
      out.solid.assignAabb(box);
    else
      out.solid = std::move(piece.solid);
    lazyBox = false;
    out.fastener = piece.fastener;
    out.direction = piece.direction;
    out.wallFace = piece.wallFace;
    out.wallKeepout = piece.wallKeepout;
  }
};

// Appends to a mount whose first `used` pieces are this build's; later ones are buffers to reuse.
MountPiece& nextPiece(ComponentMount& m, size_t& used) {
  if (used == m.pieces.size()) m.pieces.emplace_back();
  return m.pieces[used++];
}

// Whether `box` may enter a keep-out: only then does it need its polytope for the exact test.
bool nearKeepout(const Enclosure& enc, const Aabb& box) {
  for (const auto& k : enc.keepouts())
    if (box.gap(k.solid.bounds) < 0.0) return true;
  return false;
}

// Extends `box` (frame coords) along frame axis `axis` with sign `sgn` until the centre of its far
// face reaches `bite` into the wall the ray from `from` meets; reduces the bite near slanted faces.
Candidate extendToWall(const Enclosure& enc, const Frame& f, FrameBox box, int axis, double sgn,
                       const Vec3& from, const MountOptions& opt) {
  Candidate c;
  c.frame = f;
  const Vec3 a = axis == 0 ? f.u : axis == 1 ? f.e1 : f.e2;
  Vec3 w = a * sgn;
  WallHit hit;
  if (!firstWall(enc, from, w, hit)) {
    c.problem = "no wall in that direction";
    return c;
  }
  if (hit.isLid) {
    c.problem = "points at a lid";
    return c;
  }
  double nw = hit.normal.dot(w);
  double bite = std::min(opt.wallBite, enc.wallThickness());
  for (int attempt = 0; attempt < 4; ++attempt, bite *= 0.5) {
    double target = hit.inner + (attempt == 3 ? 0.0 : bite);
    double t = (target - hit.normal.dot(from)) / nw; // distance along w from `from` to the target
    FrameBox b = box;
    double reach = a.dot(from) + sgn * t;
    // The far end: the wall reach (d reach / d from = a - n / (n . a)), or the box's own end.
    double& end = sgn > 0 ? b.hi[axis] : b.lo[axis];
    const bool reached = sgn > 0 ? reach >= end : reach <= end;
    c.kink = std::abs(reach - end) < 1e-9;
    c.reachAxis = reached ? axis : -1;
    c.reachHi = sgn > 0;
    c.reachGrad = a - hit.normal / hit.normal.dot(a);
    c.attempt = attempt;
    if (reached) end = reach;
    std::array<Vec3, 8> pts;
    corners(f, b, pts);
    if (!insideHull(enc, pts)) continue;
    MountPiece piece;
    piece.wallFace = hit.face;
    piece.wallKeepout = hit.keepout;
    if (f.axisAligned) {
      Aabb world;
      for (const auto& p : pts) world.extend(p);
      if (!nearKeepout(enc, world)) {
        c.valid = true;
        c.length = (b.hi - b.lo).maxCoeff();
        c.box = world;
        c.lazyBox = true;
        c.piece = std::move(piece);
        return c;
      }
      piece.solid = Polytope::fromAabb(world);
    } else {
      auto poly = Polytope::fromPoints(std::vector<Vec3>(pts.begin(), pts.end()));
      if (!poly) {
        c.problem = "degenerate piece";
        return c;
      }
      piece.solid = std::move(poly).value();
    }
    if (entersKeepout(enc, piece.solid)) continue; // a slanted bite or a pillar beside a keep-out corner
    c.valid = true;
    c.length = (b.hi - b.lo).maxCoeff();
    c.piece = std::move(piece);
    return c;
  }
  c.problem = "cannot reach the wall without leaving the enclosure or entering a keep-out";
  return c;
}

bool hitsOwnBoxes(const Aabb& piece, const std::vector<Aabb>& own) {
  // Pieces are boxes in the screw frame; for axis-aligned frames this is exact, otherwise the
  // piece's bounds are a conservative stand-in (the checker has the final word).
  for (const auto& b : own)
    if (aabbOverlap(piece, b) > 1e-7) return true;
  return false;
}

Candidate screwCandidate(const Enclosure& enc, const Vec3& tip, const Vec3& u, double radius,
                         const std::vector<Aabb>& own, const std::vector<Aabb>& corridors, int direction,
                         const MountOptions& opt) {
  Candidate none;
  Frame f = screwFrame(u);
  const double h = radius + opt.bossClearance;
  const double sT = u.dot(tip), a1 = f.e1.dot(tip), a2 = f.e2.dot(tip);
  // The pillar starts where the screw leaves its own part (the part rests on it).
  // Whether box b crosses the pillar's footprint across the screw; then its interval along u.
  auto alongPillar = [&](const Aabb& b, double& lu, double& hu) {
    double l1, h1, l2, h2;
    project(b, f.e1, l1, h1);
    project(b, f.e2, l2, h2);
    if (h1 <= a1 - h + 1e-9 || l1 >= a1 + h - 1e-9 || h2 <= a2 - h + 1e-9 || l2 >= a2 + h - 1e-9)
      return false;
    project(b, u, lu, hu);
    return true;
  };
  double s0 = -kInf;
  for (const auto& b : own) {
    double lu, hu;
    if (alongPillar(b, lu, hu) && lu < sT) s0 = std::max(s0, hu);
  }
  if (s0 == -kInf) s0 = sT - h; // the screw holds nothing of its own part along its axis
  if (s0 >= sT - 1e-9) {
    none.problem = "its tip ends inside the part";
    return none;
  }
  // A port's corridor between the part and the tip (a socket's cable room reaching under the board):
  // the pillar starts beyond it, so the part rests on its other pillars there and the cable still
  // fits. A corridor over the tip itself leaves this screw nothing to bite in.
  for (const auto& c : corridors) {
    double lu, hu;
    if (!alongPillar(c, lu, hu) || hu <= s0 || lu >= sT) continue;
    if (hu >= sT - 0.2) {
      none.problem = "its own port's access corridor runs over the screw tip";
      return none;
    }
    s0 = std::max(s0, hu + 0.01);
  }
  // A coaxial boss only has to pass the tip; a sideways arm wraps the tip by the boss half-width.
  FrameBox box{Vec3(s0, a1 - h, a2 - h), Vec3(direction == 0 ? sT + 1e-3 : sT + h, a1 + h, a2 + h)};
  Candidate c;
  if (direction == 0) {
    c = extendToWall(enc, f, box, 0, 1.0, tip, opt);
  } else {
    int axis = direction <= 2 ? 1 : 2;
    double sgn = (direction == 1 || direction == 3) ? 1.0 : -1.0;
    c = extendToWall(enc, f, box, axis, sgn, tip, opt);
  }
  if (c.valid && hitsOwnBoxes(c.bounds(), own)) {
    c.valid = false;
    c.problem = "would run into its own part";
  }
  if (c.valid && blocksOwnCorridor(c.bounds(), corridors)) {
    c.valid = false;
    c.problem = "would block its own port's access";
  }
  c.piece.direction = direction;
  return c;
}

// Cuts an axis-aligned cradle away from the corridors it enters, across its axis only (it must still
// span part to wall), each time on the side that keeps the most of it. False when less than a quarter
// of its footprint is left: too little to rest a part on.
bool cutAwayCorridors(Aabb& cradle, int axis, const std::vector<Aabb>& corridors) {
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  const double area0 = (cradle.hi[a1] - cradle.lo[a1]) * (cradle.hi[a2] - cradle.lo[a2]);
  for (const auto& c : corridors) {
    if (aabbOverlap(cradle, c) <= 1e-7) continue;
    Aabb best;
    double bestArea = 0.0;
    for (int a : {a1, a2})
      for (int side = 0; side < 2; ++side) {
        Aabb cut = cradle;
        if (side == 0)
          cut.lo[a] = c.hi[a];
        else
          cut.hi[a] = c.lo[a];
        const double area = std::max(0.0, cut.hi[a1] - cut.lo[a1]) * std::max(0.0, cut.hi[a2] - cut.lo[a2]);
        if (area > bestArea) {
          bestArea = area;
          best = cut;
        }
      }
    if (bestArea < 0.25 * area0) return false;
    cradle = best;
  }
  return !blocksOwnCorridor(cradle, corridors);
}

// A part with "mount" but no screws rests on a cradle: a block under one face reaching a wall.
Candidate cradleCandidate(const Enclosure& enc, const std::vector<Aabb>& own, const Aabb& bounds,
                          const std::vector<Aabb>& corridors, int direction, const MountOptions& opt) {
  int axis = direction / 2;
  double sgn = direction % 2 ? -1.0 : 1.0;
  Frame f = screwFrame(Vec3::Unit(axis) * sgn);
  // Frame coordinates of the part's bounds.
  double lu, hu, l1, h1, l2, h2;
  project(bounds, f.u, lu, hu);
  project(bounds, f.e1, l1, h1);
  project(bounds, f.e2, l2, h2);
  double s1 = 0.5 * (h1 - l1) * opt.cradleFraction, s2 = 0.5 * (h2 - l2) * opt.cradleFraction;
  double c1 = 0.5 * (l1 + h1), c2 = 0.5 * (l2 + h2);
  FrameBox box{Vec3(hu, c1 - s1, c2 - s2), Vec3(hu + 1e-3, c1 + s1, c2 + s2)};
  Vec3 from = hu * f.u + c1 * f.e1 + c2 * f.e2;
  Candidate c = extendToWall(enc, f, box, 0, 1.0, from, opt);
  if (c.valid && hitsOwnBoxes(c.bounds(), own)) {
    c.valid = false;
    c.problem = "would run into its own part";
  }
  if (c.valid && blocksOwnCorridor(c.bounds(), corridors)) {
    Aabb cut = c.bounds();
    if (cutAwayCorridors(cut, axis, corridors)) {
      c.box = cut;
      c.lazyBox = true;
    } else {
      c.valid = false;
      c.problem = "would block its own port's access";
    }
  }
  c.piece.direction = direction;
  return c;
}

// A clip's two cheeks (Holding::Clip) beside the part, on opposite sides across one side axis of the
// cradle's frame, each from `grip` above the cradle's face down to the cradle's wall (so each
// reaches the wall itself). The first side axis whose two cheeks are both sound; empty if none.
std::vector<MountPiece> clipCheeks(const Enclosure& enc, const std::vector<Aabb>& own, const Aabb& bounds,
                                   const std::vector<Aabb>& corridors, int direction, const MountOptions& opt,
                                   std::vector<PieceMotion>* motion) {
  const int axis = direction / 2;
  const double sgn = direction % 2 ? -1.0 : 1.0;
  Frame f = screwFrame(Vec3::Unit(axis) * sgn);
  double lu, hu, l1, h1, l2, h2;
  project(bounds, f.u, lu, hu);
  project(bounds, f.e1, l1, h1);
  project(bounds, f.e2, l2, h2);
  const double grip = std::min(opt.clipGrip, 0.5 * (hu - lu));
  const double t = opt.clipThickness;
  for (int side = 1; side <= 2; ++side) {
    // Across e1 (side 1) or e2 (side 2); the cheeks span the cradle's fraction of the other axis.
    const double lo = side == 1 ? l1 : l2, hi = side == 1 ? h1 : h2;
    const double olo = side == 1 ? l2 : l1, ohi = side == 1 ? h2 : h1;
    const double oc = 0.5 * (olo + ohi), os = 0.5 * (ohi - olo) * opt.cradleFraction;
    std::vector<MountPiece> out;
    if (motion) motion->clear();
    for (double at : {hi, lo - t}) {
      FrameBox box;
      box.lo = Vec3(hu - grip, 0, 0);
      box.hi = Vec3(hu + 1e-3, 0, 0);
      box.lo[side] = at;
      box.hi[side] = at + t;
      box.lo[3 - side] = oc - os;
      box.hi[3 - side] = oc + os;
      const Vec3 from =
          hu * f.u + (side == 1 ? (at + 0.5 * t) * f.e1 + oc * f.e2 : oc * f.e1 + (at + 0.5 * t) * f.e2);
      Candidate c = extendToWall(enc, f, box, 0, 1.0, from, opt);
      // Like every piece: out of its own part and of its own access corridors.
      if (!c.valid || hitsOwnBoxes(c.bounds(), own) || blocksOwnCorridor(c.bounds(), corridors)) break;
      c.piece.direction = direction;
      if (motion) motion->push_back(c.motion());
      c.takeInto(out.emplace_back());
    }
    if (out.size() == 2) return out;
  }
  if (motion) motion->clear();
  return {};
}

} // namespace

ComponentMount buildMount(const Device& device, int component, const Vec3& position, int rotation,
                          const std::vector<uint8_t>& choices, const MountOptions& opt) {
  ComponentMount m;
  buildMount(device, component, position, rotation, choices, opt, m);
  return m;
}

namespace {

// A tie between the two shortest sound candidates: the choice (and so the piece) may switch.
bool lengthTie(double best, double second) {
  return std::abs(second - best) <= 1e-9 * (1.0 + std::abs(best));
}

void build(const Device& device, int component, const Vec3& position, int rotation,
           const std::vector<uint8_t>& choices, const MountOptions& opt, ComponentMount& m,
           std::vector<PieceMotion>* motion) {
  if (motion) motion->clear();
  size_t used = 0;
  m.problem.clear();
  struct Trim { // every return leaves exactly the pieces of this build
    ComponentMount& m;
    size_t& used;
    ~Trim() { m.pieces.resize(used); }
  } trim{m, used};
  const Component& comp = device.components[size_t(component)];
  if (!comp.mount) return;
  const Enclosure& enc = device.enclosure;
  const AxisRotation& R = axisRotation(rotation);
  std::vector<Aabb> own;
  own.reserve(comp.boxes.size());
  Aabb bounds;
  for (const auto& b : comp.boxes) {
    own.push_back(R.apply(b.box).translated(position));
    if (b.role == BoxRole::Body) bounds.extend(own.back());
  }
  const std::vector<Aabb> corridors = ownCorridors(enc, comp, R, position);

  if (comp.fasteners.empty()) {
    Candidate best;
    double second = kInf;
    for (int d = 0; d < 6; ++d) {
      Candidate c = cradleCandidate(enc, own, bounds, corridors, d, opt);
      if (c.valid && c.length < best.length) {
        second = best.length;
        best = std::move(c);
      } else if (c.valid) {
        second = std::min(second, c.length);
      }
    }
    if (best.valid) {
      best.piece.fastener = -1;
      const int d = best.piece.direction;
      if (lengthTie(best.length, second)) best.kink = true;
      if (motion) motion->push_back(best.motion());
      best.takeInto(nextPiece(m, used));
      if (comp.effectiveHolding() == Holding::Clip) {
        // No room for the cheeks leaves the cradle alone: still a sound mount (spec rule 4), and
        // immobilization then reports the part loose, so that the maker-ready test names it.
        std::vector<PieceMotion> cheekMotion; // filled only for the gradient: placements allocate none
        for (auto& p : clipCheeks(enc, own, bounds, corridors, d, opt, motion ? &cheekMotion : nullptr))
          nextPiece(m, used) = std::move(p);
        if (motion) motion->insert(motion->end(), cheekMotion.begin(), cheekMotion.end());
      }
    } else {
      m.problem = "no solid wall can carry a cradle for it";
    }
    return;
  }

  for (size_t k = 0; k < comp.fasteners.size(); ++k) {
    const Fastener& fs = comp.fasteners[k];
    Vec3 tip = R.apply(fs.tip()) + position;
    Vec3 u = R.apply(fs.dir);
    int wanted = k < choices.size() && choices[k] < kMountDirections ? choices[k] : -1;
    Candidate best;
    double second = kInf;
    std::string why;
    for (int d = 0; d < kMountDirections; ++d) {
      if (wanted >= 0 && d != wanted) continue;
      Candidate c = screwCandidate(enc, tip, u, fs.radius, own, corridors, d, opt);
      // A coaxial boss is preferred on near ties: the screw then bites along the pillar's axis.
      double len = c.length * (d == 0 ? 0.9 : 1.0);
      if (c.valid && len < best.length) {
        second = best.length;
        best = std::move(c);
        best.length = len;
      } else if (c.valid) {
        second = std::min(second, len);
      } else if (!c.valid && why.empty()) {
        why = c.problem;
      }
    }
    if (!best.valid && wanted >= 0) { // the asked-for direction is not sound: fall back to auto
      for (int d = 0; d < kMountDirections; ++d) {
        Candidate c = screwCandidate(enc, tip, u, fs.radius, own, corridors, d, opt);
        double len = c.length * (d == 0 ? 0.9 : 1.0);
        if (c.valid && len < best.length) {
          second = best.length;
          best = std::move(c);
          best.length = len;
        } else if (c.valid) {
          second = std::min(second, len);
        }
      }
    }
    if (!best.valid) {
      if (m.problem.empty())
        m.problem = "screw " + std::to_string(k + 1) + ": no solid wall reachable (" +
                    (why.empty() ? "blocked" : why) + ")";
      continue;
    }
    best.piece.fastener = int(k);
    if (lengthTie(best.length, second)) best.kink = true;
    if (motion) motion->push_back(best.motion());
    best.takeInto(nextPiece(m, used));
  }
}

} // namespace

void buildMount(const Device& device, int component, const Vec3& position, int rotation,
                const std::vector<uint8_t>& choices, const MountOptions& opt, ComponentMount& m) {
  build(device, component, position, rotation, choices, opt, m, nullptr);
}

void buildMountWithMotion(const Device& device, int component, const Vec3& position, int rotation,
                          const std::vector<uint8_t>& choices, const MountOptions& opt, ComponentMount& out,
                          std::vector<PieceMotion>& motion) {
  build(device, component, position, rotation, choices, opt, out, &motion);
  MW_ASSERT(motion.size() == out.pieces.size(), "one motion per mount piece");
}

namespace {

bool sameVertices(const Polytope& a, const Polytope& b, double tol) {
  if (a.vertices.size() != b.vertices.size()) return false;
  for (const Vec3& v : a.vertices) {
    bool found = false;
    for (const Vec3& w : b.vertices) found = found || (v - w).norm() <= tol;
    if (!found) return false;
  }
  return true;
}

} // namespace

std::vector<uint8_t> recoverMountChoices(const Device& device, int component, const Vec3& position,
                                         int rotation, const ComponentMount& saved, const MountOptions& opt) {
  const Component& comp = device.components[size_t(component)];
  std::vector<uint8_t> choices(comp.fasteners.size(), kMountAuto);
  if (saved.pieces.empty() || comp.fasteners.empty()) return {};
  auto matchesSaved = [&](const MountPiece& p) {
    for (const MountPiece& s : saved.pieces)
      if (sameVertices(p.solid, s.solid, 1e-6)) return true;
    return false;
  };
  const ComponentMount automatic = buildMount(device, component, position, rotation, {}, opt);
  bool anyChoice = false;
  for (size_t k = 0; k < comp.fasteners.size(); ++k) {
    auto autoPiece = std::find_if(automatic.pieces.begin(), automatic.pieces.end(),
                                  [&](const MountPiece& p) { return p.fastener == int(k); });
    if (autoPiece != automatic.pieces.end() && matchesSaved(*autoPiece)) continue; // auto rebuilds it
    for (uint8_t d = 0; d < kMountDirections; ++d) {
      std::vector<uint8_t> one(comp.fasteners.size(), kMountAuto);
      one[k] = d;
      const ComponentMount m = buildMount(device, component, position, rotation, one, opt);
      auto piece = std::find_if(m.pieces.begin(), m.pieces.end(),
                                [&](const MountPiece& p) { return p.fastener == int(k); });
      if (piece != m.pieces.end() && piece->direction == d && matchesSaved(*piece)) {
        choices[k] = d;
        anyChoice = true;
        break;
      }
    }
  }
  if (!anyChoice) return {};
  return choices;
}

} // namespace mw
