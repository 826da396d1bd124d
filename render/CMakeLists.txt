# Two libraries:
#   mw_render_math (render/math/): the orbit camera, rays and hit tests, CPU-side meshes and their
#                  builders. Pure math on glm, no GL: the UI logic (mw_ui_logic) picks and frames
#                  with it in tests without a display.
#   mw_render:     OpenGL 3.3 core drawing (shaders, meshes, lines, grid, offscreen buffers, PNG files via
#                  stb_image_write).
#                  No GLFW or ImGui here; only the UI thread calls into it.
find_package(OpenGL REQUIRED)
find_package(glm REQUIRED)

add_library(mw_render_math STATIC
  math/camera.cpp
  math/mesh_builders.cpp
  math/mesh_data.cpp
  math/ray.cpp
)
target_include_directories(mw_render_math PUBLIC ${MW_ROOT})
# mw_geometry for core/base (MW_ASSERT).
target_link_libraries(mw_render_math PUBLIC mw_geometry glm::glm)

add_library(mw_render STATIC
  backdrop.cpp
  framebuffer.cpp
  gl.cpp
  grid.cpp
  line_batch.cpp
  mesh.cpp
  mesh_renderer.cpp
  png_writer.cpp
  shader_program.cpp
)
target_include_directories(mw_render PUBLIC ${MW_ROOT})
# mw_geometry for core/base (MW_ASSERT, Status); libglvnd's libGL exports the GL entry points.
target_link_libraries(mw_render PUBLIC mw_render_math mw_geometry glm::glm OpenGL::GL)
# PNG encoding: stb_image_write, compiled into Debian's libstb (libstb-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb) # GLOBAL: tests/render decodes with it
target_link_libraries(mw_render PRIVATE PkgConfig::STB)
