# libFuzzer targets (configure with clang: CXX=clang++-14 cmake -DMW_BUILD_FUZZ=ON ...); run by
# scripts/fuzz.sh.
#   fuzz_loaders:     the device and design JSON loaders (with access boxes and keep-outs);
#   fuzz_mesh_import: the STL / glTF importer;
#   fuzz_kicad:       the KiCad board import (S-expression reader and board reader); seeds:
#                     tests/bad_input/*.kicad_pcb and the kicad-demos boards where installed.
foreach(target fuzz_loaders fuzz_mesh_import fuzz_kicad)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE mw_core)
  target_compile_definitions(${target} PRIVATE MW_ASSETS_DIR="${MW_ASSETS_DIR}")
endforeach()
