find_package(Catch2 2 REQUIRED)

# Tests find their inputs through these; the shared checker is optional (tests skip without it).
set(MW_TEST_DEFS MW_ASSETS_DIR="${MW_ASSETS_DIR}" MW_SHARED_DIR="${MW_SHARED_DIR}"
    MW_BINARY_DIR="${CMAKE_BINARY_DIR}" MW_PYTHON="${MW_PYTHON}" MW_SOURCE_DIR="${MW_ROOT}")

add_library(mw_test_main OBJECT test_main.cpp)
target_include_directories(mw_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mw_test_main PUBLIC Catch2::Catch2)

# tests/ mirrors the source tree; each binary globs the folders of the library it tests.
file(GLOB MW_GEOMETRY_TEST_SOURCES CONFIGURE_DEPENDS core/base/*_test.cpp core/geometry/*_test.cpp)
add_executable(mw_geometry_tests ${MW_GEOMETRY_TEST_SOURCES})
target_link_libraries(mw_geometry_tests PRIVATE mw_test_main mw_geometry PkgConfig::CCD)
target_compile_definitions(mw_geometry_tests PRIVATE ${MW_TEST_DEFS})
add_test(NAME geometry COMMAND mw_geometry_tests)

file(GLOB MW_CORE_TEST_SOURCES CONFIGURE_DEPENDS core/io/*_test.cpp core/model/*_test.cpp
     core/cost/*_test.cpp core/check/*_test.cpp core/optim/*_test.cpp core/plan/*_test.cpp
     core/analysis/*_test.cpp)
add_executable(mw_core_tests ${MW_CORE_TEST_SOURCES})
target_link_libraries(mw_core_tests PRIVATE mw_test_main mw_core)
target_compile_definitions(mw_core_tests PRIVATE ${MW_TEST_DEFS})
add_test(NAME core COMMAND mw_core_tests "~[agreement]")
# The comparisons with ../shared/tools/verify_design.py: skipped (exit 77) where it or numpy is absent.
add_test(NAME check_agreement COMMAND mw_core_tests "[agreement]")
set_tests_properties(check_agreement PROPERTIES SKIP_RETURN_CODE 77)

if(TARGET mw_export AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/core/export)
  file(GLOB MW_EXPORT_TEST_SOURCES CONFIGURE_DEPENDS core/export/*_test.cpp)
  if(MW_EXPORT_TEST_SOURCES)
    add_executable(mw_export_tests ${MW_EXPORT_TEST_SOURCES})
    target_link_libraries(mw_export_tests PRIVATE mw_test_main mw_export mw_core)
    target_compile_definitions(mw_export_tests PRIVATE ${MW_TEST_DEFS})
    add_test(NAME export COMMAND mw_export_tests)
  endif()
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
# render/math/), the UI logic never includes the view, CGAL only in core/export/cgal_booleans.cpp.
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
