#include "core/model/rotation.h"

namespace mw {

const std::array<AxisRotation, 24>& axisRotations() {
  static const std::array<AxisRotation, 24> table = [] {
    std::array<AxisRotation, 24> t{};
    size_t n = 0;
    t[n++] = AxisRotation{{0, 1, 2}, {1, 1, 1}}; // identity first
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (auto& p : perms)
      for (int s = 0; s < 8; ++s) {
        AxisRotation r{{int8_t(p[0]), int8_t(p[1]), int8_t(p[2])},
                       {int8_t(s & 1 ? -1 : 1), int8_t(s & 2 ? -1 : 1), int8_t(s & 4 ? -1 : 1)}};
        if (r.matrix().determinant() < 0) continue;
        if (r.axis == t[0].axis && r.sign == t[0].sign) continue;
        t[n++] = r;
      }
    return t;
  }();
  return table;
}

int axisRotationIndex(const Mat3& m, double tol) {
  const auto& t = axisRotations();
  for (size_t i = 0; i < t.size(); ++i)
    if ((t[i].matrix() - m).cwiseAbs().maxCoeff() <= tol) return int(i);
  return -1;
}

const char* rotationSetName(RotationSet s) {
  switch (s) {
  case RotationSet::Axis24:
    return "axis24";
  case RotationSet::Z4:
    return "z4";
  case RotationSet::None:
    return "none";
  }
  return "axis24";
}

bool parseRotationSet(const std::string& name, RotationSet& out) {
  if (name == "axis24")
    out = RotationSet::Axis24;
  else if (name == "z4")
    out = RotationSet::Z4;
  else if (name == "none")
    out = RotationSet::None;
  else
    return false;
  return true;
}

const std::vector<int>& allowedRotations(RotationSet s) {
  static const std::vector<int> all = [] {
    std::vector<int> v;
    for (int i = 0; i < 24; ++i) v.push_back(i);
    return v;
  }();
  static const std::vector<int> z4 = [] {
    std::vector<int> v;
    for (int i = 0; i < 24; ++i) {
      const auto& r = axisRotations()[size_t(i)];
      if (r.axis[2] == 2 && r.sign[2] == 1) v.push_back(i);
    }
    return v;
  }();
  static const std::vector<int> none = {0};
  switch (s) {
  case RotationSet::Axis24:
    return all;
  case RotationSet::Z4:
    return z4;
  case RotationSet::None:
    return none;
  }
  return all;
}

bool isAllowed(RotationSet s, int rotationIndex) {
  for (int i : allowedRotations(s))
    if (i == rotationIndex) return true;
  return false;
}

} // namespace mw
