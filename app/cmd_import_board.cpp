// `mountwise import-board BOARD.kicad_pcb (-o PART.json | --library) [--name NAME] [--max-boxes N]
// [--quiet]`:
// one component file (the format of assets/components) from a KiCad board (core/io/kicad_board.h):
// the board's box from the Edge.Cuts outline, a screw per mounting hole, a box per footprint
// merged down to --max-boxes (12), port boxes with access for connectors at the edge.
// NAME is the part's id and name (default: the board's file name and title). --library saves it
// into the user library (core/io/user_library.h) under a file name no other part uses.
//   exit 0: PART written
//   exit 2: bad input (one message naming the file, line and column); nothing written
#include "app/cli_args.h"
#include "core/io/file_io.h"
#include "core/io/json.h"
#include "core/io/kicad_board.h"
#include "core/io/user_library.h"

#include <cmath>
#include <cstdio>

namespace mw::app {

int cmdImportBoard(int argc, char** argv, int first) {
  Args a(argc, argv, first, {"-o", "--out", "--name", "--max-boxes"}, {"--quiet", "--library"});
  if (!a.error.empty()) return badInput(a.error);
  if (a.positional.size() != 1)
    return badInput("import-board needs one BOARD (.kicad_pcb)\n" + std::string(kUsage));
  const std::string* out = a.get("-o");
  if (!out) out = a.get("--out");
  const bool toLibrary = a.has("--library");
  if (!out && !toLibrary)
    return badInput("import-board needs -o PART or --library (where to write the component file)");
  if (out && toLibrary) return badInput("import-board: give -o PART or --library, not both");
  KicadImportOptions opt;
  if (const std::string* m = a.get("--max-boxes")) {
    double v;
    if (!parseNumber(*m, v) || v < 1 || v > 1000 || v != std::floor(v))
      return badInput("--max-boxes: expected a whole number from 1 to 1000, got '" + *m + "'");
    opt.maxBoxes = int(v);
  }
  const std::string& path = a.positional[0];
  auto board = importKicadBoardFile(path, opt);
  if (!board) return badInput(board.message());
  if (const std::string* name = a.get("--name")) {
    if (name->empty()) return badInput("--name: must not be empty");
    board->component.id = *name;
    board->component.name = *name;
  }
  const std::string text = json::write(boardImportToJson(*board));
  std::string written;
  if (toLibrary) {
    auto saved = saveUserPart(userComponentsDir(), text);
    if (!saved) return badInput(saved.message());
    written = *saved;
  } else {
    Status w = writeFileAtomic(*out, text);
    if (!w) return badInput(w.message());
    written = *out;
  }
  if (!a.has("--quiet")) {
    std::printf("%s\n", boardImportSummary(*board, path).c_str());
    std::printf("wrote %s\n", written.c_str());
  }
  return kExitValid;
}

} // namespace mw::app
