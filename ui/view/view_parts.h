// The parts a frame of the window draws, as bits, so the frame bench can leave some out and
// measure what each costs (`mountwise gui --bench-frames N --bench-skip grid,glass`).
#pragma once

#include <algorithm>
#include <string>

namespace mw::ui {

enum ViewPart : unsigned {
  kViewBackdrop = 1u << 0, // the gradient behind the scene
  kViewOpaque = 1u << 1,   // the solid parts
  kViewGrid = 1u << 2,     // the ground grid
  kViewLines = 1u << 3,    // outlines and assembly paths
  kViewGlass = 1u << 4,    // the translucent enclosure (and the insertion sphere)
  kViewOverlay = 1u << 5,  // feature edges, the approach arrow, the gizmo
  kViewImGui = 1u << 6,    // the panels (ImGui's draw lists are built, not drawn)
};

inline constexpr const char* kViewPartNames = "backdrop, opaque, grid, lines, glass, overlay, imgui";

inline std::string viewPartList(unsigned parts) { // bits -> "grid,glass"; "none" for 0
  static const char* names[] = {"backdrop", "opaque", "grid", "lines", "glass", "overlay", "imgui"};
  std::string out;
  for (unsigned i = 0; i < sizeof names / sizeof names[0]; ++i)
    if (parts & (1u << i)) out += (out.empty() ? "" : ",") + std::string(names[i]);
  return out.empty() ? "none" : out;
}

// "grid,glass" -> bits; false with `bad` set to the first unknown name. An empty list is no part.
inline bool parseViewParts(const std::string& list, unsigned& parts, std::string& bad) {
  static const char* names[] = {"backdrop", "opaque", "grid", "lines", "glass", "overlay", "imgui"};
  parts = 0;
  size_t at = 0;
  while (at <= list.size()) {
    const size_t comma = std::min(list.find(',', at), list.size());
    const std::string name = list.substr(at, comma - at);
    at = comma + 1;
    if (name.empty()) continue;
    bool known = false;
    for (unsigned i = 0; i < sizeof names / sizeof names[0]; ++i)
      if (name == names[i]) {
        parts |= 1u << i;
        known = true;
      }
    if (!known) {
      bad = name;
      return false;
    }
  }
  return true;
}

} // namespace mw::ui
