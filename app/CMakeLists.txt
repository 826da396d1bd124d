file(GLOB MW_APP_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(mountwise ${MW_APP_SOURCES})
target_link_libraries(mountwise PRIVATE mw_core ${CMAKE_DL_LIBS})
if(TARGET mw_export)
  target_link_libraries(mountwise PRIVATE mw_export)
  target_compile_definitions(mountwise PRIVATE MW_WITH_EXPORT=1)
endif()
if(TARGET mw_ui)
  target_link_libraries(mountwise PRIVATE mw_ui)
  target_compile_definitions(mountwise PRIVATE MW_WITH_GUI=1)
endif()
# --version prints the project's VERSION (top-level CMakeLists.txt).
target_compile_definitions(mountwise PRIVATE MW_VERSION="${PROJECT_VERSION}")

# The installed tree (core/io/asset_paths.h finds share/mountwise from bin/mountwise):
#   bin/mountwise, share/mountwise/{components,enclosures,devices}, share/doc/mountwise,
#   share/applications/mountwise.desktop, share/icons/hicolor/*/apps/mountwise.{svg,png},
#   share/mime/packages/mountwise.xml (*.device.json, *.design.json).
# The PNG icons are made from the SVG with librsvg2-bin:
#   for s in 48 128 256; do rsvg-convert -w $s -h $s mountwise.svg -o mountwise-$s.png; done
include(GNUInstallDirs)
install(TARGETS mountwise RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${MW_ASSETS_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mountwise)
install(FILES ${MW_ROOT}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/mountwise)
install(DIRECTORY ${MW_ROOT}/docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/mountwise)
set(MW_DESKTOP ${CMAKE_CURRENT_SOURCE_DIR}/desktop)
install(FILES ${MW_DESKTOP}/mountwise.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${MW_DESKTOP}/mountwise.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES ${MW_DESKTOP}/mountwise.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size 48 128 256)
  install(FILES ${MW_DESKTOP}/mountwise-${size}.png DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
          RENAME mountwise.png)
endforeach()
