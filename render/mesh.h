// A triangle mesh on the GPU: uploaded once, drawn many times. Move-only: it owns the GL buffers.
#pragma once

#include "render/gl.h"
#include "render/math/mesh_data.h"

namespace mw::render {

class Mesh {
public:
  Mesh() = default;
  Mesh(Mesh&& other) noexcept { *this = std::move(other); }
  Mesh& operator=(Mesh&& other) noexcept;
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;
  ~Mesh();

  // Attribute locations shared by every mesh shader.
  static constexpr GLuint kPosition = 0, kNormal = 1, kColor = 2;

  static Mesh upload(const MeshData& data);

  bool empty() const { return indexCount_ == 0; }
  bool hasVertexColors() const { return hasColors_; }
  // Object-space bounds, kept for sorting transparent draws and for fitting the camera.
  glm::vec3 boundsLo() const { return lo_; }
  glm::vec3 boundsHi() const { return hi_; }
  void draw() const;

private:
  void release();

  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
  GLsizei indexCount_ = 0;
  bool hasColors_ = false;
  glm::vec3 lo_{0.0f}, hi_{0.0f};
};

} // namespace mw::render
