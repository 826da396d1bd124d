#include "core/check/checker.h"

#include "core/base/format.h"

#include "core/check/blocking_rule.h"
#include "core/geometry/signed_distance.h"
#include "core/model/placed_geometry.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

namespace mw {

const char* issueKindName(IssueKind k) {
  switch (k) {
  case IssueKind::Identity:
    return "identity";
  case IssueKind::Rotation:
    return "rotation";
  case IssueKind::Lock:
    return "lock";
  case IssueKind::Path:
    return "path";
  case IssueKind::Slide:
    return "slide";
  case IssueKind::Outside:
    return "outside";
  case IssueKind::Layout:
    return "layout";
  case IssueKind::Mount:
    return "mount";
  case IssueKind::Insertion:
    return "assembly";
  case IssueKind::Fastener:
    return "fastener";
  case IssueKind::Access:
    return "access";
  }
  return "?";
}

std::vector<int> CheckReport::componentsInConflict() const {
  std::set<int> s;
  for (const auto& i : issues) {
    if (i.component >= 0) s.insert(i.component);
    if (i.other >= 0) s.insert(i.other);
  }
  return std::vector<int>(s.begin(), s.end());
}

namespace {

bool mentions(const std::string& name, std::initializer_list<const char*> words) {
  std::string s = name;
  for (auto& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  for (const char* w : words)
    if (s.find(w) != std::string::npos) return true;
  return false;
}

// What goes along an access corridor, in a maker's words: a cable into a socket, a finger to a
// switch, a line of sight for a sensor, an LED or a display.
std::string accessPathNoun(const ComponentBox& b) {
  if (mentions(b.name, {"usb", "socket", "jack", "plug", "connector", "header", "port", "barrel", "sd card"}))
    return "cable path";
  if (mentions(b.name, {"switch", "button", "knob", "key", "toggle", "slide", "lever"})) return "finger path";
  if (mentions(b.name, {"sensor", "led", "display", "screen", "lens", "camera", "eye", "window", "transducer",
                        "speaker", "microphone", "light"}))
    return "line of sight";
  return "access path";
}

// A named shape of the final layout.
struct Named {
  Shape shape;
  Aabb bounds;
  int owner;
  std::string name;   // "battery box 0"
  bool isBox = false; // component box (for the fastener-own-part exemption)
};

class Checker {
public:
  Checker(const Device& d, const Design& g, const CheckOptions& o) : dev_(d), des_(g), tol_(o.tolerance) {}

  CheckReport run() {
    report_.fillRatio = dev_.fillRatio();
    if (!identity()) return std::move(report_);
    bool geometryOk = poses();
    if (!geometryOk) return std::move(report_);
    build();
    world_.emplace(dev_, placed_);
    inside();
    layout();
    mounts();
    assembly();
    access();
    return std::move(report_);
  }

private:
  const Device& dev_;
  const Design& des_;
  double tol_;
  CheckReport report_;
  std::vector<PlacedComponent> placed_; // by component
  std::vector<int> order_;
  std::optional<ObstacleSet> world_; // the final layout as the blocking rule's obstacles

  const std::string& id(int c) const { return dev_.components[size_t(c)].id; }

  void add(IssueKind k, int c, int other, double amount, std::string msg, std::string reason) {
    report_.issues.push_back({k, c, other, amount, std::move(msg), std::move(reason)});
  }
  // Where the issue just added collides (Insertion: segment and box; Fastener: the screw).
  void locate(int segment, int box, int fastener, bool otherMount) {
    Infeasibility& i = report_.issues.back();
    i.segment = segment;
    i.box = box;
    i.fastener = fastener;
    i.otherMount = otherMount;
  }

  bool identity() {
    std::vector<int> count(dev_.components.size(), 0);
    for (const auto& p : des_.placements) count[size_t(p.component)]++;
    bool ok = true;
    std::string missing;
    for (size_t c = 0; c < count.size(); ++c) {
      if (count[c] == 0) {
        missing += (missing.empty() ? "" : ", ") + id(int(c));
        add(IssueKind::Identity, int(c), -1, 0, "identity: " + id(int(c)) + " is not placed", "not placed");
        ok = false;
      } else if (count[c] > 1) {
        add(IssueKind::Identity, int(c), -1, 0,
            "identity: " + id(int(c)) + " is placed " + std::to_string(count[c]) + " times",
            "placed more than once");
        ok = false;
      }
    }
    return ok;
  }

  bool poses() {
    bool geometryOk = true;
    for (const auto& p : des_.placements) {
      const int c = p.component;
      const Component& comp = dev_.components[size_t(c)];
      const Mat3& R = p.rotationMatrix;
      bool proper =
          (R * R.transpose() - Mat3::Identity()).cwiseAbs().maxCoeff() <= 1e-6 && R.determinant() > 0;
      if (!proper) {
        add(IssueKind::Rotation, c, -1, 0, "rotation: " + id(c) + "'s rotation is not a proper rotation",
            "not a proper rotation");
        geometryOk = false;
      } else if (p.rotation < 0 || !isAllowed(comp.rotations, p.rotation)) {
        add(IssueKind::Rotation, c, -1, 0,
            "rotation: " + id(c) + "'s rotation is not in its allowed set '" +
                rotationSetName(comp.rotations) + "'",
            "rotation not allowed");
        if (p.rotation < 0) geometryOk = false;
      }
      const char* axes[3] = {"x", "y", "z"};
      for (int a = 0; a < 3; ++a)
        if (comp.lock.locksPosition(a) && std::abs(p.position[a] - comp.lock.value(a)) > 1e-4) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "lock: %s's locked %s=%g moved to %.4f", id(c).c_str(), axes[a],
                        comp.lock.value(a), p.position[a]);
          add(IssueKind::Lock, c, -1, std::abs(p.position[a] - comp.lock.value(a)), buf,
              std::string("locked ") + axes[a] + " moved");
        }
      if (comp.lock.rotation && (axisRotation(*comp.lock.rotation).matrix() - R).cwiseAbs().maxCoeff() > 1e-6)
        add(IssueKind::Lock, c, -1, 0, "lock: " + id(c) + "'s locked rotation changed",
            "locked rotation changed");
      if ((p.path.back() - p.position).norm() > 1e-4)
        add(IssueKind::Path, c, -1, (p.path.back() - p.position).norm(),
            "path: " + id(c) + "'s path does not end at its position", "path does not end at the position");
      if (comp.slide && p.rotation >= 0) {
        Vec3 want = axisRotation(p.rotation).apply(comp.slide->dir) * comp.slide->length;
        if (p.path.size() < 3 ||
            ((p.path[p.path.size() - 1] - p.path[p.path.size() - 2]) - want).norm() > 1e-3)
          add(IssueKind::Slide, c, -1, 0, "slide: " + id(c) + "'s last path segment is not its slide",
              "the last segment is not its slide");
      }
    }
    return geometryOk;
  }

