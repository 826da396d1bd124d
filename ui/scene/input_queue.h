// Window input as the window system reports it, queued in arrival order by the window's event
// callbacks, and handed out one frame's worth at a time ("trickling", as Dear ImGui 1.87 does):
// a key or mouse button that changes twice between two frames (pressed and released) is split
// over two frames, so a press shorter than a frame is never lost, and text typed right after a
// click reaches the field that click focused. Polling key state once a frame loses both (issue 16,
// items 1 and 2). Pure logic, no GLFW header: codes are GLFW's numbers.
#pragma once

#include <cstddef>
#include <deque>
#include <utility>
#include <vector>

namespace mw::ui {

enum class InputKind { Key, Char, MouseButton, CursorPos, Scroll, CursorEnter, Focus };

// GLFW's action numbers.
inline constexpr int kInputRelease = 0, kInputPress = 1, kInputRepeat = 2;

struct InputEvent {
  InputKind kind = InputKind::Key;
  int code = 0;        // Key: GLFW key; Char: code point; MouseButton: button; CursorEnter, Focus: 0 or 1
  int action = 0;      // Key, MouseButton: kInputRelease, kInputPress or kInputRepeat
  int mods = 0;        // Key, MouseButton: GLFW modifier bits
  double x = 0, y = 0; // CursorPos: window coordinates; Scroll: offsets

  static InputEvent key(int key, int action, int mods = 0) {
    return {InputKind::Key, key, action, mods, 0, 0};
  }
  static InputEvent character(unsigned codepoint) { return {InputKind::Char, int(codepoint), 0, 0, 0, 0}; }
  static InputEvent button(int button, int action, int mods = 0) {
    return {InputKind::MouseButton, button, action, mods, 0, 0};
  }
  static InputEvent cursor(double x, double y) { return {InputKind::CursorPos, 0, 0, 0, x, y}; }
  static InputEvent scroll(double dx, double dy) { return {InputKind::Scroll, 0, 0, 0, dx, dy}; }
};

class InputQueue {
public:
  void push(const InputEvent& e) { events_.push_back(e); }
  bool empty() const { return events_.empty(); }
  size_t size() const { return events_.size(); }
  void clear() { events_.clear(); }

  // The events of the next frame, in order, up to (not including) the first one that would
  // - change a key or a mouse button that already changed in this frame,
  // - press or release a modifier (Shift, Ctrl, Alt, Super) after another key was pressed (a chord
  //   keeps its modifiers in the frame of its key),
  // - press or release a key, or type, after a mouse button changed (a click focuses the field
  //   first), or press a button after a key changed or text was typed,
  // - move the pointer or scroll after a button changed (a click lands where it was pressed), or
  //   scroll after a move (the wheel zooms where it turned).
  // Key repeats, focus and enter/leave never split a frame.
  std::vector<InputEvent> takeFrame();

private:
  std::deque<InputEvent> events_;
};

// The key presses (and repeats) among `events`, as (GLFW key, modifier bits): what the shortcuts
// read.
std::vector<std::pair<int, int>> keyPresses(const std::vector<InputEvent>& events);

} // namespace mw::ui
