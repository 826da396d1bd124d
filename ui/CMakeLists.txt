# The desktop front end, in two libraries and four folders:
#   mw_ui_logic: no GL, GLFW or ImGui header (tests/format/check_layering.sh); tests/ui drives it
#                without a display.
#     state/  the document, edits, undo, selection, commands (controller), autosave;
#     jobs/   the background work seen from the UI thread: automatic mode, analyses, export;
#     scene/  what the workspace shows (scene, highlights, animation, gizmo, layout, palette)
#             and the pointer gestures on it.
#   mw_ui (view/): the only place with GLFW, Dear ImGui and GL: the window, the ImGui panels, the
#                workspace view (OpenGL through mw_render), the frame loop. UI thread only.
find_package(OpenGL REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED imgui)

set(MW_IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends CACHE PATH
    "Debian's Dear ImGui backend sources (imgui_impl_glfw.cpp, imgui_impl_opengl3.cpp)")
if(NOT EXISTS ${MW_IMGUI_BACKENDS}/imgui_impl_glfw.cpp)
  message(FATAL_ERROR "Dear ImGui backends not found in ${MW_IMGUI_BACKENDS} (apt-get install libimgui-dev)")
endif()

add_library(mw_ui_logic STATIC
  state/actions.cpp
  state/autosave.cpp
  state/controller.cpp
  state/document.cpp
  state/editing.cpp
  state/enclosure_edit.cpp
  state/file_browser.cpp
  state/issue_text.cpp
  state/part_draft.cpp
  state/project_settings.cpp
  state/part_editor.cpp
  state/snapping.cpp
  jobs/automatic.cpp
  jobs/design_analyses.cpp
  jobs/export_runner.cpp
  jobs/jobs.cpp
  scene/animation.cpp
  scene/drop_target.cpp
  scene/gizmo.cpp
  scene/input_queue.cpp
  scene/layout.cpp
  scene/measure.cpp
  scene/part_icon.cpp
  scene/part_editor_input.cpp
  scene/part_library.cpp
  scene/part_scene.cpp
  scene/scene.cpp
  scene/scene_builder.cpp
  scene/workspace_input.cpp
)
target_include_directories(mw_ui_logic PUBLIC ${MW_ROOT})
# mw_render_math: the camera, rays and CPU meshes (render/math/, no GL).
target_link_libraries(mw_ui_logic PUBLIC mw_core mw_render_math glm::glm)
# The STL export (CGAL) when it is built: ui/jobs/export_runner.cpp runs mw::ExportJob. Without it the
# GUI builds the same and File > Export STL says why it is unavailable.
if(TARGET mw_export)
  target_link_libraries(mw_ui_logic PUBLIC mw_export)
  target_compile_definitions(mw_ui_logic PUBLIC MW_UI_WITH_EXPORT=1)
endif()

add_library(mw_imgui_backends STATIC
  ${MW_IMGUI_BACKENDS}/imgui_impl_glfw.cpp
  ${MW_IMGUI_BACKENDS}/imgui_impl_opengl3.cpp
)
find_path(MW_IMGUI_BACKEND_HEADERS imgui_impl_glfw.h PATHS ${IMGUI_INCLUDE_DIRS} PATH_SUFFIXES backends REQUIRED)
target_include_directories(mw_imgui_backends PUBLIC ${IMGUI_INCLUDE_DIRS} ${MW_IMGUI_BACKEND_HEADERS})
target_link_libraries(mw_imgui_backends PUBLIC ${IMGUI_LINK_LIBRARIES} glfw OpenGL::GL ${CMAKE_DL_LIBS})
target_compile_options(mw_imgui_backends PRIVATE -w)
if(MW_SANITIZE STREQUAL "address")
  # Debian's imgui 1.86 GL loader (imgui_impl_opengl3_loader.h) fills its 54-member proc union
  # through `ptr[53]`: one index past that array's bound, still inside the union (fixed upstream
  # later). Third-party code we may not patch: UBSan's bounds check is off for this one target.
  target_compile_options(mw_imgui_backends PRIVATE -fno-sanitize=bounds)
endif()

add_library(mw_ui STATIC
  view/analysis_panels.cpp
  view/file_dialog.cpp
  view/gui_app.cpp
  view/icons.cpp
  view/imgui_layer.cpp
  view/inspector.cpp
  view/panels.cpp
  view/part_editor_panel.cpp
  view/window.cpp
  view/workspace_view.cpp
)
target_link_libraries(mw_ui PUBLIC mw_ui_logic mw_render mw_imgui_backends glfw)
