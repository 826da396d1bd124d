// What the workspace shows, as plain data: a list of shapes with colour and highlight state, and
// polylines for assembly paths. Pure logic (no GL/GLFW/ImGui): the app fills it from the device
// model, tests inspect it, and WorkspaceView draws it.
#pragma once

#include "core/base/math.h"
#include "core/base/result.h"
#include "render/math/ray.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mw::ui {

// Polytope: convex (the view fixes the winding); Mesh: any triangle mesh with outward winding
// (an exported STL body).
enum class ItemShape { Box, Capsule, Polytope, Mesh };

// Why an item stands out; the view picks the glow colour.
enum class Highlight {
  None,
  Hovered,
  Selected,
  Infeasible, // a collision or a blocked assembly step (seed paper Fig. 3C: red)
  Costly,     // the optimizer stalled and this part carries the most cost (orange)
  Loose,      // valid, but it can rattle or fall once the lid is closed (yellow)
  Blocking,   // what a shown colliding sweep runs into (brighter, with a light outline)
};

// What an item belongs to, so a pick can be mapped back to the document.
// Printed: a body of the STL export (the export preview), drawn opaque in place of the glass.
// Sweep: the swept volume of a blocked insertion (translucent red), hidden unless its part is
// selected or hovered (showCollidingSweeps in ui/scene_builder.h); never picked, not in bounds.
// Corridor: a port's access corridor (spec rule 6), shown on the selected part only. Keepout: a
// keep-out K of the enclosure (spec "Keep-outs"), owned by no part.
enum class ItemRole { Enclosure, Component, Port, Fastener, Mount, Printed, Sweep, Corridor, Keepout, Other };

// What a colliding sweep runs into: a part (its boxes and screws) or the mount of one.
struct SweepBlocker {
  int component = -1;
  bool mount = false;
  bool operator==(const SweepBlocker& o) const { return component == o.component && mount == o.mount; }
};

struct SceneItem {
  ItemShape shape = ItemShape::Box;
  ItemRole role = ItemRole::Other;
  int owner = -1;             // document index of the owner (component index); -1: none
  int sub = -1;               // Fastener: the fastener index within its component; Component/Port: box index;
                              // Sweep: the path segment (0: path[0] -> path[1]), -1 for a screw's sweep
  glm::vec3 a{0.0f}, b{0.0f}; // Box: min, max corner; Capsule: segment ends (local frame)
  float radius = 0.0f;        // Capsule
  std::vector<glm::vec3> vertices;           // Polytope, Mesh (local frame)
  std::vector<std::array<int, 3>> triangles; // Polytope, Mesh: indices into vertices
  glm::mat4 transform{1.0f};                 // local to world
  glm::vec4 color{0.72f, 0.74f, 0.78f, 1.0f};
  bool transparent = false; // drawn as glass after the opaque items (the enclosure)
  bool pickable = true;
  bool visible = true;  // false: not drawn and not picked (parts not yet in, in the animation)
  bool outline = false; // draw the box's edges as lines
  Highlight highlight = Highlight::None;
  std::vector<SweepBlocker> blockers; // Sweep: what it runs into (empty: only the walls)

  static SceneItem box(const glm::vec3& lo, const glm::vec3& hi, const glm::vec4& color);
  static SceneItem capsule(const glm::vec3& a, const glm::vec3& b, float radius, const glm::vec4& color);
  static SceneItem polytope(std::vector<glm::vec3> vertices, std::vector<std::array<int, 3>> triangles,
                            const glm::vec4& color);
  static SceneItem mesh(std::vector<glm::vec3> vertices, std::vector<std::array<int, 3>> triangles,
                        const glm::vec4& color);
  // A convex polytope from points, through mw::convexHull; fails for fewer than 4 or flat points.
  static Result<SceneItem> hullOf(const std::vector<Vec3>& points, const glm::vec4& color);

  // World-space bounds (of the transformed local bounds).
  void bounds(glm::vec3& lo, glm::vec3& hi) const;
};

struct ScenePath {
  std::vector<glm::vec3> points; // world
  glm::vec4 color{0.98f, 0.78f, 0.30f, 1.0f};
  float widthPx = 2.5f;
  int owner = -1;
};

struct Scene {
  std::vector<SceneItem> items;
  std::vector<ScenePath> paths;
  // Bump whenever shapes (not colours, highlights or transforms) change: the view re-uploads
  // meshes only then, so dragging a part or hovering one costs no buffer rebuild.
  uint64_t geometryRevision = 0;
  // Bump on any change the view must redraw (colours, highlights, transforms, paths).
  uint64_t revision = 0;

  bool empty() const { return items.empty() && paths.empty(); }
  bool hasEnclosure() const;
  void clear();
  // World bounds of every item (sweeps aside) and path; false when there is nothing.
  bool bounds(glm::vec3& lo, glm::vec3& hi) const;
  // Lowest z of the items, sweeps aside (the grid sits there), 0 for an empty scene.
  float floorZ() const;
};

struct PickHit {
  int item = -1; // index into Scene::items; -1: nothing hit
  float t = 0.0f;
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f}; // world, unit: of the face hit, facing the ray
  explicit operator bool() const { return item >= 0; }
};

// The nearest pickable item along the ray. Transparent items (the enclosure) are hit only when
// nothing opaque is, so parts inside the glass stay clickable; a keep-out (translucent, but drawn
// as a dark solid) is picked like an opaque item.
PickHit pick(const Scene& scene, const render::Ray& ray);

inline glm::vec3 toGlm(const Vec3& v) { return glm::vec3(float(v.x()), float(v.y()), float(v.z())); }

} // namespace mw::ui
