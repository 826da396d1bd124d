#include "ui/view/icons.h"

#include <algorithm>
#include <cmath>

namespace mw::ui {
namespace {

constexpr float kPi = 3.14159265f;

ImVec2 at(ImVec2 p, float s, float x, float y) {
  return ImVec2(p.x + x * s, p.y + y * s);
} // unit coordinates

void arrowHead(ImDrawList* dl, ImVec2 tip, ImVec2 dir, float len, ImU32 col) {
  const ImVec2 n(-dir.y, dir.x);
  dl->AddTriangleFilled(
      tip, ImVec2(tip.x - dir.x * len + n.x * len * 0.6f, tip.y - dir.y * len + n.y * len * 0.6f),
      ImVec2(tip.x - dir.x * len - n.x * len * 0.6f, tip.y - dir.y * len - n.y * len * 0.6f), col);
}

} // namespace

ImU32 toImColor(const glm::vec4& c, float alphaScale) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.x, c.y, c.z, c.w * alphaScale));
}

void drawPartIcon(ImDrawList* dl, ImVec2 p, float s, PartIcon icon) {
  const glm::vec4 tint = partIconColor(icon);
  const ImU32 col = toImColor(tint), soft = toImColor(tint, 0.28f);
  const ImU32 ink = IM_COL32(20, 22, 26, 255);
  const float t = std::max(1.0f, s / 14.0f); // stroke
  // Rounded tile behind every icon, in the category colour, so groups read at a glance.
  dl->AddRectFilled(p, at(p, s, 1, 1), soft, s * 0.22f);
  switch (icon) {
  case PartIcon::Enclosure: { // isometric box
    const ImVec2 top = at(p, s, 0.5f, 0.16f), l = at(p, s, 0.18f, 0.33f), r = at(p, s, 0.82f, 0.33f);
    const ImVec2 c = at(p, s, 0.5f, 0.50f), bl = at(p, s, 0.18f, 0.70f), br = at(p, s, 0.82f, 0.70f);
    const ImVec2 bottom = at(p, s, 0.5f, 0.86f);
    const ImVec2 hex[6] = {top, r, br, bottom, bl, l};
    dl->AddPolyline(hex, 6, col, ImDrawFlags_Closed, t);
    dl->AddLine(l, c, col, t);
    dl->AddLine(r, c, col, t);
    dl->AddLine(c, bottom, col, t);
    break;
  }
  case PartIcon::Board: { // PCB with a chip and a pin header
    dl->AddRectFilled(at(p, s, 0.14f, 0.22f), at(p, s, 0.86f, 0.78f), col, s * 0.06f);
    dl->AddRectFilled(at(p, s, 0.40f, 0.40f), at(p, s, 0.64f, 0.64f), ink, s * 0.03f);
    for (int i = 0; i < 5; ++i)
      dl->AddCircleFilled(at(p, s, 0.24f + 0.13f * float(i), 0.30f), s * 0.035f, ink);
    break;
  }
  case PartIcon::Motor: { // can with a shaft
    dl->AddCircleFilled(at(p, s, 0.42f, 0.5f), s * 0.28f, col, 24);
    dl->AddCircleFilled(at(p, s, 0.42f, 0.5f), s * 0.09f, ink, 16);
    dl->AddRectFilled(at(p, s, 0.68f, 0.45f), at(p, s, 0.90f, 0.55f), col, s * 0.02f);
    break;
  }
  case PartIcon::Servo: { // body with an output horn
    dl->AddRectFilled(at(p, s, 0.16f, 0.38f), at(p, s, 0.84f, 0.80f), col, s * 0.05f);
    dl->AddCircleFilled(at(p, s, 0.36f, 0.38f), s * 0.14f, col, 16);
    dl->AddLine(at(p, s, 0.20f, 0.20f), at(p, s, 0.52f, 0.20f), col, t * 1.6f);
    dl->AddCircleFilled(at(p, s, 0.36f, 0.38f), s * 0.05f, ink, 12);
    break;
  }
  case PartIcon::Battery: { // cell with a charge bar
    dl->AddRect(at(p, s, 0.12f, 0.30f), at(p, s, 0.80f, 0.70f), col, s * 0.05f, 0, t * 1.3f);
    dl->AddRectFilled(at(p, s, 0.80f, 0.42f), at(p, s, 0.88f, 0.58f), col);
    dl->AddRectFilled(at(p, s, 0.20f, 0.38f), at(p, s, 0.56f, 0.62f), col, s * 0.02f);
    break;
  }
  case PartIcon::Sensor: { // ultrasonic pair
    dl->AddRectFilled(at(p, s, 0.10f, 0.30f), at(p, s, 0.90f, 0.70f), col, s * 0.05f);
    dl->AddCircleFilled(at(p, s, 0.32f, 0.5f), s * 0.15f, ink, 16);
    dl->AddCircleFilled(at(p, s, 0.68f, 0.5f), s * 0.15f, ink, 16);
    break;
  }
  case PartIcon::Light: { // LED with rays
    const ImVec2 c = at(p, s, 0.5f, 0.52f);
    dl->AddCircleFilled(c, s * 0.17f, col, 16);
    for (int i = 0; i < 8; ++i) {
      const float a = float(i) * kPi / 4.0f;
      dl->AddLine(ImVec2(c.x + std::cos(a) * s * 0.25f, c.y + std::sin(a) * s * 0.25f),
                  ImVec2(c.x + std::cos(a) * s * 0.36f, c.y + std::sin(a) * s * 0.36f), col, t);
    }
    break;
  }
  case PartIcon::Speaker: { // cone and waves
    const ImVec2 cone[4] = {at(p, s, 0.16f, 0.40f), at(p, s, 0.30f, 0.40f), at(p, s, 0.48f, 0.24f),
                            at(p, s, 0.48f, 0.76f)};
    dl->AddConvexPolyFilled(cone, 4, col);
    dl->AddRectFilled(at(p, s, 0.16f, 0.40f), at(p, s, 0.30f, 0.60f), col);
    dl->PathArcTo(at(p, s, 0.48f, 0.5f), s * 0.16f, -0.8f, 0.8f, 10);
    dl->PathStroke(col, 0, t);
    dl->PathArcTo(at(p, s, 0.48f, 0.5f), s * 0.30f, -0.8f, 0.8f, 12);
    dl->PathStroke(col, 0, t);
    break;
  }
  case PartIcon::Switch: { // toggle
    dl->AddRectFilled(at(p, s, 0.14f, 0.34f), at(p, s, 0.86f, 0.66f), col, s * 0.16f);
    dl->AddCircleFilled(at(p, s, 0.68f, 0.5f), s * 0.12f, ink, 16);
    break;
  }
  case PartIcon::Radio: { // waves from a dot
    const ImVec2 c = at(p, s, 0.5f, 0.74f);
    dl->AddCircleFilled(c, s * 0.07f, col, 12);
    for (float r : {0.22f, 0.38f}) {
      dl->PathArcTo(c, s * r, -kPi * 0.78f, -kPi * 0.22f, 14);
      dl->PathStroke(col, 0, t * 1.3f);
    }
    break;
  }
  case PartIcon::Generic: {
    dl->AddRect(at(p, s, 0.22f, 0.22f), at(p, s, 0.78f, 0.78f), col, s * 0.05f, 0, t * 1.3f);
    break;
  }
  }
}

