// libFuzzer target for the STL / glTF importer (core/io/mesh_import.cpp): any bytes must give an
// enclosure or one badInput Status; never a crash, a hang, an assert or an unbounded allocation.
// The importer reads files, so each input is written to a private temporary directory (external
// glTF buffers resolve there, where nothing else lies). The extension is what a user's file would
// have: .glb for the binary magic, .gltf for JSON, .stl otherwise.
#include "core/io/mesh_import.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

// The one leak LeakSanitizer finds is OpenMesh's own: silencing omerr (core/io/openmesh_reader.cpp)
// disconnects the std::cerr target its static start-up allocated, and OpenMesh's disconnect()
// never deletes a target (16 bytes, once per process). Only frames inside libOpenMeshCore match;
// a leak of ours that passes through OpenMesh's inlined headers is still reported.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOpenMeshCore.so\n"; }

namespace {

const std::string& scratchDir() {
  static const std::string dir = [] {
    char tmpl[] = "/tmp/mw_fuzz_mesh_XXXXXX";
    if (!::mkdtemp(tmpl)) __builtin_trap();
    return std::string(tmpl);
  }();
  return dir;
}

const char* extensionFor(const uint8_t* data, size_t size) {
  if (size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F') return ".glb";
  for (size_t i = 0; i < size; ++i) {
    if (data[i] == ' ' || data[i] == '\t' || data[i] == '\r' || data[i] == '\n') continue;
    return data[i] == '{' ? ".gltf" : ".stl";
  }
  return ".stl";
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = scratchDir() + "/input" + extensionFor(data, size);
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size && std::fwrite(data, 1, size, f) != size) __builtin_trap();
  std::fclose(f);
  mw::MeshImportOptions opt;
  auto enc = mw::enclosureFromMesh(path, opt);
  if (enc) (void)enc->faces().size();
  return 0;
}
