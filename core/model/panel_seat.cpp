#include "core/model/panel_seat.h"

#include <algorithm>
#include <cmath>

namespace mw {

PanelSeat panelSeat(const Device& device, const PlacedComponent& part, const PanelSeatOptions& opt) {
  PanelSeat best;
  const Enclosure& enc = device.enclosure;
  const auto& faces = enc.faces();
  const Component& comp = device.components[size_t(part.component)];
  const double engage = std::min(opt.engage, enc.wallThickness());
  for (size_t a = 0; a < part.access.size(); ++a) {
    const PlacedAccess& acc = part.access[a];
    // The face the access ray from the port's face leaves the hull through.
    int exitFace = -1;
    double tBest = kInf;
    for (size_t g = 0; g < faces.size(); ++g) {
      const double nu = faces[g].normal.dot(acc.dir);
      if (nu <= 1e-12) continue;
      const double t = (faces[g].offset - faces[g].normal.dot(acc.face)) / nu;
      if (t < tBest) {
        tBest = t;
        exitFace = int(g);
      }
    }
    if (exitFace < 0 || faces[size_t(exitFace)].normal.dot(acc.dir) < opt.minCos) continue;
    const Vec3& n = faces[size_t(exitFace)].normal;
    const double inner = enc.innerOffset(size_t(exitFace));
    double boxMax = -kInf, bodyMax = -kInf;
    for (size_t i = 0; i < part.boxes.size(); ++i) {
      const Aabb& b = part.boxes[i];
      const Vec3 c = b.center(), h = 0.5 * b.size();
      const double hi =
          n.dot(c) + std::abs(n.x()) * h.x() + std::abs(n.y()) * h.y() + std::abs(n.z()) * h.z();
      boxMax = std::max(boxMax, hi);
      if (comp.boxes[i].role == BoxRole::Body) bodyMax = std::max(bodyMax, hi);
    }
    PanelSeat s;
    s.face = exitFace;
    s.access = int(a);
    s.dir = acc.dir;
    const double need = inner + engage - boxMax; // along n
    if (need <= opt.tolerance) {
      s.seated = true;
      s.shift = 0.0;
    } else {
      const double nd = n.dot(acc.dir);
      const double room = bodyMax == -kInf ? kInf : inner - bodyMax; // the body must stay inside
      s.shift = need <= room + opt.tolerance ? need / nd : -1.0;
    }
    if (s.seated) return s;
    if (best.face < 0 || (s.shift >= 0 && (best.shift < 0 || s.shift < best.shift))) best = s;
  }
  // A port box without access (a slide switch's actuator in the shared files): the wall it would
  // pass through is any wall whose inner surface it reaches, or the nearest ahead of it; it moves
  // along that wall's normal.
  for (size_t i = 0; i < part.boxes.size(); ++i) {
    if (comp.boxes[i].role != BoxRole::Port || comp.boxes[i].access) continue;
    const Aabb& pb = part.boxes[i];
    for (size_t g = 0; g < faces.size(); ++g) {
      const Vec3& n = faces[g].normal;
      const double inner = enc.innerOffset(g);
      auto extent = [&](const Aabb& b) {
        const Vec3 c = b.center(), h = 0.5 * b.size();
        return n.dot(c) + std::abs(n.x()) * h.x() + std::abs(n.y()) * h.y() + std::abs(n.z()) * h.z();
      };
      double bodyMax = -kInf;
      for (size_t j = 0; j < part.boxes.size(); ++j)
        if (comp.boxes[j].role == BoxRole::Body) bodyMax = std::max(bodyMax, extent(part.boxes[j]));
      // The port must lead the part toward this wall: it reaches further along n than the body.
      const double hi = extent(pb);
      if (bodyMax != -kInf && hi <= bodyMax + opt.tolerance) continue;
      PanelSeat s;
      s.face = int(g);
      s.dir = n;
      const double need = inner + engage - hi;
      if (need <= opt.tolerance) {
        s.seated = true;
        s.shift = 0.0;
        return s;
      }
      const double room = bodyMax == -kInf ? kInf : inner - bodyMax;
      s.shift = need <= room + opt.tolerance ? need : -1.0;
      if (best.face < 0 || (s.shift >= 0 && (best.shift < 0 || s.shift < best.shift))) best = s;
    }
  }
  return best;
}

} // namespace mw