  void build() {
    placed_.resize(dev_.components.size());
    for (const auto& p : des_.placements) {
      order_.push_back(p.component);
      ComponentMount m =
          size_t(p.component) < des_.mounts.size() ? des_.mounts[size_t(p.component)] : ComponentMount();
      // The checker judges the pieces as given; placement does not rebuild them.
      placeComponent(dev_, p.component, p.position, p.rotation, p.path, std::move(m),
                     placed_[size_t(p.component)]);
    }
  }

  void inside() {
    const Enclosure& enc = dev_.enclosure;
    const auto& faces = enc.faces();
    for (int c : order_) {
      const PlacedComponent& P = placed_[size_t(c)];
      for (size_t i = 0; i < P.boxes.size(); ++i) {
        if (P.isPort[i]) continue;
        Vec3 ctr = P.boxes[i].center(), h = 0.5 * P.boxes[i].size();
        double worst = -kInf;
        for (size_t f = 0; f < faces.size(); ++f) {
          const Vec3& n = faces[f].normal;
          worst = std::max(worst, n.dot(ctr) + std::abs(n.x()) * h.x() + std::abs(n.y()) * h.y() +
                                      std::abs(n.z()) * h.z() - enc.innerOffset(f));
        }
        if (worst > tol_)
          add(IssueKind::Outside, c, -1, worst,
              "outside: " + id(c) + " box " + std::to_string(i) + " leaves the inner volume by " +
                  formatMm(worst),
              "sticks out of the enclosure's inner volume");
      }
      for (size_t k = 0; k < P.fasteners.size(); ++k) {
        const auto& f = P.fasteners[k];
        double worst = -kInf;
        for (size_t g = 0; g < faces.size(); ++g)
          worst = std::max(worst, std::max(faces[g].normal.dot(f.head), faces[g].normal.dot(f.tip)) +
                                      f.radius - enc.innerOffset(g));
        if (worst > tol_)
          add(IssueKind::Outside, c, -1, worst,
              "outside: " + id(c) + " fastener " + std::to_string(k) + " leaves the inner volume by " +
                  formatMm(worst),
              "screw " + std::to_string(k + 1) + " sticks out of the inner volume");
      }
      for (size_t k = 0; k < P.mount.pieces.size(); ++k) {
        double worst = -kInf;
        for (const auto& v : P.mount.pieces[k].solid.vertices)
          for (const auto& f : faces) worst = std::max(worst, f.normal.dot(v) - f.offset);
        if (worst > tol_)
          add(IssueKind::Outside, c, -1, worst,
              "outside: mount of " + id(c) + " sticks out of the enclosure by " + formatMm(worst),
              "its mount sticks out of the enclosure");
      }
      keepouts(c, P);
    }
  }

