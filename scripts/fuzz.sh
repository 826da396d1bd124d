#!/usr/bin/env bash
# libFuzzer (clang-14 from Debian, ASan+UBSan) over the parsers of outside input:
#   fuzz_loaders      the device and design JSON loaders; seeds: assets/devices, ../shared/devices
#                     when present, the bad-input corpus, tests/fuzz/seeds (access boxes, keep-outs);
#   fuzz_mesh_import  the STL / glTF importer; seeds: what tests/core/io/make_meshes.py writes;
#   fuzz_kicad        the KiCad board import; seeds: tests/bad_input/*.kicad_pcb, kicad-demos boards.
#   scripts/fuzz.sh [SECONDS] [TARGET...]   SECONDS per target, default 60 (the issue's long run:
#                                           600); default targets: all three
# Prints libFuzzer's final figures per target (stat::number_of_executed_units, cov: ft:) and fails
# on any crash, timeout, leak or out-of-memory input (kept in build-fuzz/artifacts/TARGET/).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_TO_RUN=${1:-60}
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(fuzz_loaders fuzz_mesh_import fuzz_kicad)
CXX=${CXX:-$(command -v clang++-14 || command -v clang++)}
CC=${CC:-$(command -v clang-14 || command -v clang)}
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER="$CC" \
  -DCMAKE_CXX_COMPILER="$CXX" -DMW_BUILD_FUZZ=ON -DMW_BUILD_GUI=OFF -DMW_BUILD_EXPORT=OFF \
  -DMW_BUILD_TESTS=OFF -DMW_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz --target "${TARGETS[@]}"

seed() { # TARGET CORPUS_DIR
  case $1 in
  fuzz_loaders)
    cp assets/devices/*.json tests/bad_input/*.json tests/fuzz/seeds/*.json "$2"/
    if [ -d ../shared/devices ]; then cp ../shared/devices/*.json "$2"/; fi ;;
  fuzz_mesh_import)
    python3 tests/core/io/make_meshes.py "$2" ;;
  fuzz_kicad) # the bad-input boards and the kicad-demos boards (if installed)
    cp tests/bad_input/*.kicad_pcb "$2"/
    if [ -d /usr/share/kicad/demos ]; then
      find /usr/share/kicad/demos -name '*.kicad_pcb' -size -200k -exec cp {} "$2"/ \;
    fi ;;
  esac
}

failed=0
for t in "${TARGETS[@]}"; do
  corpus=build-fuzz/corpus/$t artifacts=build-fuzz/artifacts/$t
  mkdir -p "$corpus" "$artifacts"
  seed "$t" "$corpus"
  echo "== $t: $(ls "$corpus" | wc -l) inputs in the corpus, $SECONDS_TO_RUN s"
  max_len=65536
  [ "$t" = fuzz_kicad ] && max_len=262144
  build-fuzz/tests/fuzz/$t "$corpus" -max_total_time="$SECONDS_TO_RUN" -max_len=$max_len -timeout=10 \
    -rss_limit_mb=4096 -artifact_prefix="$artifacts/" -print_final_stats=1 >"build-fuzz/$t.log" 2>&1 || true
  grep -E "^#[0-9]+[[:space:]]+(DONE|INITED)|stat::(number_of_executed_units|peak_rss_mb)|ERROR|SUMMARY" "build-fuzz/$t.log" || true
  if ls "$artifacts"/crash-* "$artifacts"/timeout-* "$artifacts"/leak-* "$artifacts"/oom-* >/dev/null 2>&1 ||
    ! grep -qE "^#[0-9]+[[:space:]]+DONE" "build-fuzz/$t.log"; then
    echo "fuzz: $t FAILED (log build-fuzz/$t.log, inputs in $artifacts/)"
    failed=1
  else
    echo "fuzz: $t: 0 crashes in $SECONDS_TO_RUN s"
  fi
done
exit $failed
