// `mountwise import MESH -o DEVICE [--wall MM] [--scale S] [--name NAME] [--max-hull-vertices N]
// [--max-volume-loss PERCENT] [--convex] [--max-keepouts N] [--min-piece-volume PERCENT] [--quiet]`:
// a device file (format device/1, no components) whose enclosure is the convex hull of an STL, OBJ,
// OFF, PLY or glTF mesh (core/io/mesh_import.h), less keep-outs covering hull minus mesh where a
// closed mesh is concave (core/export/concave_import.h; --convex: none, as before): walls
// of --wall mm (2), one lid on the face that points most nearly up. --scale multiplies every
// coordinate (file units -> mm); by default glTF is metres and the others millimetres. A hull of
// more than N vertices (2000) is simplified to N, losing at most PERCENT (5) of its volume. The
// device is named NAME (default: the mesh's file name without extension).
//   exit 0: DEVICE written
//   exit 2: bad input (one message naming the file and the problem); nothing written
#include "app/cli_args.h"
#include "core/io/device_io.h"
#include "core/io/file_io.h"
#include "core/io/json.h"
#include "core/io/mesh_import.h"
#ifdef MW_WITH_EXPORT
#include "core/export/concave_import.h"
#endif

#include <cstdio>
#include <filesystem>

namespace mw::app {

int cmdImport(int argc, char** argv, int first) {
  Args a(argc, argv, first,
         {"-o", "--out", "--wall", "--scale", "--name", "--max-hull-vertices", "--max-volume-loss",
          "--max-keepouts", "--min-piece-volume"},
         {"--quiet", "--convex"});
  if (!a.error.empty()) return badInput(a.error);
  if (a.positional.size() != 1)
    return badInput("import needs one MESH (.stl, .obj, .off, .ply, .gltf or .glb)\n" + std::string(kUsage));
  const std::string* out = a.get("-o");
  if (!out) out = a.get("--out");
  if (!out) return badInput("import needs -o DEVICE (where to write the device file)");
  MeshImportOptions opt;
  if (const std::string* w = a.get("--wall"))
    if (!parseNumber(*w, opt.wallThickness) || !(opt.wallThickness > 0))
      return badInput("--wall: expected a positive number of millimetres, got '" + *w + "'");
  if (const std::string* s = a.get("--scale"))
    if (!parseNumber(*s, opt.scale) || !(opt.scale > 0))
      return badInput("--scale: expected a positive factor (file units -> mm), got '" + *s + "'");
  double x = 0;
  if (const std::string* n = a.get("--max-hull-vertices")) {
    if (!parseNumber(*n, x) || x != double(long(x)) || !(x == 0 || (x >= 4 && x <= 1e7)))
      return badInput("--max-hull-vertices: expected a whole number from 4 to 10000000 (0: no limit), got '" +
                      *n + "'");
    opt.maxHullVertices = size_t(x);
  }
  if (const std::string* v = a.get("--max-volume-loss")) {
    if (!parseNumber(*v, x) || !(x >= 0 && x <= 100))
      return badInput("--max-volume-loss: expected a percentage from 0 to 100, got '" + *v + "'");
    opt.maxVolumeLoss = x / 100;
  }
  size_t maxKeepouts = 16;
  if (const std::string* n = a.get("--max-keepouts")) {
    if (!parseNumber(*n, x) || x != double(long(x)) || !(x >= 1 && x <= 1000))
      return badInput("--max-keepouts: expected a whole number from 1 to 1000, got '" + *n + "'");
    maxKeepouts = size_t(x);
  }
  double minPiece = -1;
  if (const std::string* v = a.get("--min-piece-volume")) {
    if (!parseNumber(*v, x) || !(x >= 0 && x < 100))
      return badInput("--min-piece-volume: expected a percentage from 0 to less than 100, got '" + *v + "'");
    minPiece = x / 100;
  }
  const std::string& mesh = a.positional[0];

  MeshImportReport report;
  std::string concaveNote, concaveSummary;
  Result<Enclosure> enc = Status::badInput("not imported");
  if (a.has("--convex")) {
    enc = enclosureFromMesh(mesh, opt, &report);
  } else {
#ifdef MW_WITH_EXPORT
    ConcaveImportOptions co;
    co.maxKeepouts = maxKeepouts;
    if (minPiece >= 0) co.minPieceVolume = minPiece;
    ConcaveImportReport cr;
    enc = enclosureFromConcaveMesh(mesh, opt, co, &cr);
    report = cr.hull;
    if (enc && cr.decomposed) {
      char line[512];
      std::snprintf(
          line, sizeof line,
          "concave: mesh %.6g mm^3, hull minus mesh %.6g mm^3 in %zu convex pieces -> %zu keep-outs "
          "(%zu merges, %zu left in); volume given away %.6g mm^3 (%.3g%% of the mesh), left in "
          "%.6g mm^3 (%.3g%%)\n",
          cr.meshVolume, cr.notchVolume, cr.pieces, cr.keepouts, cr.merged, cr.dropped, cr.givenAway,
          100 * cr.givenAwayFraction(), cr.uncovered, 100 * cr.uncoveredFraction());
      concaveSummary = line;
    } else if (enc) {
      concaveNote = cr.note;
    }
#else
    (void)maxKeepouts;
    (void)minPiece;
    enc = enclosureFromMesh(mesh, opt, &report);
    concaveNote = "this build has no CGAL (no keep-outs): took the convex hull";
#endif
  }
  if (!enc) return badInput(enc.message());
  Device dev;
  const std::string* name = a.get("--name");
  dev.name = name ? *name : std::filesystem::path(mesh).stem().string();
  dev.enclosure = std::move(enc).value();
  Status w = writeFileAtomic(*out, json::write(deviceToJson(dev)));
  if (!w) return badInput(w.message());
  if (!a.has("--quiet")) {
    const Aabb b = dev.enclosure.bounds();
    const Vec3 size = b.size();
    const Vec3 lid = dev.enclosure.lidNormals().front();
    std::printf("imported %s: %zu hull vertices, %zu faces, %.6g x %.6g x %.6g mm, wall %g mm, lid (%.4g, "
                "%.4g, %.4g)\n",
                mesh.c_str(), dev.enclosure.hullPoints().size(), dev.enclosure.faces().size(), size.x(),
                size.y(), size.z(), dev.enclosure.wallThickness(), lid.x(), lid.y(), lid.z());
    if (report.simplified())
      std::printf("simplified the hull of %zu mesh vertices from %zu to %zu vertices (OpenMesh decimation): "
                  "volume %.6g -> %.6g mm^3 (%.3g%% less)\n",
                  report.meshPoints, report.hullVertices, report.keptHullVertices, report.hullVolume,
                  report.keptVolume, 100 * report.volumeLoss());
    if (!concaveSummary.empty()) std::fputs(concaveSummary.c_str(), stdout);
    if (!concaveNote.empty()) std::printf("convex hull only: %s\n", concaveNote.c_str());
    std::printf("wrote %s (no components yet)\n", out->c_str());
  }
  return kExitValid;
}

} // namespace mw::app
