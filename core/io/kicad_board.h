// A KiCad board (.kicad_pcb, KiCad 6; KiCad 5 and 7/8 files read the same way where they agree)
// turned into one component, read straight from the S-expression file (core/io/sexpr.h).
//
// What is read and how (docs/user-guide.md, "Import a KiCad board"):
//   * the board: one box of the Edge.Cuts outline's bounds (gr_line, gr_arc with its true extent,
//     gr_rect, gr_circle, gr_poly, gr_curve, and fp_* items on Edge.Cuts inside footprints),
//     thickness from (general (thickness ...));
//   * mounting holes: footprints named MountingHole... (or of the MountingHole library) and
//     unplated (np_thru_hole) holes of `minHoleDrill` and up become screws through the board, the
//     screw size from the drill (3.2 mm -> M3);
//   * parts: one box per footprint, its courtyard (F.CrtYd / B.CrtYd, else its pads' bounds) on its
//     own side of the board, the height from the 3D model's name (..._H11mm, ..._D6.5mm lying
//     down), else from the footprint library (guessFootprintHeight);
//   * ports: a connector whose courtyard comes within `portEdgeDistance` of the outline is a port
//     box whose access points out of the nearest edge;
//   * boxes are merged greedily (least added volume first) down to `maxBoxes`.
//
// Component frame: origin at the centre of the outline's bounds, the board's bottom face at z = 0
// and its top at z = thickness; x as in KiCad, y flipped (KiCad's y points down the screen), so
// the part seen from +z looks like pcbnew's front view. Bottom-side parts hang below z = 0.
#pragma once

#include "core/base/result.h"
#include "core/io/json.h"
#include "core/model/component.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mw {

struct KicadImportOptions {
  double defaultThickness = 1.6; // board thickness when the file has no (general (thickness ...))
  int maxBoxes = 12;             // boxes of the component, the board's own box and ports included
  double portEdgeDistance = 1.0; // a connector's courtyard this close to the outline makes a port
  double portClearance = 1.0;    // access.clearance of a port: room for the plug's housing (mm)
  double portMaxRecess = 1.0;    // no body box may stand out more than this past a port's face
                                 // towards its edge (else the port stays a body box): with the
                                 // default reach (wall + 2 mm) and 1 mm of margin the access still
                                 // reaches out
  double minHoleDrill = 2.2;     // unplated holes of this drill and up are mounting holes (M2)
  double screwBelowBoard = 6.4;  // a screw's tip this far below the board, where the printed
                                 // pillar grips it (8 mm screws on 1.6 mm boards, as assets/components)
  double defaultHeight = 5.0;    // height of a footprint that no rule recognises (mm)
  double holeKeepout = 0.5;      // merged boxes keep this much beyond a screw's boss clear (mm)
  RotationSet rotations = RotationSet::Z4; // a board lies flat, its screws vertical
};

// The access of a port box (../shared/spec/device-format.md, rule 6), component frame.
struct PortAccess {
  Vec3 dir = Vec3(1, 0, 0); // one of the six axis directions
  double clearance = 1.0;
};

struct BoardImportStats {
  double outlineMin[2] = {0, 0}, outlineMax[2] = {0, 0}; // outline bounds, KiCad coordinates (mm)
  double thickness = 0;
  int footprints = 0;        // footprints in the file
  int boxedFootprints = 0;   // footprints that became a box
  int skippedFootprints = 0; // artwork, copper shapes, board-only items, mounting holes
  int mountingHoles = 0;     // fasteners
  int ports = 0;             // port boxes in the result
  int boxesBeforeMerge = 0;  // the board's box and one per boxed footprint
  double volumeBefore = 0;   // volume of the union of those boxes (mm^3)
  double volumeAfter = 0;    // volume of the union of the merged boxes (mm^3)
  double volumeAdded() const { return volumeAfter - volumeBefore; }
  std::vector<std::string> notes; // what was guessed or skipped, one line each
};

struct BoardImport {
  Component component;
  std::vector<std::optional<PortAccess>> access; // one per box of `component`
  BoardImportStats stats;
};

// `where` prefixes every message (the file name). Errors: not a KiCad board, broken
// S-expressions, a bad number, no outline; each names line and column.
Result<BoardImport> importKicadBoard(std::string_view text, const std::string& where,
                                     const KicadImportOptions& opt = {});
Result<BoardImport> importKicadBoardFile(const std::string& path, const KicadImportOptions& opt = {});

// The component object (assets/components format), with "access" on its port boxes.
json::Value boardImportToJson(const BoardImport& board);

// One line for the user (`mountwise import-board`, the window's drop): "imported NAME: board
// 160 x 99 x 1.6 mm, 12 boxes (57 footprints, 6 skipped), 6 fasteners, 1 ports, volume added ...".
std::string boardImportSummary(const BoardImport& board, const std::string& name);

// Height (mm) of a footprint above (or below) the board, and the rule that gave it
// ("model name _H11mm", "library Connector_Dsub"). `footprint` is "Library:Name"; `model` the 3D
// model's file name or path (may be empty). A height of 0 means the footprint is not a physical
// part (logos, test points, fiducials, mounting holes).
struct HeightGuess {
  double height = 0;
  std::string rule;
};
HeightGuess guessFootprintHeight(std::string_view footprint, std::string_view model,
                                 const KicadImportOptions& opt = {});

// The ISO metric screw whose close-fit clearance hole fits `drill`: its nominal diameter (mm), or
// 0 below M1.6.
double screwDiameterForDrill(double drill);

// Exact volume of a union of boxes (mm^3).
double unionVolume(const std::vector<Aabb>& boxes);

} // namespace mw
