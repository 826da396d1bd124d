// The Dear ImGui context with its GLFW and OpenGL 3 backends, the theme and the fonts.
#pragma once

#include "core/base/result.h"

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

  void beginFrame();
  void endFrame(); // ImGui::Render() and the OpenGL draw of its lists into the bound framebuffer
  const Fonts& fonts() const { return fonts_; }

private:
  bool active_ = false;
  Fonts fonts_;
};

// Dark, low-contrast panels with one blue accent: the 3-D parts carry the colour.
void applyTheme(float uiScale);

} // namespace mw::ui
