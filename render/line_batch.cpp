#include "render/line_batch.h"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace mw::render {
namespace {

const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 aA;
layout(location = 1) in vec3 aB;
layout(location = 2) in vec4 aColor;
layout(location = 3) in vec3 aCorner; // end, side, width
uniform mat4 uViewProj;
uniform vec2 uViewport;
uniform float uDepthBias;
out vec4 vColor;
out float vAcross; // pixels from the centre line
flat out float vHalfWidth;
void main() {
  vec4 ca = uViewProj * vec4(aA, 1.0);
  vec4 cb = uViewProj * vec4(aB, 1.0);
  // Clip the segment against w = eps, so an end behind the eye does not flip the quad.
  const float eps = 1e-3;
  if (ca.w < eps && cb.w < eps) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return; }
  if (ca.w < eps) ca = mix(ca, cb, (eps - ca.w) / (cb.w - ca.w));
  if (cb.w < eps) cb = mix(cb, ca, (eps - cb.w) / (ca.w - cb.w));
  vec2 half_ = 0.5 * uViewport;
  vec2 sa = ca.xy / ca.w * half_, sb = cb.xy / cb.w * half_;
  vec2 d = sb - sa;
  float len = length(d);
  d = len > 1e-4 ? d / len : vec2(1.0, 0.0);
  vec2 n = vec2(-d.y, d.x);
  float hw = 0.5 * aCorner.z + 1.0; // one extra pixel of fringe for the anti-aliased edge
  bool atB = aCorner.x > 0.5;
  vec4 c = atB ? cb : ca;
  vec2 offset = (n * aCorner.y + d * (atB ? 0.5 : -0.5)) * hw; // short caps join polylines
  c.xy += offset / half_ * c.w;
  c.z -= uDepthBias * c.w;
  gl_Position = c;
  vColor = aColor;
  vAcross = aCorner.y * hw;
  vHalfWidth = 0.5 * aCorner.z;
}
)";

const char* kFragment = R"(#version 330 core
in vec4 vColor;
in float vAcross;
flat in float vHalfWidth;
uniform float uOpacity;
out vec4 fragColor;
void main() {
  float coverage = clamp(vHalfWidth + 0.5 - abs(vAcross), 0.0, 1.0);
  fragColor = vec4(vColor.rgb, vColor.a * coverage * uOpacity);
}
)";

} // namespace

LineBatch& LineBatch::operator=(LineBatch&& other) noexcept {
  if (this != &other) {
    if (ebo_) glDeleteBuffers(1, &ebo_);
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    vertices_ = std::move(other.vertices_);
    vao_ = std::exchange(other.vao_, 0);
    vbo_ = std::exchange(other.vbo_, 0);
    ebo_ = std::exchange(other.ebo_, 0);
    uploadedSegments_ = std::exchange(other.uploadedSegments_, 0);
    capacitySegments_ = std::exchange(other.capacitySegments_, 0);
    dirty_ = other.dirty_;
  }
  return *this;
}

LineBatch::~LineBatch() {
  if (ebo_) glDeleteBuffers(1, &ebo_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void LineBatch::clear() {
  vertices_.clear();
  dirty_ = true;
}

void LineBatch::add(const glm::vec3& a, const glm::vec3& b, const glm::vec4& color, float widthPx) {
  for (float end : {0.0f, 1.0f})
    for (float side : {-1.0f, 1.0f}) vertices_.push_back(Vertex{a, b, color, glm::vec3(end, side, widthPx)});
  dirty_ = true;
}

void LineBatch::addPolyline(const std::vector<glm::vec3>& points, const glm::vec4& color, float widthPx) {
  for (size_t i = 1; i < points.size(); ++i) add(points[i - 1], points[i], color, widthPx);
}

void LineBatch::addSegments(const std::vector<glm::vec3>& pairs, const glm::vec4& color, float widthPx) {
  for (size_t i = 0; i + 1 < pairs.size(); i += 2) add(pairs[i], pairs[i + 1], color, widthPx);
}

void LineBatch::addAxes(const glm::vec3& origin, float length, float widthPx) {
  add(origin, origin + glm::vec3(length, 0, 0), {0.90f, 0.30f, 0.28f, 1.0f}, widthPx);
  add(origin, origin + glm::vec3(0, length, 0), {0.40f, 0.80f, 0.35f, 1.0f}, widthPx);
  add(origin, origin + glm::vec3(0, 0, length), {0.35f, 0.55f, 0.95f, 1.0f}, widthPx);
}

void LineBatch::upload() {
  if (!dirty_) return;
  dirty_ = false;
  const size_t segments = segmentCount();
  uploadedSegments_ = segments;
  if (segments == 0) return;
  if (vao_ == 0) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenBuffers(1, &ebo_);
  }
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  if (segments > capacitySegments_) {
    // Grow geometrically; the index pattern only depends on the count, so rebuild it only here.
    capacitySegments_ = std::max(segments, 2 * capacitySegments_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(capacitySegments_ * 4 * sizeof(Vertex)), nullptr,
                 GL_DYNAMIC_DRAW);
    std::vector<uint32_t> idx;
    idx.reserve(capacitySegments_ * 6);
    for (uint32_t s = 0; s < capacitySegments_; ++s)
      for (uint32_t k : {0u, 1u, 3u, 0u, 3u, 2u}) idx.push_back(4 * s + k);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * sizeof(uint32_t)), idx.data(),
                 GL_STATIC_DRAW);
    const auto stride = GLsizei(sizeof(Vertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, a)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, b)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, color)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetof(Vertex, corner)));
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(vertices_.size() * sizeof(Vertex)), vertices_.data());
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

Result<LineRenderer> LineRenderer::create() {
  auto program = ShaderProgram::create("lines", kVertex, kFragment);
  if (!program) return program.status();
  LineRenderer r;
  r.program_ = std::move(program).value();
  return r;
}

void LineRenderer::draw(LineBatch& batch, const Camera& camera, const LineStyle& style) {
  batch.upload();
  if (batch.uploadedSegments_ == 0) return;
  program_.use();
  program_.set("uViewProj", camera.viewProjection());
  program_.set("uViewport", camera.viewport());
  program_.set("uDepthBias", style.depthBias);
  program_.set("uOpacity", style.opacity);
  if (style.depthTest)
    glEnable(GL_DEPTH_TEST);
  else
    glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE); // lines never hide what is drawn after them
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(batch.vao_);
  glDrawElements(GL_TRIANGLES, GLsizei(batch.uploadedSegments_ * 6), GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glUseProgram(0);
}

} // namespace mw::render
