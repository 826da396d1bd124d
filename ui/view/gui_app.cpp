// The frame loop: one UI thread owns the document and is the only one calling GL. Each frame:
// events, panels (which emit actions), actions applied, pointer gestures, the optimizer's
// snapshot and events, the animation clock, the 3-D view, ImGui on top, and for --screenshot the
// PNG of the whole window after the requested number of frames.
#include "ui/view/gui_app.h"

#include "core/io/asset_paths.h"
#include "core/io/device_io.h"
#include "core/io/mesh_import.h"
#include "core/io/user_library.h"
#include "render/framebuffer.h"
#include "render/gl.h"
#include "render/png_writer.h"
#include "ui/jobs/jobs.h"
#include "ui/scene/drop_target.h"
#include "ui/scene/part_editor_input.h"
#include "ui/scene/scene_builder.h"
#include "ui/scene/workspace_input.h"
#include "ui/state/controller.h"
#include "ui/state/editing.h"
#include "ui/state/enclosure_edit.h"
#include "ui/state/part_editor.h"
#include "ui/view/analysis_panels.h"
#include "ui/view/imgui_layer.h"
#include "ui/view/inspector.h"
#include "ui/view/panels.h"
#include "ui/view/part_editor_panel.h"
#include "ui/view/window.h"
#include "ui/view/workspace_view.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <glm/trigonometric.hpp>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <numeric>
#include <thread>

