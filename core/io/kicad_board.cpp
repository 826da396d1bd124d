#include "core/io/kicad_board.h"

#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/sexpr.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>

namespace mw {

using sexpr::Node;
using Vec2 = Eigen::Vector2d;

namespace {

#define MW_TRY(expr)                                                                                         \
  do {                                                                                                       \
    Status s_ = (expr);                                                                                      \
    if (!s_) return s_;                                                                                      \
  } while (0)

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool contains(std::string_view haystack, std::string_view needle) {
  return lower(haystack).find(lower(needle)) != std::string::npos;
}

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && lower(s.substr(0, prefix.size())) == lower(prefix);
}

// The text of the value child i of a list, or "" when there is none.
std::string_view valueAt(const Node& list, size_t i) {
  const Node* n = list.at(i);
  return n && n->isValue() ? std::string_view(n->text) : std::string_view();
}

// (name x y) -> point; the message names the list.
Status readPoint(const Node& list, const char* name, Vec2& out) {
  const Node* p = list.find(name);
  if (!p)
    return Status::badInput(list.where() + ": (" + std::string(list.head()) + " ...) has no (" + name +
                            " x y)");
  MW_TRY(sexpr::readNumber(p->at(1), *p, (std::string(name) + " x").c_str(), out.x()));
  MW_TRY(sexpr::readNumber(p->at(2), *p, (std::string(name) + " y").c_str(), out.y()));
  return Status::ok();
}

// A footprint's placement: board = at + R(angle) * local, KiCad's convention (y down, positive
// angles turn counter-clockwise on screen). Bottom-side footprints are stored already mirrored.
struct Placement2 {
  Vec2 at = Vec2::Zero();
  double angleDeg = 0;
  Vec2 apply(const Vec2& p) const {
    const double a = angleDeg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
    return at + Vec2(p.x() * c + p.y() * s, -p.x() * s + p.y() * c);
  }
};

// Bounds of 2D geometry, and the segments that approximate it (for distances only).
struct Geometry {
  Vec2 lo = Vec2::Constant(kInf), hi = Vec2::Constant(-kInf);
  std::vector<std::pair<Vec2, Vec2>> segments;
  int items = 0;
  bool empty() const { return lo.x() > hi.x(); }
  void extend(const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void segment(const Vec2& a, const Vec2& b) {
    extend(a);
    extend(b);
    segments.emplace_back(a, b);
  }
};

// An arc of centre c, radius r, from angle a0 sweeping `sweep` radians (either sign): its exact
// bounds (the end points and every axis extreme the sweep passes), and a polyline for distances.
void addArc(Geometry& g, const Vec2& c, double r, double a0, double sweep) {
  const Vec2 p0 = c + r * Vec2(std::cos(a0), std::sin(a0));
  const Vec2 p1 = c + r * Vec2(std::cos(a0 + sweep), std::sin(a0 + sweep));
  g.extend(p0);
  g.extend(p1);
  const double lo = std::min(a0, a0 + sweep), hi = std::max(a0, a0 + sweep);
  for (int k = int(std::floor(lo / (kPi / 2))) - 1; k <= int(std::ceil(hi / (kPi / 2))) + 1; ++k) {
    const double t = k * kPi / 2;
    if (t >= lo && t <= hi) g.extend(c + r * Vec2(std::cos(t), std::sin(t)));
  }
  const int steps = std::clamp(int(std::ceil(std::abs(sweep) / (kPi / 36))), 1, 72);
  Vec2 prev = p0;
  for (int i = 1; i <= steps; ++i) {
    const double t = a0 + sweep * i / steps;
    const Vec2 q = c + r * Vec2(std::cos(t), std::sin(t));
    g.segments.emplace_back(prev, q);
    prev = q;
  }
}

// The arc through start, mid and end (KiCad 6+). Collinear points make a straight segment.
void addArc3(Geometry& g, const Vec2& s, const Vec2& m, const Vec2& e) {
  const double d = 2 * (s.x() * (m.y() - e.y()) + m.x() * (e.y() - s.y()) + e.x() * (s.y() - m.y()));
  const double scale = std::max({(m - s).norm(), (e - m).norm(), 1e-9});
  if (std::abs(d) < 1e-9 * scale * scale) {
    g.segment(s, m);
    g.segment(m, e);
    return;
  }
  const double ss = s.squaredNorm(), mm = m.squaredNorm(), ee = e.squaredNorm();
  const Vec2 c((ss * (m.y() - e.y()) + mm * (e.y() - s.y()) + ee * (s.y() - m.y())) / d,
               (ss * (e.x() - m.x()) + mm * (s.x() - e.x()) + ee * (m.x() - s.x())) / d);
  const double r = (s - c).norm();
  if (!(r < 1e7)) { // nearly collinear points: a straight line to within far below a micrometre
    g.segment(s, m);
    g.segment(m, e);
    return;
  }
  const double as = std::atan2(s.y() - c.y(), s.x() - c.x());
  auto ccw = [&](const Vec2& p) {
    double t = std::atan2(p.y() - c.y(), p.x() - c.x()) - as;
    while (t < 0) t += 2 * kPi;
    while (t >= 2 * kPi) t -= 2 * kPi;
    return t;
  };
  double sweep = ccw(e);
  if (sweep == 0) sweep = 2 * kPi; // start == end: a full circle
  if (ccw(m) > sweep) sweep -= 2 * kPi;
  addArc(g, c, r, as, sweep);
}

void addCircle(Geometry& g, const Vec2& c, double r) { addArc(g, c, r, 0, 2 * kPi); }

void addBezier(Geometry& g, const Vec2& p0, const Vec2& p1, const Vec2& p2, const Vec2& p3) {
  Vec2 prev = p0;
  g.extend(p0);
  for (int i = 1; i <= 64; ++i) {
    const double t = i / 64.0, u = 1 - t;
    const Vec2 q = u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3;
    g.segment(prev, q);
    prev = q;
  }
}

// The layer of a drawing item: (layer "Edge.Cuts") or, in KiCad 5, (layer Edge.Cuts).
std::string_view layerOf(const Node& item) {
  const Node* l = item.find("layer");
  return l ? valueAt(*l, 1) : std::string_view();
}

// One drawing item (gr_* or fp_*; `prefix` is "gr_" or "fp_") into `g`, placed by `T`.
// Returns false in `known` for items that are not shapes (text, dimensions).
Status addShape(const Node& item, std::string_view kind, const Placement2& T, Geometry& g, bool& known) {
  known = true;
  if (kind == "line") {
    Vec2 a, b;
    MW_TRY(readPoint(item, "start", a));
    MW_TRY(readPoint(item, "end", b));
    g.segment(T.apply(a), T.apply(b));
  } else if (kind == "rect") {
    Vec2 a, b;
    MW_TRY(readPoint(item, "start", a));
    MW_TRY(readPoint(item, "end", b));
    const Vec2 c[4] = {T.apply(a), T.apply(Vec2(b.x(), a.y())), T.apply(b), T.apply(Vec2(a.x(), b.y()))};
    for (int i = 0; i < 4; ++i) g.segment(c[i], c[(i + 1) % 4]);
  } else if (kind == "circle") {
    Vec2 c, e;
    MW_TRY(readPoint(item, "center", c));
    MW_TRY(readPoint(item, "end", e));
    addCircle(g, T.apply(c), (e - c).norm());
  } else if (kind == "arc") {
    if (item.find("mid")) {
      Vec2 s, m, e;
      MW_TRY(readPoint(item, "start", s));
      MW_TRY(readPoint(item, "mid", m));
      MW_TRY(readPoint(item, "end", e));
      addArc3(g, T.apply(s), T.apply(m), T.apply(e));
    } else { // KiCad 5: (start centre) (end first point) (angle degrees)
      Vec2 c, p;
      MW_TRY(readPoint(item, "start", c));
      MW_TRY(readPoint(item, "end", p));
      const Node* an = item.find("angle");
      if (!an) return Status::badInput(item.where() + ": arc has neither (mid x y) nor (angle a)");
      double deg;
      MW_TRY(sexpr::readNumber(an->at(1), *an, "angle", deg));
      const Vec2 cc = T.apply(c), pp = T.apply(p);
      addArc(g, cc, (pp - cc).norm(), std::atan2(pp.y() - cc.y(), pp.x() - cc.x()), deg * kPi / 180.0);
    }
  } else if (kind == "poly" || kind == "curve") {
    const Node* pts = item.find("pts");
    if (!pts) return Status::badInput(item.where() + ": " + std::string(item.head()) + " has no (pts ...)");
    std::vector<Vec2> ring;
    for (size_t i = 1; i < pts->size(); ++i) {
      const Node& p = pts->items[i];
      if (p.head() == "xy") {
        Vec2 v;
        MW_TRY(sexpr::readNumber(p.at(1), p, "xy x", v.x()));
        MW_TRY(sexpr::readNumber(p.at(2), p, "xy y", v.y()));
        ring.push_back(T.apply(v));
      } else if (p.head() == "arc") { // KiCad 7+: arcs inside polygons
        Vec2 s, m, e;
        MW_TRY(readPoint(p, "start", s));
        MW_TRY(readPoint(p, "mid", m));
        MW_TRY(readPoint(p, "end", e));
        addArc3(g, T.apply(s), T.apply(m), T.apply(e));
        ring.push_back(T.apply(e));
      }
    }
    if (ring.empty()) return Status::badInput(pts->where() + ": (pts ...) holds no (xy x y) point");
    if (kind == "curve") {
      if (ring.size() != 4)
        return Status::badInput(pts->where() + ": a Bezier curve needs 4 points, got " +
                                std::to_string(ring.size()));
      addBezier(g, ring[0], ring[1], ring[2], ring[3]);
    } else {
      for (size_t i = 0; i < ring.size(); ++i) g.segment(ring[i], ring[(i + 1) % ring.size()]);
    }
  } else {
    known = false;
    return Status::ok();
  }
  ++g.items;
  return Status::ok();
}

// Distance from an axis-aligned rectangle to a segment (0 when they touch or cross).
double pointRectDistance(const Vec2& p, const Vec2& lo, const Vec2& hi) {
  return (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
}
double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}
bool segmentHitsRect(const Vec2& a, const Vec2& b, const Vec2& lo, const Vec2& hi) {
  // Liang-Barsky clipping.
  double t0 = 0, t1 = 1;
  const Vec2 d = b - a;
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (a[k] < lo[k] || a[k] > hi[k]) return false;
      continue;
    }
    double u = (lo[k] - a[k]) / d[k], v = (hi[k] - a[k]) / d[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}
double rectSegmentDistance(const Vec2& lo, const Vec2& hi, const Vec2& a, const Vec2& b) {
  if (segmentHitsRect(a, b, lo, hi)) return 0;
  double d = std::min(pointRectDistance(a, lo, hi), pointRectDistance(b, lo, hi));
  const Vec2 corners[4] = {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())};
  for (const auto& c : corners) d = std::min(d, segmentDistance(c, a, b));
  return d;
}

struct FootprintBox {
  Aabb box; // component frame
  bool port = false;
  std::optional<PortAccess> access;
  int side = 1; // +1 top, -1 bottom
};

// Greedy merge of same-side, same-role boxes, least added bounding volume first.
struct MergeItem {
  Aabb box;
  int group = 0; // side for bodies; ports get their own groups (side and direction)
  bool port = false;
  std::optional<PortAccess> access;
};

double overlapVolume(const Aabb& a, const Aabb& b) {
  const Vec3 lo = a.lo.cwiseMax(b.lo), hi = a.hi.cwiseMin(b.hi);
  return (hi.array() > lo.array()).all() ? (hi - lo).prod() : 0.0;
}

bool coversAnyHole(const Aabb& b, const std::vector<Vec2>& holes, double r) {
  for (const auto& h : holes)
    if (h.x() > b.lo.x() - r && h.x() < b.hi.x() + r && h.y() > b.lo.y() - r && h.y() < b.hi.y() + r)
      return true;
  return false;
}

// `harmful(box)`: a merged box that must not be made (it buries a screw hole, or stands out past a
// port towards its edge) unless one of its two boxes already did; allowed as a last resort.
void mergeBoxes(std::vector<MergeItem>& items, size_t firstMergeable, int maxBoxes,
                const std::function<bool(const Aabb&)>& harmful) {
  // Boxes inside another box of their group go first: they add nothing.
  for (size_t i = firstMergeable; i < items.size();) {
    bool inside = false;
    for (size_t j = firstMergeable; j < items.size() && !inside; ++j)
      if (j != i && items[j].group == items[i].group &&
          (items[j].box.lo.array() <= items[i].box.lo.array()).all() &&
          (items[j].box.hi.array() >= items[i].box.hi.array()).all() &&
          (j < i || (items[j].box.lo != items[i].box.lo || items[j].box.hi != items[i].box.hi)))
        inside = true;
    if (inside)
      items.erase(items.begin() + long(i));
    else
      ++i;
  }
  for (bool allowHarm = false;; allowHarm = true) {
    while (int(items.size()) > maxBoxes) {
      double best = kInf;
      size_t bi = 0, bj = 0;
      for (size_t i = firstMergeable; i < items.size(); ++i)
        for (size_t j = i + 1; j < items.size(); ++j) {
          if (items[i].group != items[j].group) continue;
          Aabb m = items[i].box;
          m.extend(items[j].box);
          if (!allowHarm && harmful(m) && !harmful(items[i].box) && !harmful(items[j].box)) continue;
          const double added = m.volume() - items[i].box.volume() - items[j].box.volume() +
                               overlapVolume(items[i].box, items[j].box);
          if (added < best) {
            best = added;
            bi = i;
            bj = j;
          }
        }
      if (best == kInf) break;
      items[bi].box.extend(items[bj].box);
      items.erase(items.begin() + long(bj));
    }
    if (int(items.size()) <= maxBoxes || allowHarm) break;
  }
}

struct FootprintInfo {
  std::string name; // "Library:Name"
  std::string ref;
  std::string model;
  bool bottom = false;
  Placement2 T;
  Geometry courtyard, pads;
  bool hasThroughPad = false;
  bool boardOnly = false;
  struct Hole {
    Vec2 at;
    double drill;
    bool plated;
  };
  std::vector<Hole> holes;
};

Status readFootprint(const Node& fp, FootprintInfo& info, Geometry& outline) {
  const Node* nameN = fp.at(1);
  if (!nameN || !nameN->isValue())
    return Status::badInput(fp.where() + ": (" + std::string(fp.head()) + " ...) has no name");
  info.name = nameN->text;
  const Node* layer = fp.find("layer");
  if (!layer) return Status::badInput(fp.where() + ": footprint '" + info.name + "' has no (layer ...)");
  const std::string_view side = valueAt(*layer, 1);
  if (side != "F.Cu" && side != "B.Cu")
    return Status::badInput(layer->where() + ": footprint '" + info.name +
                            "': layer must be F.Cu or B.Cu, got '" + std::string(side) + "'");
  info.bottom = side == "B.Cu";
  const Node* at = fp.find("at");
  if (!at) return Status::badInput(fp.where() + ": footprint '" + info.name + "' has no (at x y)");
  MW_TRY(sexpr::readNumber(at->at(1), *at, "at x", info.T.at.x()));
  MW_TRY(sexpr::readNumber(at->at(2), *at, "at y", info.T.at.y()));
  if (at->at(3)) MW_TRY(sexpr::readNumber(at->at(3), *at, "at angle", info.T.angleDeg));
  if (const Node* attr = fp.find("attr"))
    for (size_t i = 1; i < attr->size(); ++i)
      if (valueAt(*attr, i) == "board_only") info.boardOnly = true;
  for (const auto& c : fp.items) {
    const std::string_view h = c.head();
    if (h == "fp_text" && valueAt(c, 1) == "reference") info.ref = std::string(valueAt(c, 2));
    if (h == "property" && valueAt(c, 1) == "Reference") info.ref = std::string(valueAt(c, 2));
    if (h == "model" && info.model.empty()) info.model = std::string(valueAt(c, 1));
    if (h.size() > 3 && h.substr(0, 3) == "fp_") {
      const std::string_view l = layerOf(c);
      Geometry* g = nullptr;
      if (l == "Edge.Cuts")
        g = &outline;
      else if (l == "F.CrtYd" || l == "B.CrtYd")
        g = &info.courtyard;
      if (!g) continue;
      bool known;
      MW_TRY(addShape(c, h.substr(3), info.T, *g, known));
    }
    if (h == "pad") {
      const std::string_view type = valueAt(c, 2);
      const std::string_view shape = valueAt(c, 3);
      const Node* pat = c.find("at");
      if (!pat) return Status::badInput(c.where() + ": pad has no (at x y)");
      Vec2 local;
      double angle = 0;
      MW_TRY(sexpr::readNumber(pat->at(1), *pat, "pad at x", local.x()));
      MW_TRY(sexpr::readNumber(pat->at(2), *pat, "pad at y", local.y()));
      if (pat->at(3)) MW_TRY(sexpr::readNumber(pat->at(3), *pat, "pad at angle", angle));
      const Vec2 centre = info.T.apply(local);
      Vec2 size(0, 0);
      if (const Node* sz = c.find("size")) {
        MW_TRY(sexpr::readNumber(sz->at(1), *sz, "pad size x", size.x()));
        MW_TRY(sexpr::readNumber(sz->at(2), *sz, "pad size y", size.y()));
        if (size.x() < 0 || size.y() < 0)
          return Status::badInput(sz->where() + ": pad size must not be negative");
      }
      // The pad's angle is absolute (footprint angle included) in KiCad's files.
      if (shape == "circle") {
        info.pads.extend(centre - Vec2::Constant(size.x() / 2));
        info.pads.extend(centre + Vec2::Constant(size.x() / 2));
      } else {
        const Placement2 P{centre, angle};
        for (int k = 0; k < 4; ++k)
          info.pads.extend(P.apply(Vec2((k & 1 ? 0.5 : -0.5) * size.x(), (k & 2 ? 0.5 : -0.5) * size.y())));
      }
      if (type == "thru_hole") info.hasThroughPad = true;
      if (const Node* dr = c.find("drill")) {
        size_t i = 1;
        bool oval = valueAt(*dr, 1) == "oval";
        if (oval) ++i;
        double d1 = 0, d2 = 0;
        if (dr->at(i) && dr->at(i)->isValue()) {
          MW_TRY(sexpr::readNumber(dr->at(i), *dr, "drill", d1));
          d2 = d1;
          if (oval && dr->at(i + 1) && dr->at(i + 1)->isValue())
            MW_TRY(sexpr::readNumber(dr->at(i + 1), *dr, "drill height", d2));
        }
        Vec2 offset(0, 0);
        if (const Node* off = dr->find("offset")) {
          MW_TRY(sexpr::readNumber(off->at(1), *off, "drill offset x", offset.x()));
          MW_TRY(sexpr::readNumber(off->at(2), *off, "drill offset y", offset.y()));
        }
        const double d = std::min(d1, d2);
        if (d < 0) return Status::badInput(dr->where() + ": drill must not be negative");
        if (d > 0 && (type == "thru_hole" || type == "np_thru_hole"))
          info.holes.push_back({Placement2{centre, angle}.apply(offset), d, type == "thru_hole"});
      }
    }
  }
  return Status::ok();
}

bool isMountingHoleFootprint(std::string_view name) {
  const size_t colon = name.find(':');
  const std::string_view lib = colon == std::string_view::npos ? std::string_view() : name.substr(0, colon);
  const std::string_view base = colon == std::string_view::npos ? name : name.substr(colon + 1);
  return startsWith(lib, "MountingHole") || startsWith(base, "MountingHole");
}

bool isConnector(const FootprintInfo& f) {
  const size_t colon = f.name.find(':');
  const std::string lib = lower(colon == std::string::npos ? "" : f.name.substr(0, colon));
  if (lib.find("connector") != std::string::npos || startsWith(lib, "terminalblock") || lib == "connectors")
    return true;
  if (f.ref.size() >= 2 && (f.ref[0] == 'J' || f.ref[0] == 'j') &&
      std::isdigit(static_cast<unsigned char>(f.ref[1])))
    return true;
  const std::string base = lower(colon == std::string::npos ? f.name : f.name.substr(colon + 1));
  for (const char* k : {"usb", "dsub", "barreljack", "rj45", "rj11", "hdmi", "jack"})
    if (base.find(k) != std::string::npos) return true;
  return false;
}

// A number after `key` ("_H", "_D") and before "mm" in a name: "CP_Radial_D6.3mm" -> 6.3.
std::optional<double> dimension(std::string_view name, std::string_view key) {
  const std::string s(name);
  for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + 1)) {
    size_t i = at + key.size(), j = i;
    while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.')) ++j;
    if (j > i && s.compare(j, 2, "mm") == 0) {
      double v = 0;
      auto r = std::from_chars(s.data() + i, s.data() + j, v);
      if (r.ec == std::errc() && r.ptr == s.data() + j && v > 0 && v < 500) return v;
    }
  }
  return std::nullopt;
}

