// Meshes of the shapes the device model is made of: boxes (component bodies and ports), capsules
// (fasteners) and convex polytopes (enclosure hulls, mount pieces). Pure CPU code (no GL).
#pragma once

#include "render/math/mesh_data.h"

#include <array>
#include <vector>

namespace mw::render {

// Axis-aligned box with flat normals (24 vertices, so edges stay crisp under lighting).
MeshData boxMesh(const glm::vec3& lo, const glm::vec3& hi);

struct CapsuleMeshOptions {
  int segments = 20; // around the axis; fasteners are small, 20 is smooth at workspace zoom
  int rings = 5;     // per hemisphere, pole to equator
};
// Capsule around segment a-b; a == b gives a sphere.
MeshData capsuleMesh(const glm::vec3& a, const glm::vec3& b, float radius,
                     const CapsuleMeshOptions& opt = {});

// A convex polytope from its triangles (for example those of mw::convexHull). Flat shaded: the
// normal of each triangle comes from its vertices, and triangles are flipped to face away from
// the centroid, so the winding of the input does not matter.
MeshData polytopeMesh(const std::vector<glm::vec3>& vertices,
                      const std::vector<std::array<int, 3>>& triangles);

// Any triangle mesh (an exported STL body: not convex, with holes), flat shaded, keeping the
// input's winding (counter-clockwise seen from outside). Degenerate triangles are left out.
MeshData triangleMesh(const std::vector<glm::vec3>& vertices,
                      const std::vector<std::array<int, 3>>& triangles);

// Line segments of a box's 12 edges (pairs of points), for outlines.
std::vector<glm::vec3> boxEdges(const glm::vec3& lo, const glm::vec3& hi);

} // namespace mw::render