  // Rule 2 with keep-outs: body boxes and screws stay out of every keep-out wall K+, mount pieces out
  // of every keep-out K (they may run into K+, a wall).
  void keepouts(int c, const PlacedComponent& P) {
    const auto& ks = dev_.enclosure.keepouts();
    for (size_t q = 0; q < ks.size(); ++q) {
      const Shape wall = Shape::makePolytope(ks[q].wall), solid = Shape::makePolytope(ks[q].solid);
      const std::string k = "keep-out " + std::to_string(q);
      for (size_t i = 0; i < P.boxes.size(); ++i) {
        if (P.isPort[i]) continue;
        double o = overlap(P.boxShape(i), P.boxes[i], wall, ks[q].wall.bounds);
        if (o > 0)
          add(IssueKind::Outside, c, -1, o,
              "keep-out: " + id(c) + " (box " + std::to_string(i) + ") enters " + k + "'s wall by " +
                  formatMm(o),
              "enters the keep-out wall");
      }
      for (size_t f = 0; f < P.fasteners.size(); ++f) {
        const Shape& s = P.fasteners[f].capsule;
        double o = overlap(s, s.bounds(), wall, ks[q].wall.bounds);
        if (o > 0)
          add(IssueKind::Outside, c, -1, o,
              "keep-out: " + id(c) + " (fastener " + std::to_string(f) + ") enters " + k + "'s wall by " +
                  formatMm(o),
              "screw " + std::to_string(f + 1) + " enters the keep-out wall");
      }
      for (size_t m = 0; m < P.mount.pieces.size(); ++m) {
        double o = overlap(P.mountShape(m), P.mount.pieces[m].solid.bounds, solid, ks[q].solid.bounds);
        if (o > 0)
          add(IssueKind::Outside, c, -1, o,
              "keep-out: mount of " + id(c) + " sticks into " + k + " by " + formatMm(o),
              "its mount sticks into " + k);
      }
    }
  }

  double overlap(const Shape& a, const Aabb& ab, const Shape& b, const Aabb& bb) const {
    if (ab.gap(bb) >= -tol_) return 0.0;
    if (!overlapsBeyond(a, b, tol_)) return 0.0;
    return -signedDistance(a, b);
  }

