// The geometry of the printable export: every operand is a convex solid built here from the
// device and the design with plain halfspace intersections; the booleans that combine them run in
// core/export/cgal_booleans.cpp. See docs/export.md.
#include "core/export/printable_export.h"

#include "core/base/format.h"
#include "core/check/checker.h"
#include "core/export/mesh_booleans.h"
#include "core/export/support_gussets.h"
#include "core/geometry/signed_distance.h"
#include "core/io/file_io.h"
#include "core/model/placed_geometry.h"
#include "core/optim/cancel_token.h"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>
#include <tuple>

namespace mw {
namespace {

using exportdetail::BoolOp;
using exportdetail::BoolStep;

struct Halfspaces {
  std::vector<Vec3> n;
  std::vector<double> d;
  void add(const Vec3& normal, double offset) {
    n.push_back(normal);
    d.push_back(offset);
  }
  void add(const Halfspaces& o) {
    n.insert(n.end(), o.n.begin(), o.n.end());
    d.insert(d.end(), o.d.begin(), o.d.end());
  }
};

Halfspaces boxPlanes(const Aabb& b) {
  Halfspaces h;
  for (int a = 0; a < 3; ++a) {
    h.add(Vec3::Unit(a), b.hi[a]);
    h.add(-Vec3::Unit(a), -b.lo[a]);
  }
  return h;
}

Halfspaces planesOf(const ConvexHull& c) {
  Halfspaces h;
  h.n = c.planeNormals;
  h.d = c.planeOffsets;
  return h;
}

Halfspaces planesOf(const Polytope& p) {
  Halfspaces h;
  h.n = p.faceNormals;
  h.d = p.faceOffsets;
  return h;
}

// The convex solid of the halfspaces, or nothing when it is empty or flat.
std::optional<ConvexHull> solidOf(const Halfspaces& h, const Vec3* hint = nullptr, double minVolume = 1e-6) {
  auto r = intersectHalfspaces(h.n, h.d, hint);
  if (!r || !(r->volume > minVolume)) return std::nullopt;
  return std::move(r).value();
}

double overlapVolume(const ConvexHull& a, const ConvexHull& b) {
  Aabb ba, bb;
  for (const auto& v : a.vertices) ba.extend(v);
  for (const auto& v : b.vertices) bb.extend(v);
  if (ba.gap(bb) >= 0) return 0.0;
  Halfspaces h = planesOf(a);
  h.add(planesOf(b));
  auto s = solidOf(h, nullptr, 0.0);
  return s ? s->volume : 0.0;
}

Aabb boundsOf(const ConvexHull& c) {
  Aabb b;
  for (const auto& v : c.vertices) b.extend(v);
  return b;
}

// A prism with a regular `segments`-gon section of circumradius r around the segment a-b.
std::optional<ConvexHull> roundPrism(const Vec3& a, const Vec3& b, double r, int segments) {
  if (!((b - a).norm() > 1e-9) || !(r > 0)) return std::nullopt;
  auto h = convexHull(prismPoints(a, b, r, segments));
  if (!h) return std::nullopt;
  return std::move(h).value();
}

// Touching added solids are grown by this much so that they overlap (mm).
constexpr double kFuseOverlap = 0.01;

// The mesh of a convex operand with its coordinates on a 2^-20 mm grid, hulled again: faces that
// should coincide (a mount on the floor, a boss under the rim) but come out of different halfspace
// intersections a few 1e-14 mm apart become exactly coplanar, which the exact booleans handle
// without slivers.
TriangleMesh operandMesh(const ConvexHull& c) {
  const double grid = std::ldexp(1.0, -20);
  std::vector<Vec3> pts;
  pts.reserve(c.vertices.size());
  for (const auto& v : c.vertices) pts.push_back((v / grid).array().round().matrix() * grid);
  auto h = convexHull(pts);
  return h ? meshOf(*h) : meshOf(c);
}

// The mesh as the STL will hold it: coordinates rounded to float, equal vertices merged, and the
// triangles that this collapses dropped.
TriangleMesh roundToFloat(const TriangleMesh& m) {
  TriangleMesh out;
  std::map<std::tuple<float, float, float>, int> index;
  std::vector<int> remap(m.vertices.size());
  for (size_t i = 0; i < m.vertices.size(); ++i) {
    const Vec3& v = m.vertices[i];
    auto key = std::make_tuple(float(v.x()), float(v.y()), float(v.z()));
    auto [it, fresh] = index.emplace(key, int(out.vertices.size()));
    if (fresh) out.vertices.emplace_back(std::get<0>(key), std::get<1>(key), std::get<2>(key));
    remap[i] = it->second;
  }
  for (const auto& t : m.triangles) {
    std::array<int, 3> r{remap[size_t(t[0])], remap[size_t(t[1])], remap[size_t(t[2])]};
    if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2]) out.triangles.push_back(r);
  }
  return out;
}

std::string quoted(const Device& d, int c) { return "'" + d.components[size_t(c)].id + "'"; }

// Greedy grouping into operands that are pairwise apart (bounding boxes separated), so that each
// group is one mesh of disjoint closed pieces and costs one boolean.
struct Batch {
  TriangleMesh mesh;
  std::vector<Aabb> boxes;
  std::string firstName;
};

