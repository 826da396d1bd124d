// Enclosures from non-convex meshes (issue 12): the convex hull of the mesh (core/io/mesh_import.h)
// plus keep-outs covering the hull minus the mesh, so that an L-, U- or notched STL imports as
// drawn rather than as its hull. CGAL cuts hull minus mesh into convex pieces
// (core/export/convex_pieces.h); here tiny pieces are merged or dropped and their number capped,
// and the volume the approximation gives away is measured exactly.
//
// The mesh must be a closed 2-manifold for "hull minus mesh" to mean anything. An open, non-
// manifold, self-intersecting or very dense mesh, or one whose hull minus mesh is negligible,
// imports as its convex hull, and the report says why (`note`). This file is part of mw_export
// (CGAL); builds without it use enclosureFromMesh (app/cmd_import.cpp, ui/state/document.cpp).
#pragma once

#include "core/base/result.h"
#include "core/io/mesh_import.h"
#include "core/model/enclosure.h"

#include <string>

namespace mw {

struct ConcaveImportOptions {
  size_t maxKeepouts = 16;       // at most this many keep-outs; more pieces are merged (cheapest first)
  double minPieceVolume = 0.002; // fraction of the hull's volume: a smaller piece (after merging) is
                                 // merged into a neighbour when that gives away less than the piece,
                                 // else dropped (its volume stays in the device)
  double freeMerge = 1e-6;       // fraction of the hull's volume: pieces whose joint hull adds no more
                                 // than this are always merged (CGAL over-splits flat notches)
  double minConcavity = 0.001;   // hull minus mesh below this fraction of the hull: taken as convex
  size_t maxTriangles = 5000;    // denser meshes are not decomposed (exact Nef polyhedra are slow,
                                 // and a window drop waits for them)
  size_t maxPieces = 2000;       // more convex pieces than this are not merged (quadratic): convex hull
};

struct ConcaveImportReport {
  MeshImportReport hull;   // the convex part, as enclosureFromMesh reports it
  bool decomposed = false; // keep-outs were computed (else the enclosure is the convex hull)
  std::string note;        // why not, when not decomposed (empty when decomposed)
  double meshVolume = 0;   // mm^3, enclosed by the mesh
  double notchVolume = 0;  // mm^3, hull minus mesh
  size_t pieces = 0;       // convex pieces of hull minus mesh (CGAL)
  size_t keepouts = 0;     // keep-outs in the enclosure
  size_t merged = 0;       // merges of two pieces into their joint hull
  size_t dropped = 0;      // tiny pieces (or ones the enclosure refused) left in the device
  double givenAway = 0;    // mm^3 of the mesh inside keep-outs: lost to the device
  double uncovered = 0;    // mm^3 of hull minus mesh outside every keep-out: kept in the device
  // Fractions of the mesh volume (what a maker compares with the part sizes).
  double givenAwayFraction() const { return meshVolume > 0 ? givenAway / meshVolume : 0; }
  double uncoveredFraction() const { return meshVolume > 0 ? uncovered / meshVolume : 0; }
};

// The enclosure of the mesh at `path`: enclosureFromMesh(path, mesh), plus keep-outs as above.
// Fails as enclosureFromMesh does, and with a message naming the keep-out when the Enclosure rejects
// one (which the options above are meant to prevent). Deterministic.
Result<Enclosure> enclosureFromConcaveMesh(const std::string& path, const MeshImportOptions& mesh = {},
                                           const ConcaveImportOptions& opt = {},
                                           ConcaveImportReport* report = nullptr);

} // namespace mw
