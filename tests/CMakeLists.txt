find_package(Catch2 2 REQUIRED)

# Tests find their inputs through these; the shared checker is optional (tests skip without it).
set(MW_TEST_DEFS MW_ASSETS_DIR="${MW_ASSETS_DIR}" MW_SHARED_DIR="${MW_SHARED_DIR}"
    MW_BINARY_DIR="${CMAKE_BINARY_DIR}" MW_PYTHON="${MW_PYTHON}" MW_SOURCE_DIR="${MW_ROOT}")

# Catch2 cases tagged [slow] (over ~2 s in a normal build: long optimizer or refiner runs) are left
# out of sanitizer builds, where our code runs 10-15 times slower; the normal build runs them.
set(MW_NOT_SLOW "")
if(MW_SANITIZE)
  set(MW_NOT_SLOW "~[slow]")
endif()

add_library(mw_test_main OBJECT test_main.cpp)
target_include_directories(mw_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${MW_ROOT})
target_link_libraries(mw_test_main PUBLIC Catch2::Catch2)
target_compile_definitions(mw_test_main PRIVATE ${MW_TEST_DEFS})

# tests/ mirrors the source tree; each binary globs the folders of the library it tests.
file(GLOB MW_GEOMETRY_TEST_SOURCES CONFIGURE_DEPENDS core/base/*_test.cpp core/geometry/*_test.cpp)
add_executable(mw_geometry_tests ${MW_GEOMETRY_TEST_SOURCES})
target_link_libraries(mw_geometry_tests PRIVATE mw_test_main mw_geometry PkgConfig::CCD)
target_compile_definitions(mw_geometry_tests PRIVATE ${MW_TEST_DEFS})
add_test(NAME geometry COMMAND mw_geometry_tests ${MW_NOT_SLOW})
# Every Catch2 binary exits 77 when a check was skipped for a missing prerequisite (MW_SKIP in
# tests/test_common.h); ctest then reports the test as skipped, and CI fails on any skip.

file(GLOB MW_CORE_TEST_SOURCES CONFIGURE_DEPENDS core/io/*_test.cpp core/model/*_test.cpp
     core/cost/*_test.cpp core/check/*_test.cpp core/optim/*_test.cpp core/plan/*_test.cpp
     core/analysis/*_test.cpp)
add_executable(mw_core_tests ${MW_CORE_TEST_SOURCES})
target_link_libraries(mw_core_tests PRIVATE mw_test_main mw_core)
target_compile_definitions(mw_core_tests PRIVATE ${MW_TEST_DEFS} MW_MOUNTWISE="$<TARGET_FILE:mountwise>")
# tests/core/plan/cmd_plan_test.cpp runs the real binary: build it with the tests. Not in the TSan
# build (scripts/sanitize.sh): it runs only the workers' cases, and the binary would pull the whole
# window (GUI, render, ImGui) into it.
if(NOT MW_SANITIZE STREQUAL "thread")
  add_dependencies(mw_core_tests mountwise)
endif()
add_test(NAME core COMMAND mw_core_tests "~[agreement]${MW_NOT_SLOW}")
# The comparisons with ../shared/tools/verify_design.py: skipped (exit 77) where it or numpy is absent.
add_test(NAME check_agreement COMMAND mw_core_tests "[agreement]")
set_tests_properties(geometry core check_agreement PROPERTIES SKIP_RETURN_CODE 77)

if(TARGET mw_export AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/export)
  file(GLOB MW_EXPORT_TEST_SOURCES CONFIGURE_DEPENDS core/export/*_test.cpp)
  if(MW_EXPORT_TEST_SOURCES)
    add_executable(mw_export_tests ${MW_EXPORT_TEST_SOURCES})
    target_link_libraries(mw_export_tests PRIVATE mw_test_main mw_export mw_core)
    target_compile_definitions(mw_export_tests PRIVATE ${MW_TEST_DEFS})
    add_test(NAME export COMMAND mw_export_tests "~[concave]${MW_NOT_SLOW}")
    # Issue 12, concave meshes: the "[concave]" cases on meshes make_concave_stl.py writes, and
    # `mountwise import`; then designs on the imported L and U checked by ../shared (77 without it).
    add_test(NAME concave_import COMMAND ${CMAKE_COMMAND} -E env MOUNTWISE=$<TARGET_FILE:mountwise>
             MW_EXPORT_TESTS=$<TARGET_FILE:mw_export_tests> MW_ASSETS_DIR=${MW_ASSETS_DIR}
             bash ${CMAKE_CURRENT_SOURCE_DIR}/core/export/run_concave_import.sh core)
    add_test(NAME concave_design COMMAND ${CMAKE_COMMAND} -E env MOUNTWISE=$<TARGET_FILE:mountwise>
             MW_ASSETS_DIR=${MW_ASSETS_DIR} MW_SHARED_DIR=${MW_SHARED_DIR} MW_PYTHON=${MW_PYTHON}
             bash ${CMAKE_CURRENT_SOURCE_DIR}/core/export/run_concave_import.sh design)
    set_tests_properties(export concave_import concave_design PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()

# render/: the CPU-side code only (PNG files); no GL context is made.
if(TARGET mw_render)
  file(GLOB MW_RENDER_TEST_SOURCES CONFIGURE_DEPENDS render/*_test.cpp)
  add_executable(mw_render_tests ${MW_RENDER_TEST_SOURCES})
  target_link_libraries(mw_render_tests PRIVATE mw_test_main mw_render PkgConfig::STB)
  add_test(NAME render COMMAND mw_render_tests)
endif()

if(TARGET mw_ui AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()

if(TARGET mw_render_math)
  file(GLOB MW_RENDER_MATH_TEST_SOURCES CONFIGURE_DEPENDS render/math/*_test.cpp)
  add_executable(mw_render_math_tests ${MW_RENDER_MATH_TEST_SOURCES})
  target_link_libraries(mw_render_math_tests PRIVATE mw_test_main mw_render_math)
  target_include_directories(mw_render_math_tests PRIVATE ${MW_ROOT})
  add_test(NAME render_math COMMAND mw_render_math_tests)
endif()

# The command line is tested end to end through the real binary.
add_test(NAME cli COMMAND ${CMAKE_COMMAND} -E env MOUNTWISE=$<TARGET_FILE:mountwise>
         MW_ASSETS_DIR=${MW_ASSETS_DIR} MW_SHARED_DIR=${MW_SHARED_DIR} MW_PYTHON=${MW_PYTHON}
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh)

# The bad-input corpus (issue 7) through every command that is built.
add_test(NAME bad_input COMMAND ${CMAKE_COMMAND} -E env MOUNTWISE=$<TARGET_FILE:mountwise>
         MW_ASSETS_DIR=${MW_ASSETS_DIR} bash ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/run_bad_input.sh)
# Both scripts exit 77 when a case could not run (no shared checker; root without setpriv).
set_tests_properties(cli bad_input PROPERTIES SKIP_RETURN_CODE 77)

# The fuzz targets' short form (tests/fuzz/fuzz_replay.cpp: the seeds and fixed-seed mutations of
# them, ordinary compiler); scripts/fuzz.sh is the long libFuzzer run.
foreach(target loaders mesh_import kicad)
  add_executable(fuzz_replay_${target} fuzz/fuzz_replay.cpp fuzz/fuzz_${target}.cpp)
  target_include_directories(fuzz_replay_${target} PRIVATE ${MW_ROOT})
  target_link_libraries(fuzz_replay_${target} PRIVATE mw_core)
  target_compile_definitions(fuzz_replay_${target} PRIVATE MW_ASSETS_DIR="${MW_ASSETS_DIR}")
endforeach()
add_test(NAME fuzz_short_loaders COMMAND fuzz_replay_loaders --mutations 200 ${MW_ASSETS_DIR}/devices
         ${CMAKE_CURRENT_SOURCE_DIR}/bad_input ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds)
add_test(NAME fuzz_short_mesh_import COMMAND fuzz_replay_mesh_import --mutations 50
         ${CMAKE_CURRENT_SOURCE_DIR}/core/io/meshes)
file(GLOB MW_BAD_BOARDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/*.kicad_pcb)
add_test(NAME fuzz_short_kicad COMMAND fuzz_replay_kicad --mutations 200 ${MW_BAD_BOARDS})

# Issue 16 item 7: each library part alone in a big box gets a valid design and no warning.
add_test(NAME library_alone COMMAND ${CMAKE_COMMAND} -E env MOUNTWISE=$<TARGET_FILE:mountwise>
         MW_ASSETS_DIR=${MW_ASSETS_DIR} MW_PYTHON=${MW_PYTHON}
         bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_library_alone.sh)
set_tests_properties(library_alone PROPERTIES SKIP_RETURN_CODE 77)

# The asset library against the spec and its conventions; skipped (77) without numpy.
if(MW_PYTHON)
  set(MW_ASSETS_PYTHON ${MW_PYTHON})
else()
  set(MW_ASSETS_PYTHON python3)
endif()
add_test(NAME assets COMMAND ${MW_ASSETS_PYTHON} ${MW_ROOT}/tools/validate_assets.py ${MW_ASSETS_DIR})
set_tests_properties(assets PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME assets_validator COMMAND ${MW_ASSETS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/validate_assets_test.py
         ${MW_ASSETS_DIR})
set_tests_properties(assets_validator PROPERTIES SKIP_RETURN_CODE 77)

# Formatting (.clang-format, docs/style.md); skipped (exit 77) only where clang-format is missing.
add_test(NAME format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format/check_format.sh)
set_tests_properties(format PROPERTIES SKIP_RETURN_CODE 77)

# Layering (docs/architecture.md): GL, GLFW and ImGui only in ui/view/ and render/ (not
# render/math/), the UI logic never includes the view, CGAL only in core/export/cgal_booleans.cpp and
# core/export/cgal_decomposition.cpp.
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.sh)

# KiCad import on Debian's kicad-demos boards (issue 18): the [kicad-demos] Catch2 cases, and each
# board designed alone in a box and accepted by the shared checker. Skipped (77) only where the
# package (or, for the designs, ../shared) is absent; setup.sh installs kicad-demos.
add_test(NAME kicad_demos COMMAND ${CMAKE_COMMAND} -E env MW_CORE_TESTS=$<TARGET_FILE:mw_core_tests>
         bash ${CMAKE_CURRENT_SOURCE_DIR}/core/io/run_kicad_demos.sh)
add_test(NAME board_import COMMAND ${CMAKE_COMMAND} -E env MOUNTWISE=$<TARGET_FILE:mountwise>
         MW_SHARED_DIR=${MW_SHARED_DIR} MW_PYTHON=${MW_PYTHON} bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_board_import.sh)
set_tests_properties(kicad_demos board_import PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(board_import PROPERTIES TIMEOUT 1800)

# `cmake --install` into a temporary prefix (moved once), the installed program run from there:
# assets found relative to the binary, desktop entry, icon, MIME types, one screenshot.
add_test(NAME install COMMAND ${CMAKE_COMMAND} -E env MW_BINARY_DIR=${CMAKE_BINARY_DIR} MW_SHARED_DIR=${MW_SHARED_DIR}
         bash ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.sh)
# RESOURCE_LOCK xvfb: its screenshot runs under `xvfb-run -a`, like the window tests (tests/ui).
set_tests_properties(install PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RESOURCE_LOCK xvfb)