namespace mw::ui {
namespace {

namespace fs = std::filesystem;

std::string findAssets() {
  auto dir = findAssetsDir(); // core/io/asset_paths.h: $MOUNTWISE_ASSETS, then next to the binary
  if (!dir) std::fprintf(stderr, "mountwise gui: %s\n", dir.message().c_str());
  return dir ? dir.value() : std::string();
}

void openInitial(AppState& st, const DocumentServices& sv, const GuiOptions& opt) {
  // Scripted runs (screenshots, benchmarks) never stop on the recovery dialog.
  const bool mayAsk = opt.recover && opt.screenshotPath.empty() && opt.benchFrames == 0;
  std::string path = opt.devicePath;
  const bool example = path.empty() && !opt.empty;
  if (example) path = st.library.assetsDir + "/devices/example.device.json";
  if (path.empty()) {
    offerRecovery(st, mayAsk); // unsaved work from last time
    return;
  }
  auto doc = openDocument(path);
  if (!doc) {
    st.setStatus(doc.message(), true);
    std::fprintf(stderr, "mountwise gui: %s\n", doc.message().c_str());
    return;
  }
  st.document = std::move(doc).value();
  if (example) {
    st.document->path.clear(); // Save asks where: never overwrite the bundled example
    st.document->name = "example";
  }
  refreshScene(st, sv);
  frameScene(st);
  st.setStatus(std::string("Opened ") + path +
                   (st.analysis.valid ? "  (valid)"
                                      : "  (" + std::to_string(st.analysis.report.issues.size()) +
                                            " issue(s): red parts, hover for why)") +
                   (st.document->openNotice.empty() ? "" : "; " + st.document->openNotice),
               !st.document->openNotice.empty());
  offerRecovery(st, mayAsk);
}

// Scripted edits for screenshots and tests, applied before the first frame.
void applyScript(AppState& st, const GuiOptions& opt) {
  if (!st.document || !st.document->device) return;
  const Device& dev = *st.document->device;
  for (const auto& m : opt.moves) {
    const int c = dev.indexOf(m.id);
    if (c < 0) {
      std::fprintf(stderr, "mountwise gui: --move: no component '%s'\n", m.id.c_str());
      continue;
    }
    setPosition(st, c, m.position, true);
  }
  if (!opt.select.empty()) {
    const int c = st.document->device->indexOf(opt.select);
    if (c >= 0) selectComponent(st, c);
  }
  if (opt.animate >= 0.0) {
    startAnimation(st);
    st.anim.playing = false;
    setAnimationTime(st, opt.animate * st.timeline.duration);
  }
  if (opt.insertionMap) apply(st, defaultServices(), Action::InsertionMap);
  if (!opt.exportPreview.empty()) {
    if (Status s = startExport(st, opt.exportPreview); !s)
      std::fprintf(stderr, "mountwise gui: --export-preview: %s\n", s.message().c_str());
  }
  if (opt.automatic) apply(st, defaultServices(), Action::Automatic);
}

// --edit-part: the part editor on a component file or on a KiCad board imported for it;
// --select box:N selects its box N (1-based, as the panel numbers them).
void openScriptedPart(AppState& st, const std::string& path, const std::string& select) {
  PartInfo part;
  part.kind = PartKind::Component;
  part.path = path;
  if (isKicadBoardPath(path)) {
    auto saved = importBoardToLibrary(st, path);
    if (!saved) {
      std::fprintf(stderr, "mountwise gui: --edit-part: %s\n", st.status.c_str());
      return;
    }
    part.path = *saved;
    part.user = true;
  } else {
    std::error_code ec;
    part.user =
        !st.library.userDir.empty() && fs::equivalent(fs::path(path).parent_path(), st.library.userDir, ec);
  }
  part.name = fs::path(part.path).stem().string();
  const std::string importStatus = st.status;
  if (Status s = openPartEditor(st, part); !s)
    std::fprintf(stderr, "mountwise gui: --edit-part: %s\n", s.message().c_str());
  else if (isKicadBoardPath(path))
    st.setStatus(importStatus); // the import summary, as a drop shows it
  if (st.partEditor.open && select.rfind("box:", 0) == 0)
    selectPartItem(st, PartSelection{PartItem::Box, std::atoi(select.c_str() + 4) - 1});
}

// --bench-frames: per-frame wall time (input, panels, hand-over from the workers, the 3-D view,
// ImGui, swap, glFinish) and the time the UI thread spends taking the workers' results.
struct FrameBench {
  std::vector<double> frameMs, pollMs, logicMs; // logic: everything before the GL draw
  std::vector<double> cpuMs;                    // process CPU time per frame (all threads: llvmpipe's too)
  std::vector<ViewPhases> phases;
  std::vector<double> imguiMs;
  int imguiVertices = 0; // of the last frame
  int runningFrames = 0, snapshots = 0, restarts = 0;
  int uploadsAtStart = 0, meshUploads = 0; // the view's mesh rebuilds during the measured frames
  static double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
  }
  static double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[size_t(std::min<double>(double(v.size() - 1), std::floor(q * double(v.size() - 1) + 0.5)))];
  }
  void print(const char* mode, int components, int width, int height, int samples) const {
    // mode: idle or running (the optimizer), then orbit or still (the camera)
    std::printf(
        "frame_bench mode=%s components=%d size=%dx%d samples=%d frames=%zu median_ms=%.2f p90_ms=%.2f "
        "p95_ms=%.2f max_ms=%.2f cpu_median_ms=%.2f cpu_mean_ms=%.2f logic_median_ms=%.2f "
        "poll_median_ms=%.3f poll_max_ms=%.3f optimizer_running_frames=%d optimizer_restarts=%d "
        "mesh_uploads=%d\n",
        mode, components, width, height, samples, frameMs.size(), quantile(frameMs, 0.5),
        quantile(frameMs, 0.9), quantile(frameMs, 0.95), quantile(frameMs, 1.0), quantile(cpuMs, 0.5),
        cpuMs.empty() ? 0.0 : std::accumulate(cpuMs.begin(), cpuMs.end(), 0.0) / double(cpuMs.size()),
        quantile(logicMs, 0.5), quantile(pollMs, 0.5), quantile(pollMs, 1.0), runningFrames, restarts,
        meshUploads);
    if (!phases.empty()) {
      auto med = [&](double ViewPhases::*f) {
        std::vector<double> v;
        for (const auto& p : phases) v.push_back(p.*f);
        return quantile(v, 0.5);
      };
      std::printf("frame_phases backdrop_ms=%.2f opaque_ms=%.2f grid_ms=%.2f lines_ms=%.2f glass_ms=%.2f "
                  "overlay_ms=%.2f blit_ms=%.2f imgui_ms=%.2f imgui_vertices=%d\n",
                  med(&ViewPhases::backdrop), med(&ViewPhases::opaque), med(&ViewPhases::grid),
                  med(&ViewPhases::lines), med(&ViewPhases::glass), med(&ViewPhases::overlay),
                  med(&ViewPhases::blit), quantile(imguiMs, 0.5), imguiVertices);
    }
    std::fflush(stdout);
  }
};

glm::vec3 dropPoint(const AppState& st, const Rect& ws, glm::vec2 pos) {
  return dropTarget(st, st.camera.screenRay(pos.x - ws.x, pos.y - ws.y)).point;
}

