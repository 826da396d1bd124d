// Edits of the enclosure's keep-outs (spec "Keep-outs", issue 12) and of a placed part's port
// access (spec rule 6, issue 11), from the palette and the inspector; each is one undo step and
// lands in the saved device file. Pure logic (no GL, GLFW or ImGui).
#pragma once

#include "core/base/result.h"
#include "core/model/component.h"
#include "core/model/enclosure.h"
#include "ui/state/app_state.h"

#include <optional>
#include <string>

namespace mw::ui {

// The palette entry that adds a keep-out box: path "builtin:keepout_box" (id "keepout_box").
PartInfo keepoutPaletteEntry();
bool isKeepoutEntry(const PartInfo& part);

struct KeepoutBoxOptions {
  double footprint = 0.3; // of the hull's extent in x and y: the box's size across
  double minSize = 15.0;  // mm: no side smaller than this
};

// The box a keep-out dropped at `where` (world) gets: a notch of the options' footprint centred
// there, reaching out through the nearest side wall of the hull and through its full height (the
// wheel well of a U-shaped robot, the grip recess of an L).
Aabb defaultKeepoutBox(const Enclosure& e, const Vec3& where, const KeepoutBoxOptions& opt = {});
// K's bounds (its points').
Aabb keepoutBounds(const Keepout& k);

// The enclosure with keep-out `index` replaced by `points` (index == count: appended; points
// empty: removed). Fails with the Enclosure's message (a keep-out that does not cut into the hull,
// a flat one).
Result<Enclosure> withKeepout(const Enclosure& e, size_t index, const std::vector<Vec3>& points);

// The enclosure with keep-out k moved and scaled so that its bounds become `box`: an affine map of
// its points, so a box stays a box and any convex keep-out stays convex, scaled about the faces
// that stay. Fails with a message naming keep-out k: a side under 1 mm (flat or turned inside
// out), or the Enclosure's rules (it no longer cuts into the hull). The inspector's fields and the
// gizmo both go through here: one rule in one place.
Result<Enclosure> withKeepoutBounds(const Enclosure& e, int k, const Aabb& box);

// Document edits (no undo record; the controller's dropPart records one around addPart).
// Returns the new keep-out's index.
Result<int> addKeepoutBox(Document& doc, const Vec3& where, const KeepoutBoxOptions& opt = {});

// App edits, each one undo step; a refusal leaves the document alone and says why on the status line.
bool addKeepout(AppState& s, const Vec3& where);
// Moves and scales keep-out k so that its bounds become `box` (any convex keep-out, box or not).
bool setKeepoutBounds(AppState& s, int k, const Aabb& box);
bool removeKeepout(AppState& s, int k);

// ---- The gizmo on a selected keep-out ----------------------------------------------------------
// Selects keep-out k (-1: none) in place of any parts: the gizmo's arrows move it, its face
// handles resize it.
void selectKeepout(AppState& s, int k);

// The bounds after dragging from `start` by `delta` mm along `axis`: face -1 (an arrow) moves the
// whole box; face 0 or 1 moves the low or high face and the opposite one stays (it may go flat or
// inside out: withKeepoutBounds refuses that at the release).
Aabb draggedKeepoutBounds(const Aabb& start, int axis, int face, double delta);

struct KeepoutDrag {
  bool active = false;
  int keepout = -1, axis = 0, face = -1; // face as in draggedKeepoutBounds
  float startT = 0.0f;                   // axis parameter of the press
  Aabb startBox, box;                    // at the press; asked for by the last update
  std::optional<Document> before;        // at the press: the undo step, or what a refusal restores
  std::string refused;                   // why `box` is refused ("": it is not)
};
// Nothing is recorded yet: the release records one undo step for the whole drag.
void beginKeepoutDrag(AppState& s, KeepoutDrag& d, int k, int axis, int face, float t);
// Drags in `stepMm` steps (a part's arrows: 0.5 mm). The workspace shows the keep-out there, not
// yet checked; bounds the enclosure refuses are not shown, and the status line says why.
void updateKeepoutDrag(AppState& s, KeepoutDrag& d, float t, float stepMm = 0.5f);
// The whole drag as one undo step (the document dirty, checked again: parts it now overlaps turn
// red); or, when the last bounds are refused, the keep-out back where it was and the reason on
// the status line. False when refused (or nothing moved).
bool endKeepoutDrag(AppState& s, KeepoutDrag& d);
// Turns the access of a port box of a placed component on (`access` set: its dir one of the six
// axis directions, clearance and reach >= 0) or off. A body box, a panel part's last access and
// a non-axis direction are refused.
bool setPortAccess(AppState& s, int component, int box, const std::optional<Access>& access);

// Where a new part would lie in a keep-out wall K+: the smallest shift along one axis that takes
// `worldBox` clear of every K+ and keeps it within `limits` (the room its origin has in the inner
// volume, as a shift range per axis). False when there is none. `shift` is zero when it is clear.
bool pushOutOfKeepouts(const Enclosure& e, const Aabb& worldBox, const Aabb& limits, Vec3& shift,
                       int& keepout);

} // namespace mw::ui
