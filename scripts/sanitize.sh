#!/usr/bin/env bash
# Sanitizer builds (issue 7):
#   ASan+UBSan over the whole test suite;
#   TSan over the tests that start, pause, edit, resume and cancel the optimizer's worker, and over
#   the UI logic's workers (mw_ui_tests, headless) and the export job, in one build (build-tsan);
#   scripts/sanitize.sh [asan|tsan|all]   (default all: asan and tsan; tsan-ui is another name for tsan)
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
if [ "$what" = asan ] || [ "$what" = all ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMW_SANITIZE=address \
    -DMW_BUILD_BENCH=OFF >/dev/null
  cmake --build build-asan
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # One leak inside libOpenMeshCore itself, once per process (the file says which and why).
  export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan-suppressions.txt:print_suppressions=0"
  # Tests that open a real window under Xvfb (GUI_WINDOW; ui_part_editor_verify needs the e2e run as
  # its fixture) run with leak checks off:
  # Mesa's GL driver, unloaded at exit, leaves 112 bytes in 2 allocations that LeakSanitizer cannot
  # attribute to any frame; every other ASan and UBSan check stays on. The UI logic itself is leak
  # checked in the first run (ui_logic).
  GUI_WINDOW='^(ui_screenshots|ui_end_to_end|ui_issue16|ui_part_editor_end_to_end|ui_part_editor_verify|install)$'
  # Not under ASan: the tests that run none of our C++ (Python and shell checks of the assets and the
  # sources), and check_agreement, the optimizer's designs on many seeds against the shared checker:
  # the code it runs is the optimizer and the checker, which core runs under ASan too, and its
  # point, agreement, is a property of the normal build (ctest runs it there). Under ASan it alone
  # would take a third of CI's 60 minutes.
  NOT_UNDER_ASAN='^(check_agreement|assets|assets_validator|format|layering)$'
  # ui_soak (the random-input soak's 15-s form) neither: the window tests above already run the view
  # code under ASan, and CI's hour has no room for a second minute or two of random input at ASan's
  # frame rate. The soak under ASan is a run by hand (docs/benchmarks.md): MOUNTWISE=build-asan/app/mountwise
  # ASAN_OPTIONS=detect_leaks=0 MW_ASSETS_DIR=assets MW_SOAK_SECONDS=600 bash tests/ui/view/soak_test.sh
  NOT_UNDER_ASAN="${NOT_UNDER_ASAN}|^ui_soak\$"
  # The two runs at the same time (CI time: they took 311 s + 253 s one after the other): the window
  # tests hold RESOURCE_LOCK xvfb, so that run is one test at a time in effect, beside the headless
  # run (two at a time, scripts/ctest_no_skips.sh). The window run's output is printed after the
  # headless run's; either failing fails this step.
  gui_log=build-asan/ctest-window-tests.log
  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 MW_CTEST_JOBS=1 scripts/ctest_no_skips.sh build-asan \
    -R "$GUI_WINDOW" >"$gui_log" 2>&1 &
  gui_pid=$!
  headless_rc=0 gui_rc=0
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 scripts/ctest_no_skips.sh build-asan \
    -E "$GUI_WINDOW|$NOT_UNDER_ASAN" || headless_rc=$?
  wait "$gui_pid" || gui_rc=$?
  cat "$gui_log"
  if [ "$headless_rc" != 0 ] || [ "$gui_rc" != 0 ]; then
    echo "sanitize: ASan test runs failed (headless exit $headless_rc, window tests exit $gui_rc)"
    exit 1
  fi
fi
# One TSan build for all the threads of docs/architecture.md: the optimizer's worker (core), and the
# UI logic's workers and the export job (headless: the GUI is configured so that mw_ui_logic and its
# tests exist, but the window is never built or run). Only the three test binaries are built; CGAL's
# two translation units are uninstrumented (core/export/CMakeLists.txt).
if [ "$what" = tsan ] || [ "$what" = tsan-ui ] || [ "$what" = all ]; then
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMW_SANITIZE=thread \
    -DMW_BUILD_GUI=ON -DMW_BUILD_EXPORT=ON -DMW_BUILD_BENCH=OFF >/dev/null
  cmake --build build-tsan --target mw_core_tests mw_ui_tests mw_export_tests
  export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
  # Repeated: start, pause, edit, resume, cancel, with two chain threads.
  build-tsan/tests/mw_core_tests "[job]" --order rand --rng-seed 1
  build-tsan/tests/mw_core_tests "the same seed gives the same design*"
  build-tsan/tests/mw_core_tests "[threads]" # the chain threads' pool: polling, then sleeping
  # The UI logic's workers polled like the frame loop polls them: start / cancel / finish of
  # BackgroundTask (retired without waiting), stale results dropped, automatic mode, autosave and
  # recovery, the rattle / tool-access analysis, the insertion map, Export STL with its read-back.
  XDG_STATE_HOME="$PWD/build-tsan/ui-logic-state" XDG_DATA_HOME="$PWD/build-tsan/ui-logic-data" \
    build-tsan/tests/ui/mw_ui_tests
  # ExportJob itself: progress, cancel, the result handed over.
  build-tsan/tests/mw_export_tests "the export job runs on a worker*"
fi
echo "sanitizers: clean"
