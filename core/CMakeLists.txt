# Libraries with no GL, GLFW or ImGui header. Sources are globbed per folder so that adding a
# file to a concept folder needs no edit here.
#   mw_geometry: base utilities (the LP interface on Clp) and the convex-geometry kernels (hulls,
#                delta, libccd reference, hull simplification through OpenMesh);
#   mw_core:     JSON and file I/O (mesh import through OpenMesh and TinyGLTF), the device model, the
#                mounts, the cost J, the checker, the optimizer, the planner and the analyses;
#   mw_export:   the one CGAL adapter (booleans for the printable enclosure; hull minus mesh in
#                convex pieces for the concave import).
file(GLOB MW_GEOMETRY_SOURCES CONFIGURE_DEPENDS base/*.cpp geometry/*.cpp)
add_library(mw_geometry STATIC ${MW_GEOMETRY_SOURCES})
target_include_directories(mw_geometry PUBLIC ${MW_ROOT})
target_link_libraries(mw_geometry PUBLIC Eigen3::Eigen Threads::Threads PRIVATE PkgConfig::CCD PkgConfig::CLP)
# OpenMesh (libopenmesh-dev): its Decimater simplifies dense hulls (geometry/hull_simplification),
# its readers read STL, OBJ, OFF and PLY (io/openmesh_reader).
find_package(OpenMesh REQUIRED)
target_link_libraries(mw_geometry PRIVATE OpenMeshCore OpenMeshTools)

file(GLOB MW_CORE_SOURCES CONFIGURE_DEPENDS io/*.cpp model/*.cpp cost/*.cpp check/*.cpp
     optim/*.cpp plan/*.cpp analysis/*.cpp)
add_library(mw_core STATIC ${MW_CORE_SOURCES})
target_link_libraries(mw_core PUBLIC mw_geometry)
# core/io/mesh_import.cpp reads glTF/glb (Debian's libtinygltf-dev, a compiled library).
find_package(TinyGLTF REQUIRED)
target_link_libraries(mw_core PRIVATE TinyGLTF::TinyGLTF OpenMeshCore)

if(MW_BUILD_EXPORT AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/export/CMakeLists.txt)
  add_subdirectory(export)
endif()
