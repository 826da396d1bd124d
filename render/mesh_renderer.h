// Draws meshes shaded with a simple camera-attached light rig. Opaque meshes are drawn in
// submission order, then transparent ones (the enclosure) far to near without depth writes, each
// back faces first, which is exact for the convex shapes of this app.
#pragma once

#include "render/math/camera.h"
#include "render/mesh.h"
#include "render/shader_program.h"

#include <glm/mat4x4.hpp>

#include <vector>

namespace mw::render {

struct MeshStyle {
  glm::vec4 color{0.72f, 0.74f, 0.78f, 1.0f}; // used when the mesh has no vertex colours
  bool transparent = false;                   // the alpha of `color` is then the surface opacity
  glm::vec4 emphasis{0.0f};                   // rgb glow added at silhouettes, a = strength (0: none)
  bool behindCoplanar = false;                // depth-biased back: a surface it shares stays in front
};

struct LightingOptions {
  float ambient = 0.42f;  // hemisphere ambient, sky half
  float ground = 0.28f;   // hemisphere ambient, ground half: undersides stay readable
  float key = 0.62f;      // key light from the camera's upper left
  float fill = 0.18f;     // fill light from the lower right
  float specular = 0.18f; // small highlight: tells flat faces apart
  float shininess = 40.0f;
};

class MeshRenderer {
public:
  static Result<MeshRenderer> create();

  LightingOptions lighting;

  // Starts a pass with this camera; the viewport must already be set.
  void begin(const Camera& camera);
  // The mesh must stay alive until flush().
  void submit(const Mesh& mesh, const glm::mat4& model, const MeshStyle& style);
  void flush();

private:
  struct Draw {
    const Mesh* mesh;
    glm::mat4 model;
    MeshStyle style;
    float depth; // view-space distance of the bounds centre, for the transparent sort
  };
  void drawOne(const Draw& d);

  ShaderProgram program_;
  glm::mat4 viewProj_{1.0f};
  glm::mat4 view_{1.0f};
  glm::vec3 eye_{0.0f}, keyDir_{0.0f}, fillDir_{0.0f};
  std::vector<Draw> opaque_, transparent_; // kept between frames: no allocation when steady
};

} // namespace mw::render
