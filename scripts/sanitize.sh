#!/usr/bin/env bash
# Sanitizer builds (issue 7):
#   ASan+UBSan over the whole test suite;
#   TSan over the tests that start, pause, edit, resume and cancel the optimizer's worker.
#   scripts/sanitize.sh [asan|tsan|all]   (default all)
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
if [ "$what" = asan ] || [ "$what" = all ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMW_SANITIZE=address \
    -DMW_BUILD_BENCH=OFF >/dev/null
  cmake --build build-asan
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 ctest --test-dir build-asan --output-on-failure -E '^ui_(screenshots|end_to_end|issue16)$'
  # The real window under Xvfb: Mesa's GL driver, unloaded at exit, leaves 112 bytes in 2
  # allocations that LeakSanitizer cannot attribute to any frame; every other ASan and UBSan check
  # stays on. The UI logic itself is leak checked above (ui_logic).
  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 ctest --test-dir build-asan --output-on-failure -R '^ui_(screenshots|end_to_end|issue16)$'
fi
if [ "$what" = tsan ] || [ "$what" = all ]; then
  cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMW_SANITIZE=thread \
    -DMW_BUILD_GUI=OFF -DMW_BUILD_EXPORT=OFF -DMW_BUILD_BENCH=OFF >/dev/null
  cmake --build build-tsan --target mw_core_tests
  # Repeated: start, pause, edit, resume, cancel, with two chain threads.
  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
    build-tsan/tests/mw_core_tests "[job]" --order rand --rng-seed 1
  TSAN_OPTIONS=halt_on_error=1 build-tsan/tests/mw_core_tests "the same seed gives the same design*"
fi
echo "sanitizers: clean"
