#include "ui/scene/input_queue.h"

#include <set>

namespace mw::ui {

namespace {

// GLFW's Shift, Control, Alt and Super keys, left and right (340..347).
bool isModifierKey(int key) { return key >= 340 && key <= 347; }

} // namespace

std::vector<InputEvent> InputQueue::takeFrame() {
  std::vector<InputEvent> out;
  std::set<int> keysChanged, buttonsChanged;
  bool typed = false, moved = false, scrolled = false, keyPressed = false;
  while (!events_.empty()) {
    const InputEvent& e = events_.front();
    bool fits = true;
    switch (e.kind) {
    case InputKind::Key:
      if (e.action == kInputRepeat) break;
      // A modifier that changes after a key went down waits for the next frame: the frame's reader
      // (ImGui) sees the modifiers as they are after the frame's events, so Ctrl released in the
      // frame that pressed A would turn Ctrl+A into a plain A (xdotool and fast fingers release Ctrl
      // first).
      fits = !keysChanged.count(e.code) && buttonsChanged.empty() && !(keyPressed && isModifierKey(e.code));
      if (fits) {
        keysChanged.insert(e.code);
        keyPressed |= e.action == kInputPress && !isModifierKey(e.code);
      }
      break;
    case InputKind::Char:
      fits = buttonsChanged.empty();
      if (fits) typed = true;
      break;
    case InputKind::MouseButton:
      if (e.action == kInputRepeat) break;
      fits = !buttonsChanged.count(e.code) && keysChanged.empty() && !typed && !scrolled;
      if (fits) buttonsChanged.insert(e.code);
      break;
    case InputKind::CursorPos:
      fits = buttonsChanged.empty() && !scrolled;
      if (fits) moved = true;
      break;
    case InputKind::Scroll:
      fits = buttonsChanged.empty() && !moved;
      if (fits) scrolled = true;
      break;
    case InputKind::CursorEnter:
    case InputKind::Focus:
      break;
    }
    if (!fits) break;
    out.push_back(e);
    events_.pop_front();
  }
  return out;
}

std::vector<std::pair<int, int>> keyPresses(const std::vector<InputEvent>& events) {
  std::vector<std::pair<int, int>> out;
  for (const InputEvent& e : events)
    if (e.kind == InputKind::Key && (e.action == kInputPress || e.action == kInputRepeat))
      out.emplace_back(e.code, e.mods);
  return out;
}

} // namespace mw::ui
