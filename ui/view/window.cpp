#include "ui/view/window.h"

#include "render/gl.h" // before GLFW, which then must not include GL itself
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <string>
#include <utility>

namespace mw::ui {

struct Window::Counter {
  unsigned long long n = 0;
};

namespace {

std::string gLastGlfwError;
std::vector<std::string> gDropped; // UI thread only: GLFW calls back from glfwPollEvents
InputQueue gInput;

void onGlfwError(int code, const char* description) {
  gLastGlfwError =
      std::string(description ? description : "unknown") + " (GLFW error " + std::to_string(code) + ")";
}

void bump(GLFWwindow* w) {
  if (auto* c = static_cast<unsigned long long*>(glfwGetWindowUserPointer(w))) ++*c;
}

// The only input callbacks: ImGui's backend installs none (ImGuiLayer feeds it from the queue).
void installCallbacks(GLFWwindow* w) {
  glfwSetCursorPosCallback(w, [](GLFWwindow* win, double x, double y) {
    gInput.push(InputEvent::cursor(x, y));
    bump(win);
  });
  glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int mods) {
    gInput.push(InputEvent::button(button, action, mods));
    bump(win);
  });
  glfwSetScrollCallback(w, [](GLFWwindow* win, double dx, double dy) {
    gInput.push(InputEvent::scroll(dx, dy));
    bump(win);
  });
  glfwSetKeyCallback(w, [](GLFWwindow* win, int key, int, int action, int mods) {
    gInput.push(InputEvent::key(key, action, mods));
    bump(win);
  });
  glfwSetCharCallback(w, [](GLFWwindow* win, unsigned int c) {
    gInput.push(InputEvent::character(c));
    bump(win);
  });
  glfwSetCursorEnterCallback(w, [](GLFWwindow* win, int entered) {
    gInput.push(InputEvent{InputKind::CursorEnter, entered, 0, 0, 0, 0});
    bump(win);
  });
  glfwSetWindowFocusCallback(w, [](GLFWwindow* win, int focused) {
    gInput.push(InputEvent{InputKind::Focus, focused, 0, 0, 0, 0});
    bump(win);
  });
  glfwSetFramebufferSizeCallback(w, [](GLFWwindow* win, int, int) { bump(win); });
  glfwSetWindowRefreshCallback(w, [](GLFWwindow* win) { bump(win); });
  glfwSetDropCallback(w, [](GLFWwindow* win, int n, const char** paths) {
    for (int i = 0; i < n; ++i)
      if (paths[i]) gDropped.emplace_back(paths[i]);
    bump(win);
  });
}

} // namespace

Result<Window> Window::create(const WindowOptions& o) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit())
    return Status::error(ErrorKind::Internal, "cannot start the window system: " + gLastGlfwError +
                                                  " (no display? run under xvfb-run)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // The still 3-D view is multisampled offscreen and blitted in; a multisampled window would make
  // that blit illegal, and ImGui anti-aliases by itself. A moving view is drawn straight into the
  // window: it needs a depth buffer.
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  GLFWwindow* w = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
  if (!w) {
    glfwTerminate();
    return Status::error(ErrorKind::Internal, "cannot open an OpenGL 3.3 core window: " + gLastGlfwError);
  }
  glfwMakeContextCurrent(w);
  glfwSwapInterval(o.vsync ? 1 : 0);
  Window win;
  win.window_ = w;
  win.events_ = new Counter();
  glfwSetWindowUserPointer(w, &win.events_->n);
  installCallbacks(w);
  return win;
}

Window::Window(Window&& other) noexcept { *this = std::move(other); }

Window& Window::operator=(Window&& other) noexcept {
  if (this != &other) {
    window_ = std::exchange(other.window_, nullptr);
    events_ = std::exchange(other.events_, nullptr);
  }
  return *this;
}

Window::~Window() {
  if (window_) {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  delete events_;
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_) != 0; }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

glm::vec2 Window::windowSize() const {
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  return glm::vec2(float(w), float(h));
}

glm::ivec2 Window::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return glm::ivec2(w, h);
}

float Window::contentScale() const {
  float x = 1.0f, y = 1.0f;
  glfwGetWindowContentScale(window_, &x, &y);
  return x > 0.0f ? x : 1.0f;
}

void Window::swapBuffers() { glfwSwapBuffers(window_); }

bool Window::waitEvents(double timeoutSeconds) {
  const auto before = events_->n;
  glfwWaitEventsTimeout(timeoutSeconds);
  return events_->n != before;
}

std::vector<std::string> Window::takeDroppedPaths() {
  std::vector<std::string> out;
  out.swap(gDropped);
  return out;
}

std::vector<InputEvent> Window::takeFrameInput() { return gInput.takeFrame(); }

bool Window::inputPending() const { return !gInput.empty(); }

glm::vec2 Window::cursorPos() const {
  double x = 0, y = 0;
  glfwGetCursorPos(window_, &x, &y);
  return glm::vec2(float(x), float(y));
}

bool Window::pollEvents() {
  const auto before = events_->n;
  glfwPollEvents();
  return events_->n != before;
}

} // namespace mw::ui
