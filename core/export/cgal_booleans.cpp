// The CGAL adapter: the only translation unit of Mountwise that includes CGAL.
//
// Booleans: Polygon Mesh Processing corefinement on Surface_mesh with the exact-constructions
// kernel (Epeck), so that the intersection points of one step are exact inputs of the next and a
// chain of booleans cannot drift into self-intersections; the result is rounded to doubles once.
// Checks: the same mesh in doubles (Epick) through is_closed, does_self_intersect,
// is_outward_oriented, does_bound_a_volume and volume. Every CGAL exception becomes a Status.
#include "core/export/mesh_booleans.h"
#include "core/export/printable_export.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <exception>
#include <iterator>
#include <map>

namespace mw {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using ExactK = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<ExactK::Point_3>;
using FastK = CGAL::Exact_predicates_inexact_constructions_kernel;
using FastMesh = CGAL::Surface_mesh<FastK::Point_3>;

// Builds a Surface_mesh; false when a triangle cannot be added (an edge with more than two
// faces, or two faces disagreeing on orientation).
template <typename Mesh>
bool toSurfaceMesh(const TriangleMesh& in, Mesh& out) {
  using Point = typename Mesh::Point;
  using VI = typename Mesh::Vertex_index;
  out.clear();
  out.reserve(in.vertices.size(), 3 * in.triangles.size() / 2, in.triangles.size());
  std::vector<VI> vs;
  vs.reserve(in.vertices.size());
  for (const auto& v : in.vertices) vs.push_back(out.add_vertex(Point(v.x(), v.y(), v.z())));
  for (const auto& t : in.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
    if (out.add_face(vs[size_t(t[0])], vs[size_t(t[1])], vs[size_t(t[2])]) == Mesh::null_face()) return false;
  }
  return true;
}

TriangleMesh fromExact(const ExactMesh& m) {
  TriangleMesh out;
  std::map<ExactMesh::Vertex_index, int> index;
  out.vertices.reserve(m.number_of_vertices());
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    index[v] = int(out.vertices.size());
    out.vertices.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  out.triangles.reserve(m.number_of_faces());
  for (auto f : m.faces()) {
    std::array<int, 3> t{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      if (k < 3) t[size_t(k)] = index[v];
      ++k;
    }
    if (k == 3) out.triangles.push_back(t);
  }
  return out;
}

// Cuts the lazy-evaluation history so that long chains do not keep every intermediate alive.
void makeExact(ExactMesh& m) {
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    CGAL::exact(p.x());
    CGAL::exact(p.y());
    CGAL::exact(p.z());
  }
}

} // namespace

namespace exportdetail {

Result<TriangleMesh> evaluateBooleans(const TriangleMesh& start, const std::vector<BoolStep>& steps,
                                      const std::function<bool(size_t)>& afterStep) {
  std::string stage = "reading the starting solid";
  try {
    ExactMesh acc;
    if (!toSurfaceMesh(start, acc))
      return Status::error(ErrorKind::Internal, "CGAL: the starting solid is not a manifold triangle mesh");
    for (size_t i = 0; i < steps.size(); ++i) {
      const BoolStep& s = steps[i];
      stage = (s.op == BoolOp::Union ? "adding " : "cutting ") + s.what;
      if (s.operand.empty()) continue;
      ExactMesh operand;
      if (!toSurfaceMesh(s.operand, operand))
        return Status::error(ErrorKind::Internal, "CGAL: " + s.what + " is not a manifold triangle mesh");
      bool ok = s.op == BoolOp::Union ? PMP::corefine_and_compute_union(acc, operand, acc)
                                      : PMP::corefine_and_compute_difference(acc, operand, acc);
      if (!ok)
        return Status::error(ErrorKind::Internal,
                             "CGAL: " + stage +
                                 " would leave a non-manifold edge or vertex (two solids touching "
                                 "along an edge or at a point); nudge the part or the mount");
      makeExact(acc);
      if (afterStep && !afterStep(i)) return Status::error(ErrorKind::Cancelled, "export cancelled");
    }
    stage = "rounding the result to doubles";
    return fromExact(acc);
  } catch (const std::exception& e) {
    return Status::error(ErrorKind::Internal, "CGAL failed while " + stage + ": " + e.what());
  } catch (...) {
    return Status::error(ErrorKind::Internal, "CGAL failed while " + stage + " (unknown exception)");
  }
}

} // namespace exportdetail

MeshCheck checkMesh(const TriangleMesh& mesh) {
  MeshCheck c;
  c.triangles = mesh.triangles.size();
  try {
    FastMesh m;
    if (!toSurfaceMesh(mesh, m)) {
      c.problem = "not a manifold mesh: an edge has more than two triangles, two triangles disagree on "
                  "orientation, or a triangle is degenerate";
      return c;
    }
    std::vector<FastMesh::Halfedge_index> pinched;
    PMP::non_manifold_vertices(m, std::back_inserter(pinched));
    c.manifold = pinched.empty();
    c.closed = CGAL::is_closed(m);
    c.selfIntersects = PMP::does_self_intersect(m);
    auto fcc = m.add_property_map<FastMesh::Face_index, std::size_t>("f:cc", 0).first;
    c.pieces = int(PMP::connected_components(m, fcc));
    if (c.closed) {
      c.outward = PMP::is_outward_oriented(m);
      c.volume = CGAL::to_double(PMP::volume(m));
      if (!c.selfIntersects) c.boundsVolume = PMP::does_bound_a_volume(m);
    }
    if (!c.manifold)
      c.problem = std::to_string(pinched.size()) + " non-manifold vertex(es)";
    else if (!c.closed)
      c.problem = "not closed (the mesh has a border)";
    else if (c.selfIntersects)
      c.problem = "self-intersecting";
    else if (!c.outward)
      c.problem = "inside out (triangles face inward)";
    else if (!c.boundsVolume)
      c.problem = "does not bound a volume";
  } catch (const std::exception& e) {
    c.problem = std::string("CGAL failed while checking the mesh: ") + e.what();
  }
  return c;
}

} // namespace mw