std::vector<Batch> disjointBatches(const std::vector<ExportOperand>& ops, bool batch) {
  std::vector<Batch> out;
  for (const auto& op : ops) {
    Aabb b = boundsOf(op.solid);
    size_t g = batch ? 0 : out.size();
    for (; g < out.size(); ++g) {
      bool apart = true;
      for (const auto& m : out[g].boxes)
        if (m.gap(b) <= 1e-3) {
          apart = false;
          break;
        }
      if (apart) break;
    }
    if (g == out.size()) {
      out.emplace_back();
      out.back().firstName = op.what;
    }
    out[g].boxes.push_back(b);
    out[g].mesh.append(operandMesh(op.solid));
  }
  return out;
}

struct BodyPlan {
  ExportBody body;
  std::vector<BoolStep> steps;
};

void planSteps(BodyPlan& p, bool batch) {
  auto addBatches = [&](const std::vector<ExportOperand>& ops, BoolOp op, const std::string& what) {
    auto batches = disjointBatches(ops, batch);
    for (size_t i = 0; i < batches.size(); ++i) {
      std::string w = batches[i].boxes.size() == 1 ? batches[i].firstName + " of " + p.body.name : what;
      if (batches.size() > 1 && batches[i].boxes.size() > 1)
        w += " (batch " + std::to_string(i + 1) + " of " + std::to_string(batches.size()) + ")";
      p.steps.push_back(BoolStep{op, std::move(batches[i].mesh), w});
    }
  };
  p.steps.clear();
  addBatches(p.body.hollow, BoolOp::Difference, "the inside of " + p.body.name);
  addBatches(p.body.walls, BoolOp::Union, "the keep-out walls of " + p.body.name);
  addBatches(p.body.opened, BoolOp::Difference, "the access openings of " + p.body.name);
  addBatches(p.body.added, BoolOp::Union, "the mounts and bosses of " + p.body.name);
  addBatches(p.body.removed, BoolOp::Difference, "the holes and openings of " + p.body.name);
}

// Solves [a; b; c] x = r for the point where three planes meet; false when they do not.
bool meet(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& r, Vec3& x) {
  Mat3 m;
  m.row(0) = a;
  m.row(1) = b;
  m.row(2) = c;
  if (std::abs(m.determinant()) < 1e-9) return false;
  x = m.colPivHouseholderQr().solve(r);
  return true;
}

// What every stage of the export reads: the device, its enclosure's faces and wall thickness, and
// the parts where the design puts them (the bosses must stay clear of them).
struct ExportContext {
  const Device& device;
  const ExportOptions& opt;
  const Enclosure& enc;
  const std::vector<EnclosureFace>& faces;
  double t;                           // wall thickness
  Aabb hb;                            // the hull's bounds
  Halfspaces hullH;                   // the hull, as halfspaces
  std::vector<PlacedComponent> parts; // per component
};

// ---- The design must place every component once, with an axis rotation; the options must make
// sense. Returns the placement of each component.
Result<std::vector<const Placement*>> checkedPlacements(const Device& device, const Design& design,
                                                        const ExportOptions& opt) {
  const size_t nc = device.components.size();
  std::vector<const Placement*> placed(nc, nullptr);
  for (const auto& p : design.placements) {
    if (p.component < 0 || size_t(p.component) >= nc)
      return Status::badInput("design: a placement names no component of the device");
    if (placed[size_t(p.component)])
      return Status::badInput("design: component " + quoted(device, p.component) + " is placed twice");
    if (p.rotation < 0)
      return Status::badInput("design: the rotation of " + quoted(device, p.component) +
                              " is not one of the 24 axis rotations");
    placed[size_t(p.component)] = &p;
  }
  for (size_t c = 0; c < nc; ++c)
    if (!placed[c]) return Status::badInput("design: component " + quoted(device, int(c)) + " is not placed");
  if (opt.requireValidDesign) {
    CheckReport rep = checkDesign(device, design);
    if (!rep.valid())
      return Status::badInput("the design is not valid (" + std::to_string(rep.issues.size()) +
                              " violation(s), first: " + rep.issues.front().message +
                              "); run 'mountwise check', or export anyway with --force");
  }
  if (!(opt.pilotFactor > 0 && opt.pilotFactor < 1))
    return Status::badInput("export: the pilot factor must be in (0, 1)");
  if (!(opt.portClearance >= 0)) return Status::badInput("export: the port clearance must not be negative");
  if (opt.holeSegments < 6) return Status::badInput("export: holes need at least 6 segments");
  if (!(opt.accessMargin >= 0)) return Status::badInput("export: the access margin must not be negative");
  if (!(opt.gussetMaxOverhangDeg > 0 && opt.gussetMaxOverhangDeg < 90))
    return Status::badInput("export: the gusset angle must be in (0, 90) degrees");
  return placed;
}

// ---- Lids: the face each of the device's lids names (in the device's order), -1 for none or for
// a face an earlier lid already names.
std::vector<int> lidFaces(const Enclosure& enc, std::vector<std::string>& warnings) {
  const auto& faces = enc.faces();
  std::vector<int> lidFace(enc.lidNormals().size(), -1);
  for (size_t i = 0; i < lidFace.size(); ++i) {
    Vec3 u = enc.lidNormals()[i].normalized();
    double best = 0.999;
    for (size_t f = 0; f < faces.size(); ++f)
      if (faces[f].isLid && faces[f].normal.dot(u) > best) {
        best = faces[f].normal.dot(u);
        lidFace[i] = int(f);
      }
    for (size_t j = 0; j < i; ++j)
      if (lidFace[j] == lidFace[i]) {
        warnings.push_back("lids[" + std::to_string(i) + "] names the same face as lids[" +
                           std::to_string(j) + "]; one plate is exported for both");
        lidFace[i] = -1;
      }
  }
  return lidFace;
}