// MW_GUI_TRACE=FILE: the end-to-end test reads where things are and what state the app is in
// (palette rows, gizmo handles in window pixels; automatic mode, validity, animation time).
void writeTrace(const std::string& path, const AppState& st, const PanelContext& ctx, const Rect& ws,
                int frame) {
  std::string t = "frame " + std::to_string(frame) + "\n";
  char buf[256];
  for (const auto& [i, c] : ctx.rowCentres) {
    std::snprintf(buf, sizeof buf, "row %s %.0f %.0f\n", st.library.parts[size_t(i)].id.c_str(), c.x, c.y);
    t += buf;
  }
  for (const auto& [a, c] : ctx.buttonCentres) {
    std::snprintf(buf, sizeof buf, "button %d %.0f %.0f %s\n", int(a), c.x, c.y, actionInfo(a).label);
    t += buf;
  }
  if (st.gizmo.visible) {
    for (int a = 0; a < 3; ++a) {
      const glm::vec3 o = st.camera.project(st.gizmo.origin), e = st.camera.project(st.gizmo.tip(a));
      std::snprintf(buf, sizeof buf, "handle %d %.1f %.1f %.1f %.1f\n", a, o.x + ws.x, o.y + ws.y, e.x + ws.x,
                    e.y + ws.y);
      t += buf;
    }
  }
  const int sel = selectedComponent(st);
  if (sel >= 0) {
    const Vec3 p = st.document->state.components[size_t(sel)].position;
    std::snprintf(buf, sizeof buf, "selected %d %.3f %.3f %.3f\n", sel, p.x(), p.y(), p.z());
    t += buf;
  }
  std::snprintf(buf, sizeof buf,
                "enclosure %d\ncomponents %d\nauto %s\nvalid %d\npending %d\nanim %d %d %.3f\ndirty "
                "%d\nprompt %d\ndiscard %d\n",
                st.document && st.document->hasEnclosure ? 1 : 0,
                st.document ? st.document->componentCount() : 0,
                st.automatic == AutoState::Idle      ? "idle"
                : st.automatic == AutoState::Running ? "running"
                                                     : "paused",
                st.analysis.valid ? 1 : 0, st.checkPending ? 1 : 0, st.anim.active ? 1 : 0,
                st.anim.playing ? 1 : 0, st.anim.time, st.document && st.document->dirty ? 1 : 0,
                st.prompt.isOpen() ? 1 : 0, st.confirmDiscard != Action::Count ? 1 : 0);
  t += buf;
  t += "status " + st.status + "\n";
  if (st.document && st.document->device) {
    // Keep-outs and the ports with access: what the issue 11/12 steps of the e2e test assert on.
    const Device& dv = *st.document->device;
    int access = 0;
    for (const Component& c : dv.components)
      for (const ComponentBox& b : c.boxes) access += b.access ? 1 : 0;
    std::snprintf(buf, sizeof buf, "keepouts %zu\naccessports %d\n", dv.enclosure.keepouts().size(), access);
    t += buf;
    // Each keep-out's bounds and where to click it (the middle of its top, on screen); the
    // selected one and its face handles (0..5: -x +x -y +y -z +z).
    for (size_t k = 0; k < dv.enclosure.keepouts().size(); ++k) {
      const Aabb b = keepoutBounds(dv.enclosure.keepouts()[k]);
      const glm::vec3 q =
          st.camera.project(toGlm(Vec3(0.5 * (b.lo.x() + b.hi.x()), 0.5 * (b.lo.y() + b.hi.y()), b.hi.z())));
      std::snprintf(buf, sizeof buf, "keepout %zu %.3f %.3f %.3f %.3f %.3f %.3f\nkeepoutpx %zu %.0f %.0f\n",
                    k, b.lo.x(), b.lo.y(), b.lo.z(), b.hi.x(), b.hi.y(), b.hi.z(), k, q.x + ws.x, q.y + ws.y);
      t += buf;
    }
    std::snprintf(buf, sizeof buf, "keepoutsel %d\n", st.selection.keepout);
    t += buf;
    if (st.gizmo.visible && st.gizmo.keepout >= 0)
      for (int f = 0; f < 6; ++f) {
        const glm::vec3 q = st.camera.project(st.gizmo.faceCentre(f));
        std::snprintf(buf, sizeof buf, "facehandle %d %.1f %.1f\n", f, q.x + ws.x, q.y + ws.y);
        t += buf;
      }
  }
  t += std::string("confirm ") + (st.confirmDiscard != Action::Count ? "1" : "0") + "\n"; // unsaved prompt
  if (st.prompt.isOpen()) t += "promptpath " + st.prompt.path() + "\nprompterror " + st.prompt.error + "\n";
  t += partEditorTrace(st, glm::vec2(ws.x, ws.y));
  for (const auto& [name, c] : ctx.widgetCentres) {
    std::snprintf(buf, sizeof buf, "widget %s %.0f %.0f\n", name.c_str(), c.x, c.y);
    t += buf;
  }
  std::snprintf(buf, sizeof buf,
                "export %d\npreview %d\nimap %d %d\nloose %zu\ntools %zu\nrecovery %d\nbusy %d\n",
                st.exporter.active() ? 1 : 0, st.preview.active ? 1 : 0, st.insertion.open ? 1 : 0,
                st.insertion.result.ok ? st.insertion.result.map.freeCount() : -1, loosePartsShown(st).size(),
                st.extras.data.toolIssues.size(), st.recovery.open ? 1 : 0, backgroundBusy(st) ? 1 : 0);
  t += buf;
  std::snprintf(buf, sizeof buf, "imgui %d %d %d\n", ImGui::GetIO().WantCaptureKeyboard ? 1 : 0,
                ImGui::GetIO().WantTextInput ? 1 : 0, ImGui::GetIO().WantCaptureMouse ? 1 : 0);
  t += buf;
  // Issue 16: the filter text and field, the tool and gizmo, the camera, the selection and the
  // clipboard, the measurement, the file dialog, and where the floor's corners are on screen.
  t += "filter " + st.paletteFilter + "\n";
  if (ctx.filterCentre) {
    std::snprintf(buf, sizeof buf, "filterpos %.0f %.0f\n", ctx.filterCentre->x, ctx.filterCentre->y);
    t += buf;
  }
  std::snprintf(buf, sizeof buf, "tool %d\ngizmo %d %d\n", int(st.tool), st.gizmo.visible ? 1 : 0,
                st.gizmo.kind == GizmoKind::Rotate ? 1 : 0);
  t += buf;
  const glm::vec3 f = st.camera.forward();
  std::snprintf(buf, sizeof buf, "camera %d %.3f %.3f %.3f\n", st.camera.orthographic() ? 1 : 0, f.x, f.y,
                f.z);
  t += buf;
  std::snprintf(buf, sizeof buf, "selection %zu\nclipboard %zu\nundo %zu\n", st.selection.components.size(),
                st.clipboard.size(), st.history.undoCount());
  t += buf;
  std::snprintf(buf, sizeof buf, "measure %zu %.2f %.2f\n", st.measure.points.size(), st.measure.distance(),
                st.measure.facesParallel() ? st.measure.faceGap() : -1.0f);
  t += buf;
  if (st.prompt.isOpen())
    t += "promptfolder " + st.prompt.browser.folder + "\npromptname " + st.prompt.browser.name + "\n";
  if (st.document && st.document->device) {
    const Aabb in = innerBounds(st.document->device->enclosure);
    for (int k = 0; k < 4; ++k) { // inner floor corners: x lo/hi, y lo/hi
      const glm::vec3 w(float(k & 1 ? in.hi.x() : in.lo.x()), float(k & 2 ? in.hi.y() : in.lo.y()),
                        float(in.lo.z()));
      const glm::vec3 p = st.camera.project(w);
      std::snprintf(buf, sizeof buf, "floor %d %.1f %.1f %.1f %.1f\n", k, w.x, w.y, p.x + ws.x, p.y + ws.y);
      t += buf;
    }
  }
  for (int c = 0; st.document && c < st.document->componentCount(); ++c) {
    glm::vec3 lo, hi; // where to click it: the middle of its top, on screen
    if (componentBounds(st.scene, c, lo, hi)) {
      const glm::vec3 q = st.camera.project(glm::vec3(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y), hi.z));
      std::snprintf(buf, sizeof buf, "partpx %d %.1f %.1f\n", c, q.x + ws.x, q.y + ws.y);
      t += buf;
    }
    const Vec3 p = st.document->state.components[size_t(c)].position;
    std::snprintf(buf, sizeof buf, "part %d %s %.3f %.3f %.3f %d\n", c,
                  st.document->device->components[size_t(c)].id.c_str(), p.x(), p.y(), p.z(),
                  std::find(st.infeasibleComponents.begin(), st.infeasibleComponents.end(), c) !=
                          st.infeasibleComponents.end()
                      ? 1
                      : 0);
    t += buf;
  }
  const std::string tmp = path + ".tmp";
  if (FILE* f = std::fopen(tmp.c_str(), "w")) {
    std::fputs(t.c_str(), f);
    std::fclose(f);
    std::rename(tmp.c_str(), path.c_str());
  }
}

