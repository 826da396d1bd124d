#include "render/mesh_renderer.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>

namespace mw::render {
namespace {

// Lighting per vertex (Gouraud): the parts are boxes, capsules and hulls with flat or smooth
// normals, where per-pixel lighting looks the same, and software GL (llvmpipe) then shades each
// pixel with one interpolated colour instead of two normalizations, the light terms and two
// transcendental calls (issue 16, item 12).
const char* kVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aColor;
uniform mat4 uModel;
uniform mat4 uNormalMatrix;
uniform mat4 uViewProj;
uniform vec4 uColor;
uniform int uVertexColors;
uniform int uTransparent;
uniform int uInside; // drawing the far (inner) side of a transparent hull: light its inside
uniform vec4 uEmphasis;
uniform vec3 uEye;
uniform vec3 uKeyDir;
uniform vec3 uFillDir;
uniform float uAmbient, uGround, uKey, uFill, uSpecular, uShininess;
out vec4 vShade;
void main() {
  vec4 world = uModel * vec4(aPosition, 1.0);
  vec4 base = uVertexColors != 0 ? aColor : uColor;
  vec3 n = normalize(mat3(uNormalMatrix) * aNormal);
  if (uInside != 0) n = -n;
  vec3 v = normalize(uEye - world.xyz);
  float hemi = mix(uGround, uAmbient, 0.5 + 0.5 * n.z);
  float key = max(dot(n, uKeyDir), 0.0);
  float fill = max(dot(n, uFillDir), 0.0);
  float h = max(dot(n, normalize(uKeyDir + v)), 0.0);
  float spec = h / (uShininess - uShininess * h + h); // Schlick's approximation of h^s
  float rim = 1.0 - max(dot(n, v), 0.0);
  rim *= rim;
  vec3 rgb = base.rgb * (hemi + uKey * key + uFill * fill) + vec3(uSpecular * spec);
  rgb += uEmphasis.rgb * uEmphasis.a * (0.25 + 0.9 * rim);
  float alpha = base.a;
  if (uTransparent != 0) alpha = mix(base.a, min(1.0, 2.2 * base.a), rim); // glass: edges denser
  vShade = vec4(rgb, alpha);
  gl_Position = uViewProj * world;
}
)";

const char* kFragment = R"(#version 330 core
in vec4 vShade;
out vec4 fragColor;
void main() { fragColor = vShade; }
)";

} // namespace

Result<MeshRenderer> MeshRenderer::create() {
  auto program = ShaderProgram::create("mesh", kVertex, kFragment);
  if (!program) return program.status();
  MeshRenderer r;
  r.program_ = std::move(program).value();
  return r;
}

void MeshRenderer::begin(const Camera& camera) {
  viewProj_ = camera.viewProjection();
  view_ = camera.view();
  eye_ = camera.eye();
  // Lights ride with the camera, so no orbit ever leaves the visible side dark.
  keyDir_ = glm::normalize(-camera.forward() + 0.8f * camera.up() - 0.5f * camera.right());
  fillDir_ = glm::normalize(-camera.forward() - 0.4f * camera.up() + 0.7f * camera.right());
  opaque_.clear();
  transparent_.clear();
}

void MeshRenderer::submit(const Mesh& mesh, const glm::mat4& model, const MeshStyle& style) {
  if (mesh.empty()) return;
  const glm::vec3 centre = 0.5f * (mesh.boundsLo() + mesh.boundsHi());
  const float depth = -(view_ * model * glm::vec4(centre, 1.0f)).z;
  (style.transparent ? transparent_ : opaque_).push_back(Draw{&mesh, model, style, depth});
}

void MeshRenderer::drawOne(const Draw& d) {
  program_.set("uModel", d.model);
  program_.set("uNormalMatrix", glm::mat4(glm::inverseTranspose(glm::mat3(d.model))));
  program_.set("uColor", d.style.color);
  program_.set("uVertexColors", d.mesh->hasVertexColors() ? 1 : 0);
  program_.set("uTransparent", d.style.transparent ? 1 : 0);
  program_.set("uEmphasis", d.style.emphasis);
  if (d.style.behindCoplanar) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
  }
  d.mesh->draw();
  if (d.style.behindCoplanar) glDisable(GL_POLYGON_OFFSET_FILL);
}

void MeshRenderer::flush() {
  program_.use();
  program_.set("uViewProj", viewProj_);
  program_.set("uEye", eye_);
  program_.set("uKeyDir", keyDir_);
  program_.set("uFillDir", fillDir_);
  program_.set("uAmbient", lighting.ambient);
  program_.set("uGround", lighting.ground);
  program_.set("uKey", lighting.key);
  program_.set("uFill", lighting.fill);
  program_.set("uSpecular", lighting.specular);
  program_.set("uShininess", lighting.shininess);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  program_.set("uInside", 0);
  // Near to far: the depth test then rejects hidden pixels before they are shaded.
  std::sort(opaque_.begin(), opaque_.end(), [](const Draw& a, const Draw& b) { return a.depth < b.depth; });
  for (const Draw& d : opaque_) drawOne(d);

  if (!transparent_.empty()) {
    std::sort(transparent_.begin(), transparent_.end(),
              [](const Draw& a, const Draw& b) { return a.depth > b.depth; });
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (const Draw& d : transparent_) {
      glCullFace(GL_FRONT); // far side first, lit from the inside
      program_.set("uInside", 1);
      drawOne(d);
      glCullFace(GL_BACK);
      program_.set("uInside", 0);
      drawOne(d);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glDisable(GL_CULL_FACE);
  glUseProgram(0);
}

} // namespace mw::render
