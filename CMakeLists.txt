cmake_minimum_required(VERSION 3.20)
project(Mountwise VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(MW_BUILD_GUI "Build the GLFW/ImGui desktop front end" ON)
option(MW_BUILD_EXPORT "Build the CGAL export adapter" ON)
option(MW_BUILD_TESTS "Build the Catch2 tests" ON)
option(MW_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(MW_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
set(MW_SANITIZE "" CACHE STRING "Sanitizer build: '', 'address' (ASan+UBSan) or 'thread' (TSan)")

add_compile_options(-Wall -Wextra)
if(MW_BUILD_FUZZ)
  # Coverage instrumentation and the sanitizers in every library, not just in the fuzz targets:
  # libFuzzer can only steer by the edges it sees (tests/fuzz links -fsanitize=fuzzer).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(MW_SANITIZE OR MW_BUILD_FUZZ)
  # After the build type's -O2 -g, so these win: UBSan at -O2 with full debug info triples compile
  # time (optimizer.cpp: 95 s against 36 s CPU), and -O1 with line tables is what ASan recommends.
  add_compile_options(-O1 -g1)
endif()
if(MW_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(MW_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
# Clp (coinor-libclp-dev) is the one LP solver: the immobilization LP (issue 6) and the Chebyshev
# centre of half-space intersections (core/base/lp_solver.h).
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
set(MW_HAVE_CLP ${CLP_FOUND})

# Every target includes from the repository root: #include "core/model/device.h".
set(MW_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
set(MW_ASSETS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/assets)
set(MW_SHARED_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../shared)
# The build tree has the installed layout (core/io/asset_paths.h): build/app/mountwise finds
# build/share/mountwise as the installed bin/mountwise finds share/mountwise. Nothing else.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
file(CREATE_LINK ${MW_ASSETS_DIR} ${CMAKE_BINARY_DIR}/share/mountwise SYMBOLIC)
# The shared checker needs Python 3 with numpy; pick the first interpreter that has it.
set(MW_PYTHON "")
foreach(py python3 /usr/bin/python3)
  execute_process(COMMAND ${py} -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    set(MW_PYTHON ${py})
    break()
  endif()
endforeach()
if(NOT MW_PYTHON)
  message(STATUS "No Python 3 with numpy: tests that run the shared checker will skip")
endif()

add_subdirectory(core)
if(MW_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(render)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(MW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MW_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(MW_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# `cmake --install build --prefix P`: bin/mountwise, share/mountwise (the assets), the docs, the
# desktop entry, icon and MIME types (app/CMakeLists.txt). `cpack -G DEB` in build/ packs the same
# tree for /usr; dpkg-shlibdeps derives the Debian dependencies from the binary's libraries.
set(CPACK_PACKAGE_NAME mountwise)
set(CPACK_PACKAGE_VENDOR "Mountwise")
set(CPACK_PACKAGE_CONTACT "Mountwise developers <mountwise@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "assembly-aware design of printable electromechanical devices")
set(CPACK_PACKAGE_DESCRIPTION
    "Place boards, motors, batteries and sensors into an enclosure: Mountwise finds where each part goes, in which order and along which path it is inserted, builds the printed mounts and exports the printable enclosure.")
set(CPACK_PACKAGE_INSTALL_DIRECTORY mountwise)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # mountwise_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Mesa's drivers: the GUI draws with OpenGL 3.3 (llvmpipe where there is no GPU).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
set(CPACK_GENERATOR DEB)
include(CPack)