// The enclosure starts as the whole hull (its given points, exactly) less the hollow: the inner
// volume, open through every lid face. The lid plates are cut off last, so that the rim is made by
// one plane only (no nearly coincident faces, see docs/export.md).
Result<BodyPlan> enclosureBody(const ExportContext& x) {
  Halfspaces hollowH;
  for (const auto& f : x.faces) hollowH.add(f.normal, f.isLid ? f.offset + 1.0 : f.offset - x.t);
  auto hollow = solidOf(hollowH);
  if (!hollow) return Status::badInput("enclosure: no inner volume");
  BodyPlan encl;
  encl.body.name = "enclosure";
  encl.body.start = ExportOperand{"the hull", x.enc.hull(), -1};
  encl.body.hollow.push_back(ExportOperand{"the inner volume, open at the lids", *hollow, -1});
  // The printed solid is the hull minus every K, minus the inner volume less every K+ (spec): the
  // shell, plus each K+ within the hull, minus each K (after the mounts, so that none pokes into K).
  const auto& ks = x.enc.keepouts();
  for (size_t q = 0; q < ks.size(); ++q) {
    Halfspaces h = planesOf(ks[q].wall);
    h.add(x.hullH);
    if (auto w = solidOf(h))
      encl.body.walls.push_back(ExportOperand{"the wall of keep-out " + std::to_string(q), *w, -1});
    encl.body.removed.push_back(ExportOperand{"keep-out " + std::to_string(q), ks[q].hull, -1});
  }
  return encl;
}

// One plate per lid face: the hull's slab within a wall thickness of that face.
struct LidPlates {
  std::vector<BodyPlan> plans;
  std::vector<int> lidOfPlan;         // the device lid of plans[i]
  std::vector<ExportOperand> cutters; // the room of each plate, cut off the enclosure at the end
};

LidPlates lidPlates(const ExportContext& x, const std::vector<int>& lidFace,
                    std::vector<std::string>& warnings) {
  LidPlates out;
  for (size_t i = 0; i < lidFace.size(); ++i) {
    int f = lidFace[i];
    if (f < 0) continue;
    const EnclosureFace& face = x.faces[size_t(f)];
    Halfspaces h = x.hullH;
    h.add(-face.normal, -(face.offset - x.t));
    for (size_t j = 0; j < i; ++j) // an edge shared with an earlier lid belongs to that lid
      if (lidFace[j] >= 0)
        h.add(x.faces[size_t(lidFace[j])].normal, x.faces[size_t(lidFace[j])].offset - x.t);
    auto slab = solidOf(h);
    if (!slab) {
      warnings.push_back("lids[" + std::to_string(i) + "] leaves no plate (covered by an earlier lid)");
      continue;
    }
    Halfspaces cut = boxPlanes(x.hb.inflated(5.0));
    cut.add(-face.normal, -(face.offset - x.t));
    if (auto c = solidOf(cut))
      out.cutters.push_back(ExportOperand{"the room of lids[" + std::to_string(i) + "]", *c, -1});
    BodyPlan lp;
    lp.body.name = "lid_" + std::to_string(i);
    lp.body.start = ExportOperand{"the plate of lids[" + std::to_string(i) + "]", *slab, -1};
    for (size_t q = 0; q < x.enc.keepouts().size(); ++q)
      if (overlapVolume(x.enc.keepouts()[q].hull, *slab) > 1e-6)
        lp.body.removed.push_back(
            ExportOperand{"keep-out " + std::to_string(q), x.enc.keepouts()[q].hull, -1});
    out.plans.push_back(std::move(lp));
    out.lidOfPlan.push_back(int(i));
  }
  return out;
}

// ---- The placed parts (for the bosses' collision tests).
std::vector<PlacedComponent> placedParts(const Device& device, const std::vector<const Placement*>& placed) {
  std::vector<PlacedComponent> parts(placed.size());
  for (size_t c = 0; c < placed.size(); ++c) {
    const Placement& p = *placed[c];
    std::vector<Vec3> path = p.path;
    if (path.empty() || (path.back() - p.position).norm() > 1e-9) path.push_back(p.position);
    placeComponent(device, int(c), p.position, p.rotation, path, ComponentMount{}, parts[c]);
  }
  return parts;
}

