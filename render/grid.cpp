#include "render/grid.h"

#include <cmath>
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

const char* kGridFragment = R"(#version 330 core
in vec3 vWorld;
uniform vec3 uCentre;
uniform float uRadius;
uniform float uSpacing;
uniform float uMajor;
uniform vec4 uMinorColor, uMajorColor, uXColor, uYColor;
out vec4 fragColor;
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
void main() {
  vec2 p = vWorld.xy;
  vec2 fw = fwidth(p); // before any discard: derivatives need the whole pixel quad
  float fade = 1.0 - smoothstep(0.45 * uRadius, uRadius, length(p - uCentre.xy));
  if (fade <= 0.0) discard;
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
  fragColor = vec4(c.rgb, c.a * fade);
  if (fragColor.a < 0.004) discard;
}
)";

} // namespace

Result<Grid> Grid::create() {
  auto program = ShaderProgram::create("grid", kGridVertex, kGridFragment);
  if (!program) return program.status();
  Grid g;
  g.program_ = std::move(program).value();
  glGenVertexArrays(1, &g.vao_); // core profile refuses draws without a bound VAO
  return g;
}

Grid& Grid::operator=(Grid&& other) noexcept {
  if (this != &other) {
    if (vao_) glDeleteVertexArrays(1, &vao_);
    program_ = std::move(other.program_);
    vao_ = std::exchange(other.vao_, 0);
  }
  return *this;
}

Grid::~Grid() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
}

void Grid::draw(const Camera& camera, const GridOptions& o) {
  program_.use();
  // Centre on the target, snapped to major lines so the pattern does not swim while panning.
  const float major = o.spacing * float(o.majorEvery);
  glm::vec3 centre(std::round(camera.target().x / major) * major,
                   std::round(camera.target().y / major) * major, o.height);
  program_.set("uViewProj", camera.viewProjection());
  program_.set("uCentre", centre);
  program_.set("uRadius", o.fadeRadius);
  program_.set("uSpacing", o.spacing);
  program_.set("uMajor", float(o.majorEvery));
  program_.set("uMinorColor", o.minorColor);
  program_.set("uMajorColor", o.majorColor);
  program_.set("uXColor", o.xAxisColor);
  program_.set("uYColor", o.yAxisColor);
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