void drawActionIcon(ImDrawList* dl, ImVec2 p, float s, Action a, ImU32 col, bool state) {
  const float t = std::max(1.2f, s / 11.0f);
  switch (a) {
  case Action::ToolSelect: { // pointer arrow
    const ImVec2 arrow[7] = {at(p, s, 0.28f, 0.12f), at(p, s, 0.28f, 0.80f), at(p, s, 0.44f, 0.64f),
                             at(p, s, 0.56f, 0.90f), at(p, s, 0.66f, 0.85f), at(p, s, 0.54f, 0.60f),
                             at(p, s, 0.76f, 0.60f)};
    dl->AddPolyline(arrow, 7, col, ImDrawFlags_Closed, t);
    break;
  }
  case Action::ToolMove: { // four-way arrows
    const ImVec2 c = at(p, s, 0.5f, 0.5f);
    const float r = 0.36f * s;
    const ImVec2 dirs[4] = {ImVec2(1, 0), ImVec2(-1, 0), ImVec2(0, 1), ImVec2(0, -1)};
    for (const ImVec2& d : dirs) {
      const ImVec2 tip(c.x + d.x * r, c.y + d.y * r);
      dl->AddLine(c, ImVec2(c.x + d.x * r * 0.6f, c.y + d.y * r * 0.6f), col, t);
      arrowHead(dl, tip, d, s * 0.16f, col);
    }
    break;
  }
  case Action::ToolRotate: { // circular arrow
    const ImVec2 c = at(p, s, 0.5f, 0.52f);
    const float r = 0.30f * s, a1 = kPi * 1.65f;
    dl->PathArcTo(c, r, kPi * 0.15f, a1, 20);
    dl->PathStroke(col, 0, t);
    const ImVec2 tip(c.x + std::cos(a1) * r, c.y + std::sin(a1) * r);
    arrowHead(dl, ImVec2(tip.x + s * 0.06f, tip.y + s * 0.02f), ImVec2(std::sin(a1) * -1.0f, std::cos(a1)),
              s * 0.16f, col);
    break;
  }
  case Action::Automatic: { // play triangle with a spark
    const ImVec2 tri[3] = {at(p, s, 0.22f, 0.18f), at(p, s, 0.22f, 0.82f), at(p, s, 0.74f, 0.5f)};
    dl->AddConvexPolyFilled(tri, 3, col);
    dl->AddLine(at(p, s, 0.82f, 0.10f), at(p, s, 0.82f, 0.34f), col, t * 0.8f);
    dl->AddLine(at(p, s, 0.70f, 0.22f), at(p, s, 0.94f, 0.22f), col, t * 0.8f);
    break;
  }
  case Action::PauseResume: {
    if (state) { // paused: offer resume
      const ImVec2 tri[3] = {at(p, s, 0.28f, 0.18f), at(p, s, 0.28f, 0.82f), at(p, s, 0.80f, 0.5f)};
      dl->AddConvexPolyFilled(tri, 3, col);
    } else {
      dl->AddRectFilled(at(p, s, 0.26f, 0.20f), at(p, s, 0.42f, 0.80f), col, s * 0.03f);
      dl->AddRectFilled(at(p, s, 0.58f, 0.20f), at(p, s, 0.74f, 0.80f), col, s * 0.03f);
    }
    break;
  }
  case Action::Plan: { // ordered list
    for (int i = 0; i < 3; ++i) {
      const float y = 0.24f + 0.26f * float(i);
      dl->AddCircleFilled(at(p, s, 0.20f, y), s * 0.07f, col, 10);
      dl->AddLine(at(p, s, 0.36f, y), at(p, s, 0.86f, y), col, t);
    }
    break;
  }
  case Action::InsertionMap: { // a globe with an arrow coming in
    const ImVec2 c = at(p, s, 0.56f, 0.56f);
    dl->AddCircle(c, s * 0.30f, col, 20, t);
    dl->AddLine(ImVec2(c.x - s * 0.30f, c.y), ImVec2(c.x + s * 0.30f, c.y), col, t * 0.7f);
    for (int k = 0; k <= 16; ++k) { // a meridian (ImGui 1.86 has no ellipse)
      const float a = 2.0f * kPi * float(k) / 16.0f;
      dl->PathLineTo(ImVec2(c.x + s * 0.13f * std::cos(a), c.y + s * 0.30f * std::sin(a)));
    }
    dl->PathStroke(col, 0, t * 0.7f);
    dl->AddLine(at(p, s, 0.08f, 0.08f), at(p, s, 0.30f, 0.30f), col, t);
    arrowHead(dl, at(p, s, 0.34f, 0.34f), ImVec2(0.7071f, 0.7071f), s * 0.16f, col);
    break;
  }
  case Action::Animate: { // film frame with a play mark
    dl->AddRect(at(p, s, 0.12f, 0.22f), at(p, s, 0.88f, 0.78f), col, s * 0.06f, 0, t);
    const ImVec2 tri[3] = {at(p, s, 0.42f, 0.36f), at(p, s, 0.42f, 0.64f), at(p, s, 0.64f, 0.5f)};
    dl->AddConvexPolyFilled(tri, 3, col);
    break;
  }
  case Action::ViewFit: { // frame corners
    const float a = 0.16f, b = 0.84f, l = 0.22f;
    for (float x : {a, b})
      for (float y : {a, b}) {
        const float dx = x == a ? l : -l, dy = y == a ? l : -l;
        dl->AddLine(at(p, s, x, y), at(p, s, x + dx, y), col, t);
        dl->AddLine(at(p, s, x, y), at(p, s, x, y + dy), col, t);
      }
    dl->AddCircleFilled(at(p, s, 0.5f, 0.5f), s * 0.08f, col, 12);
    break;
  }
  case Action::ToolMeasure: { // a ruler with ticks
    const ImVec2 a = at(p, s, 0.10f, 0.62f), b = at(p, s, 0.62f, 0.10f), c = at(p, s, 0.90f, 0.38f),
                 d = at(p, s, 0.38f, 0.90f);
    dl->AddQuad(a, b, c, d, col, t);
    for (int k = 1; k <= 4; ++k) {
      const float u = 0.10f + 0.104f * float(k), v = 0.62f - 0.104f * float(k), l = k % 2 ? 0.10f : 0.16f;
      dl->AddLine(at(p, s, u, v), at(p, s, u + l, v + l), col, t);
    }
    break;
  }
  default:
    dl->AddCircleFilled(at(p, s, 0.5f, 0.5f), s * 0.12f, col, 12);
    break;
  }
}

} // namespace mw::ui
