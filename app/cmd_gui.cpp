// `mountwise gui [DEVICE] [--screenshot PNG] [--frames N] [--size WxH] [--empty] [--select ID]
//  [--move ID:X,Y,Z[;ID:X,Y,Z...]] [--animate FRACTION] [--auto] [--stall-seconds S]
//  [--save-on-exit DESIGN] [--export-preview DIR] [--insertion-map] [--bench-frames N] [--threads K]
//  [--no-recover] [--bench-phases] [--bench-still] [--bench-skip PARTS] [--samples N]
//  [--edit-part PART.json|BOARD.kicad_pcb]`.
#include "app/cli_args.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

#ifdef MW_WITH_GUI
#include "ui/view/gui_app.h"
#endif

namespace mw::app {

#ifdef MW_WITH_GUI
int cmdGui(int argc, char** argv, int first) {
  Args a(argc, argv, first,
         {"--screenshot", "--frames", "--size", "--select", "--move", "--animate", "--stall-seconds",
          "--save-on-exit", "--export-preview", "--bench-frames", "--threads", "--samples", "--edit-part",
          "--bench-skip"},
         {"--empty", "--auto", "--insertion-map", "--no-recover", "--bench-phases", "--bench-still"});
  if (!a.error.empty()) return badInput(a.error);
  ui::GuiOptions opt;
  if (a.positional.size() > 1) return badInput("gui takes at most one DEVICE");
  if (!a.positional.empty()) opt.devicePath = a.positional[0];
  opt.empty = a.has("--empty");
  opt.automatic = a.has("--auto");
  if (const auto* s = a.get("--screenshot")) opt.screenshotPath = *s;
  if (const auto* f = a.get("--frames")) {
    opt.frames = std::atoi(f->c_str());
    if (opt.frames < 1) return badInput("--frames: expected a positive number");
  }
  if (const auto* s = a.get("--size")) {
    if (std::sscanf(s->c_str(), "%dx%d", &opt.width, &opt.height) != 2 || opt.width < 320 || opt.height < 240)
      return badInput("--size: expected WIDTHxHEIGHT, at least 320x240");
  }
  if (const auto* s = a.get("--select")) opt.select = *s;
  if (const auto* s = a.get("--export-preview")) {
    if (s->empty()) return badInput("--export-preview: expected a folder");
    opt.exportPreview = *s;
  }
  opt.insertionMap = a.has("--insertion-map");
  if (opt.insertionMap && opt.select.empty())
    return badInput("--insertion-map needs --select ID (the part to map)");
  opt.recover = !a.has("--no-recover");
  if (const auto* t = a.get("--threads")) {
    opt.threads = std::atoi(t->c_str());
    if (opt.threads < 1 || opt.threads > 64) return badInput("--threads: expected 1 to 64");
  }
  if (const auto* f = a.get("--bench-frames")) {
    opt.benchFrames = std::atoi(f->c_str());
    if (opt.benchFrames < 1) return badInput("--bench-frames: expected a positive number");
  }
  opt.benchPhases = a.has("--bench-phases");
  opt.benchStill = a.has("--bench-still");
  if (const auto* s = a.get("--bench-skip")) {
    std::string bad;
    if (!ui::parseViewParts(*s, opt.benchSkip, bad))
      return badInput("--bench-skip: unknown part '" + bad + "' (expected " + ui::kViewPartNames + ")");
  }
  if (const auto* n = a.get("--samples")) {
    opt.samples = std::atoi(n->c_str());
    if (opt.samples < 1 || opt.samples > 16) return badInput("--samples: expected 1 to 16 (MSAA samples)");
  }
  if (const auto* s = a.get("--save-on-exit")) opt.saveOnExit = *s;
  if (const auto* s = a.get("--edit-part")) {
    if (s->empty()) return badInput("--edit-part: expected a component file or a .kicad_pcb board");
    opt.editPart = *s;
  }
  if (const auto* s = a.get("--animate")) {
    double t = 0;
    if (!parseNumber(*s, t) || t < 0 || t > 1) return badInput("--animate: expected a fraction from 0 to 1");
    opt.animate = t;
  }
  if (const auto* s = a.get("--stall-seconds")) {
    double t = 0;
    if (!parseNumber(*s, t) || t <= 0) return badInput("--stall-seconds: expected a positive number");
    opt.stallSeconds = t;
  }
  if (const auto* s = a.get("--move")) {
    std::stringstream in(*s);
    std::string item;
    while (std::getline(in, item, ';')) {
      const auto colon = item.rfind(':');
      ui::GuiMove m;
      double x, y, z;
      if (colon == std::string::npos || std::sscanf(item.c_str() + colon + 1, "%lf,%lf,%lf", &x, &y, &z) != 3)
        return badInput("--move: expected ID:X,Y,Z, got '" + item + "'");
      m.id = item.substr(0, colon);
      m.position = Vec3(x, y, z);
      opt.moves.push_back(m);
    }
  }
  return ui::runGui(opt);
}
#else
int cmdGui(int, char**, int) { return badInput("this build has no GUI (configure with -DMW_BUILD_GUI=ON)"); }
#endif

} // namespace mw::app
