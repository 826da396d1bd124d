// Enclosures from mesh files: STL (binary or ASCII), OBJ, OFF (ASCII) and PLY (ASCII or binary),
// read by OpenMesh's readers behind checks of our own (core/io/openmesh_reader.h), and glTF 2.0
// (.gltf with embedded or external buffers, .glb) read by TinyGLTF. The enclosure is the convex
// hull of the mesh's vertices (core/export/concave_import.h adds keep-outs for the rest), so open,
// non-manifold or self-intersecting meshes are fine; only the vertices of non-degenerate faces count. A hull
// of more than maxHullVertices vertices (a dense scan, a finely tessellated CAD mesh) is simplified to that
// many by OpenMesh's Decimater (core/geometry/hull_simplification.h); the volume it loses is reported and
// bounded.
//
// Units and frames: the device frame is millimetres, z up. STL, OBJ, OFF and PLY are read as
// millimetres in that frame. glTF is metres, y up: positions are placed by the world matrix of their node in
// the default scene (node.matrix or translation/rotation/scale, parents first), then scaled to millimetres
// and turned z up ((x, y, z) -> (x, -z, y), a proper rotation). A glTF without scenes uses every mesh
// untransformed. Points, lines and skins/morph targets are ignored.
//
// Every error is Status::badInput with one line naming the file and the problem:
//   "'box.stl': binary STL header says 12 triangles (684 bytes) but the file has 654 bytes"
//   "'part.gltf': meshes[0].primitives[0]: POSITION accessor 7 does not exist (the file has 1)"
// Indices in messages (triangle, vertex, accessors[k]) count from 0 (OBJ vertices, as in the
// format, from 1); line numbers from 1.
#pragma once

#include "core/base/math.h"
#include "core/base/result.h"
#include "core/model/enclosure.h"

#include <string>
#include <vector>

namespace mw {

struct MeshImportOptions {
  double wallThickness = 2.0; // mm, the enclosure walls
  double scale = 0;           // file units -> mm, in [1e-9, 1e9]; 0: glTF metres -> mm (1000), others as mm
  bool applyNodeTransforms = true; // glTF: place meshes by their nodes in the default scene
  double minExtent = 1.0;          // mm; a hull whose largest extent is smaller is refused (units hint)
  double maxExtent = 10000.0;      // mm; a hull whose largest extent is larger is refused; 0: no limit
  size_t maxHullVertices = 2000;   // larger hulls are simplified to this many vertices (every query
                                   // on the enclosure grows with its faces); at least 4; 0: no limit
  double maxVolumeLoss = 0.05;     // a simplification that loses more of the hull's volume than
                                   // this fraction is refused (allow more vertices); 1: any
};

// What enclosureFromMesh made of the mesh (for `mountwise import` to report).
struct MeshImportReport {
  size_t meshPoints = 0;       // distinct vertices of the mesh's non-degenerate faces
  size_t hullVertices = 0;     // vertices of their convex hull
  size_t keptHullVertices = 0; // after simplification; hullVertices when none was needed
  double hullVolume = 0;       // mm^3, the convex hull of all points
  double keptVolume = 0;       // mm^3, the hull the enclosure is built on
  bool simplified() const { return keptHullVertices < hullVertices; }
  double volumeLoss() const { return hullVolume > 0 ? 1 - keptVolume / hullVolume : 0; } // fraction
};

// True for the extensions the importer reads: .stl, .obj, .off, .ply, .gltf, .glb (any letter
// case).
bool isMeshPath(const std::string& path);

// The distinct vertices of the mesh's non-degenerate triangles, in millimetres, z up (sorted, so
// the result does not depend on the triangle order). Fails on unreadable, empty, truncated or
// malformed files, non-finite coordinates, unsupported glTF features (sparse or non-float
// positions), and meshes with no triangle or only zero-area ones.
Result<std::vector<Vec3>> readMeshPoints(const std::string& path, const MeshImportOptions& opt = {});

// The non-degenerate triangles of the mesh, three corners each (file order, polygons fanned), in
// the same millimetres and frame as readMeshPoints and with the same failures. The concave import
// (core/export/concave_import.h) takes the hull minus this surface.
Result<std::vector<Vec3>> readMeshTriangles(const std::string& path, const MeshImportOptions& opt = {});

// The enclosure of a mesh: the convex hull of readMeshPoints, walls of opt.wallThickness, and one
// lid: the hull face whose outward normal points most nearly up (+z). Also fails when the hull is
// flat or degenerate, its size is outside [minExtent, maxExtent] (the message suggests a scale), or
// simplifying it to maxHullVertices vertices loses more than maxVolumeLoss of its volume (the
// message suggests a larger budget). `report`, when given, receives the counts and volumes.
// The hull is taken at float precision (1e-6 of the size): faces planar only up to float rounding
// stay one face, and hull vertices may move by up to 1e-5 of the size onto their faces' planes.
Result<Enclosure> enclosureFromMesh(const std::string& path, const MeshImportOptions& opt = {},
                                    MeshImportReport* report = nullptr);

} // namespace mw
