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

# One target's run: its log in build-fuzz/TARGET.log, its verdict in build-fuzz/TARGET.verdict.
fuzz_one() { # TARGET
  local t=$1 corpus=build-fuzz/corpus/$1 artifacts=build-fuzz/artifacts/$1 max_len=65536
  mkdir -p "$corpus" "$artifacts"
  seed "$t" "$corpus"
  [ "$t" = fuzz_kicad ] && max_len=262144
  {
    echo "== $t: $(ls "$corpus" | wc -l) inputs in the corpus, $SECONDS_TO_RUN s"
    build-fuzz/tests/fuzz/$t "$corpus" -max_total_time="$SECONDS_TO_RUN" -max_len=$max_len -timeout=10 \
      -rss_limit_mb=4096 -artifact_prefix="$artifacts/" -print_final_stats=1 >"build-fuzz/$t.log" 2>&1 || true
    grep -E "^#[0-9]+[[:space:]]+(DONE|INITED)|stat::(number_of_executed_units|peak_rss_mb)|ERROR|SUMMARY" "build-fuzz/$t.log" || true
    if ls "$artifacts"/crash-* "$artifacts"/timeout-* "$artifacts"/leak-* "$artifacts"/oom-* >/dev/null 2>&1 ||
      ! grep -qE "^#[0-9]+[[:space:]]+DONE" "build-fuzz/$t.log"; then
      echo "fuzz: $t FAILED (log build-fuzz/$t.log, inputs in $artifacts/)"
    else
      echo "fuzz: $t: 0 crashes in $SECONDS_TO_RUN s"
    fi
  } >"build-fuzz/$t.verdict"
}

# MW_FUZZ_JOBS targets at a time (default 2, CI's two cores): each libFuzzer process is one thread,
# so two of them on two cores get the same CPU seconds each as one alone; the three targets' 60 s
# take 2 minutes instead of 3. Every target still runs its full SECONDS_TO_RUN.
jobs_max=${MW_FUZZ_JOBS:-2}
running=0
for t in "${TARGETS[@]}"; do
  if [ "$running" -ge "$jobs_max" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  rm -f "build-fuzz/$t.verdict"
  fuzz_one "$t" &
  running=$((running + 1))
done
wait || true
failed=0
for t in "${TARGETS[@]}"; do
  cat "build-fuzz/$t.verdict" 2>/dev/null || echo "fuzz: $t FAILED (no verdict: its run stopped early)"
  grep -q "^fuzz: $t: 0 crashes" "build-fuzz/$t.verdict" || failed=1
done
exit $failed