// A file dropped on the window as the enclosure (an STL/glTF mesh, or an enclosure JSON file).
PartInfo enclosureFromFile(const std::string& path) {
  PartInfo part;
  part.kind = PartKind::Enclosure;
  part.path = path;
  part.name = fs::path(path).stem().string();
  return part;
}

// Files dropped onto the window: a KiCad board goes into My parts, a mesh becomes the enclosure, a
// device or design file is opened, an enclosure file replaces the enclosure.
void openDroppedFiles(AppState& state, const DocumentServices& services,
                      const std::vector<std::string>& paths, bool recover) {
  for (const std::string& p : paths) {
    if (isKicadBoardPath(p)) {
      (void)importBoardToLibrary(state, p); // the summary or the error on the status line
    } else if (isMeshPath(p)) {
      // Read once, on a worker: the concave decomposition must not stall the window.
      startEnclosureImport(state, p);
    } else if (auto doc = openDocument(p)) {
      state.document = std::move(doc).value();
      state.history.clear();
      state.selection.clear();
      state.planNotice = PlanNotice{};
      refreshScene(state, services);
      frameScene(state);
      state.setStatus("Opened " + p +
                          (state.document->openNotice.empty() ? "" : "; " + state.document->openNotice),
                      !state.document->openNotice.empty());
      rememberRecent(state.recent, p);
      offerRecovery(state, recover);
    } else if (loadEnclosure(p)) {
      dropPart(state, services, enclosureFromFile(p), glm::vec3(0.0f));
    } else {
      state.setStatus("Cannot open " + p + ": " + doc.message(), true);
    }
  }
}

