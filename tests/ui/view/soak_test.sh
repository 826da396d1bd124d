#!/usr/bin/env bash
# Soak of the real window (Xvfb + Mesa software GL): random xdotool input from a fixed seed for a
# fixed time, then the checks of soak.py (no crash, exit 0, no sanitizer report, the last save
# reopens to the same design).
#   MW_SOAK_SECONDS (default 60; ctest's ui_soak is 15, the long run 600), MW_SOAK_SEED (1).
# Run against an ASan build's binary, an ASan or UBSan report fails it (scripts/sanitize.sh leaves
# ui_soak out of CI's ASan run: see there). Exit 77 (ctest: skipped) without xvfb-run or xdotool.
set -euo pipefail
: "${MOUNTWISE:?path to the mountwise binary}"
for tool in xvfb-run xdotool python3; do
  if ! command -v "$tool" >/dev/null 2>&1; then echo "SKIP: $tool is not installed"; exit 77; fi
done
OUT="${MW_GUI_OUT:-$(mktemp -d)}/soak"
if [ -z "${MW_SOAK_INNER:-}" ]; then
  rm -rf "$OUT"; mkdir -p "$OUT"
  export MW_SOAK_INNER=1 LIBGL_ALWAYS_SOFTWARE=1 MW_GUI_OUT="${MW_GUI_OUT:-$(dirname "$OUT")}"
  # -r: no key autorepeat. On a loaded machine xdotool can be descheduled between a key's press and
  # release for longer than the server's repeat delay (660 ms), and the server then types the key
  # again ("desiggn.jjjson"); the soak never means to hold a key.
  exec xvfb-run -a -s "-screen 0 1920x1080x24 -r" bash "$0"
fi
# A fresh state directory: no autosave of an earlier run offers itself.
export XDG_STATE_HOME="$OUT/state"
exec python3 "$(dirname "$0")/soak.py" "$MOUNTWISE" "$OUT" "${MW_SOAK_SECONDS:-60}" "${MW_SOAK_SEED:-1}"
