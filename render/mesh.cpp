#include "render/mesh.h"

#include <utility>

namespace mw::render {

Mesh& Mesh::operator=(Mesh&& other) noexcept {
  if (this != &other) {
    release();
    vao_ = std::exchange(other.vao_, 0);
    vbo_ = std::exchange(other.vbo_, 0);
    ebo_ = std::exchange(other.ebo_, 0);
    indexCount_ = std::exchange(other.indexCount_, 0);
    hasColors_ = other.hasColors_;
    lo_ = other.lo_;
    hi_ = other.hi_;
  }
  return *this;
}

Mesh::~Mesh() { release(); }

void Mesh::release() {
  if (ebo_) glDeleteBuffers(1, &ebo_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  vao_ = vbo_ = ebo_ = 0;
  indexCount_ = 0;
}

Mesh Mesh::upload(const MeshData& data) {
  MW_ASSERT(data.normals.size() == data.positions.size(), "Mesh::upload: one normal per position");
  MW_ASSERT(data.colors.empty() || data.colors.size() == data.positions.size(),
            "Mesh::upload: no colours or one per position");
  Mesh m;
  if (data.empty()) return m;
  data.bounds(m.lo_, m.hi_);
  m.hasColors_ = !data.colors.empty();

  // One interleaved-by-block buffer: positions, normals, then colours.
  const size_t nv = data.positions.size();
  const size_t posBytes = nv * sizeof(glm::vec3), colBytes = m.hasColors_ ? nv * sizeof(glm::vec4) : 0;
  glGenVertexArrays(1, &m.vao_);
  glBindVertexArray(m.vao_);
  glGenBuffers(1, &m.vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(2 * posBytes + colBytes), nullptr, GL_STATIC_DRAW);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(posBytes), data.positions.data());
  glBufferSubData(GL_ARRAY_BUFFER, GLintptr(posBytes), GLsizeiptr(posBytes), data.normals.data());
  glEnableVertexAttribArray(kPosition);
  glVertexAttribPointer(kPosition, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(kNormal);
  glVertexAttribPointer(kNormal, 3, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void*>(posBytes));
  if (m.hasColors_) {
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(2 * posBytes), GLsizeiptr(colBytes), data.colors.data());
    glEnableVertexAttribArray(kColor);
    glVertexAttribPointer(kColor, 4, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void*>(2 * posBytes));
  } else {
    glDisableVertexAttribArray(kColor); // the shader then takes the draw colour (see MeshStyle)
  }
  glGenBuffers(1, &m.ebo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(data.indices.size() * sizeof(uint32_t)),
               data.indices.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  m.indexCount_ = GLsizei(data.indices.size());
  return m;
}

void Mesh::draw() const {
  if (indexCount_ == 0) return;
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

} // namespace mw::render
