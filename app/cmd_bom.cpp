// `mountwise bom DEVICE [-o FILE.csv]`: the bill of materials (core/io/bom.h) as CSV: a line per
// part with its count and screws, a line per screw size, the printed bodies. To stdout, or
// written atomically to FILE.
//   exit 0: written
//   exit 2: bad input (one message naming the file and the problem); nothing written
#include "app/cli_args.h"
#include "core/io/bom.h"
#include "core/io/file_io.h"

#include <cstdio>

namespace mw::app {

int cmdBom(int argc, char** argv, int first) {
  Args a(argc, argv, first, {"-o", "--out"}, {});
  if (!a.error.empty()) return badInput(a.error);
  if (a.positional.size() != 1) return badInput("bom needs one DEVICE\n" + std::string(kUsage));
  auto dev = loadDeviceForCommand(a.positional[0]);
  if (!dev) return badInput(dev.message());
  const std::string csv = bomCsv(billOfMaterials(dev.value()));
  const std::string* out = a.get("-o");
  if (!out) out = a.get("--out");
  if (!out) {
    std::fputs(csv.c_str(), stdout);
    return kExitValid;
  }
  if (Status w = writeFileAtomic(*out, csv); !w) return badInput(w.message());
  return kExitValid;
}

} // namespace mw::app