// ---- Mount pieces, grown by fuseOverlap (so that touching pieces overlap and fuse, rather than
// meet along an edge) and clipped to the hull.
void addMountPieces(const ExportContext& x, const Design& design, BodyPlan& encl,
                    std::vector<std::string>& warnings) {
  for (size_t c = 0; c < x.device.components.size(); ++c) {
    const Component& comp = x.device.components[c];
    const auto& pieces = c < design.mounts.size() ? design.mounts[c].pieces : std::vector<MountPiece>{};
    if (comp.mount && pieces.empty())
      warnings.push_back("component " + quoted(x.device, int(c)) + " needs a mount but the design has none");
    for (size_t k = 0; k < pieces.size(); ++k) {
      Halfspaces h = planesOf(pieces[k].solid);
      for (auto& d : h.d) d += kFuseOverlap;
      h.add(x.hullH);
      // A clip's pieces (a cradle and two cheeks, Holding::Clip) print like any mount piece.
      const char* kind = comp.effectiveHolding() == Holding::Clip ? "clip of " : "mount of ";
      std::string what = kind + quoted(x.device, int(c)) + " piece " + std::to_string(k + 1);
      auto s = solidOf(h);
      if (!s) {
        warnings.push_back(what + " lies outside the enclosure; left out");
        continue;
      }
      if (s->volume < 0.999 * pieces[k].solid.volume())
        warnings.push_back(what + " leaves the enclosure; clipped");
      encl.body.added.push_back(ExportOperand{what, std::move(*s), int(c)});
    }
  }
}

// ---- Pilot holes for the part screws: from the head down to the tip (and pilotExtraDepth
// further, as far as the inner volume allows).
void addPilotHoles(const ExportContext& x, BodyPlan& encl) {
  for (size_t c = 0; c < x.parts.size(); ++c) {
    const PlacedComponent& pc = x.parts[c];
    for (size_t k = 0; k < pc.fasteners.size(); ++k) {
      const PlacedFastener& f = pc.fasteners[k];
      double extra = x.opt.pilotExtraDepth;
      for (size_t g = 0; g < x.faces.size() && extra > 0; ++g) { // keep the bottom in the inner volume
        double nu = x.faces[g].normal.dot(f.dir);
        if (nu > 1e-12)
          extra = std::min(extra, (x.enc.innerOffset(g) - f.radius - x.faces[g].normal.dot(f.tip)) / nu);
      }
      extra = std::max(0.0, extra);
      auto hole = roundPrism(f.head, f.tip + extra * f.dir, x.opt.pilotFactor * f.radius, x.opt.holeSegments);
      if (!hole) continue;
      encl.body.removed.push_back(
          ExportOperand{"pilot hole of " + quoted(x.device, int(c)) + " screw " + std::to_string(k + 1),
                        std::move(*hole), int(c)});
    }
  }
}

// ---- Port openings: every port box crossing a wall (solid or lid) gets a clearance hole
// through that wall, along the world axis closest to the wall's normal.
std::vector<ExportOperand> portOpenings(const ExportContext& x) {
  std::vector<ExportOperand> openings;
  for (size_t c = 0; c < x.parts.size(); ++c) {
    const PlacedComponent& pc = x.parts[c];
    for (size_t b = 0; b < pc.boxes.size(); ++b) {
      if (!pc.isPort[b]) continue;
      const Aabb& box = pc.boxes[b];
      for (size_t g = 0; g < x.faces.size(); ++g) {
        const Vec3& n = x.faces[g].normal;
        // Crossing: the box (less the checker's 0.05 mm of touching) enters the wall's slab.
        Halfspaces cross = boxPlanes(box.inflated(-0.05));
        cross.add(x.hullH);
        cross.add(-n, -(x.faces[g].offset - x.t));
        if (!solidOf(cross)) continue;
        int axis = 0;
        for (int a = 1; a < 3; ++a)
          if (std::abs(n[a]) > std::abs(n[axis])) axis = a;
        Aabb hole = box.inflated(x.opt.portClearance);
        if (n[axis] > 0)
          hole.hi[axis] = std::max(hole.hi[axis], x.hb.hi[axis] + 2.0);
        else
          hole.lo[axis] = std::min(hole.lo[axis], x.hb.lo[axis] - 2.0);
        Halfspaces h = boxPlanes(hole);
        h.add(-n, -(x.faces[g].offset - x.t - x.opt.portClearance)); // the wall only: mounts inside stay
        auto s = solidOf(h);
        if (!s) continue;
        // A panel part's bushing hole: the wall it clamps with its nut (Holding::Panel).
        const bool panel = x.device.components[c].effectiveHolding() == Holding::Panel;
        std::string what = (panel ? "panel hole for " : "opening for ") + quoted(x.device, int(c)) +
                           " port box " + std::to_string(b + 1) + (x.faces[g].isLid ? " (in a lid)" : "");
        openings.push_back(ExportOperand{what, std::move(*s), int(c)});
      }
    }
  }
  return openings;
}

// ---- Access openings (spec rule 6): each access corridor, B (the port box grown by the access
// clearance across d) swept along d until it is outside the hull, grown across d by accessMargin,
// from B's back face to past the hull's bounds. A valid design keeps every part, screw and mount piece
// out of the corridor, so the cut takes only walls, lids and keep-out walls (and the bosses and
// gussets of the export keep out of it).
std::vector<ExportOperand> accessOpenings(const ExportContext& x) {
  std::vector<ExportOperand> out;
  for (const PlacedComponent& pc : x.parts) {
    const Component& comp = x.device.components[size_t(pc.component)];
    for (const PlacedAccess& a : pc.access) {
      const int axis = std::abs(a.dir.x()) > 0.5 ? 0 : std::abs(a.dir.y()) > 0.5 ? 1 : 2;
      Aabb o = a.grown.inflated(x.opt.accessMargin);
      o.lo[axis] = a.grown.lo[axis];
      o.hi[axis] = a.grown.hi[axis];
      if (a.dir[axis] > 0)
        o.hi[axis] = std::max(o.hi[axis], x.hb.hi[axis] + 2.0);
      else
        o.lo[axis] = std::min(o.lo[axis], x.hb.lo[axis] - 2.0);
      auto s = solidOf(boxPlanes(o));
      if (!s) continue;
      out.push_back(ExportOperand{"access opening for " + quoted(x.device, pc.component) + " " +
                                      comp.boxLabel(size_t(a.box)),
                                  std::move(*s), pc.component});
    }
  }
  return out;
}

