// The GLFW window with its OpenGL 3.3 core context (view side: includes GLFW in the .cpp only).
// Owns glfwInit/glfwTerminate, so there is exactly one per process.
#pragma once

#include "core/base/result.h"
#include "ui/scene/input_queue.h"

#include <glm/vec2.hpp>

#include <string>
#include <vector>

struct GLFWwindow;

namespace mw::ui {

struct WindowOptions {
  int width = 1600; // screen coordinates
  int height = 1000;
  std::string title = "Mountwise";
  bool vsync = true; // off for screenshots: nothing is shown, so no reason to wait
};

class Window {
public:
  static Result<Window> create(const WindowOptions& options);
  Window() = default;
  Window(Window&& other) noexcept;
  Window& operator=(Window&& other) noexcept;
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;
  ~Window();

  GLFWwindow* handle() const { return window_; }
  bool shouldClose() const;
  void requestClose();
  glm::vec2 windowSize() const;       // screen coordinates (what the mouse reports)
  glm::ivec2 framebufferSize() const; // pixels (differs on HiDPI screens)
  float contentScale() const;         // the monitor's UI scale, 1 on ordinary screens
  void swapBuffers();
  // Sleeps until an input event or `timeoutSeconds`; returns whether any event arrived.
  bool waitEvents(double timeoutSeconds);
  bool pollEvents();
  // Files dropped onto the window since the last call (GLFW drop callback).
  std::vector<std::string> takeDroppedPaths();
  // Keys, text, buttons, pointer and wheel from the event callbacks, one frame's worth at a time
  // (InputQueue::takeFrame: a press shorter than a frame is never lost).
  std::vector<InputEvent> takeFrameInput();
  bool inputPending() const; // events wait for a later frame
  // Window pixels of the pointer now (for the first frame, before any event).
  glm::vec2 cursorPos() const;

private:
  GLFWwindow* window_ = nullptr;
  struct Counter;
  Counter* events_ = nullptr; // incremented by the input callbacks (chained before ImGui's)
};

} // namespace mw::ui
