#include "core/export/concave_import.h"

#include "core/base/format.h"
#include "core/export/convex_pieces.h"
#include "core/geometry/convex_hull.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mw {
namespace {

struct Piece {
  std::vector<Vec3> points; // hull vertices
  double volume = 0;        // of their hull, mm^3
};

constexpr double kNoMerge = std::numeric_limits<double>::infinity();

// The volume the joint hull of a and b adds to them (the pieces are disjoint, so this is what a
// merge gives away, less any overlap with third pieces).
double mergeCost(const Piece& a, const Piece& b, Piece* merged = nullptr) {
  std::vector<Vec3> all = a.points;
  all.insert(all.end(), b.points.begin(), b.points.end());
  auto h = convexHull(all);
  if (!h) return kNoMerge;
  if (merged) {
    merged->points = h->vertices;
    merged->volume = h->volume;
  }
  return h->volume - a.volume - b.volume;
}

// Greedy merging of the cheapest pairs: always while a merge costs at most `free`, and further
// while there are more than `cap` pieces. Costs are cached; ties go to the lowest indices.
class Merger {
public:
  explicit Merger(std::vector<Piece> pieces) : p_(std::move(pieces)) {
    const size_t n = p_.size();
    cost_.assign(n, std::vector<double>(n, kNoMerge));
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j) cost_[i][j] = cost_[j][i] = mergeCost(p_[i], p_[j]);
    alive_.assign(n, true);
  }

  size_t count() const { return size_t(std::count(alive_.begin(), alive_.end(), true)); }

  // The cheapest partner of i (or of every pair when i is npos); false when there is none.
  bool cheapest(size_t i, size_t& a, size_t& b, double& c) const {
    c = kNoMerge;
    for (size_t x = 0; x < p_.size(); ++x) {
      if (!alive_[x] || (i != npos && x != i)) continue;
      for (size_t y = 0; y < p_.size(); ++y)
        if (y != x && alive_[y] && cost_[x][y] < c && (i != npos || y > x)) {
          c = cost_[x][y];
          a = std::min(x, y);
          b = std::max(x, y);
        }
    }
    return c < kNoMerge;
  }

  void merge(size_t a, size_t b) {
    Piece m;
    mergeCost(p_[a], p_[b], &m);
    p_[a] = std::move(m);
    alive_[b] = false;
    for (size_t y = 0; y < p_.size(); ++y)
      if (y != a && alive_[y]) cost_[a][y] = cost_[y][a] = mergeCost(p_[a], p_[y]);
    ++merges;
  }

  void drop(size_t i) {
    alive_[i] = false;
    ++drops;
  }

  void mergeDown(double free, size_t cap) {
    size_t a = 0, b = 0;
    double c = 0;
    while (count() > 1 && cheapest(npos, a, b, c) && (c <= free || count() > cap)) merge(a, b);
  }

  // The smallest living piece under `tiny` is merged into its cheapest partner when that gives away
  // less than the piece holds, else dropped; until none is left.
  void absorbTiny(double tiny) {
    for (;;) {
      size_t s = npos;
      for (size_t i = 0; i < p_.size(); ++i)
        if (alive_[i] && p_[i].volume < tiny && (s == npos || p_[i].volume < p_[s].volume)) s = i;
      if (s == npos) return;
      size_t a = 0, b = 0;
      double c = 0;
      if (cheapest(s, a, b, c) && c < p_[s].volume)
        merge(a, b);
      else
        drop(s);
    }
  }

  std::vector<Piece> result() const {
    std::vector<Piece> out;
    for (size_t i = 0; i < p_.size(); ++i)
      if (alive_[i]) out.push_back(p_[i]);
    return out;
  }

  size_t merges = 0, drops = 0;
  static constexpr size_t npos = size_t(-1);

private:
  std::vector<Piece> p_;
  std::vector<std::vector<double>> cost_;
  std::vector<bool> alive_;
};

std::string percent(double fraction) { return formatNumber(100 * fraction, 3) + "%"; }

} // namespace

