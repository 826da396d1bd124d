#include "core/geometry/hull_simplification.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <algorithm>

namespace mw {
namespace {

struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
};
using HullMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

} // namespace

Result<ConvexHull> simplifyHull(const ConvexHull& hull, const HullSimplificationOptions& opt) {
  MW_ASSERT(opt.maxVertices >= 4, "simplifyHull: maxVertices below 4");
  if (hull.vertices.size() <= opt.maxVertices) return hull;

  HullMesh mesh;
  std::vector<HullMesh::VertexHandle> vh;
  vh.reserve(hull.vertices.size());
  for (const Vec3& v : hull.vertices) vh.push_back(mesh.add_vertex(HullMesh::Point(v.x(), v.y(), v.z())));
  for (const auto& t : hull.triangles) {
    const auto f = mesh.add_face(vh[size_t(t[0])], vh[size_t(t[1])], vh[size_t(t[2])]);
    MW_ASSERT(f.is_valid(), "simplifyHull: the hull is not a closed, consistently oriented mesh");
  }
  OpenMesh::Decimater::DecimaterT<HullMesh> decimater(mesh);
  OpenMesh::Decimater::ModQuadricT<HullMesh>::Handle quadric;
  decimater.add(quadric);
  decimater.module(quadric).unset_max_err(); // no error bound: the vertex count is the budget
  decimater.initialize();
  decimater.decimate_to(opt.maxVertices);
  mesh.garbage_collection();

  std::vector<Vec3> kept;
  kept.reserve(mesh.n_vertices());
  for (const auto v : mesh.vertices()) {
    const HullMesh::Point& p = mesh.point(v);
    kept.emplace_back(p[0], p[1], p[2]);
  }
  // The decimater stops early only where every remaining collapse would break the mesh (never on
  // a closed convex surface with more than 4 vertices); keep the budget regardless.
  if (kept.size() > opt.maxVertices) kept.resize(opt.maxVertices);
  auto out = convexHull(kept, opt.hull);
  if (!out)
    return Status::badInput("simplified to " + std::to_string(opt.maxVertices) +
                            " vertices the hull is flat: " + out.message());
  return out;
}

} // namespace mw
