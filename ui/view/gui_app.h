// Entry point of the desktop front end (GLFW + OpenGL 3.3 + Dear ImGui). app/ calls it for
// `mountwise gui` and for `mountwise` with no arguments.
#pragma once

#include "core/base/math.h"
#include "ui/view/view_parts.h"

#include <string>
#include <vector>

namespace mw::ui {

struct GuiMove {
  std::string id; // component id
  Vec3 position = Vec3::Zero();
};

struct GuiOptions {
  std::string devicePath;     // device or design file to open; empty: the embedded example
  bool empty = false;         // start on an empty workspace instead of the example
  std::string screenshotPath; // when set: render `frames` frames, write this PNG and exit
  int frames = 5;             // frames to render before the screenshot
  int width = 1600;           // window size in pixels
  int height = 1000;
  // Scripted start (screenshots, tests, docs): applied in this order after opening.
  std::vector<GuiMove> moves; // move components (each an undoable edit, checked)
  std::string select;         // select this component
  double animate = -1.0;      // >= 0: open the assembly animation paused at this fraction
  bool automatic = false;     // press Automatic (with --screenshot: shoot once it finished)
  double stallSeconds = 10.0; // optimizer: no improvement for this long raises the stall notice
  std::string saveOnExit;     // write the project (design path) when the window closes
  std::string exportPreview;  // export the STL files into this folder on start and show them
  bool insertionMap = false;  // open the insertion-direction map of the selected part (--select)
  int benchFrames = 0;        // > 0: time this many frames after `frames` warm-up ones, print, exit
  bool benchPhases = false;   // with benchFrames: also time each drawing phase (glFinish after each)
  bool benchStill = false;    // with benchFrames: a still camera (the anti-aliased picture each
                              // frame) instead of orbiting 2 px a frame (the moving picture)
  int samples = -1;           // MSAA samples of the 3-D view; -1: the default (WorkspaceViewOptions)
  unsigned benchSkip = 0;     // with benchFrames: ViewPart bits left out of every frame (what each costs)
  bool recover = true;        // offer a newer autosave for recovery (never in scripted runs)
  int threads = 0;            // optimizer chain threads; 0: min(2, hardware threads)
  std::string editPart;       // open the part editor on this component file (a copy in the user
                              // library unless it is in it), or on a .kicad_pcb imported there
};

// Returns the process exit code (0 ok, 1 no window or GL, 2 bad input).
int runGui(const GuiOptions& options);

} // namespace mw::ui
