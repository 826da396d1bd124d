#!/usr/bin/env bash
# Regenerates the stored designs that tests export and check (tests/core/export/designs/NAME.design.json
# for assets/devices/NAME.json; not next to the device, where the app would open it as its project),
# after a change to a device file, the model or the rules made them stop fitting. Each is made by
# the optimizer with a fixed seed and one thread (reproducible), then must pass `mountwise check`
# and, where ../shared is present, the shared checker.
#   tools/regen_designs.sh [BUILD_DIR]   default: build
set -euo pipefail
cd "$(dirname "$0")/.."
MW="${1:-build}/app/mountwise"
[ -x "$MW" ] || { echo "no $MW: build first (cmake --build ${1:-build})"; exit 2; }
for name in crusher chirpy; do
  dev="assets/devices/$name.json" out="tests/core/export/designs/$name.design.json"
  "$MW" design "$dev" -o "$out" --seed 1 --threads 1 --reproducible --quiet
  "$MW" check "$dev" "$out"
  if [ -f ../shared/tools/verify_design.py ]; then python3 ../shared/tools/verify_design.py "$dev" "$out"; fi
done
