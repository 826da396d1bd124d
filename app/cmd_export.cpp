// `mountwise export DEVICE DESIGN --out DIR [--force] [--no-3mf] [--no-gussets] [--clearance MM]
// [--access-margin MM] [--pilot F] [--gusset-design FILE] [--quiet]`: enclosure.stl, lid_K.stl and print.3mf
// (core/export, docs/export.md), with the printability report and the access rays. Exit 0 when written; exit
// 2 with one message for bad input (including a design that `check` rejects, unless
// --force) and for a failed boolean.
#include "app/cli_args.h"

#ifdef MW_WITH_EXPORT
#include "core/export/printable_export.h"
#include "core/io/device_io.h"
#endif

#include <algorithm>
#include <cstdio>
#include <string>

namespace mw::app {

#ifndef MW_WITH_EXPORT

int cmdExport(int, char**, int) {
  return badInput("'export' needs CGAL: this build has no mw_export (install libcgal-dev and rebuild)");
}

#else

namespace {

// Issue 14: per body, the surface needing support in the chosen print orientation (faces looking
// down, tilted more than 45 degrees from vertical), before and after the export's gussets.
void printPrintability(const ExportResult& res) {
  std::printf("printability (support under faces steeper than 45 degrees from vertical, print orientation "
              "of print.3mf):\n");
  for (const auto& b : res.bodies) {
    const BodyPrintability& p = b.print;
    std::printf("  %-10s %-28s support %8.1f mm^2", b.name.c_str(), p.chosen.label.c_str(),
                p.chosen.area.support);
    if (p.gussets > 0) std::printf("  (%.1f mm^2 before %d gusset(s))", p.supportBefore, p.gussets);
    std::printf("\n");
    for (const auto& r : p.remaining)
      std::printf("      %7.1f mm^2 under %s%s%s\n", r.area, r.what.c_str(), r.why.empty() ? "" : ": ",
                  r.why.c_str());
  }
}

} // namespace

int cmdExport(int argc, char** argv, int first) {
  Args a(argc, argv, first, {"--out", "-o", "--clearance", "--access-margin", "--pilot", "--gusset-design"},
         {"--force", "--no-3mf", "--no-gussets", "--quiet"});
  if (!a.error.empty()) return badInput(a.error);
  if (a.positional.size() != 2)
    return badInput("export needs DEVICE and DESIGN (and --out DIR)\n" + std::string(kUsage));
  const std::string* out = a.get("--out");
  if (!out) out = a.get("-o");
  if (!out || out->empty()) return badInput("export: --out DIR is required");

  ExportOptions opt;
  opt.requireValidDesign = !a.has("--force");
  opt.write3mf = !a.has("--no-3mf");
  opt.gussets = !a.has("--no-gussets");
  if (const auto* c = a.get("--clearance")) {
    if (!parseNumber(*c, opt.portClearance) || opt.portClearance < 0)
      return badInput("--clearance: expected a non-negative number of mm");
  }
  if (const auto* m = a.get("--access-margin")) {
    if (!parseNumber(*m, opt.accessMargin) || opt.accessMargin < 0)
      return badInput("--access-margin: expected a non-negative number of mm");
  }
  if (const auto* p = a.get("--pilot")) {
    if (!parseNumber(*p, opt.pilotFactor) || !(opt.pilotFactor > 0 && opt.pilotFactor < 1))
      return badInput("--pilot: expected a fraction of the screw diameter in (0, 1), e.g. 0.8");
  }

  auto dev = loadDeviceForCommand(a.positional[0]);
  if (!dev) return badInput(dev.message());
  auto des = readDesignFile(a.positional[1], *dev);
  if (!des) return badInput(des.message());

  auto res = buildPrintable(*dev, *des, opt);
  if (!res) return badInput(res.message());
  Status st = writePrintable(*res, *out, opt);
  if (!st) return badInput(st.message());
  if (const auto* g = a.get("--gusset-design")) { // the gussets as mount pieces, for a checker to judge
    st = writeDesignFile(*g, designWithGussets(*des, *res), *dev);
    if (!st) return badInput(st.message());
  }

  if (!a.has("--quiet")) {
    for (const auto& w : res->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    for (const auto& b : res->bodies)
      std::printf("%-10s %9.0f mm^3  %6zu triangles  %s\n", b.name.c_str(), b.volume, b.mesh.triangles.size(),
                  b.pieces == 1 ? "one piece" : (std::to_string(b.pieces) + " pieces").c_str());
    if (!res->lidScrews.empty()) {
      double longest = 0;
      for (const auto& s : res->lidScrews) longest = std::max(longest, s.pilotDepth);
      std::printf("lid screws: %zu x M%.0f, at most %.0f mm long (lid %.1f mm + pilot %.1f mm)\n",
                  res->lidScrews.size(), 2 * opt.lidScrewRadius, dev->enclosure.wallThickness() + longest,
                  dev->enclosure.wallThickness(), longest);
    }
    printPrintability(*res);
    if (!res->access.empty()) {
      int rays = 0, blocked = 0;
      for (const auto& r : res->access) {
        rays += r.rays;
        blocked += r.blocked;
      }
      std::printf("access: %zu port(s) open to the outside, %d rays cast from the port faces, %d blocked\n",
                  res->access.size(), rays, blocked);
    }
    for (const auto& f : res->files) std::printf("wrote %s\n", f.c_str());
    std::printf("export: %.2f s, %zu boolean operations\n", res->seconds, res->booleanOps);
  }
  return kExitValid;
}

#endif

} // namespace mw::app