Result<Enclosure> enclosureFromConcaveMesh(const std::string& path, const MeshImportOptions& meshOpt,
                                           const ConcaveImportOptions& opt, ConcaveImportReport* report) {
  const std::string where = "'" + path + "': ";
  if (!(opt.minPieceVolume >= 0 && opt.minPieceVolume < 1))
    return Status::badInput(where + "minPieceVolume must be a fraction in [0, 1), not " +
                            formatNumber(opt.minPieceVolume, 4));
  if (!(opt.freeMerge >= 0 && opt.freeMerge < 1) || !(opt.minConcavity >= 0 && opt.minConcavity < 1))
    return Status::badInput(where + "freeMerge and minConcavity must be fractions in [0, 1)");

  ConcaveImportReport rep;
  auto enc = enclosureFromMesh(path, meshOpt, &rep.hull);
  if (!enc) return enc;
  auto convex = [&](std::string why) -> Result<Enclosure> {
    rep.note = std::move(why);
    if (report) *report = rep;
    return enc;
  };
  if (opt.maxKeepouts == 0) return convex("keep-outs are off (at most 0)");
  auto corners = readMeshTriangles(path, meshOpt);
  if (!corners) return corners.status();
  const size_t triangles = corners->size() / 3;
  if (triangles > opt.maxTriangles)
    return convex("the mesh has " + std::to_string(triangles) + " triangles, more than the " +
                  std::to_string(opt.maxTriangles) + " decomposed exactly: took its convex hull");
  // A cheap look first (doubles; meaningful for closed meshes, which are all that are decomposed):
  // most meshes are convex, and exact Nef polyhedra of a dense convex mesh cost seconds for nothing.
  double signedVolume = 0;
  for (size_t t = 0; t + 2 < corners->size(); t += 3) {
    const Vec3 &a = (*corners)[t], &b = (*corners)[t + 1], &c = (*corners)[t + 2];
    signedVolume += a.dot(b.cross(c)) / 6;
  }
  const double quickNotch = std::max(0.0, rep.hull.hullVolume - std::abs(signedVolume));
  if (quickNotch <= opt.minConcavity * rep.hull.hullVolume)
    return convex("the mesh is convex (hull minus mesh is " + percent(quickNotch / rep.hull.hullVolume) +
                  " of the hull)");
  auto split = exportdetail::convexPiecesOfHullMinusMesh(corners.value());
  if (!split) return convex(split.message() + ": took its convex hull");
  const double hullVolume = split->hullVolume;
  rep.meshVolume = split->meshVolume;
  rep.notchVolume = hullVolume - split->meshVolume;
  rep.pieces = split->pieces.size();
  if (rep.notchVolume <= opt.minConcavity * hullVolume || split->pieces.empty())
    return convex("the mesh is convex (hull minus mesh is " + percent(rep.notchVolume / hullVolume) +
                  " of the hull)");
  if (split->pieces.size() > opt.maxPieces)
    return convex("hull minus mesh has " + std::to_string(split->pieces.size()) +
                  " convex pieces, more than the " + std::to_string(opt.maxPieces) +
                  " merged: took its convex hull");

  std::vector<Piece> pieces;
  for (size_t i = 0; i < split->pieces.size(); ++i) {
    auto h = convexHull(split->pieces[i]);
    if (!h) continue; // flat after rounding to doubles: nothing to keep out
    pieces.push_back({h->vertices, h->volume});
  }
  Merger m(std::move(pieces));
  m.mergeDown(opt.freeMerge * hullVolume, opt.maxKeepouts);
  m.absorbTiny(opt.minPieceVolume * hullVolume);
  rep.merged = m.merges;
  rep.dropped = m.drops;

  // The enclosure's own rules (at least 4 points, not flat, cuts into the hull) piece by piece, so
  // that one sliver the rounding flattened does not lose the others.
  const Enclosure& hull = enc.value();
  std::vector<std::vector<Vec3>> keepouts;
  for (const Piece& p : m.result()) {
    if (Enclosure::build(hull.hullPoints(), hull.wallThickness(), hull.lidNormals(), {p.points})) {
      keepouts.push_back(p.points);
    } else {
      ++rep.dropped;
    }
  }
  if (keepouts.empty())
    return convex("no convex piece of hull minus mesh is large enough: took its convex hull");
  auto concave = Enclosure::build(hull.hullPoints(), hull.wallThickness(), hull.lidNormals(), keepouts);
  if (!concave) return Status::badInput(where + concave.message());

  auto cover = exportdetail::coverOfHullMinusMesh(corners.value(), keepouts);
  if (!cover) return Status::badInput(where + cover.message());
  rep.decomposed = true;
  rep.keepouts = keepouts.size();
  rep.givenAway = cover->meshCovered;
  rep.uncovered = cover->notchUncovered;
  if (report) *report = rep;
  return concave;
}

} // namespace mw
