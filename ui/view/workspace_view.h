// Draws the Scene (view side, OpenGL through mw_render; UI thread only): opaque parts, backdrop,
// ground grid, the glass enclosure, outlines, assembly paths and the gizmo, into an offscreen
// buffer that is blitted into the workspace rectangle. Meshes are uploaded only when the scene's
// geometry revision changes.
//
// Anti-aliasing follows the motion (issue 16, item 12): a frame in which the picture changed
// (orbiting, dragging, the animation) is drawn single-sampled straight into the window, and the
// first frame after it that changes nothing draws the same picture again multisampled into the
// offscreen buffer, which then stays up (blitted under ImGui each frame). Under Mesa's software
// GL, 2 or 4 samples cost as much as the rest of the frame together, and the copy another tenth.
#pragma once

#include "render/backdrop.h"
#include "render/framebuffer.h"
#include "render/grid.h"
#include "render/line_batch.h"
#include "render/mesh.h"
#include "render/mesh_renderer.h"
#include "ui/scene/layout.h"
#include "ui/state/app_state.h"
#include "ui/view/view_parts.h"

#include <map>
#include <memory>
#include <vector>

namespace mw::ui {

// Where a frame's GL time goes (--bench-phases: glFinish after each phase), in ms.
struct ViewPhases {
  double backdrop = 0, opaque = 0, grid = 0, lines = 0, glass = 0, overlay = 0, blit = 0;
  bool rendered = false; // false: the cached view was blitted again
};

class WorkspaceView {
public:
  // `samples`: MSAA samples of the still picture (-1: kDefaultSamples; 1: no anti-aliasing).
  static Result<std::unique_ptr<WorkspaceView>> create(int samples = -1);
  static constexpr int kDefaultSamples = 4;
  int samples() const { return lastSamples_; } // of the picture drawn last
  // The picture shown was drawn while it moved (single-sampled, not kept): one more frame draws
  // the still one.
  bool refinePending() const { return haveDrawn_ && !stillValid_; }

  // `workspace` in window coordinates; `pixelScale` = framebuffer pixels per window unit;
  // `framebufferHeight` of the window (GL's origin is bottom-left). The 3-D view is drawn again
  // only when what it shows changed (scene, camera, gizmo, toggles, size); otherwise the last
  // picture is blitted (polyscope's scene buffer): a frame for a tooltip costs no 3-D drawing.
  Status render(AppState& state, const Rect& workspace, float pixelScale, int framebufferHeight);

  int uploads() const { return uploads_; } // mesh rebuilds so far (frame bench)
  // Redraw even when nothing changed (the frame bench measures the drawing itself).
  void setAlwaysRedraw(bool on) { alwaysRedraw_ = on; }
  // Times each phase (with a glFinish after it) into `phases`; null: off.
  void setPhaseTimer(ViewPhases* phases) { phases_ = phases; }
  // ViewPart bits to leave out (the frame bench's --bench-skip); 0: everything drawn.
  void setSkipped(unsigned parts) { skipped_ = parts; }

private:
  // Everything the picture depends on, to tell whether it must be drawn again.
  struct ViewKey {
    uint64_t geometry = 0, scene = 0, sphere = 0;
    glm::mat4 viewProj{0.0f};
    int width = 0, height = 0;
    bool gizmo = false;
    int gizmoKind = 0, gizmoHot = -1;
    glm::vec3 gizmoOrigin{0.0f}, gizmoLo{0.0f}, gizmoHi{0.0f}; // lo, hi: a keep-out's face handles
    float gizmoLength = 0.0f;
    unsigned toggles = 0;
    size_t selection = 0;
    bool operator==(const ViewKey& o) const;
  };
  ViewKey keyOf(const AppState& s, int w, int h) const;
  render::MeshRenderer meshes_;
  render::LineRenderer lineRenderer_;
  render::Grid grid_;
  render::Backdrop backdrop_;
  render::Framebuffer still_; // kDefaultSamples: the picture kept while nothing changes
  int lastSamples_ = 1;
  bool stillValid_ = false; // still_ holds the picture of drawn_
  render::LineBatch lines_, overlay_;
  std::vector<render::Mesh> cache_;
  uint64_t cachedGeometry_ = ~uint64_t(0);
  render::Mesh sphere_; // the insertion-direction map around the selected part
  uint64_t sphereRevision_ = ~uint64_t(0);
  int uploads_ = 0;
  // Feature edges of the enclosure and the sweeps, rebuilt with the meshes (not every frame).
  std::map<size_t, std::vector<glm::vec3>> edges_;
  ViewKey drawn_;
  bool haveDrawn_ = false, alwaysRedraw_ = false;
  ViewPhases* phases_ = nullptr;
  unsigned skipped_ = 0;
};

} // namespace mw::ui
