// The 24 rotations that map coordinate axes to axes, and the allowed subsets of the format
// ("axis24", "z4", "none"). Every component rotation is one of these, so a rotated box stays an
// axis-aligned box: the kernels rely on that.
#pragma once

#include "core/base/math.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mw {

// world[i] = sign[i] * local[axis[i]]
struct AxisRotation {
  std::array<int8_t, 3> axis;
  std::array<int8_t, 3> sign;

  Vec3 apply(const Vec3& v) const {
    return Vec3(sign[0] * v[axis[0]], sign[1] * v[axis[1]], sign[2] * v[axis[2]]);
  }
  // Inverse: local[axis[i]] = sign[i] * world[i]
  Vec3 applyInverse(const Vec3& w) const {
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[axis[i]] = sign[i] * w[i];
    return v;
  }
  Aabb apply(const Aabb& b) const {
    Aabb r;
    for (int i = 0; i < 3; ++i) {
      double lo = b.lo[axis[i]], hi = b.hi[axis[i]];
      r.lo[i] = sign[i] > 0 ? lo : -hi;
      r.hi[i] = sign[i] > 0 ? hi : -lo;
    }
    return r;
  }
  Mat3 matrix() const {
    Mat3 m = Mat3::Zero();
    for (int i = 0; i < 3; ++i) m(i, axis[i]) = sign[i];
    return m;
  }
};

// Index 0 is the identity; indices are stable (files and tests may rely on them).
const std::array<AxisRotation, 24>& axisRotations();
inline const AxisRotation& axisRotation(int index) { return axisRotations()[size_t(index)]; }

// Index of the axis rotation equal to m within tol, or -1 (not an axis rotation, or improper).
int axisRotationIndex(const Mat3& m, double tol = 1e-6);

enum class RotationSet { Axis24, Z4, None };

const char* rotationSetName(RotationSet s);
bool parseRotationSet(const std::string& name, RotationSet& out);
// Indices of the rotations in the set, identity first.
const std::vector<int>& allowedRotations(RotationSet s);
bool isAllowed(RotationSet s, int rotationIndex);

} // namespace mw