  void layout() {
    const size_t n = order_.size();
    auto boxName = [&](int c, size_t k) { return id(c) + " box " + std::to_string(k); };
    auto fName = [&](int c, size_t k) { return id(c) + " fastener " + std::to_string(k); };
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) {
        const auto &A = placed_[size_t(order_[i])], &B = placed_[size_t(order_[j])];
        if (A.boxBounds.gap(B.boxBounds) >= -tol_) continue;
        for (size_t a = 0; a < A.boxes.size(); ++a)
          for (size_t b = 0; b < B.boxes.size(); ++b) {
            double o = overlap(A.boxShape(a), A.boxes[a], B.boxShape(b), B.boxes[b]);
            if (o > 0)
              add(IssueKind::Layout, order_[i], order_[j], o,
                  "layout: " + boxName(order_[i], a) + " overlaps " + boxName(order_[j], b) + " by " +
                      formatMm(o),
                  "overlaps " + id(order_[j]));
          }
      }
    for (int a : order_) {
      const auto& A = placed_[size_t(a)];
      for (size_t k = 0; k < A.fasteners.size(); ++k)
        for (int b : order_) {
          if (b == a) continue;
          const auto& B = placed_[size_t(b)];
          Aabb fb = A.fasteners[k].capsule.bounds();
          if (fb.gap(B.boxBounds) >= -tol_) continue;
          for (size_t q = 0; q < B.boxes.size(); ++q) {
            double o = overlap(A.fasteners[k].capsule, fb, B.boxShape(q), B.boxes[q]);
            if (o > 0)
              add(IssueKind::Layout, a, b, o,
                  "layout: " + fName(a, k) + " overlaps " + boxName(b, q) + " by " + formatMm(o),
                  "screw " + std::to_string(k + 1) + " hits " + id(b));
          }
        }
    }
    std::vector<std::pair<int, size_t>> allf;
    for (int a : order_)
      for (size_t k = 0; k < placed_[size_t(a)].fasteners.size(); ++k) allf.emplace_back(a, k);
    for (size_t i = 0; i < allf.size(); ++i)
      for (size_t j = i + 1; j < allf.size(); ++j) {
        const auto& fa = placed_[size_t(allf[i].first)].fasteners[allf[i].second].capsule;
        const auto& fb = placed_[size_t(allf[j].first)].fasteners[allf[j].second].capsule;
        double o = overlap(fa, fa.bounds(), fb, fb.bounds());
        if (o > 0)
          add(IssueKind::Layout, allf[i].first, allf[j].first, o,
              "layout: " + fName(allf[i].first, allf[i].second) + " overlaps " +
                  fName(allf[j].first, allf[j].second) + " by " + formatMm(o),
              "screw " + std::to_string(allf[i].second + 1) + " hits a screw of " + id(allf[j].first));
      }
    for (int o : order_) {
      const auto& M = placed_[size_t(o)];
      for (size_t k = 0; k < M.mount.pieces.size(); ++k) {
        Shape ms = M.mountShape(k);
        const Aabb& mb = M.mount.pieces[k].solid.bounds;
        for (int b : order_) {
          const auto& B = placed_[size_t(b)];
          for (size_t q = 0; q < B.boxes.size(); ++q) {
            double d = overlap(ms, mb, B.boxShape(q), B.boxes[q]);
            if (d > 0)
              add(IssueKind::Layout, o, b, d,
                  "layout: mount of " + id(o) + " overlaps " + boxName(b, q) + " by " + formatMm(d),
                  b == o ? "its mount runs into the part itself" : "its mount runs into " + id(b));
          }
          if (b == o) continue;
          for (size_t q = 0; q < B.fasteners.size(); ++q) {
            const Shape& fs = B.fasteners[q].capsule;
            double d = overlap(ms, mb, fs, fs.bounds());
            if (d > 0)
              add(IssueKind::Layout, o, b, d,
                  "layout: mount of " + id(o) + " overlaps " + fName(b, q) + " by " + formatMm(d),
                  "its mount is in the way of a screw of " + id(b));
          }
        }
      }
    }
  }

