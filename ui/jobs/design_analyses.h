// The analyses beyond the check, for the workspace: which parts rattle or fall once the lids are
// closed (core/analysis/immobilization.h), where the screwdriver cannot reach
// (core/analysis/tool_access.h), and the insertion-direction map of one component
// (core/analysis/insertion_map.h). They run on a BackgroundTask after each check, on immutable
// copies (shared_ptr<const Device>, a Design), and the UI takes the result when it is there.
// Pure logic (no GL): the colours and the sphere mesh for the view are plain data.
#pragma once

#include "core/analysis/immobilization.h"
#include "core/analysis/insertion_map.h"
#include "core/analysis/tool_access.h"
#include "render/math/mesh_data.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <memory>
#include <string>
#include <vector>

namespace mw::ui {

// ---- Rattle and tool access --------------------------------------------------------------------

struct LoosePart {
  int component = -1;
  bool canDrop = false;    // falls with gravity (a downward translation is free)
  std::string description; // "free to translate along (0, 0, 1)"
};

struct DesignExtras {
  bool ran = false; // false: not computed (no device, or the layout is not a fixed layout)
  bool immobilizationAvailable = false;
  std::string immobilizationNote; // why it did not run (no LP solver, ...)
  std::vector<LoosePart> loose;   // parts that can rattle or fall, by component
  std::vector<ToolAccessIssue> toolIssues;
  double seconds = 0.0;
  bool cancelled = false; // stopped by the token: incomplete

  const LoosePart* looseOf(int component) const;
  std::vector<int> looseComponents() const;
  std::vector<const ToolAccessIssue*> toolIssuesOf(int component) const;
};

// Both analyses on the final layout (lids closed). Quick: a few milliseconds at 30 parts. `cancel`
// (the BackgroundTask's token) is checked between parts and screws; a cancelled run returns early
// with `cancelled` set, and what it holds is incomplete.
DesignExtras analyzeExtras(const Device& device, const Design& design, const CancelToken* cancel = nullptr);

// One line for the tooltip: "can rattle: free to translate along (0, 0, 1)" / "can fall out".
// `detail`: with the free motion the analysis found.
std::string looseText(const LoosePart& p, bool detail = false);

// ---- The insertion-direction map ---------------------------------------------------------------

struct InsertionMapResult {
  bool ok = false;
  std::string error; // why there is no map (the layout is not a fixed layout)
  InsertionMap map;
  double currentAlpha = 0.0, currentBeta = 0.0; // the component's approach in the analyzed design
  // That exact direction judged like a cell (the grid only samples cell centres, which a tight
  // fit can tell apart from the exact approach).
  DirectionStatus currentStatus = DirectionStatus::Free;
  int currentBlocker = -1;
};

// The map of `component` given the parts inserted before it in `design`'s order. `cancel` is
// checked between the map's directions; a cancelled map is not ok (error "cancelled").
InsertionMapResult computeInsertionMap(const Device& device, const Design& design, int component,
                                       double stepDeg = 2.0, const CancelToken* cancel = nullptr);

// Map colours: free green, blocked by a part red, by a wall dark red-brown, by a mount orange.
glm::vec4 directionColor(DirectionStatus status);
// Grid cell of approach angles (radians); -1 outside the map.
int cellOf(const InsertionMap& map, double alpha, double beta);
// One line for the map's hover: "alpha -60, beta 30: blocked by battery".
std::string cellText(const InsertionMap& map, int cell, const Device& device);

// The sphere drawn around the part: a latitude-longitude mesh with a colour per map cell. A cell
// with travel direction u sits at centre - radius * u: where the part comes from.
render::MeshData insertionSphere(const InsertionMap& map, const glm::vec3& centre, float radius,
                                 float alpha = 0.55f);

} // namespace mw::ui
