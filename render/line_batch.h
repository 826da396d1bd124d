// Thick lines for assembly paths, axes, outlines and widget handles. Core-profile GL has no wide
// lines, so each segment becomes a screen-space quad in the vertex shader (width in pixels,
// anti-aliased edges). LineBatch holds the segments and their GPU buffer; LineRenderer draws it.
#pragma once

#include "render/gl.h"
#include "render/math/camera.h"
#include "render/shader_program.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <vector>

namespace mw::render {

class LineBatch {
public:
  LineBatch() = default;
  LineBatch(LineBatch&& other) noexcept { *this = std::move(other); }
  LineBatch& operator=(LineBatch&& other) noexcept;
  LineBatch(const LineBatch&) = delete;
  LineBatch& operator=(const LineBatch&) = delete;
  ~LineBatch();

  void clear();
  void add(const glm::vec3& a, const glm::vec3& b, const glm::vec4& color, float widthPx = 2.0f);
  void addPolyline(const std::vector<glm::vec3>& points, const glm::vec4& color, float widthPx = 2.0f);
  // Pairs of points (a0, b0, a1, b1, ...), as boxEdges() makes them.
  void addSegments(const std::vector<glm::vec3>& pairs, const glm::vec4& color, float widthPx = 2.0f);
  // Red x, green y, blue z.
  void addAxes(const glm::vec3& origin, float length, float widthPx = 2.0f);

  size_t segmentCount() const { return vertices_.size() / 4; }
  bool empty() const { return vertices_.empty(); }

private:
  friend class LineRenderer;
  struct Vertex {
    glm::vec3 a, b;
    glm::vec4 color;
    glm::vec3 corner; // end (0: a, 1: b), side (-1, +1), width in pixels
  };
  void upload(); // when changed since the last draw

  std::vector<Vertex> vertices_; // 4 per segment
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
  size_t uploadedSegments_ = 0, capacitySegments_ = 0;
  bool dirty_ = false;
};

struct LineStyle {
  bool depthTest = true;   // false: drawn over everything (widget handles)
  float depthBias = 2e-4f; // NDC depth pulled towards the eye: outlines win over their own faces
  float opacity = 1.0f;
};

class LineRenderer {
public:
  static Result<LineRenderer> create();
  // Uploads the batch if it changed; the viewport must already be set to camera.viewport().
  void draw(LineBatch& batch, const Camera& camera, const LineStyle& style = {});

private:
  ShaderProgram program_;
};

} // namespace mw::render
