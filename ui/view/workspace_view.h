// Draws the Scene (view side, OpenGL through mw_render; UI thread only): backdrop, opaque parts,
// ground grid, the glass enclosure, outlines, assembly paths and the gizmo, into a multisampled
// offscreen buffer that is blitted into the workspace rectangle. Meshes are uploaded only when
// the scene's geometry revision changes.
#pragma once

#include "render/backdrop.h"
#include "render/framebuffer.h"
#include "render/grid.h"
#include "render/line_batch.h"
#include "render/mesh.h"
#include "render/mesh_renderer.h"
#include "ui/scene/layout.h"
#include "ui/state/app_state.h"

#include <memory>
#include <vector>

namespace mw::ui {

class WorkspaceView {
public:
  static Result<std::unique_ptr<WorkspaceView>> create();

  // `workspace` in window coordinates; `pixelScale` = framebuffer pixels per window unit;
  // `framebufferHeight` of the window (GL's origin is bottom-left).
  Status render(AppState& state, const Rect& workspace, float pixelScale, int framebufferHeight);

  int uploads() const { return uploads_; } // mesh rebuilds so far (frame bench)

private:
  render::MeshRenderer meshes_;
  render::LineRenderer lineRenderer_;
  render::Grid grid_;
  render::Backdrop backdrop_;
  render::Framebuffer target_;
  render::LineBatch lines_, overlay_;
  std::vector<render::Mesh> cache_;
  uint64_t cachedGeometry_ = ~uint64_t(0);
  render::Mesh sphere_; // the insertion-direction map around the selected part
  uint64_t sphereRevision_ = ~uint64_t(0);
  int uploads_ = 0;
};

} // namespace mw::ui
