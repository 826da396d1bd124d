#include "ui/view/imgui_layer.h"

#include "render/gl.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <sys/stat.h>
#include <utility>

namespace mw::ui {
namespace {

bool fileExists(const char* p) {
  struct stat st {};
  return ::stat(p, &st) == 0;
}

// A system font reads far better than ImGui's built-in bitmap font; Debian puts DejaVu here.
// When it is missing the built-in font is used, scaled.
const char* findUiFont() {
  for (const char* p : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                        "/usr/share/fonts/TTF/DejaVuSans.ttf", "/usr/share/fonts/dejavu/DejaVuSans.ttf"})
    if (fileExists(p)) return p;
  return nullptr;
}

} // namespace

void applyTheme(float s) {
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 0.0f; // docked panels: square against the window edges
  style.ChildRounding = 4.0f;
  style.FrameRounding = 4.0f;
  style.PopupRounding = 4.0f;
  style.GrabRounding = 4.0f;
  style.TabRounding = 4.0f;
  style.ScrollbarRounding = 6.0f;
  style.WindowBorderSize = 0.0f;
  style.PopupBorderSize = 1.0f;
  style.FrameBorderSize = 0.0f;
  style.WindowPadding = ImVec2(10, 10);
  style.FramePadding = ImVec2(8, 5);
  style.ItemSpacing = ImVec2(8, 6);
  style.ItemInnerSpacing = ImVec2(6, 4);
  style.ScrollbarSize = 12.0f;
  style.IndentSpacing = 14.0f;
  style.WindowMenuButtonPosition = ImGuiDir_None;

  ImVec4* c = style.Colors;
  const ImVec4 bg(0.118f, 0.126f, 0.141f, 1.0f);     // panels
  const ImVec4 bgDeep(0.090f, 0.096f, 0.108f, 1.0f); // menu and status bars
  const ImVec4 frame(0.176f, 0.188f, 0.212f, 1.0f);
  const ImVec4 frameHover(0.224f, 0.239f, 0.271f, 1.0f);
  const ImVec4 accent(0.259f, 0.525f, 0.957f, 1.0f);
  const ImVec4 accentSoft(0.259f, 0.525f, 0.957f, 0.35f);
  c[ImGuiCol_Text] = ImVec4(0.88f, 0.89f, 0.91f, 1.0f);
  c[ImGuiCol_TextDisabled] = ImVec4(0.47f, 0.49f, 0.53f, 1.0f);
  c[ImGuiCol_WindowBg] = bg;
  c[ImGuiCol_ChildBg] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_PopupBg] = ImVec4(0.145f, 0.153f, 0.172f, 0.98f);
  c[ImGuiCol_Border] = ImVec4(0.30f, 0.31f, 0.35f, 0.55f);
  c[ImGuiCol_FrameBg] = frame;
  c[ImGuiCol_FrameBgHovered] = frameHover;
  c[ImGuiCol_FrameBgActive] = frameHover;
  c[ImGuiCol_TitleBg] = bgDeep;
  c[ImGuiCol_TitleBgActive] = bgDeep;
  c[ImGuiCol_MenuBarBg] = bgDeep;
  c[ImGuiCol_ScrollbarBg] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_CheckMark] = accent;
  c[ImGuiCol_SliderGrab] = accent;
  c[ImGuiCol_SliderGrabActive] = accent;
  c[ImGuiCol_Button] = frame;
  c[ImGuiCol_ButtonHovered] = frameHover;
  c[ImGuiCol_ButtonActive] = accentSoft;
  c[ImGuiCol_Header] = accentSoft;
  c[ImGuiCol_HeaderHovered] = ImVec4(0.259f, 0.525f, 0.957f, 0.22f);
  c[ImGuiCol_HeaderActive] = ImVec4(0.259f, 0.525f, 0.957f, 0.45f);
  c[ImGuiCol_Separator] = ImVec4(0.26f, 0.27f, 0.30f, 1.0f);
  c[ImGuiCol_SeparatorHovered] = accent;
  c[ImGuiCol_SeparatorActive] = accent;
  c[ImGuiCol_ResizeGrip] = ImVec4(0, 0, 0, 0);
  c[ImGuiCol_DragDropTarget] = accent;
  c[ImGuiCol_NavHighlight] = accent;
  c[ImGuiCol_ModalWindowDimBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.45f);
  style.ScaleAllSizes(s);
  ImGui::GetStyle() = style;
}

