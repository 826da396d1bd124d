#include "core/geometry/shape.h"

namespace mw {

Aabb Shape::bounds() const {
  switch (kind) {
  case ShapeKind::Box:
    return box;
  case ShapeKind::SweptBox:
    return Aabb(box.lo + sweep.cwiseMin(Vec3::Zero()), box.hi + sweep.cwiseMax(Vec3::Zero()));
  case ShapeKind::Capsule:
    return Aabb(a.cwiseMin(b).array() - radius, a.cwiseMax(b).array() + radius);
  case ShapeKind::Polytope:
    MW_ASSERT(poly, "Polytope shape without a polytope");
    return poly->bounds;
  }
  return box;
}

Vec3 Shape::support(const Vec3& d) const {
  switch (kind) {
  case ShapeKind::Box:
  case ShapeKind::SweptBox: {
    Vec3 p(d.x() >= 0 ? box.hi.x() : box.lo.x(), d.y() >= 0 ? box.hi.y() : box.lo.y(),
           d.z() >= 0 ? box.hi.z() : box.lo.z());
    if (kind == ShapeKind::SweptBox && d.dot(sweep) > 0) p += sweep;
    return p;
  }
  case ShapeKind::Capsule: {
    Vec3 p = d.dot(b) > d.dot(a) ? b : a;
    const double len = d.norm();
    if (len > 0) p += (radius / len) * d;
    return p;
  }
  case ShapeKind::Polytope: {
    MW_ASSERT(poly && !poly->vertices.empty(), "Polytope shape without vertices");
    const auto& v = poly->vertices;
    size_t best = 0;
    double bestDot = d.dot(v[0]);
    for (size_t i = 1; i < v.size(); ++i) {
      const double x = d.dot(v[i]);
      if (x > bestDot) bestDot = x, best = i;
    }
    return v[best];
  }
  }
  return box.hi;
}

} // namespace mw
