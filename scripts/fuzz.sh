#!/usr/bin/env bash
# Fuzzes the device and design loaders with libFuzzer (clang from Debian).
#   scripts/fuzz.sh [SECONDS]   default 60; the issue's long run is 600
# The seed corpus is the benchmark devices (../shared/devices when present) and assets/devices.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_TO_RUN=${1:-60}
CXX=${CXX:-$(command -v clang++-14 || command -v clang++)}
CC=${CC:-$(command -v clang-14 || command -v clang)}
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER="$CC" \
  -DCMAKE_CXX_COMPILER="$CXX" -DMW_BUILD_FUZZ=ON -DMW_BUILD_GUI=OFF -DMW_BUILD_EXPORT=OFF \
  -DMW_BUILD_TESTS=OFF -DMW_BUILD_BENCH=OFF >/dev/null
cmake --build build-fuzz --target fuzz_loaders
CORPUS=build-fuzz/corpus
mkdir -p "$CORPUS"
cp assets/devices/*.json "$CORPUS"/
[ -d ../shared/devices ] && cp ../shared/devices/*.json "$CORPUS"/
cp tests/bad_input/*.json "$CORPUS"/
mkdir -p build-fuzz/artifacts
build-fuzz/tests/fuzz/fuzz_loaders "$CORPUS" -max_total_time="$SECONDS_TO_RUN" -max_len=65536 \
  -timeout=10 -rss_limit_mb=4096 -artifact_prefix=build-fuzz/artifacts/ -print_final_stats=1 2>&1 |
  tee build-fuzz/fuzz.log | grep -E "^#[0-9]+ +(DONE|INITED)|stat::|ERROR|crash" || true
# The KiCad board import, seeded with the bad-input boards and the kicad-demos boards (if installed).
cmake --build build-fuzz --target fuzz_kicad
KICAD_CORPUS=build-fuzz/corpus-kicad
mkdir -p "$KICAD_CORPUS"
cp tests/bad_input/*.kicad_pcb "$KICAD_CORPUS"/
[ -d /usr/share/kicad/demos ] && find /usr/share/kicad/demos -name '*.kicad_pcb' -size -200k -exec cp {} "$KICAD_CORPUS"/ \;
build-fuzz/tests/fuzz/fuzz_kicad "$KICAD_CORPUS" -max_total_time="$SECONDS_TO_RUN" -max_len=262144 \
  -timeout=10 -rss_limit_mb=4096 -artifact_prefix=build-fuzz/artifacts/ -print_final_stats=1 2>&1 |
  tee build-fuzz/fuzz-kicad.log | grep -E "^#[0-9]+ +(DONE|INITED)|stat::|ERROR|crash" || true
if ls build-fuzz/artifacts/crash-* build-fuzz/artifacts/timeout-* build-fuzz/artifacts/leak-* >/dev/null 2>&1; then
  echo "fuzz: FAILED, artifacts in build-fuzz/artifacts/"
  exit 1
fi
echo "fuzz: 0 crashes in ${SECONDS_TO_RUN} s"