// ---- Lid bosses: in each corner of a lid opening between two solid walls, a column hanging
// from the rim, as long as the parts, their paths and their screws leave room for.

// A corner of a lid's opening, in the lid plane: the two walls' inward directions m and their
// lines m . x = q at the rim, and the boss axis where it meets the rim.
struct RimCorner {
  Vec3 m[2];
  double q[2];
  Vec3 axisTop;
};

// The corners of lid face f's opening between two solid (not lid) walls, rim at n . x = top.
std::vector<RimCorner> rimCorners(const ExportContext& x, int f, double top) {
  const Vec3 n = x.faces[size_t(f)].normal;
  // The opening's outline: a thin slice of the hollow just below the rim.
  Halfspaces slice;
  for (size_t g = 0; g < x.faces.size(); ++g)
    if (int(g) != f) slice.add(x.faces[g].normal, x.faces[g].offset - x.t);
  slice.add(n, top);
  slice.add(-n, -(top - 1.0));
  auto sl = solidOf(slice);
  if (!sl) return {};
  std::vector<RimCorner> corners;
  const double eps = 1e-6 * (1.0 + x.enc.diameter());
  for (const Vec3& v : sl->vertices) {
    if (std::abs(n.dot(v) - top) > eps) continue;
    std::vector<int> active;
    for (size_t g = 0; g < x.faces.size(); ++g)
      if (int(g) != f && std::abs(x.faces[g].normal.dot(v) - (x.faces[g].offset - x.t)) < eps)
        active.push_back(int(g));
    if (active.size() != 2 || x.faces[size_t(active[0])].isLid || x.faces[size_t(active[1])].isLid) continue;
    // The walls' directions within the lid plane, and their lines at the rim.
    RimCorner k;
    bool okm = true;
    for (int s = 0; s < 2; ++s) {
      const EnclosureFace& w = x.faces[size_t(active[size_t(s)])];
      Vec3 p = w.normal - w.normal.dot(n) * n;
      double len = p.norm();
      if (len < 1e-6) okm = false;
      k.m[s] = p / len;
      k.q[s] = (w.offset - x.t - w.normal.dot(n) * top) / len;
    }
    if (!okm) continue;
    const double w = x.opt.bossWidth;
    if (!meet(k.m[0], k.m[1], n, Vec3(k.q[0] - 0.5 * w, k.q[1] - 0.5 * w, top), k.axisTop)) continue;
    corners.push_back(k);
  }
  return corners;
}

// A boss at one corner with its screw holes: the longest of bossLengths that is clear.
struct CornerBoss {
  ConvexHull boss, pilot, through; // the column, its pilot hole, the lid's through hole
  double length = 0.0, pilotDepth = 0.0;
};

std::optional<CornerBoss> fitCornerBoss(const ExportContext& x,
                                        const exportdetail::PrintedClearance& clearance, const RimCorner& k,
                                        const Vec3& n, double top) {
  const double bite = std::min(1.0, 0.5 * x.t);
  const double w = x.opt.bossWidth;
  for (double L : x.opt.bossLengths) {
    Halfspaces h = x.hullH; // the top reaches into the lid's room, which is cut off at the end
    for (int s = 0; s < 2; ++s) {
      h.add(k.m[s], k.q[s] + bite);
      h.add(-k.m[s], -(k.q[s] - w));
    }
    h.add(n, top + 0.5);
    h.add(-n, -(top - L));
    Vec3 hint = k.axisTop - 0.5 * L * n;
    auto boss = solidOf(h, &hint);
    if (!boss) continue;
    if (!clearance.clear(*boss, -1)) continue; // parts, paths, screws, access corridors, keep-outs
    const double pilotDepth = L - 1.0;
    auto pilot = roundPrism(k.axisTop + 1.0 * n, k.axisTop - pilotDepth * n,
                            x.opt.pilotFactor * x.opt.lidScrewRadius, x.opt.holeSegments);
    auto through = roundPrism(k.axisTop + (x.t + 1.0) * n, k.axisTop - 1.0 * n,
                              x.opt.lidScrewRadius + x.opt.lidHoleClearance, x.opt.holeSegments);
    if (!pilot || !through) continue;
    return CornerBoss{std::move(*boss), std::move(*pilot), std::move(*through), L, pilotDepth};
  }
  return std::nullopt;
}