// The application state before the first frame: worker options, the parts library, the document
// (the example, a file, or a recovered autosave) framed in the window's workspace, the script.
std::unique_ptr<AppState> startState(const GuiOptions& opt, const DocumentServices& services,
                                     const Window& window, float uiScale) {
  auto st = std::make_unique<AppState>();
  AppState& state = *st;
  state.runner.options.threads =
      opt.threads > 0 ? opt.threads : int(std::max(1u, std::min(2u, std::thread::hardware_concurrency())));
  state.runner.options.stallSeconds = opt.stallSeconds;
  state.recent = loadRecentFiles();
  state.library.assetsDir = findAssets();
  state.library.userDir = userComponentsDir(); // "My parts"
  reloadLibrary(state);
  state.camera.setAngles(glm::radians(-60.0f), glm::radians(28.0f));
  openInitial(state, services, opt);
  if (!state.document) frameScene(state);
  const Layout first = computeLayout(window.windowSize().x, window.windowSize().y, uiScale);
  state.camera.setViewport(first.workspace.w, first.workspace.h);
  if (state.document) frameScene(state);
  applyScript(state, opt);
  if (!opt.editPart.empty()) openScriptedPart(state, opt.editPart, opt.select);
  state.autosaveClock.lastWrite =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  return st;
}

// ---- Panels: drawn in this order (later ones on top), then what they asked for is applied.
void drawPanels(PanelContext& ctx) {
  drawToolPanel(ctx);
  drawPartsPanel(ctx);
  drawStatusBar(ctx);
  drawWorkspaceOverlay(ctx);
  drawAutomaticPanel(ctx);
  drawAnimationPanel(ctx);
  drawExportPanel(ctx);
  drawInsertionMapPanel(ctx);
  drawDialogs(ctx);
  drawPartEditorOverlay(ctx);
  drawPartEditorDialogs(ctx);
  collectShortcuts(ctx);
}

void applyPanelRequests(AppState& state, const DocumentServices& services, const PanelContext& ctx) {
  for (Action a : ctx.actions) apply(state, services, a);
  if (ctx.drop && size_t(ctx.drop->part) < state.library.parts.size()) {
    const PartInfo part = state.library.parts[size_t(ctx.drop->part)];
    dropPart(state, services, part, dropPoint(state, ctx.layout.workspace, ctx.drop->pos));
  }
  if (ctx.rescanLibrary) {
    reloadLibrary(state);
    state.setStatus("Parts library: " + std::to_string(state.library.parts.size()) + " parts");
  }
}

