# mw_render: OpenGL 3.3 core drawing (shaders, meshes, lines, grid, offscreen buffers, PNG files) and
# the pure-math camera and ray helpers. No GLFW or ImGui here; only the UI thread calls into it.
find_package(OpenGL REQUIRED)
find_package(glm REQUIRED)

add_library(mw_render STATIC
  backdrop.cpp
  camera.cpp
  framebuffer.cpp
  gl.cpp
  grid.cpp
  line_batch.cpp
  mesh.cpp
  mesh_builders.cpp
  mesh_data.cpp
  mesh_renderer.cpp
  png_writer.cpp
  ray.cpp
  shader_program.cpp
)
target_include_directories(mw_render PUBLIC ${MW_ROOT})
# mw_geometry for core/base (MW_ASSERT, Status); libglvnd's libGL exports the GL entry points.
target_link_libraries(mw_render PUBLIC mw_geometry glm::glm OpenGL::GL)
# PNG encoding: stb_image_write, compiled into Debian's libstb (libstb-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb) # GLOBAL: tests/render decodes with it
target_link_libraries(mw_render PRIVATE PkgConfig::STB)
