# mw_export: the one CGAL adapter (booleans and mesh checks for the printable enclosure, issue 5;
# hull minus mesh in convex pieces for the concave import, issue 12). Only cgal_booleans.cpp and
# cgal_decomposition.cpp include CGAL; the rest of the target (geometry of the operands, STL and
# 3MF writers, keep-out merging) is plain C++ so that the heavy CGAL translation units compile once.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL CONFIG QUIET)
if(NOT CGAL_FOUND)
  message(WARNING "CGAL not found (apt-get install libcgal-dev libgmp-dev libmpfr-dev): "
                  "'mountwise export' is left out of this build")
  return()
endif()
file(GLOB MW_EXPORT_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(mw_export STATIC ${MW_EXPORT_SOURCES})
if(MW_SANITIZE)
  # The two CGAL translation units are CGAL's templates around a thin conversion layer; instrumented
  # they take 17 of the sanitizer build's 25 minutes on 2 cores (CI has 60). Their callers, the
  # operands' geometry and the mesh checks stay instrumented.
  set_source_files_properties(cgal_booleans.cpp cgal_decomposition.cpp PROPERTIES COMPILE_OPTIONS
                              "-fno-sanitize=all")
endif()
target_link_libraries(mw_export PUBLIC mw_core PRIVATE CGAL::CGAL)
message(STATUS "mw_export: CGAL ${CGAL_VERSION}")
