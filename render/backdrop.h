// A vertical gradient behind the workspace: reads as depth without competing with the parts.
#pragma once

#include "render/shader_program.h"

namespace mw::render {

// Fills the current viewport; depth is left untouched. `behind`: only where the depth buffer is
// still clear (drawn after the opaque parts, it shades only the pixels they leave free).
class Backdrop {
public:
  static Result<Backdrop> create();
  Backdrop() = default;
  Backdrop(Backdrop&& other) noexcept { *this = std::move(other); }
  Backdrop& operator=(Backdrop&& other) noexcept;
  Backdrop(const Backdrop&) = delete;
  Backdrop& operator=(const Backdrop&) = delete;
  ~Backdrop();

  void draw(const glm::vec3& top, const glm::vec3& bottom, bool behind = false);

private:
  ShaderProgram program_;
  GLuint vao_ = 0;
};

} // namespace mw::render