  void mounts() {
    const auto& walls = dev_.enclosure.walls();
    for (int c : order_) {
      const Component& comp = dev_.components[size_t(c)];
      const PlacedComponent& P = placed_[size_t(c)];
      const auto& pieces = P.mount.pieces;
      if (comp.mount && pieces.empty()) {
        add(IssueKind::Mount, c, -1, 0, "mount: " + id(c) + " needs a mount and has none", "has no mount");
        continue;
      }
      if (pieces.empty()) continue;
      for (size_t k = 0; k < P.fasteners.size(); ++k) {
        bool in = false;
        for (size_t q = 0; q < pieces.size() && !in; ++q)
          in = signedDistance(P.fasteners[k].tip, P.mountShape(q)) <= tol_;
        if (!in)
          add(IssueKind::Mount, c, -1, 0,
              "mount: the tip of " + id(c) + " fastener " + std::to_string(k) + " is not inside its mount",
              "screw " + std::to_string(k + 1) + " does not reach its mount");
      }
      std::vector<uint8_t> reach(pieces.size(), 0);
      for (size_t q = 0; q < pieces.size(); ++q)
        for (const auto& w : walls)
          if (!reach[q] && pieces[q].solid.bounds.gap(w.solid.bounds) <= tol_ &&
              signedDistance(P.mountShape(q), Shape::makePolytope(w.solid)) <= tol_)
            reach[q] = 1;
      for (bool changed = true; changed;) {
        changed = false;
        for (size_t q = 0; q < pieces.size(); ++q) {
          if (reach[q]) continue;
          for (size_t r = 0; r < pieces.size(); ++r)
            if (r != q && reach[r] && signedDistance(P.mountShape(q), P.mountShape(r)) <= tol_) {
              reach[q] = 1;
              changed = true;
              break;
            }
        }
      }
      size_t loose = size_t(std::count(reach.begin(), reach.end(), 0));
      if (loose)
        add(IssueKind::Mount, c, -1, 0,
            "mount: " + std::to_string(loose) + " mount piece(s) of " + id(c) +
                " not attached to a solid wall",
            "its mount does not reach a solid wall");
    }
  }

  // Spec rule 5 through the one blocking rule (blocking_rule.h): each box swept along each path
  // segment, then each screw's insertion, against the walls, the mounts and the parts already in.
  void assembly() {
    const ObstacleSet& world = *world_;
    Shape hull = Shape::makePolytope(dev_.enclosure.hullPolytope());
    std::vector<int> rank(dev_.components.size(), -1);
    for (size_t i = 0; i < order_.size(); ++i) rank[size_t(order_[i])] = int(i);
    for (int c : order_) {
      const PlacedComponent& P = placed_[size_t(c)];
      for (size_t k = 0; k < P.boxes.size(); ++k) {
        Aabb start = P.boxes[k].translated(P.path.front() - P.position);
        if (signedDistance(Shape::makeBox(start), hull) < -tol_) {
          add(IssueKind::Path, c, -1, 0,
              "path: " + id(c) + "'s path does not start outside the enclosure (box " + std::to_string(k) +
                  ")",
              "its path does not start outside the enclosure");
          break;
        }
      }
      // Parts already in: the earlier ones, and for a screw its own part (the rule exempts its boxes).
      auto earlier = [&](int b) { return rank[size_t(b)] < rank[size_t(c)]; };
      auto inserted = [&](int b) { return b == c || earlier(b); };
      const size_t ns = P.segmentCount();
      for (size_t g = 0; g < ns; ++g)
        for (size_t k = 0; k < P.boxes.size(); ++k) {
          const Shape& sw = P.sweep(g, k);
          const std::string name =
              id(c) + " box " + std::to_string(k) + " (segment " + std::to_string(g + 1) + ")";
          bool wallSeen = false; // one wall message per sweep
          world.blockers(Mover::box(c, int(k), P.isPort[k] && g + 1 == ns), sw, sw.bounds(), tol_, earlier,
                         [&](const Obstacle& o) {
                           if (o.kind == Obstacle::Kind::Wall && wallSeen) return true;
                           wallSeen |= o.kind == Obstacle::Kind::Wall;
                           const double d = -signedDistance(sw, o.shape);
                           if (o.kind == Obstacle::Kind::Wall) {
                             const std::string w = wallName(dev_.enclosure, o.index);
                             add(IssueKind::Insertion, c, -1, d,
                                 "assembly: " + name + " hits " + w + " by " + formatMm(d),
                                 "blocked during insertion by " + w);
                           } else if (o.kind == Obstacle::Kind::Mount) {
                             add(IssueKind::Insertion, c, o.owner, d,
                                 "assembly: " + name + " hits mount of " + id(o.owner) + " by " + formatMm(d),
                                 o.owner == c ? "blocked during insertion by its own mount"
                                              : "blocked during insertion by the mount of " + id(o.owner));
                           } else {
                             add(IssueKind::Insertion, c, o.owner, d,
                                 "assembly: " + name + " hits " + shapeName(o) + " by " + formatMm(d),
                                 "blocked during insertion by " + id(o.owner));
                           }
                           locate(int(g), int(k), -1, o.kind == Obstacle::Kind::Mount);
                           return true;
                         });
        }
      for (size_t k = 0; k < P.fasteners.size(); ++k) {
        const Shape& sw = P.fasteners[k].sweep;
        const std::string name = id(c) + " fastener " + std::to_string(k) + " (insertion)";
        const std::string screw = "screw " + std::to_string(k + 1);
        bool wallSeen = false;
        world.blockers(Mover::fastener(c, int(k)), sw, sw.bounds(), tol_, inserted, [&](const Obstacle& o) {
          if (o.kind == Obstacle::Kind::Wall && wallSeen) return true;
          wallSeen |= o.kind == Obstacle::Kind::Wall;
          const double d = -signedDistance(sw, o.shape);
          if (o.kind == Obstacle::Kind::Wall) {
            const std::string w = wallName(dev_.enclosure, o.index);
            add(IssueKind::Fastener, c, -1, d, "assembly: " + name + " hits " + w + " by " + formatMm(d),
                screw + " hits " + w);
          } else if (o.kind == Obstacle::Kind::Mount) {
            add(IssueKind::Fastener, c, o.owner, d,
                "assembly: " + name + " hits mount of " + id(o.owner) + " by " + formatMm(d),
                screw + " is blocked by the mount of " + id(o.owner));
          } else {
            add(IssueKind::Fastener, c, o.owner, d,
                "assembly: " + name + " hits " + shapeName(o) + " by " + formatMm(d),
                o.owner == c ? screw + " is blocked by another of its screws"
                             : screw + " is blocked by " + id(o.owner));
          }
          locate(-1, -1, int(k), o.kind == Obstacle::Kind::Mount);
          return true;
        });
      }
    }
  }

