#include "ui/scene/layout.h"

#include <algorithm>

namespace mw::ui {

Layout computeLayout(float windowWidth, float windowHeight, float uiScale, const LayoutOptions& o) {
  const float w = std::max(windowWidth, 1.0f), h = std::max(windowHeight, 1.0f);
  float left = o.leftWidth * uiScale, right = o.rightWidth * uiScale;
  const float status = std::min(o.statusHeight * uiScale, 0.5f * h);
  const float minWork = std::min(o.minWorkspaceWidth * uiScale, 0.5f * w);
  if (left + right + minWork > w) { // shrink both panels in proportion
    const float k = std::max(w - minWork, 0.0f) / (left + right);
    left *= k;
    right *= k;
  }
  const float body = h - status;
  Layout l;
  l.left = Rect{0.0f, 0.0f, left, body};
  l.right = Rect{w - right, 0.0f, right, body};
  l.status = Rect{0.0f, body, w, status};
  l.workspace = Rect{left, 0.0f, std::max(w - left - right, 1.0f), std::max(body, 1.0f)};
  return l;
}

} // namespace mw::ui
