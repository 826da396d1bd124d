// STL (binary and ASCII), OBJ, OFF (ASCII) and PLY (ASCII and binary) meshes through OpenMesh's
// readers (libopenmesh-dev); internal to core/io (the public entry is core/io/mesh_import.h).
//
// Those readers accept broken files without a word (measured on tests/core/io/meshes: a binary
// STL cut short reads as 0 triangles and success, a truncated ASCII STL as its first facets, an
// OBJ vertex that does not parse is skipped and every later index shifts, an OFF header claiming
// 10^9 vertices throws std::bad_alloc). So each file first passes checks of our own that name the
// line, triangle or vertex at fault and bound the counts by the file size, and what OpenMesh read
// is checked again: vertex and face counts against the header, faces it refused, finite numbers.
#pragma once

#include "core/base/math.h"
#include "core/base/result.h"

#include <string>
#include <vector>

namespace mw {

enum class MeshFileFormat { Stl, Obj, Off, Ply };

const char* meshFileFormatName(MeshFileFormat f); // "STL", "OBJ", "OFF", "PLY"

// The sorted distinct vertices of the non-degenerate faces in `bytes` (a file of `format`),
// multiplied by `scale`. Messages do not name the file (the caller prefixes its path). `triangles`,
// when given, receives the kept triangles (three corners each, polygons fanned).
Result<std::vector<Vec3>> readOpenMeshPoints(const std::string& bytes, MeshFileFormat format, double scale,
                                             std::vector<Vec3>* triangles = nullptr);

} // namespace mw
