#include "render/grid.h"

#include <glm/matrix.hpp>

#include <cmath>
#include <string>
#include <utility>

namespace mw::render {
namespace {

const char* kGridVertex = R"(#version 330 core
uniform mat4 uViewProj;
uniform vec3 uCentre;
uniform float uRadius;
out vec3 vWorld;
void main() {
  const vec2 corners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(1.0, 1.0));
  vec2 c = corners[gl_VertexID];
  vWorld = vec3(uCentre.xy + uRadius * c, uCentre.z);
  gl_Position = uViewProj * vec4(vWorld, 1.0);
}
)";

// The line pattern, shared by the plane (Grid::draw) and the backdrop pass (drawOnBackdrop).
const char* kGridLines = R"(
uniform vec3 uCentre;
uniform float uRadius;
uniform float uSpacing;
uniform float uMajor;
uniform vec4 uMinorColor, uMajorColor, uXColor, uYColor;
// Coverage of the lines of spacing s at p, about `width` pixels wide, and how dense they are.
// `fw`: fwidth(p), computed once for every line set (derivatives are the costly part under
// software GL).
float lines(vec2 p, vec2 fw, float s, float width, out float density) {
  vec2 coord = p / s;
  vec2 deriv = max(fw / s, vec2(1e-6));
  vec2 dist = abs(fract(coord - 0.5) - 0.5) / deriv; // pixels to the nearest line
  density = max(deriv.x, deriv.y);
  return 1.0 - clamp(min(dist.x, dist.y) - 0.5 * width + 0.5, 0.0, 1.0);
}
float axis(float v, float fw, float width) {
  return 1.0 - clamp(abs(v) / max(fw, 1e-6) - 0.5 * width + 0.5, 0.0, 1.0);
}
// The grid's colour at p on the plane, its alpha faded towards uRadius.
vec4 gridColor(vec2 p, vec2 fw) {
  float fade = 1.0 - smoothstep(0.45 * uRadius, uRadius, length(p - uCentre.xy));
  float dMinor, dMajor;
  float minor = lines(p, fw, uSpacing, 1.0, dMinor);
  float major = lines(p, fw, uSpacing * uMajor, 1.3, dMajor);
  minor *= 1.0 - smoothstep(0.12, 0.35, dMinor); // fewer than ~3 px apart: fade before moire
  major *= 1.0 - smoothstep(0.12, 0.35, dMajor);
  vec4 c = vec4(uMinorColor.rgb, uMinorColor.a * minor);
  c = mix(c, vec4(uMajorColor.rgb, uMajorColor.a), major);
  float ax = axis(p.y, fw.y, 1.8); // the x axis is the line y = 0
  float ay = axis(p.x, fw.x, 1.8);
  c = mix(c, uXColor, ax * uXColor.a);
  c = mix(c, uYColor, ay * uYColor.a);
  return vec4(c.rgb, c.a * fade);
}
)";

const char* kGridFragmentMain = R"(
in vec3 vWorld;
out vec4 fragColor;
void main() {
  vec2 p = vWorld.xy;
  vec2 fw = fwidth(p); // before any discard: derivatives need the whole pixel quad
  if (length(p - uCentre.xy) >= uRadius) discard;
  fragColor = gridColor(p, fw);
  if (fragColor.a < 0.004) discard;
}
)";

// One triangle over the viewport at the far plane (drawn only where the depth buffer is still
// clear): the backdrop's gradient, and where the pixel's ray meets the plane z = uHeight, the grid
// over it. The ray comes from the near and far points of the pixel, interpolated linearly in clip
// space (w = 1, so that is exact) and divided per pixel; orthographic views work the same.
const char* kFloorVertex = R"(#version 330 core
uniform mat4 uInvViewProj;
out vec4 vNear, vFar;
out float vT;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  vT = 0.5 * (p.y + 1.0);
  vNear = uInvViewProj * vec4(p, -1.0, 1.0);
  vFar = uInvViewProj * vec4(p, 1.0, 1.0);
  gl_Position = vec4(p, 1.0, 1.0);
}
)";

const char* kFloorFragmentMain = R"(
in vec4 vNear, vFar;
in float vT;
uniform vec3 uTop, uBottom;
uniform float uHeight;
out vec4 fragColor;
void main() {
  vec3 back = mix(uBottom, uTop, clamp(vT, 0.0, 1.0));
  vec3 n = vNear.xyz / vNear.w, f = vFar.xyz / vFar.w;
  float dz = f.z - n.z;
  float t = abs(dz) > 1e-9 ? (uHeight - n.z) / dz : -1.0;
  bool hit = t > 0.0 && t < 1.0;
  vec2 p = hit ? mix(n.xy, f.xy, t) : uCentre.xy + vec2(2.0 * uRadius); // missed: outside the fade
  vec2 fw = fwidth(p);
  vec4 g = gridColor(p, fw);
  // A select, not a blend: NaNs of a missed ray never reach the picture.
  fragColor = vec4(hit ? mix(back, g.rgb, g.a) : back, 1.0);
}
)";

} // namespace

Result<Grid> Grid::create() {
  const std::string head = "#version 330 core\n";
  auto program = ShaderProgram::create("grid", kGridVertex, (head + kGridLines + kGridFragmentMain).c_str());
  if (!program) return program.status();
  auto floor = ShaderProgram::create("grid on backdrop", kFloorVertex,
                                     (head + kGridLines + kFloorFragmentMain).c_str());
  if (!floor) return floor.status();
  Grid g;
  g.program_ = std::move(program).value();
  g.floorProgram_ = std::move(floor).value();
  glGenVertexArrays(1, &g.vao_); // core profile refuses draws without a bound VAO
  return g;
}

Grid& Grid::operator=(Grid&& other) noexcept {
  if (this != &other) {
    if (vao_) glDeleteVertexArrays(1, &vao_);
    program_ = std::move(other.program_);
    floorProgram_ = std::move(other.floorProgram_);
    vao_ = std::exchange(other.vao_, 0);
  }
  return *this;
}

Grid::~Grid() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

namespace {

void setLineUniforms(ShaderProgram& program, const Camera& camera, const GridOptions& o) {
  // Centre on the target, snapped to major lines so the pattern does not swim while panning.
  const float major = o.spacing * float(o.majorEvery);
  glm::vec3 centre(std::round(camera.target().x / major) * major,
                   std::round(camera.target().y / major) * major, o.height);
  program.set("uCentre", centre);
  program.set("uRadius", o.fadeRadius);
  program.set("uSpacing", o.spacing);
  program.set("uMajor", float(o.majorEvery));
  program.set("uMinorColor", o.minorColor);
  program.set("uMajorColor", o.majorColor);
  program.set("uXColor", o.xAxisColor);
  program.set("uYColor", o.yAxisColor);
}

} // namespace

void Grid::drawOnBackdrop(const Camera& camera, const GridOptions& o, const glm::vec3& top,
                          const glm::vec3& bottom) {
  floorProgram_.use();
  setLineUniforms(floorProgram_, camera, o);
  floorProgram_.set("uInvViewProj", glm::inverse(camera.viewProjection()));
  floorProgram_.set("uHeight", o.height);
  floorProgram_.set("uTop", top);
  floorProgram_.set("uBottom", bottom);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL); // only where nothing was drawn
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
  glUseProgram(0);
}

void Grid::draw(const Camera& camera, const GridOptions& o) {
  program_.use();
  setLineUniforms(program_, camera, o);
  program_.set("uViewProj", camera.viewProjection());
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glUseProgram(0);
}

} // namespace mw::render
