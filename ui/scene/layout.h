// Where the panels go: tool panel on the left, parts palette on the right, status bar at the
// bottom, the 3-D workspace in the rest (seed paper Fig. 3A). Pure logic, window pixels, y down.
#pragma once

namespace mw::ui {

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
  bool contains(float px, float py) const { return px >= x && px < x + w && py >= y && py < y + h; }
  float right() const { return x + w; }
  float bottom() const { return y + h; }
};

struct LayoutOptions {
  float leftWidth = 300.0f;         // tool panel, before UI scaling
  float rightWidth = 300.0f;        // parts palette
  float statusHeight = 28.0f;       // status bar
  float minWorkspaceWidth = 240.0f; // narrow windows shrink the side panels first
};

struct Layout {
  Rect left, right, status, workspace;
};

Layout computeLayout(float windowWidth, float windowHeight, float uiScale, const LayoutOptions& options = {});

} // namespace mw::ui