std::string fileStem(std::string_view path) {
  std::string s(path);
  const size_t slash = s.find_last_of("/\\");
  if (slash != std::string::npos) s = s.substr(slash + 1);
  const size_t dot = s.rfind('.');
  if (dot != std::string::npos && dot > 0) s = s.substr(0, dot);
  return s;
}

std::string sanitizeId(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return out.empty() ? std::string("board") : out;
}

std::string formatMm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

} // namespace

double screwDiameterForDrill(double drill) {
  // ISO 273 close-fit clearance holes.
  static const double kSizes[][2] = {{1.6, 1.7}, {2.0, 2.2}, {2.5, 2.7}, {3.0, 3.2},  {4.0, 4.3},
                                     {5.0, 5.3}, {6.0, 6.4}, {8.0, 8.4}, {10.0, 10.5}};
  double best = 0;
  for (const auto& s : kSizes)
    if (s[1] <= drill + 0.01) best = s[0];
  return best;
}

HeightGuess guessFootprintHeight(std::string_view footprint, std::string_view model,
                                 const KicadImportOptions& opt) {
  const size_t colon = footprint.find(':');
  const std::string lib(colon == std::string_view::npos ? std::string_view() : footprint.substr(0, colon));
  const std::string base(colon == std::string_view::npos ? footprint : footprint.substr(colon + 1));
  const std::string modelName = fileStem(model);

  // Not physical parts.
  for (const char* k : {"MountingHole", "Symbol", "Logo", "TestPoint", "Fiducial", "NetTie"})
    if (startsWith(lib, k) || startsWith(base, k)) return {0, std::string("library ") + k + " (no part)"};
  if (startsWith(base, "SolderJumper")) return {0, "SolderJumper (no part)"};

  // Sizes stated in the 3D model's name, then in the footprint's.
  for (const std::string* n : {&modelName, &base}) {
    if (n->empty()) continue;
    const char* src = n == &modelName ? "model name" : "footprint name";
    if (auto h = dimension(*n, "_H")) return {*h, std::string(src) + " _H" + formatMm(*h) + "mm"};
    if (auto d = dimension(*n, "_D")) {
      if (contains(*n, "Horizontal") || contains(*n, "Axial"))
        return {*d, std::string(src) + " _D" + formatMm(*d) + "mm, lying"};
      if (startsWith(*n, "CP_Radial") || startsWith(*n, "C_Radial"))
        return {std::max(11.0, 2 * *d), std::string(src) + " _D" + formatMm(*d) + "mm radial: max(11, 2 D)"};
      if (startsWith(*n, "LED_D"))
        return {1.75 * *d, std::string(src) + " _D" + formatMm(*d) + "mm LED: 1.75 D"};
      if (startsWith(*n, "C_Disc"))
        return {*d + 1.5, std::string(src) + " _D" + formatMm(*d) + "mm disc: D + 1.5"};
    }
  }

  // Name rules inside a library, then the library table (first match wins).
  struct Rule {
    const char* lib;  // library name prefix
    const char* name; // substring of the footprint or model name ("" = any)
    double height;
  };
  static const Rule kRules[] = {
      {"Connector_USB", "Micro", 3.0},
      {"Connector_USB", "USB_C", 3.5},
      {"Connector_USB", "Mini", 4.0},
      {"Connector_USB", "USB_B", 11.0},
      {"Connector_USB", "", 7.0},
      {"Connector_Dsub", "", 12.6},
      {"Connector_BarrelJack", "", 11.0},
      {"Connector_RJ", "", 14.0},
      {"Connector_Audio", "", 6.0},
      {"Connector_PinHeader", "", 8.5},
      {"Connector_PinSocket", "", 8.5},
      {"Connector_IDC", "", 9.0},
      {"Connector_JST", "JST_SH", 3.0},
      {"Connector_JST", "JST_XH", 7.0},
      {"Connector_JST", "", 6.0},
      {"Connector_Molex", "", 8.0},
      {"Connector_Phoenix", "", 12.0},
      {"TerminalBlock", "", 12.0},
      {"Connector", "", 10.0},
      {"Capacitor_THT", "", 11.0},
      {"Capacitor_SMD", "CP_Elec", 10.0},
      {"Capacitor_SMD", "", 2.0},
      {"Capacitor_Tantalum_SMD", "", 3.0},
      {"Resistor_THT", "Vertical", 10.0},
      {"Resistor_THT", "Array_SIP", 6.0},
      {"Resistor_THT", "", 3.0},
      {"Resistor_SMD", "", 1.0},
      {"Inductor_SMD", "", 4.0},
      {"Inductor_THT", "", 10.0},
      {"Diode_SMD", "", 2.0},
      {"Diode_THT", "", 4.0},
      {"LED_SMD", "", 1.5},
      {"LED_THT", "", 9.0},
      {"Package_DIP", "Socket", 8.0},
      {"Package_DIP", "", 5.0},
      {"Package_TO_SOT_THT", "TO-92", 5.2},
      {"Package_TO_SOT_THT", "Horizontal", 5.0},
      {"Package_TO_SOT_THT", "", 20.0},
      {"Package_", "", 2.5},
      {"Crystal", "Vertical", 13.5},
      {"Crystal", "", 5.0},
      {"Oscillator", "", 6.0},
      {"Button_Switch_THT", "", 10.0},
      {"Button_Switch_SMD", "", 4.0},
      {"Potentiometer", "", 12.0},
      {"Relay_THT", "", 16.0},
      {"Relay_SMD", "", 10.0},
      {"Transformer", "", 25.0},
      {"Buzzer_Beeper", "", 10.0},
      {"Fuse", "", 10.0},
      {"Battery", "", 10.0},
      {"Display", "", 10.0},
      {"Module", "", 10.0},
      {"RF_Module", "", 3.0},
      {"Heatsink", "", 25.0},
      {"Varistor", "", 10.0},
      {"Converter_DCDC", "", 10.0},
      {"Valve", "", 45.0},
      {"Socket", "", 8.0},
      {"Jumper", "", 8.5},
      {"Sensor", "", 5.0},
      {"OptoDevice", "", 5.0},
  };
  for (const auto& r : kRules) {
    if (!startsWith(lib, r.lib)) continue;
    if (*r.name && !contains(base, r.name) && !contains(modelName, r.name)) continue;
    return {r.height, std::string("library ") + r.lib + (*r.name ? std::string(" (") + r.name + ")" : "")};
  }
  return {opt.defaultHeight, "default (no rule for library '" + lib + "')"};
}

