#!/usr/bin/env bash
# Smoke test of an installed Mountwise: check_installed.sh PREFIX
# Runs PREFIX/bin/mountwise from an empty folder with a clean environment (no MOUNTWISE_ASSETS, no
# path into a checkout): --version, design and check of the shipped example, the installed desktop
# entry, icon and MIME types, and one `gui --screenshot` under xvfb-run. Used by the ctest
# "install" (cmake --install into a temporary prefix) and by scripts/test_deb.sh (the .deb, /usr).
# Exit 0 all passed, 1 a failure, 77 all passed but the screenshot was skipped (no xvfb-run).
set -u
P="${1:?usage: check_installed.sh PREFIX}"
HERE="$(cd "$(dirname "$0")" && pwd)"
BIN="$P/bin/mountwise"
SHARE="$P/share/mountwise"
T=$(mktemp -d /tmp/mw_installed.XXXXXX)
trap 'rm -rf "$T"' EXIT
fails=0
pass=0
ok() { pass=$((pass + 1)); echo "ok   $1"; }
fail() { fails=$((fails + 1)); echo "FAIL $1"; }
# The installed binary, run from $T with nothing of the caller's environment but PATH's system dirs
# (and the sanitizers' options, for scripts/sanitize.sh).
CLEAN=(PATH=/usr/bin:/bin HOME="$T" XDG_STATE_HOME="$T/state")
[ -n "${ASAN_OPTIONS:-}" ] && CLEAN+=(ASAN_OPTIONS="$ASAN_OPTIONS")
[ -n "${UBSAN_OPTIONS:-}" ] && CLEAN+=(UBSAN_OPTIONS="$UBSAN_OPTIONS")
run() { (cd "$T" && env -i "${CLEAN[@]}" "$@"); }

for f in "$BIN" "$SHARE/devices/example-n8.device.json" "$SHARE/components/arduino_uno.json" \
  "$SHARE/enclosures/box_140x100x60.json" "$P/share/doc/mountwise/README.md" \
  "$P/share/doc/mountwise/user-guide.md" "$P/share/applications/mountwise.desktop" \
  "$P/share/mime/packages/mountwise.xml" "$P/share/icons/hicolor/scalable/apps/mountwise.svg" \
  "$P/share/icons/hicolor/256x256/apps/mountwise.png" "$P/share/icons/hicolor/48x48/apps/mountwise.png"; do
  [ -s "$f" ] && ok "installed ${f#"$P"/}" || fail "missing ${f#"$P"/}"
done
if command -v desktop-file-validate >/dev/null 2>&1; then
  out=$(desktop-file-validate "$P/share/applications/mountwise.desktop" 2>&1) && [ -z "$out" ] &&
    ok "desktop-file-validate" || fail "desktop-file-validate: $out"
else
  echo "note: desktop-file-validate not installed (desktop-file-utils); entry not validated"
fi
grep -q '<glob pattern="\*.device.json"/>' "$P/share/mime/packages/mountwise.xml" &&
  ok "MIME type for *.device.json" || fail "no *.device.json glob in mountwise.xml"

out=$(run "$BIN" --version 2>&1) && [[ "$out" =~ ^mountwise\ [0-9]+\.[0-9]+\.[0-9]+$ ]] &&
  ok "--version: $out" || fail "--version: '$out'"
out=$(run "$BIN" design --help 2>&1) && grep -q "^usage: mountwise design" <<<"$out" &&
  ok "design --help" || fail "design --help: $out"

EX="$SHARE/devices/example-n8.device.json"
if out=$(run "$BIN" design "$EX" -o "$T/example.design.json" --seed 1 --quiet 2>&1); then
  ok "design the shipped example"
else
  fail "design the shipped example: $out"
fi
out=$(run "$BIN" check "$EX" "$T/example.design.json" 2>&1) && grep -q "^VALID" <<<"$out" &&
  ok "check: $(grep '^VALID' <<<"$out")" || fail "check: $out"
# The independent checker agrees, where ../shared is (MW_SHARED_DIR; Python with numpy).
V="${MW_SHARED_DIR:-}/tools/verify_design.py"
if [ -f "$V" ] && python3 -c "import numpy" 2>/dev/null; then
  out=$(python3 "$V" "$EX" "$T/example.design.json" 2>&1) && ok "verify_design.py accepts it" ||
    fail "verify_design.py: $out"
else
  echo "note: no shared checker (MW_SHARED_DIR) here; the design was checked by mountwise only"
fi

shot=skipped
if command -v xvfb-run >/dev/null 2>&1; then
  out=$(cd "$T" && env -i "${CLEAN[@]}" MOUNTWISE_ASSETS="$T/nowhere" LIBGL_ALWAYS_SOFTWARE=1 \
    xvfb-run -a -s "-screen 0 1280x800x24" "$BIN" gui --size 640x480 --frames 2 --screenshot "$T/none.png" 2>&1)
  # A wrong MOUNTWISE_ASSETS is reported, not silently replaced by the installed assets.
  grep -q "MOUNTWISE_ASSETS='$T/nowhere' is not an assets folder" <<<"$out" &&
    ok "gui names a wrong MOUNTWISE_ASSETS" || fail "gui with a wrong MOUNTWISE_ASSETS: $out"
  # The bundled example from the installed assets; the GUI says nothing on stderr when all is found.
  if err=$(cd "$T" && env -i "${CLEAN[@]}" LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1280x800x24" "$BIN" gui --size 1200x760 --frames 4 --screenshot "$T/shot.png" \
    2>&1 >"$T/gui.out") && [ -z "$err" ] && [ -s "$T/shot.png" ]; then
    read -r w h sd _ <<<"$(python3 "$HERE/../ui/view/png_stats.py" "$T/shot.png" 0.2 0.02 0.8 0.95)"
    if [ "$w" = 1200 ] && python3 -c "import sys; sys.exit(0 if $sd >= 15 else 1)"; then
      ok "gui --screenshot of the bundled example (${w}x${h}, grey stddev $sd, $(stat -c %s "$T/shot.png") bytes)"
      shot=done
    else
      fail "gui --screenshot: ${w}x${h}, grey stddev $sd (a blank window?)"
    fi
  else
    fail "gui --screenshot: $err $(cat "$T/gui.out")"
  fi
else
  echo "SKIP gui --screenshot: xvfb-run is not installed (apt-get install xvfb)"
fi

echo "installed mountwise in $P: $pass passed, $fails failed"
[ "$fails" = 0 ] || exit 1
[ "$shot" = done ] || exit 77
