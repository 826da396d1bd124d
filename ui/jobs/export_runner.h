// File > Export STL... seen from the UI thread: the printable export (core/export, CGAL) runs on
// its own worker (mw::ExportJob) with copies of the device and the realized design; the UI polls
// progress and the stage name once a frame and never waits. When the job has written
// enclosure.stl and lid_K.stl, a second short task reads the written STL files back
// (readBinaryStl: what a slicer will see) into plain meshes for the workspace preview.
//
// Pure logic (no GL). Without CGAL (no mw_export target) available() is false and start() fails
// with a message; the header is the same either way.
#pragma once

#include "core/base/result.h"
#include "ui/state/document.h"

#include <glm/vec3.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace mw::ui {

// One exported body as read back from its STL file.
struct PreviewBody {
  std::string name; // "enclosure", "lid_0", ...
  std::string file; // the STL it was read from
  std::vector<glm::vec3> vertices;
  std::vector<std::array<int, 3>> triangles; // winding as in the file (outward)
  double volume = 0.0;                       // mm^3
  int pieces = 0;                            // edge-connected pieces
  // Printability (issue 14), from the export: the print orientation chosen for print.3mf, the area
  // that needs support there, and what it was before the export's gussets.
  std::string printOrientation;
  double supportArea = 0.0, supportBefore = 0.0; // mm^2
  int gussets = 0;
};

struct ExportOutcome {
  bool ok = false;
  std::string message; // why not, when !ok ("cancelled", a CGAL step, a file error)
  std::string directory;
  std::vector<PreviewBody> bodies; // enclosure first, then the lids
  std::vector<std::string> files;  // everything written (STL files and print.3mf)
  std::vector<std::string> warnings;
  double seconds = 0.0; // geometry and booleans
};

class ExportRunner {
public:
  ExportRunner();
  ~ExportRunner(); // cancels and joins
  ExportRunner(const ExportRunner&) = delete;
  ExportRunner& operator=(const ExportRunner&) = delete;

  // Whether this build has the CGAL export.
  static bool available();

  // Starts exporting `design` (realized from the document) into `directory`. `requireValid`
  // false exports a design the checker rejects.
  Status start(const Device& device, const Design& design, const std::string& directory,
               bool requireValid = true);
  void cancel();

  bool active() const;       // started, outcome not yet taken
  double progress() const;   // 0 .. 1
  std::string stage() const; // "fusing mounts", "reading back enclosure.stl", ...
  double elapsed() const;    // seconds since start
  // Once a frame: true once, when the outcome is ready (then take it).
  bool poll();
  ExportOutcome take();

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Reads a binary STL written by the export into a preview body (vertices merged as slicers do).
// Fails without CGAL's target only because the reader lives in mw_export.
Result<PreviewBody> readPreviewBody(const std::string& name, const std::string& path);

} // namespace mw::ui
