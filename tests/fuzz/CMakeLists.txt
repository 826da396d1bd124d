# libFuzzer targets (configure with clang: CXX=clang++-14 cmake -DMW_BUILD_FUZZ=ON ...).
add_executable(fuzz_loaders fuzz_loaders.cpp)
target_compile_options(fuzz_loaders PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_loaders PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_loaders PRIVATE mw_core)
target_compile_definitions(fuzz_loaders PRIVATE MW_ASSETS_DIR="${MW_ASSETS_DIR}")

# The KiCad board import (S-expression reader and board reader); seeds: tests/bad_input/*.kicad_pcb
# and the kicad-demos boards where installed.
add_executable(fuzz_kicad fuzz_kicad.cpp)
target_compile_options(fuzz_kicad PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_kicad PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_kicad PRIVATE mw_core)
