#include "app/cli.h"
#include "app/cli_args.h"
#include "app/help.h"

#include "core/io/device_io.h"
#include "core/model/fit_check.h"

#include <cstdlib>
#include <string>

namespace mw::app {

const char* kUsage =
    "usage:\n"
    "  mountwise [GUI OPTIONS]                     open the app on the embedded example\n"
    "  mountwise gui [DEVICE] [--screenshot PNG] [--frames N] [--size WxH] [--empty]\n"
    "                [--select ID] [--move ID:X,Y,Z] [--animate T] [--auto] [--export-preview DIR]\n"
    "                [--bench-frames N] [--no-recover]   (see docs/user-guide.md)\n"
    "  mountwise design DEVICE -o DESIGN [--seed N] [--time-limit S] [--threads K] [--method M]\n"
    "                   [--no-incremental] [--chains N] [--stall S] [--from DESIGN] [--cpu-clock]\n"
    "                   [--plan-interval N] [--block-iterations N] [--restart-iterations N]\n"
    "                   [--reproducible] [--quiet] [--strict]\n"
    "                   [--balance-moves N] [--balance-time S] [--no-balance]   (docs/balance.md)\n"
    "  mountwise check DEVICE DESIGN [--json] [--tol MM] [--tool-access warn|error|off] [--rattle]\n"
    "                  [--strict]   maker-ready: also nothing rattles or falls, every screw drivable\n"
    "  mountwise plan DEVICE DESIGN -o DESIGN2     order and paths for a fixed layout\n"
    "  mountwise export DEVICE DESIGN --out DIR    printable STL of enclosure, mounts and lids\n"
    "  mountwise import MESH -o DEVICE [--wall MM] [--scale S] [--name NAME] [--max-hull-vertices N]\n"
    "                   [--convex] [--max-keepouts N] [--min-piece-volume PERCENT]\n"
    "                   device file from an STL, OBJ, OFF, PLY (mm) or glTF (m) mesh: its convex hull,\n"
    "                   less keep-outs where a closed mesh is concave\n"
    "  mountwise import-board BOARD.kicad_pcb -o PART [--name NAME] [--max-boxes N]\n"
    "                   component file from a KiCad board (outline, holes, footprints)\n"
    "  mountwise bom DEVICE [-o FILE.csv]          bill of materials: parts, counts, screws by size\n"
    "  mountwise --version                         the version\n"
    "  mountwise COMMAND --help                    a command's options\n";

bool parseNumber(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end && *end == 0 && out == out && out < 1e300 && out > -1e300;
}

Result<Device> loadDeviceForCommand(const std::string& path) {
  auto dev = readDeviceFile(path);
  if (!dev) return dev.status();
  for (int c = 0; c < int(dev->components.size()); ++c) {
    Status fit = checkComponentFits(*dev, c);
    if (!fit) return Status::badInput("'" + path + "': impossible device: " + fit.message());
  }
  return dev;
}

int runCli(int argc, char** argv) {
  if (argc < 2) return cmdGui(argc, argv, 1);
  std::string cmd = argv[1];
  if (cmd == "--version" || cmd == "-V") {
    std::printf("mountwise %s\n", MW_VERSION);
    return 0;
  }
  bool help = asksForHelp(argc, argv, 2);
  if (cmd == "-h" || cmd == "--help" || cmd == "help") {
    if (argc < 3) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    cmd = argv[2]; // `mountwise help COMMAND` is `mountwise COMMAND --help`
    help = true;
  }
  if (const char* text = commandHelp(cmd); text && help) {
    std::fputs(text, stdout);
    return 0;
  }
  if (cmd == "check") return cmdCheck(argc, argv, 2);
  if (cmd == "design") return cmdDesign(argc, argv, 2);
  if (cmd == "export") return cmdExport(argc, argv, 2);
  if (cmd == "plan") return cmdPlan(argc, argv, 2);
  if (cmd == "import") return cmdImport(argc, argv, 2);
  if (cmd == "import-board") return cmdImportBoard(argc, argv, 2);
  if (cmd == "gui") return cmdGui(argc, argv, 2);
  if (cmd == "bom") return cmdBom(argc, argv, 2);
  // `mountwise --no-recover`, `mountwise --size 1200x800`: the app's own options, no command
  // (--help, -h and --version were answered above).
  if (cmd.size() > 1 && cmd[0] == '-') {
    if (help) {
      std::fputs(commandHelp("gui"), stdout);
      return 0;
    }
    return cmdGui(argc, argv, 1);
  }
  return badInput("unknown command '" + cmd + "'\n" + kUsage);
}

} // namespace mw::app
