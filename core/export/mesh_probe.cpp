#include "core/export/mesh_probe.h"

#include "core/model/design.h"
#include "core/model/device.h"
#include "core/model/placed_geometry.h"

#include <algorithm>
#include <cmath>

namespace mw {

MeshProbe::MeshProbe(const std::vector<const TriangleMesh*>& meshes, double cell) : cell_(cell) {
  Aabb all;
  for (const TriangleMesh* m : meshes)
    for (const auto& t : m->triangles) {
      Tri tri{m->vertices[size_t(t[0])], m->vertices[size_t(t[1])], m->vertices[size_t(t[2])]};
      all.extend(tri.a);
      all.extend(tri.b);
      all.extend(tri.c);
      tris_.push_back(tri);
    }
  if (tris_.empty()) return;
  for (int axis = 0; axis < 3; ++axis) {
    AxisGrid& g = grid_[axis];
    const int u[2] = {(axis + 1) % 3, (axis + 2) % 3};
    for (int k = 0; k < 2; ++k) {
      g.lo[k] = all.lo[u[k]];
      g.n[k] = std::max(1, int(std::ceil((all.hi[u[k]] - all.lo[u[k]]) / cell_)) + 1);
    }
    g.cells.assign(size_t(g.n[0]) * size_t(g.n[1]), {});
    for (size_t i = 0; i < tris_.size(); ++i) {
      const Tri& t = tris_[i];
      int from[2], to[2];
      for (int k = 0; k < 2; ++k) {
        double lo = std::min({t.a[u[k]], t.b[u[k]], t.c[u[k]]}),
               hi = std::max({t.a[u[k]], t.b[u[k]], t.c[u[k]]});
        from[k] = std::clamp(int(std::floor((lo - g.lo[k]) / cell_)), 0, g.n[k] - 1);
        to[k] = std::clamp(int(std::floor((hi - g.lo[k]) / cell_)), 0, g.n[k] - 1);
      }
      for (int x = from[0]; x <= to[0]; ++x)
        for (int y = from[1]; y <= to[1]; ++y)
          g.cells[size_t(x) * size_t(g.n[1]) + size_t(y)].push_back(int(i));
    }
  }
}

int MeshProbe::hits(const Vec3& o, int axis, int sign, double minS) const {
  if (tris_.empty()) return 0;
  const AxisGrid& g = grid_[axis];
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const int cx = int(std::floor((o[u] - g.lo[0]) / cell_)), cy = int(std::floor((o[v] - g.lo[1]) / cell_));
  if (cx < 0 || cy < 0 || cx >= g.n[0] || cy >= g.n[1]) return 0;
  int n = 0;
  for (int i : g.cells[size_t(cx) * size_t(g.n[1]) + size_t(cy)]) {
    const Tri& t = tris_[size_t(i)];
    // Edge functions of the projected triangle at the ray's (u, v).
    auto edge = [&](const Vec3& p, const Vec3& q) {
      return (q[u] - p[u]) * (o[v] - p[v]) - (q[v] - p[v]) * (o[u] - p[u]);
    };
    const double e0 = edge(t.a, t.b), e1 = edge(t.b, t.c), e2 = edge(t.c, t.a);
    const double area = e0 + e1 + e2;
    if (area == 0.0) continue; // parallel to the ray
    if (!((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0))) continue;
    // Barycentric interpolation of the axis coordinate.
    const double at = (e1 * t.a[axis] + e2 * t.b[axis] + e0 * t.c[axis]) / area;
    if (double(sign) * (at - o[axis]) > minS) ++n;
  }
  return n;
}

bool MeshProbe::inside(const Vec3& p) const {
  int votes = 0;
  for (int axis = 0; axis < 3; ++axis) votes += hits(p, axis, 1) % 2;
  return votes >= 2;
}

bool triangleCrossesBox(const Vec3& a, const Vec3& b, const Vec3& c, const Aabb& box) {
  const Vec3 centre = 0.5 * (box.lo + box.hi), half = 0.5 * (box.hi - box.lo);
  const Vec3 v[3] = {a - centre, b - centre, c - centre};
  // Separated along `axis` when the triangle's projection lies outside the box's, or just touches it.
  auto separated = [&](const Vec3& axis) {
    const double r =
        half.x() * std::abs(axis.x()) + half.y() * std::abs(axis.y()) + half.z() * std::abs(axis.z());
    const double p0 = v[0].dot(axis), p1 = v[1].dot(axis), p2 = v[2].dot(axis);
    const double lo = std::min({p0, p1, p2}), hi = std::max({p0, p1, p2});
    return lo >= r || hi <= -r;
  };
  const Vec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  for (int k = 0; k < 3; ++k)
    if (separated(Vec3::Unit(k))) return false;
  const Vec3 n = e[0].cross(e[1]);
  if (n.squaredNorm() > 0 && separated(n)) return false;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) {
      const Vec3 axis = Vec3::Unit(k).cross(e[j]);
      if (axis.squaredNorm() > 1e-24 && separated(axis)) return false;
    }
  return true;
}

int trianglesCrossing(const std::vector<const TriangleMesh*>& meshes, const Aabb& box) {
  int n = 0;
  for (const TriangleMesh* m : meshes)
    for (const auto& t : m->triangles)
      n += triangleCrossesBox(m->vertices[size_t(t[0])], m->vertices[size_t(t[1])], m->vertices[size_t(t[2])],
                              box);
  return n;
}

namespace {

double hullExcess(const Device& device, const Vec3& p) {
  double e = -kInf;
  for (const auto& f : device.enclosure.faces()) e = std::max(e, f.normal.dot(p) - f.offset);
  return e;
}

} // namespace

std::vector<AccessRays> castAccessRays(const Device& device, const Design& design,
                                       const std::vector<const TriangleMesh*>& bodies,
                                       const AccessRayOptions& opt) {
  std::vector<AccessRays> out;
  MeshProbe probe(bodies);
  PlacedComponent pc;
  for (const auto& p : design.placements) {
    if (p.component < 0 || size_t(p.component) >= device.components.size() || p.rotation < 0) continue;
    const Component& comp = device.components[size_t(p.component)];
    if (!comp.hasAccess()) continue;
    placeComponent(device, p.component, p.position, p.rotation, {p.position}, ComponentMount{}, pc);
    for (const PlacedAccess& a : pc.access) {
      const int axis = std::abs(a.dir.x()) > 0.5 ? 0 : std::abs(a.dir.y()) > 0.5 ? 1 : 2;
      const int sign = a.dir[axis] > 0 ? 1 : -1;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const Vec3 size = a.grown.size();
      const int nu = std::max(opt.minPerSide, int(std::ceil(size[u] / opt.spacing)));
      const int nv = std::max(opt.minPerSide, int(std::ceil(size[v] / opt.spacing)));
      AccessRays r;
      r.port = comp.id + ": " + comp.boxLabel(size_t(a.box));
      for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
          Vec3 o = a.face;
          o[u] = a.grown.lo[u] + (i + 0.5) * size[u] / nu; // cell centres
          o[v] = a.grown.lo[v] + (j + 0.5) * size[v] / nv;
          ++r.rays;
          if (probe.hits(o, axis, sign) > 0) ++r.blocked;
          if (hullExcess(device, o) < -1e-6) ++r.insideHull;
        }
      out.push_back(std::move(r));
    }
  }
  return out;
}

} // namespace mw