// ---- Pointer gestures on the workspace, from ImGui's view of the mouse.
PointerState pointerFromImGui() {
  const ImGuiIO& io = ImGui::GetIO();
  PointerState ptr;
  ptr.pos = glm::vec2(io.MousePos.x, io.MousePos.y);
  ptr.delta = glm::vec2(io.MouseDelta.x, io.MouseDelta.y);
  if (!ImGui::IsMousePosValid()) ptr.delta = glm::vec2(0.0f);
  for (int b = 0; b < 3; ++b) {
    ptr.down[b] = io.MouseDown[b];
    ptr.pressed[b] = ImGui::IsMouseClicked(b);
    ptr.released[b] = ImGui::IsMouseReleased(b);
  }
  ptr.wheel = io.MouseWheel;
  ptr.shift = io.KeyShift;
  ptr.alt = io.KeyAlt;
  ptr.captured = io.WantCaptureMouse || ImGui::GetDragDropPayload() != nullptr;
  return ptr;
}

// ---- Draw: clear the window, the 3-D workspace, then ImGui on top.
// `imguiMs`: the time of ImGui's draw (with `finishImGui`, its GL work included).
void drawFrame(Window& window, WorkspaceView& view, ImGuiLayer& layer, AppState& state, const Layout& layout,
               bool finishImGui, bool drawImGui, double& imguiMs) {
  const glm::ivec2 fb = window.framebufferSize();
  const glm::vec2 winSize = window.windowSize();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb.x, fb.y);
  glClearColor(0.118f, 0.126f, 0.141f, 1.0f);
  // Depth too: the moving 3-D view is drawn straight into the window and needs it clear, and an
  // unscissored clear is the cheap one under software GL (WorkspaceView::render).
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const float pxScale = winSize.x > 0 ? float(fb.x) / winSize.x : 1.0f;
  {
    PartSceneSwap swap(state); // the part editor's scene in the workspace while it is open
    if (Status s = view.render(state, layout.workspace, pxScale, fb.y); !s)
      std::fprintf(stderr, "mountwise gui: %s\n", s.message().c_str());
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb.x, fb.y);
  const auto t0 = std::chrono::steady_clock::now();
  layer.endFrame(drawImGui);
  if (finishImGui) glFinish();
  imguiMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// --bench-frames with --auto: the bench measures frames with the optimizer at work, so it starts
// it again from the initial state when it finishes.
void restartAutomaticForBench(AppState& state, const DocumentServices& services, FrameBench& bench) {
  stopAutomatic(state, false);
  if (state.document && state.document->device) state.document->state = initialState(*state.document->device);
  documentChanged(state);
  apply(state, services, Action::Automatic);
  ++bench.restarts;
}

// ---- --screenshot: the PNG of the whole window, once nothing it should show is still computing
// (the optimizer with --auto, the export, the insertion map, the rattle check; bounded) and
// panels that just appeared have settled their size. Returns false to keep going, else sets
// `exitCode`.
bool screenshotTaken(Window& window, AppState& state, const GuiOptions& opt, double waitedSeconds,
                     int& exitCode) {
  const bool waiting =
      (opt.automatic && state.runner.active()) || backgroundBusy(state) || state.framesOwed > 0;
  if (waiting && waitedSeconds < 600.0) return false;
  if (!opt.exportPreview.empty() && !state.preview.active) {
    std::fprintf(stderr, "mountwise gui: --export-preview: no preview (%s)\n", state.status.c_str());
    exitCode = 1;
  }
  const glm::ivec2 fb = window.framebufferSize();
  std::vector<uint8_t> rgba;
  Status s = render::readWindowPixels(0, 0, fb.x, fb.y, rgba);
  if (s) s = render::writePng(opt.screenshotPath, fb.x, fb.y, rgba);
  if (!s) {
    std::fprintf(stderr, "mountwise gui: %s\n", s.message().c_str());
    exitCode = 1;
  } else {
    std::printf("wrote %s (%dx%d)\n", opt.screenshotPath.c_str(), fb.x, fb.y);
  }
  return true;
}

double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// ---- Window, ImGui and the GL resources of the workspace view; members are destroyed in reverse
// order, the view's GL objects first and the window (with its context) last.
struct GuiResources {
  Window window;
  ImGuiLayer layer;
  std::unique_ptr<WorkspaceView> view;
  float uiScale = 1.0f;
};