void addLidBosses(const ExportContext& x, const exportdetail::PrintedClearance& clearance,
                  const std::vector<int>& lidFace, LidPlates& lids, BodyPlan& encl, ExportResult& res) {
  for (size_t li = 0; li < lids.plans.size(); ++li) {
    const int lidIdx = lids.lidOfPlan[li];
    const int f = lidFace[size_t(lidIdx)];
    const Vec3 n = x.faces[size_t(f)].normal;
    const double top = x.faces[size_t(f)].offset - x.t; // the rim: where the lid rests
    int made = 0;
    for (const RimCorner& k : rimCorners(x, f, top)) {
      auto b = fitCornerBoss(x, clearance, k, n, top);
      if (!b) continue;
      std::string tag = "lid_" + std::to_string(lidIdx) + " screw " + std::to_string(made + 1);
      encl.body.added.push_back(ExportOperand{"boss for " + tag, std::move(b->boss), -1});
      encl.body.removed.push_back(ExportOperand{"pilot hole for " + tag, std::move(b->pilot), -1});
      lids.plans[li].body.removed.push_back(ExportOperand{"hole for " + tag, std::move(b->through), -1});
      res.lidScrews.push_back(LidScrew{lidIdx, k.axisTop, -n, b->length, b->pilotDepth});
      ++made;
    }
    if (made == 0)
      res.warnings.push_back("lid_" + std::to_string(lidIdx) +
                             ": no corner has room for a screw boss; hold the lid with tape or glue");
  }
}

// ---- The booleans: each body's steps in order, cancellable between steps, then rounded to the
// STL's floats. Progress runs over [from, to] of the whole export.
struct ProgressSpan {
  const ExportOptions& opt;
  double from = 0.0, to = 1.0;
  size_t total = 0, done = 0;
  void report(const std::string& stage) const {
    if (opt.progress) opt.progress(from + (to - from) * (total ? double(done) / double(total) : 1.0), stage);
  }
};

Status evaluateBody(BodyPlan& p, ProgressSpan& span, ExportResult& res) {
  const ExportOptions& opt = span.opt;
  if (opt.cancel && !opt.cancel->checkpoint()) return Status::error(ErrorKind::Cancelled, "export cancelled");
  span.report("building " + p.body.name);
  auto mesh = exportdetail::evaluateBooleans(operandMesh(p.body.start.solid), p.steps, [&](size_t i) {
    ++span.done;
    span.report(p.steps[i].what);
    return !(opt.cancel && !opt.cancel->checkpoint());
  });
  if (!mesh) return mesh.status();
  res.booleanOps += p.steps.size();
  p.body.mesh = roundToFloat(mesh.value());
  p.body.volume = p.body.mesh.volume();
  p.body.pieces = p.body.mesh.connectedPieces();
  if (p.body.mesh.empty())
    return Status::error(ErrorKind::Internal, "export: " + p.body.name + " came out empty");
  return Status::ok();
}

Status evaluateBodies(std::vector<BodyPlan*>& plans, ProgressSpan span, ExportResult& res) {
  for (auto* p : plans) {
    planSteps(*p, span.opt.batchDisjoint);
    span.total += p->steps.size();
  }
  for (auto* p : plans)
    if (Status s = evaluateBody(*p, span, res); !s) return s;
  return Status::ok();
}

// ---- Print orientation (issue 14): the candidates of a body, natural ones first (the enclosure
// open side up, a lid outer face down), then the six axis directions.
std::vector<PrintOrientation> orientationCandidates(const ExportContext& x, const std::vector<int>& lidFace,
                                                    int lid) {
  std::vector<PrintOrientation> c;
  auto add = [&](const Vec3& down, const std::string& label) {
    for (const auto& o : c)
      if (o.down.dot(down) > 1.0 - 1e-9) return;
    c.push_back(PrintOrientation{down, label, {}});
  };
  if (lid >= 0) {
    const Vec3 n = x.faces[size_t(lidFace[size_t(lid)])].normal;
    add(n, "outer face down");
    add(-n, "outer face up");
  } else {
    for (size_t i = 0; i < lidFace.size(); ++i)
      if (lidFace[i] >= 0)
        add(-x.faces[size_t(lidFace[i])].normal, "open side up (lid_" + std::to_string(i) + " up)");
    for (size_t i = 0; i < lidFace.size(); ++i)
      if (lidFace[i] >= 0) add(x.faces[size_t(lidFace[i])].normal, "lid_" + std::to_string(i) + " side down");
  }
  return withAxisCandidates(std::move(c));
}

// The support area of `mesh` in orientation `down`, by the added operand it lies on (the centroid of
// each triangle that needs support on the operand's boundary); what lies on none is the body's own.
struct SupportShare {
  std::vector<double> byAdded;
  double own = 0.0;
};

SupportShare supportByOperand(const TriangleMesh& mesh, const Vec3& down,
                              const std::vector<ExportOperand>& added, const OverhangOptions& opt) {
  SupportShare share;
  share.byAdded.assign(added.size(), 0.0);
  const double lowest = lowestAlong(mesh, down);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!needsSupport(mesh, t, down, lowest, opt)) continue;
    const auto& tri = mesh.triangles[t];
    const Vec3 c =
        (mesh.vertices[size_t(tri[0])] + mesh.vertices[size_t(tri[1])] + mesh.vertices[size_t(tri[2])]) / 3.0;
    const double area = triangleArea(mesh, t);
    bool owned = false;
    for (size_t j = 0; j < added.size() && !owned; ++j) {
      const ConvexHull& h = added[j].solid;
      double excess = -kInf;
      for (size_t k = 0; k < h.planeNormals.size(); ++k)
        excess = std::max(excess, h.planeNormals[k].dot(c) - h.planeOffsets[k]);
      if (std::abs(excess) < 1e-3) {
        share.byAdded[j] += area;
        owned = true;
      }
    }
    if (!owned) share.own += area;
  }
  return share;
}

