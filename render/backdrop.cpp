#include "render/backdrop.h"

#include <utility>

namespace mw::render {
namespace {

const char* kBackdropVertex = R"(#version 330 core
uniform float uDepth;
out float vT;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0); // one big triangle
  vT = 0.5 * (p.y + 1.0);
  gl_Position = vec4(p, uDepth, 1.0);
}
)";

const char* kBackdropFragment = R"(#version 330 core
in float vT;
uniform vec3 uTop, uBottom;
out vec4 fragColor;
void main() { fragColor = vec4(mix(uBottom, uTop, clamp(vT, 0.0, 1.0)), 1.0); }
)";

} // namespace

Result<Backdrop> Backdrop::create() {
  auto program = ShaderProgram::create("backdrop", kBackdropVertex, kBackdropFragment);
  if (!program) return program.status();
  Backdrop b;
  b.program_ = std::move(program).value();
  glGenVertexArrays(1, &b.vao_);
  return b;
}

Backdrop& Backdrop::operator=(Backdrop&& other) noexcept {
  if (this != &other) {
    if (vao_) glDeleteVertexArrays(1, &vao_);
    program_ = std::move(other.program_);
    vao_ = std::exchange(other.vao_, 0);
  }
  return *this;
}

Backdrop::~Backdrop() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void Backdrop::draw(const glm::vec3& top, const glm::vec3& bottom, bool behind) {
  program_.use();
  program_.set("uTop", top);
  program_.set("uBottom", bottom);
  program_.set("uDepth", behind ? 1.0f : 0.0f);
  if (behind) { // at the far plane: only where nothing was drawn (early depth test skips the rest)
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
  } else {
    glDisable(GL_DEPTH_TEST);
  }
  glDepthMask(GL_FALSE);
  glDisable(GL_BLEND);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glEnable(GL_DEPTH_TEST);
  glUseProgram(0);
}

} // namespace mw::render