double unionVolume(const std::vector<Aabb>& boxes) {
  std::vector<const Aabb*> live;
  for (const auto& b : boxes)
    if (!b.empty() && b.volume() > 0) live.push_back(&b);
  std::vector<double> xs;
  for (const Aabb* b : live) {
    xs.push_back(b->lo.x());
    xs.push_back(b->hi.x());
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  double total = 0;
  std::vector<const Aabb*> inX, inY;
  std::vector<double> ys;
  std::vector<std::pair<double, double>> zs;
  for (size_t i = 0; i + 1 < xs.size(); ++i) {
    const double xm = 0.5 * (xs[i] + xs[i + 1]);
    inX.clear();
    ys.clear();
    for (const Aabb* b : live)
      if (b->lo.x() < xm && b->hi.x() > xm) {
        inX.push_back(b);
        ys.push_back(b->lo.y());
        ys.push_back(b->hi.y());
      }
    std::sort(ys.begin(), ys.end());
    ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
    double area = 0;
    for (size_t j = 0; j + 1 < ys.size(); ++j) {
      const double ym = 0.5 * (ys[j] + ys[j + 1]);
      zs.clear();
      for (const Aabb* b : inX)
        if (b->lo.y() < ym && b->hi.y() > ym) zs.emplace_back(b->lo.z(), b->hi.z());
      std::sort(zs.begin(), zs.end());
      double len = 0, lo = -kInf, hi = -kInf;
      for (const auto& z : zs) {
        if (z.first > hi) {
          if (hi > lo) len += hi - lo;
          lo = z.first;
          hi = z.second;
        } else {
          hi = std::max(hi, z.second);
        }
      }
      if (hi > lo) len += hi - lo;
      area += len * (ys[j + 1] - ys[j]);
    }
    total += area * (xs[i + 1] - xs[i]);
  }
  return total;
}

Result<BoardImport> importKicadBoard(std::string_view text, const std::string& where,
                                     const KicadImportOptions& opt) {
  MW_ASSERT(opt.maxBoxes >= 1, "maxBoxes must allow the board's box");
  auto fail = [&](const Status& s) { return Status::badInput("'" + where + "': " + s.message()); };
  auto parsed = sexpr::parse(text);
  if (!parsed) return fail(Status::badInput("not a readable KiCad board: " + parsed.message()));
  const Node& root = *parsed;
  if (root.head() != "kicad_pcb") {
    const std::string got =
        root.head().empty() ? std::string("a list without a name") : "(" + std::string(root.head()) + " ...)";
    return fail(Status::badInput(root.where() + ": not a KiCad board: expected (kicad_pcb ...), got " + got));
  }
  BoardImport out;
  BoardImportStats& st = out.stats;
  if (const Node* v = root.find("version")) {
    double ver;
    Status s = sexpr::readNumber(v->at(1), *v, "version", ver);
    if (!s) return fail(s);
    if (ver < 20171130)
      st.notes.push_back("file version " + std::string(valueAt(*v, 1)) +
                         " predates KiCad 5; read as KiCad 5");
  } else {
    return fail(
        Status::badInput(root.where() + ": (kicad_pcb ...) has no (version ...): not a KiCad board file"));
  }

  st.thickness = opt.defaultThickness;
  bool haveThickness = false;
  if (const Node* g = root.find("general"))
    if (const Node* t = g->find("thickness")) {
      Status s = sexpr::readNumber(t->at(1), *t, "thickness", st.thickness);
      if (!s) return fail(s);
      if (!(st.thickness > 0) || st.thickness > 50)
        return fail(Status::badInput(t->where() + ": thickness must be between 0 and 50 mm, got " +
                                     std::string(valueAt(*t, 1))));
      haveThickness = true;
    }
  if (!haveThickness)
    st.notes.push_back("no (general (thickness ...)): the board is " + formatMm(st.thickness) + " mm thick");

  Geometry outline;
  std::vector<FootprintInfo> fps;
  for (const auto& item : root.items) {
    const std::string_view h = item.head();
    if (h.size() > 3 && h.substr(0, 3) == "gr_" && layerOf(item) == "Edge.Cuts") {
      bool known;
      Status s = addShape(item, h.substr(3), Placement2{}, outline, known);
      if (!s) return fail(s);
    } else if (h == "footprint" || h == "module") {
      FootprintInfo f;
      Status s = readFootprint(item, f, outline);
      if (!s) return fail(s);
      fps.push_back(std::move(f));
    }
  }
  if (outline.empty() || outline.items == 0)
    return fail(Status::badInput(
        root.where() + ": the board has no outline: no gr_line, gr_arc, gr_rect, gr_circle or gr_poly "
                       "on layer Edge.Cuts"));
  const Vec2 size = outline.hi - outline.lo;
  if (!(size.maxCoeff() < 10000))
    return fail(Status::badInput(root.where() + ": the Edge.Cuts outline spans " + formatMm(size.maxCoeff()) +
                                 " mm; a board over 10 m is not plausible"));
  if (size.x() < 1e-3 || size.y() < 1e-3)
    return fail(Status::badInput(root.where() + ": the Edge.Cuts outline is flat (" + formatMm(size.x()) +
                                 " x " + formatMm(size.y()) + " mm)"));
  st.outlineMin[0] = outline.lo.x();
  st.outlineMin[1] = outline.lo.y();
  st.outlineMax[0] = outline.hi.x();
  st.outlineMax[1] = outline.hi.y();
  st.footprints = int(fps.size());

  const Vec2 centre = 0.5 * (outline.lo + outline.hi);
  const double t = st.thickness;
  auto toFrame = [&](const Vec2& p) { return Vec2(p.x() - centre.x(), centre.y() - p.y()); };

  Component& c = out.component;
  c.id = sanitizeId(fileStem(where));
  c.name = c.id;
  if (const Node* tb = root.find("title_block"))
    if (const Node* ti = tb->find("title"); ti && !valueAt(*ti, 1).empty())
      c.name = std::string(valueAt(*ti, 1));
  c.category = "board";
  c.source = "KiCad board " + std::filesystem::path(where).filename().string() + " (mountwise import-board)";
  c.rotations = opt.rotations;
  c.mount = true;

  // Mounting holes -> screws through the board.
  std::vector<Vec2> holeAt;
  auto addScrew = [&](const Vec2& kicadAt, double drill, const std::string& what) {
    if ((kicadAt.array() < outline.lo.array()).any() || (kicadAt.array() > outline.hi.array()).any()) {
      st.notes.push_back(what + " lies outside the board outline: no screw");
      return;
    }
    const Vec2 p = toFrame(kicadAt);
    for (const auto& h : holeAt)
      if ((h - p).norm() < 0.5) return;
    double d = screwDiameterForDrill(drill);
    if (d == 0) {
      d = std::max(0.5, drill - 0.2);
      st.notes.push_back(what + ": drill " + formatMm(drill) + " mm is below M1.6; a " + formatMm(d) +
                         " mm pin");
    }
    Fastener f;
    f.head = Vec3(p.x(), p.y(), t);
    f.dir = Vec3(0, 0, -1);
    f.length = t + opt.screwBelowBoard;
    f.radius = d / 2;
    c.fasteners.push_back(f);
    holeAt.push_back(p);
  };
  for (const auto& f : fps) {
    if (isMountingHoleFootprint(f.name)) {
      const FootprintInfo::Hole* big = nullptr;
      for (const auto& h : f.holes)
        if (!big || h.drill > big->drill) big = &h;
      if (big) {
        addScrew(big->at, big->drill, "mounting hole " + f.ref);
      } else if (auto d = dimension(f.name, "_")) {
        addScrew(f.T.at, *d, "mounting hole " + f.ref);
        st.notes.push_back("mounting hole " + f.ref + " has no drill; " + formatMm(*d) + " mm from its name");
      } else {
        st.notes.push_back("mounting hole " + f.ref + " has no drill and no size in its name: skipped");
      }
      continue;
    }
    for (const auto& h : f.holes)
      if (!h.plated && h.drill >= opt.minHoleDrill) addScrew(h.at, h.drill, "unplated hole of " + f.ref);
  }
  st.mountingHoles = int(c.fasteners.size());
  if (c.fasteners.empty()) st.notes.push_back("no mounting holes: the part rests on a printed cradle");

  // One box per physical footprint.
  std::vector<MergeItem> items;
  MergeItem board;
  board.box = Aabb(Vec3(outline.lo.x() - centre.x(), centre.y() - outline.hi.y(), 0),
                   Vec3(outline.hi.x() - centre.x(), centre.y() - outline.lo.y(), t));
  board.group = 0;
  items.push_back(board);
  std::vector<Aabb> before{board.box};
  for (const auto& f : fps) {
    if (isMountingHoleFootprint(f.name) || f.boardOnly) {
      ++st.skippedFootprints;
      continue;
    }
    const HeightGuess hg = guessFootprintHeight(f.name, f.model, opt);
    if (hg.height <= 0) {
      ++st.skippedFootprints;
      continue;
    }
    const Geometry* g = nullptr;
    if (!f.courtyard.empty())
      g = &f.courtyard;
    else if (!f.pads.empty() && (f.hasThroughPad || !f.model.empty()))
      g = &f.pads;
    if (!g) {
      ++st.skippedFootprints;
      st.notes.push_back("footprint " + (f.ref.empty() ? f.name : f.ref) +
                         ": no courtyard, no 3D model, no through-hole pad (copper or artwork): no box");
      continue;
    }
    if (g->lo.x() >= outline.hi.x() || g->hi.x() <= outline.lo.x() || g->lo.y() >= outline.hi.y() ||
        g->hi.y() <= outline.lo.y()) {
      ++st.skippedFootprints;
      st.notes.push_back("footprint " + (f.ref.empty() ? f.name : f.ref) +
                         " lies outside the board outline: no box");
      continue;
    }
    const Vec2 lo = toFrame(Vec2(g->lo.x(), g->hi.y())), hi = toFrame(Vec2(g->hi.x(), g->lo.y()));
    if (!(hi.x() > lo.x() && hi.y() > lo.y())) {
      ++st.skippedFootprints;
      continue;
    }
    MergeItem m;
    m.box = f.bottom ? Aabb(Vec3(lo.x(), lo.y(), -hg.height), Vec3(hi.x(), hi.y(), 0))
                     : Aabb(Vec3(lo.x(), lo.y(), t), Vec3(hi.x(), hi.y(), t + hg.height));
    m.group = f.bottom ? 2 : 1;
    if (isConnector(f)) {
      double d = kInf;
      for (const auto& s : outline.segments)
        d = std::min(d, rectSegmentDistance(g->lo, g->hi, s.first, s.second));
      // The nearest edge of the board's box (the outline's bounds): the access must leave the
      // part there, since every body box has to stay inside the enclosure. A connector that is
      // only near an inner edge (a notch) stays a body box.
      const double gaps[4] = {outline.hi.x() - g->hi.x(), g->lo.x() - outline.lo.x(),
                              outline.hi.y() - g->hi.y(), g->lo.y() - outline.lo.y()};
      const int k = int(std::min_element(gaps, gaps + 4) - gaps);
      if (d <= opt.portEdgeDistance && gaps[k] > opt.portEdgeDistance + 1e-9)
        st.notes.push_back(
            "connector " + (f.ref.empty() ? f.name : f.ref) + " is " + formatMm(gaps[k]) +
            " mm inside the board's edge (near an inner edge of the outline only): a body box");
      if (d <= opt.portEdgeDistance && gaps[k] <= opt.portEdgeDistance + 1e-9) {
        PortAccess a;
        // KiCad's y points down: its +y edge is the frame's -y side.
        a.dir = k == 0 ? Vec3(1, 0, 0) : k == 1 ? Vec3(-1, 0, 0) : k == 2 ? Vec3(0, -1, 0) : Vec3(0, 1, 0);
        a.clearance = opt.portClearance;
        m.port = true;
        m.access = a;
        m.group = 10 + (f.bottom ? 8 : 0) + k; // ports merge only with ports of the same side and edge
      }
    }
    ++st.boxedFootprints;
    before.push_back(m.box);
    items.push_back(m);
  }
  st.boxesBeforeMerge = int(items.size());
  st.volumeBefore = unionVolume(before);

  // Merged boxes keep clear of the screws' bosses (the mount builder's pillar half-width is the
  // screw radius + 0.8 mm), so that no merge buries a hole that no part covered.
  double holeR = 0;
  std::vector<Vec2> holes2;
  for (const auto& f : c.fasteners) {
    holes2.emplace_back(f.head.x(), f.head.y());
    holeR = std::max(holeR, f.radius + 0.8 + opt.holeKeepout);
  }
  // A port's access has to reach the outside within a few mm (rule 6: reach, default wall + 2),
  // while every body box stays inside: no body box may stand out past the port's face towards its
  // edge by more than portMaxRecess.
  auto recess = [](const MergeItem& port, const Aabb& body) {
    const Vec3& d = port.access->dir;
    const int axis = std::abs(d.x()) > 0.5 ? 0 : std::abs(d.y()) > 0.5 ? 1 : 2;
    return d[axis] > 0 ? body.hi[axis] - port.box.hi[axis] : port.box.lo[axis] - body.lo[axis];
  };
  std::vector<MergeItem> ports;
  for (const auto& m : items)
    if (m.port) ports.push_back(m);
  auto harmful = [&](const Aabb& b) {
    if (coversAnyHole(b, holes2, holeR)) return true;
    for (const auto& p : ports)
      if (recess(p, b) > opt.portMaxRecess) return true;
    return false;
  };
  mergeBoxes(items, 1, opt.maxBoxes, harmful);
  for (auto& p : items) {
    if (!p.port) continue;
    double worst = -kInf;
    for (const auto& b : items)
      if (!b.port) worst = std::max(worst, recess(p, b.box));
    if (worst > opt.portMaxRecess) {
      st.notes.push_back("a port box at the edge has body boxes " + formatMm(worst) +
                         " mm past its face towards that edge: its access could never reach out; a body box");
      p.port = false;
      p.access.reset();
    }
  }
  if (int(items.size()) > opt.maxBoxes)
    st.notes.push_back(std::to_string(items.size()) +
                       " boxes remain: the board and its ports alone exceed maxBoxes " +
                       std::to_string(opt.maxBoxes));

  std::vector<Aabb> after;
  for (const auto& m : items) {
    ComponentBox b;
    b.box = m.box;
    b.role = m.port ? BoxRole::Port : BoxRole::Body;
    c.boxes.push_back(b);
    out.access.push_back(m.access);
    after.push_back(m.box);
    if (m.port) ++st.ports;
  }
  st.volumeAfter = unionVolume(after);
  return out;
}

Result<BoardImport> importKicadBoardFile(const std::string& path, const KicadImportOptions& opt) {
  ReadFileOptions ro;
  ro.maxBytes = sexpr::ParseOptions().maxBytes;
  auto text = readFile(path, ro);
  if (!text) return text.status();
  return importKicadBoard(*text, path, opt);
}

json::Value boardImportToJson(const BoardImport& board) {
  json::Value o = componentToJson(board.component);
  const json::Value* boxes = o.find("boxes");
  MW_ASSERT(boxes && boxes->isArray() && boxes->size() == board.access.size(), "one access slot per box");
  json::Value withAccess = *boxes;
  for (size_t i = 0; i < board.access.size(); ++i) {
    if (!board.access[i]) continue;
    json::Value a = json::Value::object();
    a.set("dir", vecToJson(board.access[i]->dir));
    a.set("clearance", board.access[i]->clearance);
    withAccess.items()[i].set("access", std::move(a));
  }
  o.set("boxes", std::move(withAccess));
  return o;
}

std::string boardImportSummary(const BoardImport& board, const std::string& name) {
  const BoardImportStats& s = board.stats;
  const Vec3 size = board.component.boxes.empty() ? Vec3::Zero() : board.component.boxes.front().box.size();
  const double pct = s.volumeBefore > 0 ? 100.0 * s.volumeAdded() / s.volumeBefore : 0.0;
  char buf[512];
  std::snprintf(
      buf, sizeof buf,
      "imported %s: board %.6g x %.6g x %.6g mm, %zu boxes (%d footprints, %d skipped), %d fasteners, "
      "%d ports, volume added %.0f mm^3 (%.1f%%)%s",
      name.c_str(), size.x(), size.y(), size.z(), board.component.boxes.size(), s.boxedFootprints,
      s.skippedFootprints, s.mountingHoles, s.ports, s.volumeAdded(), pct,
      board.component.fasteners.empty() ? ", no mounting holes: cradle" : "");
  return buf;
}

} // namespace mw