void choosePrintOrientation(const ExportContext& x, const std::vector<int>& lidFace, int lid, ExportBody& b) {
  b.print.candidates = orientationCandidates(x, lidFace, lid);
  size_t k = chooseOrientation(b.mesh, b.print.candidates, x.opt.orientation);
  b.print.chosen = b.print.candidates[k];
  b.print.supportBefore = b.print.chosen.area.support;
}

// Gussets under the added operands that need support in the chosen orientation. True when any was
// made (the body must be built again).
bool addGussets(const ExportContext& x, const exportdetail::PrintedClearance& clearance, BodyPlan& p,
                std::vector<std::string>& why) {
  const Vec3 down = p.body.print.chosen.down;
  SupportShare share = supportByOperand(p.body.mesh, down, p.body.added, x.opt.orientation.overhang);
  exportdetail::GussetOptions gopt;
  gopt.maxOverhangDeg = x.opt.gussetMaxOverhangDeg;
  why.assign(p.body.added.size(), "");
  bool any = false;
  for (size_t j = 0; j < p.body.added.size(); ++j) {
    if (share.byAdded[j] < 0.01) continue;
    ExportOperand& op = p.body.added[j];
    auto g = exportdetail::gussetUnder(op.solid, down, x.device, clearance, op.component, why[j], gopt);
    if (!g) continue;
    op.solid = std::move(*g);
    op.what += " with a gusset";
    op.gusset = true;
    ++p.body.print.gussets;
    any = true;
  }
  return any;
}

void measureFinal(const ExportContext& x, const std::vector<std::string>& why, ExportBody& b) {
  for (auto& c : b.print.candidates) c.area = overhangArea(b.mesh, c.down, x.opt.orientation.overhang);
  for (const auto& c : b.print.candidates)
    if (c.down.dot(b.print.chosen.down) > 1.0 - 1e-9) b.print.chosen = c;
  if (b.print.gussets == 0) b.print.supportBefore = b.print.chosen.area.support;
  SupportShare share = supportByOperand(b.mesh, b.print.chosen.down, b.added, x.opt.orientation.overhang);
  b.print.remaining.clear();
  for (size_t j = 0; j < b.added.size(); ++j)
    if (share.byAdded[j] >= 0.01)
      b.print.remaining.push_back(SupportNeed{
          b.added[j].what, share.byAdded[j], j < why.size() && !why[j].empty() ? why[j] : "no gusset tried"});
  if (share.own >= 0.01)
    b.print.remaining.push_back(
        SupportNeed{"the body's own surfaces (hole and opening tops, ceilings)", share.own, ""});
  b.printRotation = printRotation(b.print.chosen.down);
}

} // namespace

