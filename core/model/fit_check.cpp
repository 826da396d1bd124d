#include "core/model/fit_check.h"

#include <cmath>
#include <sstream>

namespace mw {

std::optional<Vec3> pointInHalfspaces(const std::vector<Vec3>& n, const std::vector<double>& d, double tol) {
  const size_t m = n.size();
  auto feasible = [&](const Vec3& x) {
    for (size_t k = 0; k < m; ++k)
      if (n[k].dot(x) > d[k] + tol) return false;
    return true;
  };
  for (size_t i = 0; i < m; ++i)
    for (size_t j = i + 1; j < m; ++j)
      for (size_t k = j + 1; k < m; ++k) {
        Mat3 a;
        a.row(0) = n[i];
        a.row(1) = n[j];
        a.row(2) = n[k];
        double det = a.determinant();
        if (std::abs(det) < 1e-12) continue;
        Vec3 x = a.inverse() * Vec3(d[i], d[j], d[k]);
        if (isFinite(x) && feasible(x)) return x;
      }
  return std::nullopt;
}

Status checkComponentFits(const Device& device, int component) {
  const Component& c = device.components[size_t(component)];
  const Enclosure& enc = device.enclosure;
  const Aabb local = c.insideBounds();
  if (local.empty()) return Status::ok();
  const auto& faces = enc.faces();
  bool anyRotation = false;
  for (int r : c.rotationChoices()) {
    Aabb b = axisRotation(r).apply(local);
    Vec3 ctr = b.center(), h = 0.5 * b.size();
    std::vector<Vec3> n;
    std::vector<double> d;
    // origin t: box = b + t inside { n_f . x <= offset_f - thickness }
    for (size_t f = 0; f < faces.size(); ++f) {
      const Vec3& nf = faces[f].normal;
      double support =
          nf.dot(ctr) + std::abs(nf.x()) * h.x() + std::abs(nf.y()) * h.y() + std::abs(nf.z()) * h.z();
      n.push_back(nf);
      d.push_back(enc.innerOffset(f) - support);
    }
    if (!pointInHalfspaces(n, d, 1e-7)) continue;
    anyRotation = true;
    for (int a = 0; a < 3; ++a)
      if (c.lock.locksPosition(a)) {
        n.push_back(Vec3::Unit(a));
        d.push_back(c.lock.value(a));
        n.push_back(-Vec3::Unit(a));
        d.push_back(-c.lock.value(a));
      }
    if (pointInHalfspaces(n, d, 1e-6)) return Status::ok();
  }
  std::ostringstream os;
  Vec3 s = local.size();
  os << "components[" << component << "] '" << c.id << "': ";
  if (!anyRotation) {
    os << "its body and screws (" << s.x() << " x " << s.y() << " x " << s.z()
       << " mm) do not fit in the enclosure's inner volume in any allowed rotation";
  } else {
    os << "lock: at the locked";
    const char* names[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
      if (c.lock.locksPosition(a)) os << " " << names[a] << "=" << c.lock.value(a);
    os << (c.lock.rotation ? " and rotation" : "") << " the part cannot lie inside the inner volume";
  }
  return Status::error(ErrorKind::Infeasible, os.str());
}

} // namespace mw