Result<GuiResources> createResources(const GuiOptions& opt) {
  WindowOptions wo;
  wo.width = opt.width;
  wo.height = opt.height;
  wo.vsync = opt.screenshotPath.empty(); // nothing is shown for a screenshot: no reason to wait
  auto win = Window::create(wo);
  if (!win) return win.status();
  GuiResources r;
  r.window = std::move(win).value();
  r.uiScale = r.window.contentScale();
  auto layer = ImGuiLayer::create(r.window.handle(), r.uiScale);
  if (!layer) return layer.status();
  r.layer = std::move(layer).value();
  auto view = WorkspaceView::create(opt.samples);
  if (!view) return view.status();
  r.view = std::move(view).value();
  // The bench times the drawing itself: every frame draws the 3-D view, as while orbiting.
  r.view->setAlwaysRedraw(opt.benchFrames > 0);
  if (opt.benchFrames > 0) r.view->setSkipped(opt.benchSkip);
  return r;
}

// Wall time of one frame: its start, the hand-over from the workers, everything before the draw.
struct FrameTimes {
  std::chrono::steady_clock::time_point start;
  double cpuStart = 0.0; // process CPU time at the start (ms)
  double pollMs = 0.0, logicMs = 0.0, imguiMs = 0.0;
};

// ---- --bench-frames: the frame is finished with glFinish (its GL work counts, not the next
// one's) and recorded after the warm-up frames; true after the last one, when the figures are
// printed.
bool benchFrameDone(Window& window, const AppState& state, const GuiOptions& opt, const FrameTimes& t,
                    const ViewPhases& phases, const WorkspaceView& view, int frame, FrameBench& bench) {
  glFinish();
  window.swapBuffers();
  if (frame == opt.frames) bench.uploadsAtStart = view.uploads();
  if (frame > opt.frames) {
    bench.meshUploads = view.uploads() - bench.uploadsAtStart;
    bench.frameMs.push_back(msSince(t.start));
    bench.cpuMs.push_back(FrameBench::processCpuMs() - t.cpuStart);
    bench.pollMs.push_back(t.pollMs);
    bench.logicMs.push_back(t.logicMs);
    bench.runningFrames += state.runner.running() ? 1 : 0;
    if (opt.benchPhases) {
      bench.phases.push_back(phases);
      bench.imguiMs.push_back(t.imguiMs);
      if (const ImDrawData* dd = ImGui::GetDrawData()) bench.imguiVertices = dd->TotalVtxCount;
    }
  }
  if (frame < opt.frames + opt.benchFrames) return false;
  const glm::ivec2 fb = window.framebufferSize();
  const std::string mode = std::string(opt.automatic ? "running" : "idle") +
                           (opt.benchStill ? "-still" : "-orbit") + " skipped=" + viewPartList(opt.benchSkip);
  bench.print(mode.c_str(), state.document ? state.document->componentCount() : 0, fb.x, fb.y,
              view.samples());
  return true;
}

} // namespace