  // Spec rule 6: each port with access reaches the outside (a) along a corridor nothing blocks (b).
  void access() {
    const ObstacleSet& world = *world_;
    auto all = [](int) { return true; };
    for (int c : order_) {
      const Component& comp = dev_.components[size_t(c)];
      const PlacedComponent& P = placed_[size_t(c)];
      for (const auto& a : P.access) {
        const std::string port = comp.boxLabel(size_t(a.box));
        if (a.exit > a.reach + tol_) {
          char buf[256];
          std::snprintf(buf, sizeof buf, "%s is %.1f mm inside the wall (it may be %g)", port.c_str(), a.exit,
                        a.reach);
          add(IssueKind::Access, c, -1, a.exit - a.reach, "access: " + id(c) + ": " + buf, buf);
          locate(-1, a.box, -1, false);
        }
        // One message per blocking part (and per mount), with its deepest overlap.
        struct Block {
          int owner;
          bool mount;
          double depth;
        };
        std::vector<Block> blocks;
        const Aabb cb = a.corridor.bounds();
        world.blockers(Mover::corridor(c, a.box), a.corridor, cb, tol_, all, [&](const Obstacle& o) {
          const bool mount = o.kind == Obstacle::Kind::Mount;
          const double d = -signedDistance(a.corridor, o.shape);
          for (auto& b : blocks)
            if (b.owner == o.owner && b.mount == mount) {
              b.depth = std::max(b.depth, d);
              return true;
            }
          blocks.push_back({o.owner, mount, d});
          return true;
        });
        const std::string path =
            port + "'s " + accessPathNoun(dev_.components[size_t(c)].boxes[size_t(a.box)]);
        for (const auto& b : blocks) {
          const std::string by = !b.mount       ? id(b.owner)
                                 : b.owner == c ? "its own mount"
                                                : "the mount of " + id(b.owner);
          const std::string why = path + " is blocked by " + by;
          add(IssueKind::Access, c, b.owner, b.depth,
              "access: " + id(c) + ": " + why + " (by " + formatMm(b.depth) + ")", why);
          locate(-1, a.box, -1, b.mount);
        }
      }
    }
  }

  std::string shapeName(const Obstacle& o) const {
    return id(o.owner) + (o.kind == Obstacle::Kind::Box ? " box " : " fastener ") + std::to_string(o.index);
  }
};

} // namespace

CheckReport checkDesign(const Device& device, const Design& design, const CheckOptions& opt) {
  return Checker(device, design, opt).run();
}

} // namespace mw
