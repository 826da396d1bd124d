// The concave-import side of the CGAL adapter (core/export/convex_pieces.h): exact Nef polyhedra
// for hull minus mesh, cut into convex pieces by CGAL::convex_decomposition_3. Kept apart from
// core/export/cgal_booleans.cpp because the Nef headers are the slowest to compile of all CGAL; the
// two are the only translation units that include CGAL (docs/architecture.md).
#include "core/export/convex_pieces.h"

#include "core/base/assert.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Nef_polyhedron_3.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/convex_decomposition_3.h>
#include <CGAL/convex_hull_3.h>

#include <array>
#include <exception>
#include <map>

namespace mw::exportdetail {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = K::Point_3;
using Polyhedron = CGAL::Polyhedron_3<K>;
using Nef = CGAL::Nef_polyhedron_3<K>;

struct Solid {
  std::vector<Point> points; // distinct corners
  Nef mesh, hull;
};

// The closed mesh and its convex hull as Nef polyhedra; a message when the corners do not make a
// closed, non-self-intersecting 2-manifold.
Result<Solid> solidOf(const std::vector<Vec3>& corners) {
  MW_ASSERT(corners.size() % 3 == 0, "corners come three to a triangle");
  Solid s;
  std::map<std::array<double, 3>, size_t> index;
  std::vector<std::vector<size_t>> polygons;
  polygons.reserve(corners.size() / 3);
  for (size_t t = 0; t < corners.size(); t += 3) {
    std::vector<size_t> poly;
    for (size_t k = 0; k < 3; ++k) {
      const Vec3& c = corners[t + k];
      auto [it, fresh] = index.try_emplace({c.x(), c.y(), c.z()}, s.points.size());
      if (fresh) s.points.emplace_back(c.x(), c.y(), c.z());
      poly.push_back(it->second);
    }
    polygons.push_back(std::move(poly));
  }
  if (s.points.size() < 4) return Status::badInput("the mesh has fewer than 4 distinct vertices");
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons) && !PMP::orient_polygon_soup(s.points, polygons))
    return Status::badInput("the mesh is not a 2-manifold surface (an edge has more than two triangles, "
                            "or triangles meet at a single vertex)");
  Polyhedron p;
  PMP::polygon_soup_to_polygon_mesh(s.points, polygons, p);
  if (!CGAL::is_closed(p)) return Status::badInput("the mesh is not closed (it has a border or a hole)");
  if (PMP::does_self_intersect(p)) return Status::badInput("the mesh intersects itself");
  if (!PMP::is_outward_oriented(p)) PMP::reverse_face_orientations(p);
  s.mesh = Nef(p);
  Polyhedron h;
  CGAL::convex_hull_3(s.points.begin(), s.points.end(), h);
  s.hull = Nef(h);
  return s;
}

double volumeOf(Polyhedron p) {
  PMP::triangulate_faces(p);
  return CGAL::to_double(PMP::volume(p));
}

// The marked volumes of `n` (destroyed: decomposed in place), as convex polyhedra.
std::vector<Polyhedron> convexPieces(Nef& n) {
  CGAL::convex_decomposition_3(n);
  std::vector<Polyhedron> out;
  auto ci = n.volumes_begin();
  for (++ci; ci != n.volumes_end(); ++ci) // the first volume is the unbounded outside
    if (ci->mark()) {
      Polyhedron p;
      n.convert_inner_shell_to_polyhedron(ci->shells_begin(), p);
      out.push_back(std::move(p));
    }
  return out;
}

double volumeOf(Nef n) {
  double v = 0;
  for (const Polyhedron& p : convexPieces(n)) v += volumeOf(p);
  return v;
}

Nef nefOfHull(const std::vector<Vec3>& points) {
  std::vector<Point> pts;
  for (const Vec3& v : points) pts.emplace_back(v.x(), v.y(), v.z());
  Polyhedron h;
  CGAL::convex_hull_3(pts.begin(), pts.end(), h);
  return Nef(h);
}

} // namespace

Result<HullMinusMesh> convexPiecesOfHullMinusMesh(const std::vector<Vec3>& corners) {
  try {
    auto s = solidOf(corners);
    if (!s) return s.status();
    HullMinusMesh out;
    out.hullVolume = volumeOf(s->hull);
    out.meshVolume = volumeOf(s->mesh);
    Nef notch = (s->hull - s->mesh).regularization();
    for (const Polyhedron& p : convexPieces(notch)) {
      std::vector<Vec3> pts;
      for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v)
        pts.emplace_back(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()),
                         CGAL::to_double(v->point().z()));
      out.pieces.push_back(std::move(pts));
      out.pieceVolumes.push_back(volumeOf(p));
    }
    return out;
  } catch (const std::exception& e) {
    return Status::error(ErrorKind::Internal, std::string("CGAL failed on hull minus mesh: ") + e.what());
  }
}

Result<CoverVolumes> coverOfHullMinusMesh(const std::vector<Vec3>& corners,
                                          const std::vector<std::vector<Vec3>>& keepouts) {
  try {
    auto s = solidOf(corners);
    if (!s) return s.status();
    Nef cover;
    for (const auto& k : keepouts) cover = cover + nefOfHull(k);
    CoverVolumes out;
    out.meshCovered = volumeOf((s->mesh * cover).regularization());
    out.notchUncovered = volumeOf(((s->hull - s->mesh) - cover).regularization());
    return out;
  } catch (const std::exception& e) {
    return Status::error(ErrorKind::Internal,
                         std::string("CGAL failed measuring the keep-outs: ") + e.what());
  }
}

} // namespace mw::exportdetail
