// The ground grid: a plane z = height drawn by a procedural shader (anti-aliased lines from
// screen-space derivatives, minor lines fading out before they alias, a fade towards the horizon),
// with the world x and y axes tinted. Drawn after opaque meshes, without depth writes.
#pragma once

#include "render/math/camera.h"
#include "render/shader_program.h"

namespace mw::render {

struct GridOptions {
  float height = 0.0f;       // z of the plane (the scene's floor)
  float spacing = 10.0f;     // mm between minor lines
  int majorEvery = 5;        // every 5th line is major (50 mm)
  float fadeRadius = 600.0f; // mm from the camera target where the grid has faded out
  glm::vec4 minorColor{0.60f, 0.64f, 0.70f, 0.20f};
  glm::vec4 majorColor{0.66f, 0.70f, 0.78f, 0.42f};
  glm::vec4 xAxisColor{0.86f, 0.36f, 0.34f, 0.85f};
  glm::vec4 yAxisColor{0.42f, 0.76f, 0.40f, 0.85f};
};

class Grid {
public:
  static Result<Grid> create();
  Grid() = default;
  Grid(Grid&& other) noexcept { *this = std::move(other); }
  Grid& operator=(Grid&& other) noexcept;
  Grid(const Grid&) = delete;
  Grid& operator=(const Grid&) = delete;
  ~Grid();

  void draw(const Camera& camera, const GridOptions& options);

private:
  ShaderProgram program_;
  GLuint vao_ = 0; // attribute-less: the quad comes from gl_VertexID
};

} // namespace mw::render