Result<ImGuiLayer> ImGuiLayer::create(GLFWwindow* window, float uiScale) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;              // the layout is computed every frame: nothing to persist
  io.ConfigInputTextCursorBlink = false; // a blinking caret would need frames while idle
  io.ConfigWindowsMoveFromTitleBarOnly = true;

  ImGuiLayer layer;
  if (const char* path = findUiFont()) {
    layer.fonts_.regular = io.Fonts->AddFontFromFileTTF(path, 15.0f * uiScale);
    layer.fonts_.large = io.Fonts->AddFontFromFileTTF(path, 21.0f * uiScale);
  }
  if (!layer.fonts_.regular) {
    ImFontConfig cfg;
    cfg.SizePixels = 13.0f * uiScale;
    layer.fonts_.regular = io.Fonts->AddFontDefault(&cfg);
    cfg.SizePixels = 20.0f * uiScale;
    layer.fonts_.large = io.Fonts->AddFontDefault(&cfg);
  }
  applyTheme(uiScale);
  // No backend callbacks: the window queues every event and beginFrame hands them to ImGui.
  if (!ImGui_ImplGlfw_InitForOpenGL(window, false)) {
    ImGui::DestroyContext();
    return Status::error(ErrorKind::Internal, "ImGui: the GLFW backend did not start");
  }
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return Status::error(ErrorKind::Internal, "ImGui: the OpenGL 3 backend did not start");
  }
  layer.active_ = true;
  return layer;
}

ImGuiLayer::ImGuiLayer(ImGuiLayer&& other) noexcept { *this = std::move(other); }

ImGuiLayer& ImGuiLayer::operator=(ImGuiLayer&& other) noexcept {
  if (this != &other) {
    active_ = std::exchange(other.active_, false);
    fonts_ = other.fonts_;
    mouse_ = other.mouse_;
    mouseInside_ = other.mouseInside_;
    std::copy(std::begin(other.mouseDown_), std::end(other.mouseDown_), std::begin(mouseDown_));
  }
  return *this;
}

ImGuiLayer::~ImGuiLayer() {
  if (!active_) return;
  ImGui_ImplOpenGL3_Shutdown(); // reverse of create, as in the ImGui examples
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void ImGuiLayer::setInitialCursor(glm::vec2 cursor, bool inside) {
  mouse_ = cursor;
  mouseInside_ = inside;
}

void ImGuiLayer::beginFrame(const std::vector<InputEvent>& input) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame(); // display size, time, cursor shape (its polled pointer is replaced below)
  ImGuiIO& io = ImGui::GetIO();
  for (const InputEvent& e : input) {
    switch (e.kind) {
    case InputKind::Key:
      if (e.code >= 0 && e.code < int(IM_ARRAYSIZE(io.KeysDown)) && e.action != kInputRepeat)
        io.KeysDown[e.code] = e.action == kInputPress;
      break;
    case InputKind::Char:
      io.AddInputCharacter(unsigned(e.code));
      break;
    case InputKind::MouseButton:
      if (e.code >= 0 && e.code < 5 && e.action != kInputRepeat) mouseDown_[e.code] = e.action == kInputPress;
      break;
    case InputKind::CursorPos:
      mouse_ = glm::vec2(float(e.x), float(e.y));
      mouseInside_ = true;
      break;
    case InputKind::Scroll:
      io.MouseWheelH += float(e.x);
      io.MouseWheel += float(e.y);
      break;
    case InputKind::CursorEnter: {
      const bool held = std::any_of(std::begin(mouseDown_), std::end(mouseDown_), [](bool d) { return d; });
      mouseInside_ = e.code != 0 || held; // a drag keeps the pointer (X grabs it)
      break;
    }
    case InputKind::Focus:
      io.AddFocusEvent(e.code != 0);
      if (e.code == 0) std::fill(std::begin(mouseDown_), std::end(mouseDown_), false);
      break;
    }
  }
  io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
  io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
  io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
  io.MousePos = mouseInside_ ? ImVec2(mouse_.x, mouse_.y) : ImVec2(-FLT_MAX, -FLT_MAX);
  for (int b = 0; b < 5; ++b) io.MouseDown[b] = mouseDown_[b];
  ImGui::NewFrame();
  if (!fontFilterSet_ && io.Fonts->TexID) {
    // Every ImGui primitive samples the font atlas (shapes use its white texel). Glyphs sit on
    // whole pixels at their rasterized size, so nearest sampling looks the same as linear, and
    // software GL does it at a fraction of the cost.
    GLint previous = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
    glBindTexture(GL_TEXTURE_2D, GLuint(reinterpret_cast<intptr_t>(io.Fonts->TexID)));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, GLuint(previous));
    fontFilterSet_ = true;
  }
}

void ImGuiLayer::endFrame(bool draw) {
  ImGui::Render();
  if (draw) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

} // namespace mw::ui