int runGui(const GuiOptions& opt) {
  auto resources = createResources(opt);
  if (!resources) {
    std::fprintf(stderr, "mountwise gui: %s\n", resources.message().c_str());
    return 1;
  }
  Window& window = resources->window;
  const float uiScale = resources->uiScale;
  const bool shot = !opt.screenshotPath.empty();

  DocumentServices services = defaultServices();
  std::unique_ptr<AppState> st = startState(opt, services, window, uiScale);
  AppState& state = *st;
  const std::string glInfo = render::glDescription();
  const bool bench = opt.benchFrames > 0;
  FrameBench benchStats;
  const auto shotStart = std::chrono::steady_clock::now();
  const char* trace = std::getenv("MW_GUI_TRACE");
  if (trace && !*trace) trace = nullptr;
  WorkspaceInput input, partInput; // the design's workspace, the part editor's
  int frame = 0;
  auto last = std::chrono::steady_clock::now();
  int exitCode = 0;
  bool wasRunning = false;
  ViewPhases phases;
  if (bench && opt.benchPhases) resources->view->setPhaseTimer(&phases);
  {
    const glm::vec2 c = window.cursorPos(), size = window.windowSize();
    resources->layer.setInitialCursor(c, c.x >= 0 && c.y >= 0 && c.x < size.x && c.y < size.y);
  }
  glm::vec2 lastWindowSize = window.windowSize();
  while (!window.shouldClose() && !state.quitRequested) {
    // ---- Events. A frame is drawn only for input, a running optimizer or animation, finished
    // background work or an owed redraw (requestRedraw); otherwise the loop sleeps in
    // glfwWaitEventsTimeout and the idle window costs nothing (issue 16, item 11). The waits are
    // short while a worker computes, so its result shows promptly; the 1 s wake-up keeps the
    // autosave clock going.
    const bool scripted = shot || bench;
    if (scripted || state.runner.active() || state.anim.playing || state.framesOwed > 0 ||
        window.inputPending())
      window.pollEvents();
    else
      window.waitEvents(backgroundBusy(state) ? 0.05 : 1.0);
    const std::vector<std::string> dropped = window.takeDroppedPaths();
    const glm::vec2 sizeNow = window.windowSize();
    if (window.inputPending() || !dropped.empty() || sizeNow != lastWindowSize) state.requestRedraw(true);
    lastWindowSize = sizeNow;
    // ---- The workers' results (the optimizer's snapshot and events, the background jobs): at
    // every wake-up; they request a redraw when something arrived.
    FrameTimes times{std::chrono::steady_clock::now()};
    times.cpuStart = bench ? FrameBench::processCpuMs() : 0.0;
    pollAutomatic(state);
    pollBackground(state);
    times.pollMs = msSince(times.start);
    if (wasRunning && !state.runner.active()) {
      frameScene(state);
      if (bench && opt.automatic && frame < opt.frames + opt.benchFrames)
        restartAutomaticForBench(state, services, benchStats);
    }
    wasRunning = state.runner.active();
    // Autosave a dirty, saved-before project at most every 30 s to its sidecar (on a worker).
    if (!shot)
      tickAutosave(
          state, std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count());
    if (!scripted && !state.runner.active() && !state.anim.playing && state.framesOwed <= 0) {
      last = std::chrono::steady_clock::now(); // the animation clock does not jump after a sleep
      continue;
    }
    openDroppedFiles(state, services, dropped, opt.recover);
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::min(0.1, std::chrono::duration<double>(now - last).count());
    last = now;

    // ---- This frame's input (InputQueue: a short press is never lost), the panels, the pointer.
    const std::vector<InputEvent> events = window.takeFrameInput();
    resources->layer.beginFrame(events);
    const glm::vec2 winSize = window.windowSize();
    const Layout layout = computeLayout(winSize.x, winSize.y, uiScale);
    if (state.camera.viewport() != glm::vec2(layout.workspace.w, layout.workspace.h)) {
      state.camera.setViewport(layout.workspace.w, layout.workspace.h);
      updateGizmo(state);
      updatePartGizmo(state);
    }
    PanelContext ctx{state,   services,    layout, resources->layer.fonts(),
                     uiScale, glInfo,      {},     std::nullopt,
                     false,   {},          {},     {},
                     {},      std::nullopt};
    ctx.keyPresses = keyPresses(events);
    drawPanels(ctx);
    applyPanelRequests(state, services, ctx);
    if (state.partEditor.open)
      handlePartEditorPointer(state, partInput, pointerFromImGui(), layout.workspace);
    else
      handlePointer(state, input, pointerFromImGui(), layout.workspace);
    tickAnimation(state, dt);
    if (bench && !opt.benchStill) state.camera.orbit(2.0f, 0.0f); // as a user orbiting the view
    if (trace) writeTrace(trace, state, ctx, layout.workspace, frame);

    times.logicMs = msSince(times.start);
    drawFrame(window, *resources->view, resources->layer, state, layout, bench && opt.benchPhases,
              !(bench && (opt.benchSkip & kViewImGui)), times.imguiMs);
    ++frame;
    if (state.framesOwed > 0) --state.framesOwed;
    if (resources->view->refinePending()) state.framesOwed = std::max(state.framesOwed, 1); // anti-aliased

    if (bench) {
      if (benchFrameDone(window, state, opt, times, phases, *resources->view, frame, benchStats)) break;
      continue;
    }
    if (shot && frame >= opt.frames &&
        screenshotTaken(window, state, opt, msSince(shotStart) / 1000.0, exitCode))
      break;
    window.swapBuffers();
  }
  stopAutomatic(state, false);
  if (!opt.saveOnExit.empty() && state.document && state.document->device) {
    if (Status s = saveDocument(*state.document, opt.saveOnExit); !s) {
      std::fprintf(stderr, "mountwise gui: %s\n", s.message().c_str());
      exitCode = 1;
    }
  }
  return exitCode;
}

} // namespace mw::ui
