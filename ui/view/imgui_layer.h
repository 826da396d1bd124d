// The Dear ImGui context with its GLFW and OpenGL 3 backends, the theme and the fonts.
#pragma once

#include "core/base/result.h"
#include "ui/scene/input_queue.h"

#include <glm/vec2.hpp>

#include <vector>

struct GLFWwindow;
struct ImFont;

namespace mw::ui {

struct Fonts {
  ImFont* regular = nullptr;
  ImFont* large = nullptr; // workspace hints and dialog titles
};

class ImGuiLayer {
public:
  // Needs the window's context current. `uiScale` sizes fonts and spacing (HiDPI).
  static Result<ImGuiLayer> create(GLFWwindow* window, float uiScale);
  ImGuiLayer() = default;
  ImGuiLayer(ImGuiLayer&& other) noexcept;
  ImGuiLayer& operator=(ImGuiLayer&& other) noexcept;
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;
  ~ImGuiLayer();

  // `input`: this frame's events (Window::takeFrameInput), applied to ImGui's IO in order before
  // ImGui::NewFrame. `cursor`: where the pointer is before the first event arrives.
  void beginFrame(const std::vector<InputEvent>& input);
  void setInitialCursor(glm::vec2 cursor, bool inside);
  // ImGui::Render() and (`draw`) the OpenGL draw of its lists into the bound framebuffer.
  void endFrame(bool draw = true);
  const Fonts& fonts() const { return fonts_; }

private:
  bool active_ = false;
  Fonts fonts_;
  // The pointer as the queued events left it (ImGui's backend would poll it, losing short clicks).
  glm::vec2 mouse_{0.0f};
  bool mouseInside_ = false;
  bool mouseDown_[5] = {false, false, false, false, false};
  bool fontFilterSet_ = false; // the font atlas samples nearest (set once it exists)
};

// Dark, low-contrast panels with one blue accent: the 3-D parts carry the colour.
void applyTheme(float uiScale);

} // namespace mw::ui