Result<ExportResult> buildPrintable(const Device& device, const Design& design, const ExportOptions& opt) {
  auto t0 = std::chrono::steady_clock::now();
  auto placed = checkedPlacements(device, design, opt);
  if (!placed) return placed.status();

  ExportResult res;
  const Enclosure& enc = device.enclosure;
  ExportContext x{device, opt, enc, enc.faces(), enc.wallThickness(), enc.bounds(), {}, {}};
  for (const auto& f : x.faces) x.hullH.add(f.normal, f.offset);
  const std::vector<int> lidFace = lidFaces(enc, res.warnings);
  auto enclosure = enclosureBody(x);
  if (!enclosure) return enclosure.status();
  BodyPlan& encl = enclosure.value();
  LidPlates lids = lidPlates(x, lidFace, res.warnings);
  x.parts = placedParts(device, placed.value());
  const exportdetail::PrintedClearance clearance(device, x.parts);

  addMountPieces(x, design, encl, res.warnings);
  addPilotHoles(x, encl);
  std::vector<ExportOperand> openings = portOpenings(x);
  addLidBosses(x, clearance, lidFace, lids, encl, res);
  // Openings go into every body they cut (a port by a lid edge cuts the lid and the wall).
  for (auto& o : openings) {
    if (overlapVolume(o.solid, enc.hull()) > 1e-6) encl.body.removed.push_back(o);
    for (auto& lp : lids.plans)
      if (overlapVolume(o.solid, lp.body.start.solid) > 1e-6) lp.body.removed.push_back(o);
  }
  for (auto& o : accessOpenings(x)) {
    if (overlapVolume(o.solid, enc.hull()) > 1e-6) encl.body.opened.push_back(o);
    for (auto& lp : lids.plans)
      if (overlapVolume(o.solid, lp.body.start.solid) > 1e-6) lp.body.opened.push_back(o);
  }
  for (auto& c : lids.cutters) encl.body.removed.push_back(std::move(c));

  // Extension point (issue 15): mount kinds that are not fused into the enclosure (a clip printed
  // apart, a panel part held by a nut through a wall) would add their own bodies here, or cuts in
  // encl.body.removed; every body in `plans` is built, oriented, reported and written alike.
  std::vector<BodyPlan*> plans{&encl};
  std::vector<int> lidOf{-1};
  for (size_t i = 0; i < lids.plans.size(); ++i) {
    plans.push_back(&lids.plans[i]);
    lidOf.push_back(lids.lidOfPlan[i]);
  }
  const bool gussets = opt.gussets;
  if (Status s = evaluateBodies(plans, ProgressSpan{opt, 0.0, gussets ? 0.7 : 1.0}, res); !s) return s;
  for (size_t i = 0; i < plans.size(); ++i) choosePrintOrientation(x, lidFace, lidOf[i], plans[i]->body);

  // Gussets where a mount piece or a boss would need support, then those bodies once more.
  std::vector<std::vector<std::string>> why(plans.size());
  std::vector<BodyPlan*> again;
  if (gussets)
    for (size_t i = 0; i < plans.size(); ++i)
      if (addGussets(x, clearance, *plans[i], why[i])) again.push_back(plans[i]);
  if (Status s = evaluateBodies(again, ProgressSpan{opt, gussets ? 0.7 : 1.0, 1.0}, res); !s) return s;
  if (opt.progress) opt.progress(1.0, "done");

  for (size_t i = 0; i < plans.size(); ++i) {
    ExportBody& b = plans[i]->body;
    measureFinal(x, why[i], b);
    if (b.pieces > 1)
      res.warnings.push_back(
          b.name + " has " + std::to_string(b.pieces) +
          " separate pieces: a mount piece does not reach a wall, or a cut splits the body");
    res.bodies.push_back(std::move(b));
  }
  if (opt.checkAccessRays) {
    std::vector<const TriangleMesh*> meshes;
    for (const auto& b : res.bodies) meshes.push_back(&b.mesh);
    res.access = castAccessRays(device, design, meshes);
    for (const auto& a : res.access)
      if (a.blocked > 0)
        res.warnings.push_back(a.port + ": " + std::to_string(a.blocked) + " of " + std::to_string(a.rays) +
                               " rays from the port face hit the print (its access path is not open)");
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

Design designWithGussets(const Design& design, const ExportResult& result) {
  Design out = design;
  for (const auto& b : result.bodies)
    for (const auto& op : b.added) {
      if (!op.gusset || op.component < 0) continue;
      auto poly = Polytope::fromPoints(op.solid.vertices);
      if (!poly) continue;
      if (out.mounts.size() <= size_t(op.component)) out.mounts.resize(size_t(op.component) + 1);
      MountPiece piece;
      piece.solid = std::move(poly).value();
      out.mounts[size_t(op.component)].pieces.push_back(std::move(piece));
    }
  return out;
}

namespace {

// The 3MF layout: every body turned for printing (its chosen orientation, the long side along y),
// resting on the bed, in rows from the bed's front left corner, 10 mm apart.
std::vector<ThreeMfObject> layOut(const std::vector<ExportBody>& bodies, const ExportOptions& opt,
                                  std::vector<std::string>& warnings) {
  const double gap = 10.0;
  std::vector<ThreeMfObject> objects;
  double x = gap, y = gap, rowDepth = 0.0;
  for (const auto& b : bodies) {
    ThreeMfObject o;
    o.name = b.name;
    o.mesh = b.mesh;
    Mat3 turn = b.printRotation;
    Aabb rb;
    for (const auto& v : o.mesh.vertices) rb.extend(turn * v);
    if (rb.size().x() > rb.size().y())
      turn = Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()).toRotationMatrix() * turn;
    for (auto& v : o.mesh.vertices) v = turn * v;
    const Aabb bb = o.mesh.bounds();
    const Vec3 size = bb.size();
    if (x > gap && x + size.x() > opt.bedX) { // next row
      x = gap;
      y += rowDepth + gap;
      rowDepth = 0.0;
    }
    if (x + size.x() > opt.bedX || y + size.y() > opt.bedY)
      warnings.push_back(b.name + " does not fit on the " + formatMm(opt.bedX) + " x " + formatMm(opt.bedY) +
                         " bed beside the others; move it to a plate of its own in the slicer");
    const Vec3 shift(x - bb.lo.x(), y - bb.lo.y(), -bb.lo.z());
    for (auto& v : o.mesh.vertices) v += shift;
    x += size.x() + gap;
    rowDepth = std::max(rowDepth, size.y());
    objects.push_back(std::move(o));
  }
  return objects;
}

} // namespace

Status writePrintable(ExportResult& result, const std::string& dir, const ExportOptions& opt) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::error(ErrorKind::Io, "cannot create '" + dir + "': " + ec.message());
  if (!std::filesystem::is_directory(dir, ec))
    return Status::error(ErrorKind::Io, "'" + dir + "' is not a directory");
  result.files.clear();
  for (const auto& b : result.bodies) {
    std::string path = (std::filesystem::path(dir) / (b.name + ".stl")).string();
    Status st = writeBinaryStl(path, b.mesh, "Mountwise " + b.name + ", binary STL, millimetres");
    if (!st) return st;
    result.files.push_back(path);
  }
  if (opt.write3mf) {
    std::string path = (std::filesystem::path(dir) / "print.3mf").string();
    Status st = writeFileAtomic(path, threeMf(layOut(result.bodies, opt, result.warnings)));
    if (!st) return st;
    result.files.push_back(path);
  }
  return Status::ok();
}

} // namespace mw
