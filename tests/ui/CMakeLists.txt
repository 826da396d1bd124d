# tests/ui mirrors ui/: state/, jobs/, scene/ are the UI logic without a display (Catch2, one
# binary); view/ drives the real window under Xvfb (shell scripts).
file(GLOB MW_UI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/state/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/jobs/*_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scene/*_test.cpp)
add_executable(mw_ui_tests ${MW_UI_TEST_SOURCES})
target_link_libraries(mw_ui_tests PRIVATE mw_test_main mw_ui_logic)
target_include_directories(mw_ui_tests PRIVATE ${MW_ROOT})
target_compile_definitions(mw_ui_tests PRIVATE ${MW_TEST_DEFS})
add_test(NAME ui_logic COMMAND mw_ui_tests ${MW_NOT_SLOW})
# XDG_DATA_HOME: the user library ("My parts") of the tests, never the user's own.
set_tests_properties(ui_logic PROPERTIES ENVIRONMENT
                     "XDG_STATE_HOME=${CMAKE_BINARY_DIR}/ui-logic-state;XDG_DATA_HOME=${CMAKE_BINARY_DIR}/ui-logic-data"
                     SKIP_RETURN_CODE 77)

# GUI tests: they exit 77 (skipped) when xvfb-run or xdotool is missing.
set(MW_GUI_TEST_ENV MOUNTWISE=$<TARGET_FILE:mountwise> MW_ASSETS_DIR=${MW_ASSETS_DIR}
    MW_GUI_OUT=${CMAKE_BINARY_DIR}/gui-test-output
    # Autosaves of unsaved work go here, not into the user's ~/.local/state.
    XDG_STATE_HOME=${CMAKE_BINARY_DIR}/gui-test-output/state
    # The user library ("My parts") of the GUI tests, never the user's own.
    XDG_DATA_HOME=${CMAKE_BINARY_DIR}/gui-test-output/data)
add_test(NAME ui_screenshots COMMAND ${CMAKE_COMMAND} -E env ${MW_GUI_TEST_ENV}
         bash ${CMAKE_CURRENT_SOURCE_DIR}/view/screenshot_test.sh)
add_test(NAME ui_end_to_end COMMAND ${CMAKE_COMMAND} -E env ${MW_GUI_TEST_ENV}
         bash ${CMAKE_CURRENT_SOURCE_DIR}/view/e2e_test.sh)
add_test(NAME ui_issue16 COMMAND ${CMAKE_COMMAND} -E env ${MW_GUI_TEST_ENV}
         bash ${CMAKE_CURRENT_SOURCE_DIR}/view/issue16_test.sh)
add_test(NAME ui_part_editor_end_to_end COMMAND ${CMAKE_COMMAND} -E env ${MW_GUI_TEST_ENV}
         bash ${CMAKE_CURRENT_SOURCE_DIR}/view/part_editor_e2e_test.sh)
add_test(NAME ui_part_editor_verify COMMAND ${CMAKE_COMMAND} -E env ${MW_GUI_TEST_ENV}
         MW_SHARED_DIR=${MW_SHARED_DIR} MW_PYTHON=${MW_PYTHON} bash ${CMAKE_CURRENT_SOURCE_DIR}/view/verify_e2e_design.sh)
set_tests_properties(ui_part_editor_end_to_end PROPERTIES FIXTURES_SETUP part_editor_design)
set_tests_properties(ui_part_editor_verify PROPERTIES FIXTURES_REQUIRED part_editor_design)
# The soak's short form (tests/ui/view/soak_test.sh: random xdotool input from seed 1 for 15 s, then
# the last Save As reopened; docs/benchmarks.md). Its final Save As used to need retries: Ctrl+A
# reached the name field without Ctrl (fixed in ui/scene/input_queue.cpp) and a reopened dialog kept
# the old cursor (ui/view/file_dialog.cpp). The 10-minute run: MW_SOAK_SECONDS=600.
add_test(NAME ui_soak COMMAND ${CMAKE_COMMAND} -E env ${MW_GUI_TEST_ENV} MW_SOAK_SECONDS=15 MW_SOAK_SEED=1
         bash ${CMAKE_CURRENT_SOURCE_DIR}/view/soak_test.sh)
set_tests_properties(ui_screenshots ui_end_to_end ui_issue16 ui_part_editor_end_to_end ui_part_editor_verify ui_soak
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# ctest runs in parallel in CI (scripts/ctest_no_skips.sh, -j2): the window tests one at a time (two
# `xvfb-run -a` started together can pick the same display number, and they share the user library
# in gui-test-output/data), and first (COST, until ctest has measured times), so that they run in one
# slot while the other slot works through the headless tests. The install test takes the same lock.
set_tests_properties(ui_screenshots ui_end_to_end ui_issue16 ui_part_editor_end_to_end ui_part_editor_verify ui_soak
                     PROPERTIES RESOURCE_LOCK xvfb COST 1000)
