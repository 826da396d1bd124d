#include "ui/view/workspace_view.h"

#include "render/gl.h"
#include "render/math/mesh_builders.h"
#include "ui/jobs/jobs.h"

#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cmath>
#include <map>

namespace mw::ui {
namespace {

render::MeshData meshOf(const SceneItem& it) {
  switch (it.shape) {
  case ItemShape::Box:
    return render::boxMesh(glm::min(it.a, it.b), glm::max(it.a, it.b));
  case ItemShape::Capsule:
    return render::capsuleMesh(it.a, it.b, it.radius);
  case ItemShape::Polytope:
    return render::polytopeMesh(it.vertices, it.triangles);
  case ItemShape::Mesh:
    return render::triangleMesh(it.vertices, it.triangles);
  }
  return {};
}

// Edges between triangles of different planes, as point pairs.
std::vector<glm::vec3> featureEdges(const SceneItem& it) {
  std::map<std::pair<int, int>, std::vector<glm::vec3>> normals;
  for (const auto& t : it.triangles) {
    const glm::vec3 a = it.vertices[size_t(t[0])], b = it.vertices[size_t(t[1])],
                    c = it.vertices[size_t(t[2])];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    for (int k = 0; k < 3; ++k) {
      int i = t[size_t(k)], j = t[size_t((k + 1) % 3)];
      if (i > j) std::swap(i, j);
      normals[{i, j}].push_back(n);
    }
  }
  std::vector<glm::vec3> out;
  for (const auto& [e, ns] : normals) {
    if (ns.size() == 2 && std::abs(glm::dot(ns[0], ns[1])) > 0.9995f) continue;
    out.push_back(it.vertices[size_t(e.first)]);
    out.push_back(it.vertices[size_t(e.second)]);
  }
  return out;
}

const glm::vec4 kRed(0.93f, 0.20f, 0.18f, 1.0f);
const glm::vec4 kOrange(0.98f, 0.60f, 0.10f, 1.0f);
const glm::vec4 kYellow(1.0f, 0.93f, 0.0f, 1.0f);
const glm::vec4 kBlocking(1.0f, 0.42f, 0.36f, 1.0f);

render::MeshStyle styleOf(const SceneItem& it) {
  render::MeshStyle st;
  st.color = it.color;
  st.transparent = it.transparent;
  // A sweep shares faces with its part's final box: no z-fighting, the part shows in its own colour.
  st.behindCoplanar = it.role == ItemRole::Sweep;
  switch (it.highlight) {
  case Highlight::None:
    break;
  case Highlight::Hovered:
    st.emphasis = glm::vec4(1.0f, 1.0f, 1.0f, 0.35f);
    break;
  case Highlight::Selected:
    st.emphasis = glm::vec4(0.35f, 0.65f, 1.0f, 0.9f);
    break;
  case Highlight::Infeasible:
    st.color = glm::vec4(glm::mix(glm::vec3(kRed), glm::vec3(it.color), 0.12f), it.color.a);
    st.emphasis = glm::vec4(1.0f, 0.25f, 0.2f, 0.6f);
    break;
  case Highlight::Costly:
    st.color = glm::vec4(glm::mix(glm::vec3(kOrange), glm::vec3(it.color), 0.25f), it.color.a);
    st.emphasis = glm::vec4(1.0f, 0.7f, 0.2f, 0.6f);
    break;
  case Highlight::Loose:
    st.color = glm::vec4(glm::mix(glm::vec3(kYellow), glm::vec3(it.color), 0.05f), it.color.a);
    st.emphasis = glm::vec4(1.0f, 1.0f, 0.55f, 0.7f);
    break;
  case Highlight::Blocking: // what a shown sweep runs into: a lighter, glowing red
    st.color = glm::vec4(glm::mix(glm::vec3(kBlocking), glm::vec3(it.color), 0.10f), it.color.a);
    st.emphasis = glm::vec4(1.0f, 0.80f, 0.70f, 0.95f);
    break;
  }
  return st;
}

glm::vec4 axisColor(int axis, bool hot, bool locked) {
  if (locked) return glm::vec4(0.45f, 0.46f, 0.50f, 0.9f);
  glm::vec4 c = axis == 0   ? glm::vec4(0.93f, 0.30f, 0.28f, 1.0f)
                : axis == 1 ? glm::vec4(0.36f, 0.80f, 0.32f, 1.0f)
                            : glm::vec4(0.30f, 0.52f, 0.98f, 1.0f);
  if (hot) c = glm::vec4(1.0f, 0.92f, 0.35f, 1.0f);
  return c;
}

} // namespace

Result<std::unique_ptr<WorkspaceView>> WorkspaceView::create(int samples) {
  auto v = std::make_unique<WorkspaceView>();
  auto m = render::MeshRenderer::create();
  if (!m) return m.status();
  v->meshes_ = std::move(m).value();
  auto l = render::LineRenderer::create();
  if (!l) return l.status();
  v->lineRenderer_ = std::move(l).value();
  auto g = render::Grid::create();
  if (!g) return g.status();
  v->grid_ = std::move(g).value();
  auto b = render::Backdrop::create();
  if (!b) return b.status();
  v->backdrop_ = std::move(b).value();
  auto still = render::Framebuffer::create(
      64, 64, render::FramebufferOptions{samples > 0 ? samples : kDefaultSamples});
  if (!still) return still.status();
  v->still_ = std::move(still).value();
  return v;
}

bool WorkspaceView::ViewKey::operator==(const ViewKey& o) const {
  return geometry == o.geometry && scene == o.scene && sphere == o.sphere && viewProj == o.viewProj &&
         width == o.width && height == o.height && gizmo == o.gizmo && gizmoKind == o.gizmoKind &&
         gizmoHot == o.gizmoHot && gizmoOrigin == o.gizmoOrigin && gizmoLo == o.gizmoLo &&
         gizmoHi == o.gizmoHi && gizmoLength == o.gizmoLength && toggles == o.toggles &&
         selection == o.selection;
}

WorkspaceView::ViewKey WorkspaceView::keyOf(const AppState& s, int w, int h) const {
  ViewKey k;
  k.geometry = s.scene.geometryRevision;
  k.scene = s.scene.revision;
  glm::vec3 c(0.0f);
  float r = 0.0f;
  const bool sphere = insertionSphereFrame(s, c, r);
  k.sphere = sphere ? s.insertion.sphereRevision * 1315423911u + uint64_t(std::lround(r * 100.0f)) +
                          uint64_t(std::lround((c.x + 3.0f * c.y + 7.0f * c.z) * 100.0f))
                    : 0;
  k.viewProj = s.camera.viewProjection();
  k.width = w;
  k.height = h;
  k.gizmo = s.gizmo.visible;
  k.gizmoKind = int(s.gizmo.kind);
  k.gizmoHot = s.gizmo.hot;
  k.gizmoOrigin = s.gizmo.origin;
  k.gizmoLo = s.gizmo.keepout >= 0 ? s.gizmo.boxLo : glm::vec3(0.0f);
  k.gizmoHi = s.gizmo.keepout >= 0 ? s.gizmo.boxHi : glm::vec3(0.0f);
  k.gizmoLength = s.gizmo.length;
  k.toggles = (s.view.grid ? 1u : 0u) | (s.view.paths ? 2u : 0u) | (s.view.enclosure ? 4u : 0u) |
              (s.anim.active ? 8u : 0u) | (s.gizmo.locked[0] ? 16u : 0u) | (s.gizmo.locked[1] ? 32u : 0u) |
              (s.gizmo.locked[2] ? 64u : 0u);
  k.selection = 0;
  for (int c2 : s.selection.components) k.selection = k.selection * 31 + size_t(c2) + 1;
  k.selection = k.selection * 31 + size_t(s.selection.keepout + 1);
  return k;
}

Status WorkspaceView::render(AppState& s, const Rect& ws, float scale, int fbHeight) {
  using Clock = std::chrono::steady_clock;
  auto mark = Clock::now();
  auto phase = [&](double ViewPhases::*field) { // with the timer on: finish the GL work, book it
    if (!phases_) return;
    glFinish();
    const auto now = Clock::now();
    phases_->*field = std::chrono::duration<double, std::milli>(now - mark).count();
    mark = now;
  };
  if (phases_) *phases_ = ViewPhases{};
  const int w = std::max(1, int(std::lround(ws.w * scale))), h = std::max(1, int(std::lround(ws.h * scale)));
  if (still_.width() != w || still_.height() != h) {
    Status st = still_.resize(w, h);
    if (!st) return st;
    haveDrawn_ = stillValid_ = false;
  }
  const int x = int(std::lround(ws.x * scale));
  const int y = fbHeight - int(std::lround((ws.y + ws.h) * scale));
  const ViewKey key = keyOf(s, w, h);
  const bool same = haveDrawn_ && key == drawn_;
  if (same && stillValid_ && !alwaysRedraw_) { // nothing changed: show the still picture again
    still_.blitToWindow(x, y);
    phase(&ViewPhases::blit);
    return render::glStatus("workspace view");
  }
  // Changed since the last frame: straight into the window's back buffer, single-sampled (no
  // copy either); unchanged since (the motion stopped): the still picture, multisampled, kept.
  const bool direct = !same;
  if (direct) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(x, y, w, h);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, y, w, h);
    lastSamples_ = 1;
  } else {
    still_.bind();
    lastSamples_ = still_.samples();
  }
  if (phases_) phases_->rendered = true;
  Scene& scene = s.scene;
  if (cachedGeometry_ != scene.geometryRevision || cache_.size() != scene.items.size()) {
    cache_.clear();
    edges_.clear();
    for (const auto& it : scene.items) cache_.push_back(render::Mesh::upload(meshOf(it)));
    cachedGeometry_ = scene.geometryRevision;
    ++uploads_;
  }
  // Feature edges once per geometry, on first use (they walk every triangle).
  auto edgesOf = [&](size_t item) -> const std::vector<glm::vec3>& {
    auto it = edges_.find(item);
    if (it == edges_.end()) it = edges_.emplace(item, featureEdges(scene.items[item])).first;
    return it->second;
  };
  const render::Camera& cam = s.camera;
  auto drawn = [&](unsigned part) { return (skipped_ & part) == 0; };
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  glClearDepth(1.0);
  // Drawn straight into the window, whose depth drawFrame() has just cleared with its colour: a
  // clear here would be scissored to the workspace, which Mesa's llvmpipe can only do by drawing
  // a quad over it (colour and depth), about 1.7 ms of CPU per frame at 1400x860.
  if (!direct) glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  // Opaque parts, then the backdrop only where they left the depth buffer clear.
  meshes_.begin(cam);
  for (size_t i = 0; i < scene.items.size() && drawn(kViewOpaque); ++i) {
    const SceneItem& it = scene.items[i];
    if (!it.visible || it.transparent) continue;
    meshes_.submit(cache_[i], it.transform, styleOf(it));
  }
  meshes_.flush();
  phase(&ViewPhases::opaque);
  if (drawn(kViewBackdrop))
    backdrop_.draw(glm::vec3(0.30f, 0.33f, 0.38f), glm::vec3(0.13f, 0.14f, 0.16f), true);
  phase(&ViewPhases::backdrop);

  if (s.view.grid && drawn(kViewGrid)) {
    render::GridOptions g;
    g.height = scene.floorZ() - 0.05f;
    glm::vec3 lo, hi;
    // Faded out at 1.5 diagonals: the floor near the device, not to the horizon (each grid pixel is
    // shaded in software GL).
    if (scene.bounds(lo, hi)) g.fadeRadius = std::max(250.0f, 1.5f * glm::length(hi - lo));
    grid_.draw(cam, g);
  }
  phase(&ViewPhases::grid);

  // Outlines, paths.
  lines_.clear();
  for (const auto& it : scene.items) {
    if (!it.visible || !it.outline || it.shape != ItemShape::Box) continue;
    const glm::vec3 off(it.transform[3]);
    glm::vec4 col(0.05f, 0.06f, 0.08f, 0.55f);
    if (it.highlight == Highlight::Infeasible) col = glm::vec4(0.55f, 0.02f, 0.02f, 0.9f);
    if (it.highlight == Highlight::Loose) col = glm::vec4(0.40f, 0.33f, 0.0f, 1.0f);
    if (it.highlight == Highlight::Selected) col = glm::vec4(0.55f, 0.80f, 1.0f, 1.0f);
    if (it.highlight == Highlight::Blocking) col = glm::vec4(1.0f, 0.90f, 0.84f, 1.0f);
    const float width = it.highlight == Highlight::Blocking   ? 2.6f
                        : it.highlight == Highlight::Selected ? 2.0f
                                                              : 1.2f;
    lines_.addSegments(render::boxEdges(glm::min(it.a, it.b) + off, glm::max(it.a, it.b) + off), col, width);
  }
  // What a shown sweep runs into, when it is a mount (a polytope): its edges, bright.
  for (size_t i = 0; i < scene.items.size(); ++i) {
    const SceneItem& it = scene.items[i];
    if (it.visible && it.highlight == Highlight::Blocking && it.shape == ItemShape::Polytope)
      lines_.addSegments(edgesOf(i), glm::vec4(1.0f, 0.90f, 0.84f, 1.0f), 2.6f);
  }
  if (s.view.paths && !s.anim.active) {
    for (const auto& p : scene.paths) {
      glm::vec4 col = p.color;
      col.a = s.selection.contains(p.owner) ? 1.0f : 0.55f;
      lines_.addPolyline(p.points, col, s.selection.contains(p.owner) ? 3.0f : 1.6f);
    }
  }
  if (!lines_.empty() && drawn(kViewLines)) lineRenderer_.draw(lines_, cam);
  phase(&ViewPhases::lines);

  // Glass enclosure, and the insertion-direction sphere around the selected part.
  glm::vec3 sphereCentre(0.0f);
  float sphereRadius = 0.0f;
  const bool sphere = insertionSphereFrame(s, sphereCentre, sphereRadius);
  if (sphere && sphereRevision_ != s.insertion.sphereRevision) {
    sphere_ = render::Mesh::upload(s.insertion.sphere);
    sphereRevision_ = s.insertion.sphereRevision;
  }
  meshes_.begin(cam);
  for (size_t i = 0; i < scene.items.size() && drawn(kViewGlass); ++i) {
    const SceneItem& it = scene.items[i];
    if (!it.visible || !it.transparent) continue;
    meshes_.submit(cache_[i], it.transform, styleOf(it));
  }
  if (sphere && drawn(kViewGlass)) {
    render::MeshStyle st;
    st.transparent = true;
    const glm::mat4 model =
        glm::scale(glm::translate(glm::mat4(1.0f), sphereCentre), glm::vec3(sphereRadius));
    meshes_.submit(sphere_, model, st);
  }
  meshes_.flush();
  phase(&ViewPhases::glass);

  // Enclosure feature edges (not the triangulation), so the hull reads where the glass is faint.
  overlay_.clear();
  for (size_t i = 0; i < scene.items.size(); ++i) {
    const SceneItem& it = scene.items[i];
    if (it.role == ItemRole::Keepout && it.visible) // dark edges: the keep-out reads as a solid cut-out
      overlay_.addSegments(edgesOf(i),
                           it.highlight == Highlight::Selected  ? glm::vec4(0.55f, 0.80f, 1.0f, 1.0f)
                           : it.highlight == Highlight::Hovered ? glm::vec4(0.42f, 0.46f, 0.60f, 1.0f)
                                                                : glm::vec4(0.10f, 0.10f, 0.16f, 0.95f),
                           it.highlight == Highlight::None ? 1.8f : 2.4f);
    else if (it.role == ItemRole::Corridor && it.visible)
      overlay_.addSegments(edgesOf(i), glm::vec4(it.color.r, it.color.g, it.color.b, 0.9f), 1.4f);
    if (it.role != ItemRole::Enclosure || !it.visible) continue;
    overlay_.addSegments(edgesOf(i), glm::vec4(0.80f, 0.88f, 0.98f, 0.55f), 1.4f);
  }
  // Colliding sweeps: darker edges on the translucent red solid, so its shape reads.
  const glm::vec4 sweepEdge(0.50f, 0.03f, 0.03f, 0.95f);
  for (size_t i = 0; i < scene.items.size(); ++i) {
    const SceneItem& it = scene.items[i];
    if (it.role != ItemRole::Sweep || !it.visible) continue;
    if (it.shape == ItemShape::Polytope)
      overlay_.addSegments(edgesOf(i), sweepEdge, 1.8f);
    else if (it.shape == ItemShape::Capsule)
      overlay_.add(it.a, it.b, sweepEdge, 1.8f);
    else if (it.shape == ItemShape::Box)
      overlay_.addSegments(render::boxEdges(glm::min(it.a, it.b), glm::max(it.a, it.b)), sweepEdge, 1.8f);
  }
  if (!overlay_.empty() && drawn(kViewOverlay)) lineRenderer_.draw(overlay_, cam);

  // The part's current approach on the sphere: a white arrow coming in from where it starts.
  if (sphere && drawn(kViewOverlay)) {
    overlay_.clear();
    const InsertionMapResult& r = s.insertion.result;
    const Vec3 u = approachDirection(r.currentAlpha, r.currentBeta);
    const glm::vec3 d(float(u.x()), float(u.y()), float(u.z()));
    const glm::vec3 from = sphereCentre - 1.7f * sphereRadius * d,
                    to = sphereCentre - 1.02f * sphereRadius * d;
    const glm::vec4 white(1.0f, 1.0f, 1.0f, 0.95f);
    overlay_.add(from, to, white, 3.0f);
    const glm::vec3 side = glm::normalize(glm::abs(d.z) < 0.9f ? glm::cross(d, glm::vec3(0, 0, 1))
                                                               : glm::cross(d, glm::vec3(1, 0, 0)));
    const float hl = 0.18f * sphereRadius;
    overlay_.add(to, to - hl * d + 0.5f * hl * side, white, 3.0f);
    overlay_.add(to, to - hl * d - 0.5f * hl * side, white, 3.0f);
    render::LineStyle ls;
    ls.depthTest = false;
    lineRenderer_.draw(overlay_, cam, ls);
  }

  // The gizmo, over everything.
  if (s.gizmo.visible && drawn(kViewOverlay)) {
    overlay_.clear();
    const Gizmo& g = s.gizmo;
    for (int a = 0; a < 3; ++a) {
      const glm::vec4 col = axisColor(a, g.hot == a, g.kind == GizmoKind::Translate && g.locked[size_t(a)]);
      if (g.kind == GizmoKind::Translate) {
        const glm::vec3 tip = g.tip(a);
        overlay_.add(g.origin, tip, col, g.hot == a ? 5.0f : 3.5f);
        // Arrow head: a small cross of segments.
        const glm::vec3 u = axisVector((a + 1) % 3), v = axisVector((a + 2) % 3), d = axisVector(a);
        const float hl = 0.18f * g.length;
        for (const glm::vec3& side : {u, -u, v, -v})
          overlay_.add(tip, tip - hl * d + 0.45f * hl * side, col, 3.0f);
      } else {
        overlay_.addPolyline(g.ring(a), col, g.hot == a ? 4.5f : 3.0f);
      }
    }
    // A keep-out's face handles: a small square facing the viewer at the centre of each face, in
    // its axis's colour (hot: yellow).
    if (g.keepout >= 0) {
      const glm::vec3 r = cam.right(), u = cam.up();
      for (int f = 0; f < 6; ++f) {
        const glm::vec3 c = g.faceCentre(f);
        const float h = GizmoOptions{}.facePixels * cam.pixelSizeAt(c);
        const glm::vec4 col = axisColor(f / 2, g.hot == 3 + f, false);
        const glm::vec3 p[4] = {c - h * r - h * u, c + h * r - h * u, c + h * r + h * u, c - h * r + h * u};
        for (int e = 0; e < 4; ++e) overlay_.add(p[e], p[(e + 1) % 4], col, g.hot == 3 + f ? 4.0f : 2.5f);
        overlay_.add(p[0], p[2], col, 1.5f);
        overlay_.add(p[1], p[3], col, 1.5f);
      }
    }
    render::LineStyle ls;
    ls.depthTest = false;
    lineRenderer_.draw(overlay_, cam, ls);
  }

  phase(&ViewPhases::overlay);
  glDisable(GL_DEPTH_TEST);
  if (direct) {
    glDisable(GL_SCISSOR_TEST);
  } else {
    still_.blitToWindow(x, y);
  }
  phase(&ViewPhases::blit);
  drawn_ = key;
  haveDrawn_ = true;
  stillValid_ = !direct;
  return render::glStatus("workspace view");
}

} // namespace mw::ui
