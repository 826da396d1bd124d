// libFuzzer target for the KiCad board import: any bytes must give a component or an error Status
// (never a crash, a hang, an assert or unbounded memory), through the S-expression reader, the
// board reader and the JSON writer.
#include "core/io/device_io.h"
#include "core/io/json.h"
#include "core/io/kicad_board.h"
#include "core/io/sexpr.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (!mw::sexpr::parse(text)) return 0;
  auto board = mw::importKicadBoard(text, "fuzz.kicad_pcb");
  if (!board) return 0;
  // What the importer returns must be a component the loader accepts.
  auto back = mw::parseComponent(mw::boardImportToJson(*board), "component");
  if (!back) __builtin_trap();
  return 0;
}
