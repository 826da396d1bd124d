// The printable export (issue 5): the enclosure shell fused with the mount pieces and the lid
// bosses, with pilot holes and port openings cut out, and one plate per lid. Binary STL in mm,
// and a 3MF with every body laid out for printing.
//
// This header is the whole interface of the CGAL adapter: plain types only (Vec3, TriangleMesh,
// Status/Result). CGAL is included by core/export/cgal_booleans.cpp alone; every CGAL failure
// (exception or refused boolean) comes back as a Status with a message naming the step.
// See docs/export.md for the geometry and the choice of Polygon Mesh Processing corefinement.
#pragma once

#include "core/base/math.h"
#include "core/base/result.h"
#include "core/export/mesh_probe.h"
#include "core/export/printability.h"
#include "core/export/triangle_mesh.h"
#include "core/geometry/convex_hull.h"
#include "core/model/design.h"
#include "core/model/device.h"

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace mw {

class CancelToken;

// What CGAL says about a mesh (core/export/cgal_booleans.cpp).
struct MeshCheck {
  bool manifold = false;      // every edge has exactly two faces, every vertex one fan
  bool closed = false;        // CGAL::is_closed
  bool selfIntersects = true; // PMP::does_self_intersect
  bool outward = false;       // PMP::is_outward_oriented
  bool boundsVolume = false;  // PMP::does_bound_a_volume
  double volume = 0.0;        // PMP::volume (0 unless closed)
  size_t triangles = 0;
  int pieces = 0;      // connected components
  std::string problem; // empty when all of the above are as a printer wants them
  bool ok() const { return problem.empty(); }
};
MeshCheck checkMesh(const TriangleMesh& mesh);

// ---- The export ----------------------------------------------------------------------------

struct ExportOptions {
  // Pilot holes for the component screws: diameter = pilotFactor * 2 * fastener radius, from the
  // head down to the tip (+ pilotExtraDepth, kept inside the inner volume).
  double pilotFactor = 0.8;
  double pilotExtraDepth = 0.0;
  int holeSegments = 24; // sides of the polygon that approximates a round hole
  // Port openings: the port box grown by this on every side, cut through the wall it crosses.
  double portClearance = 0.5;
  // Access openings (spec rule 6): each access corridor, the port box grown by its clearance across
  // its direction and swept out of the hull, is cut out of every body it crosses, grown across the
  // direction by this much more: FDM printers make holes smaller than drawn (mm).
  double accessMargin = 0.2;
  // Lid screws: a boss in every corner of the opening between two solid walls (where no part,
  // insertion path, screw, access corridor or keep-out is in the way), a through hole in the lid, a
  // pilot hole in the boss.
  double lidScrewRadius = 1.5;                        // M3
  double lidHoleClearance = 0.2;                      // through-hole radius = screw radius + this
  double bossWidth = 6.0;                             // distance from each wall the boss covers (mm)
  std::vector<double> bossLengths = {12.0, 9.0, 6.0}; // longest that fits is taken
  // Printability: each body is printed in the candidate orientation that needs least support.
  OrientationOptions orientation;
  // Gussets: a mount piece or boss that would need support in that orientation gets a gusset down to
  // the wall it touches, leaning at most gussetMaxOverhangDeg from vertical, where one is clear of
  // everything a mount piece must avoid (an export-only addition: the design file is unchanged).
  bool gussets = true;
  double gussetMaxOverhangDeg = 40.0; // 5 degrees inside the 45-degree limit (float rounding)
  // Cast rays from every access port's face outward through the bodies (castAccessRays); a blocked
  // ray is a warning.
  bool checkAccessRays = true;
  // The 3MF's print bed (mm): PrusaSlicer's default printer, the Original Prusa i3 MK3S.
  double bedX = 250.0, bedY = 210.0;
  // Refuse a design that `mountwise check` rejects (the CLI's --force turns this off).
  bool requireValidDesign = true;
  bool write3mf = true;
  // Group operands that are pairwise apart into one mesh, one boolean per group (false: one
  // boolean per operand, the baseline of bench/export_bench).
  bool batchDisjoint = true;
  // Progress in [0, 1] with the step's name; called on the exporting thread. Checked between
  // boolean operations, as is `cancel` (a cancelled export returns ErrorKind::Cancelled).
  std::function<void(double, const std::string&)> progress;
  CancelToken* cancel = nullptr;
};

// The convex operands of a body, kept so that tests and the UI can account for every solid.
struct ExportOperand {
  std::string what;    // "mount of 'battery' piece 1", "pilot hole of 'battery' screw 2", ...
  ConvexHull solid;    // world frame, mm
  int component = -1;  // owning component, or -1
  bool gusset = false; // a mount piece or boss with a gusset under it (export-only)
};

struct LidScrew {
  int lid = -1; // index into the device's "lids"
  Vec3 axisTop; // where the axis meets the lid's inner plane (top of the boss)
  Vec3 dir;     // insertion direction (into the enclosure)
  double bossLength = 0.0;
  double pilotDepth = 0.0; // below the boss top
};

// Support still needed in the chosen orientation, by what carries it.
struct SupportNeed {
  std::string what;  // "mount of 'battery' piece 2", or "the body's own surfaces" (hole tops, ceilings)
  double area = 0.0; // mm^2
  std::string why;   // why no gusset removes it (empty for the body's own surfaces)
};

struct BodyPrintability {
  PrintOrientation chosen;                  // the orientation of the 3MF, with its areas
  std::vector<PrintOrientation> candidates; // every orientation measured (final mesh), in order tried
  double supportBefore = 0.0;               // the chosen orientation's support area without gussets
  int gussets = 0;                          // mount pieces and bosses that got one
  std::vector<SupportNeed> remaining;       // where support is still needed
};

struct ExportBody {
  std::string name; // "enclosure", "lid_0", ...
  TriangleMesh mesh;
  double volume = 0.0; // mm^3
  int pieces = 0;      // edge-connected pieces (1 for a printable body)
  // How it was built: ((((start - hollow) + walls) - opened) + added) - removed, every operand
  // convex. walls: the keep-out walls K+ within the hull; opened: the access openings (cut before the
  // mounts, so that a mount touching a corridor keeps its size); removed: the keep-outs K, holes,
  // port openings, the lids' rooms. Operands in one list may overlap each other.
  ExportOperand start;
  std::vector<ExportOperand> hollow, walls, opened, added, removed;
  BodyPrintability print;
  Mat3 printRotation = Mat3::Identity(); // orientation for the print bed (3MF): print.chosen.down to -z
};

struct ExportResult {
  std::vector<ExportBody> bodies; // enclosure first, then lid_K in the order of the device's lids
  std::vector<LidScrew> lidScrews;
  std::vector<AccessRays> access; // the rays cast from each access port (checkAccessRays)
  std::vector<std::string> warnings;
  std::vector<std::string> files; // written by writePrintable
  double seconds = 0.0;           // geometry + booleans (not the file writing)
  size_t booleanOps = 0;
};

// Builds the bodies. Fails with ErrorKind::BadInput for a design that does not fit the device
// (a component missing or placed twice, a rotation that is not an axis rotation, an invalid
// design when requireValidDesign), ErrorKind::Internal when a CGAL boolean fails.
Result<ExportResult> buildPrintable(const Device& device, const Design& design,
                                    const ExportOptions& opt = {});

// The design with every gusset the export put under a mount piece added to that piece's mount (it
// contains the piece), so that a checker can judge the gussets by the rules of mount pieces.
Design designWithGussets(const Design& design, const ExportResult& result);

// Writes enclosure.stl, lid_K.stl (and print.3mf) into `dir` (created if missing); fills files.
Status writePrintable(ExportResult& result, const std::string& dir, const ExportOptions& opt = {});

// ---- Files ------------------------------------------------------------------------------------

// Binary STL: 80-byte header, triangle count, per triangle normal + 3 vertices (float), attribute.
std::string binaryStl(const TriangleMesh& mesh, const std::string& header);
Status writeBinaryStl(const std::string& path, const TriangleMesh& mesh, const std::string& header);
// Reads binary STL, merging vertices with bit-identical coordinates (as slicers and admesh do).
Result<TriangleMesh> readBinaryStl(const std::string& path);

struct ThreeMfObject {
  std::string name;
  TriangleMesh mesh; // already in print orientation and position
};
// A 3MF package (OPC zip, stored entries) with one named object and one build item per body.
std::string threeMf(const std::vector<ThreeMfObject>& objects);

} // namespace mw
