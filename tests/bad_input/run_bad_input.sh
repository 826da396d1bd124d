#!/usr/bin/env bash
# The bad-input corpus: every case through every command that exists; each must exit 2 with one
# message naming the field or the problem, and write nothing.
set -u
: "${MOUNTWISE:?set MOUNTWISE to the mountwise binary}"
: "${MW_ASSETS_DIR:?set MW_ASSETS_DIR}"
C="$(cd "$(dirname "$0")" && pwd)"
A="$MW_ASSETS_DIR/devices"
T=$(mktemp -d /tmp/mw_bad.XXXXXX)
trap 'chmod -R u+rwx "$T"; rm -rf "$T"' EXIT
fails=0
pass=0
skips=0

# Commands that are built (a placeholder command says "not available").
cmds="check design"
for c in plan export; do
  if ! "$MOUNTWISE" "$c" 2>&1 | grep -qE "not available|needs CGAL"; then cmds="$cmds $c"; fi
done

run() { # run CMD DEVICE DESIGN
  local cmd=$1 dev=$2 des=$3
  case $cmd in
  check) "$MOUNTWISE" check "$dev" "$des" ;;
  design) "$MOUNTWISE" design "$dev" -o "$T/out.json" --time-limit 5 --quiet ;;
  plan) "$MOUNTWISE" plan "$dev" "$des" -o "$T/out.json" ;;
  export) "$MOUNTWISE" export "$dev" "$des" --out "$T/export" ;;
  esac
}

# judge LABEL EXIT OUTPUT PATTERN: exit 2, one line matching the pattern, and no file written.
judge() {
  local label=$1 rc=$2 out=$3 pattern=$4 lines
  lines=$(grep -c . <<<"$out")
  if [ "$rc" != 2 ]; then
    echo "FAIL $label: exit $rc, wanted 2"; echo "$out" | head -3; fails=$((fails + 1)); return
  fi
  if ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL $label: message lacks /$pattern/: $out"; fails=$((fails + 1)); return
  fi
  if [ "$lines" != 1 ]; then
    echo "FAIL $label: $lines lines, wanted one message"; echo "$out" | head -3; fails=$((fails + 1)); return
  fi
  if [ -e "$T/out.json" ]; then
    echo "FAIL $label: bad input still wrote a file"; fails=$((fails + 1)); return
  fi
  pass=$((pass + 1))
}

# case FILE PATTERN: a bad device (with the example's design) or a bad design (with its device).
expect_bad() {
  local dev=$1 des=$2 pattern=$3 name=$4
  for cmd in $cmds; do
    [ "$cmd" = design ] && [ "$dev" = "$A/example-n8.device.json" ] && continue # design reads no design
    rm -rf "$T/out.json" "$T/export"
    local out rc
    out=$(timeout 60 bash -c "$(declare -f run); MOUNTWISE='$MOUNTWISE' T='$T' run $cmd '$dev' '$des'" 2>&1)
    rc=$?
    judge "$name ($cmd)" "$rc" "$out" "$pattern"
  done
}

# Mesh files (tests/core/io/meshes, written by make_meshes.py) go through `mountwise import`: exit 2,
# one message matching the pattern, no device written.
imports=0
expect_bad_import() {
  local mesh=$1 pattern=$2 name=$3
  rm -rf "$T/out.json"
  local out rc
  out=$(timeout 60 "$MOUNTWISE" import "$mesh" -o "$T/out.json" 2>&1)
  rc=$?
  imports=$((imports + 1))
  judge "$name (import)" "$rc" "$out" "$pattern"
}

# KiCad boards go through `mountwise import-board`: exit 2, one message with line and column, no
# part written.
boards=0
expect_bad_board() {
  local board=$1 pattern=$2 name=$3
  rm -rf "$T/out.json"
  local out rc
  out=$(timeout 60 "$MOUNTWISE" import-board "$board" -o "$T/out.json" 2>&1)
  rc=$?
  boards=$((boards + 1))
  judge "$name (import-board)" "$rc" "$out" "$pattern"
}

DES="$A/example-n8.design.json"
DEV="$A/example-n8.device.json"
while IFS='|' read -r file pattern; do
  [ -z "$file" ] || [ "${file#\#}" != "$file" ] && continue
  case $file in
  *.device.json) expect_bad "$C/$file" "$DES" "$pattern" "$file" ;;
  *.design.json) expect_bad "$DEV" "$C/$file" "$pattern" "$file" ;;
  *.stl | *.obj | *.off | *.ply | *.gltf | *.glb) expect_bad_import "$C/$file" "$pattern" "$file" ;;
  *.kicad_pcb) expect_bad_board "$C/$file" "$pattern" "$file" ;;
  esac
done <"$C/cases.txt"

# Generated at run time: too big to keep in the repository, or not files at all.
head -c $((100 * 1024 * 1024)) /dev/zero | tr '\0' ' ' >"$T/huge.json"
expect_bad "$T/huge.json" "$DES" "files over 32 MB are refused" "100 MB device"
expect_bad "$DEV" "$T/huge.json" "files over 32 MB are refused" "100 MB design"
expect_bad "$T/missing.json" "$DES" "cannot open" "missing device"
expect_bad "$T" "$DES" "is a directory" "directory as device"
expect_bad "$DEV" "$T" "is a directory" "directory as design"
cp "$DEV" "$T/locked.json" && chmod 000 "$T/locked.json"
if [ "$(id -u)" != 0 ]; then
  expect_bad "$T/locked.json" "$DES" "cannot open|permission" "unreadable device"
elif command -v setpriv >/dev/null 2>&1; then
  # Root reads everything: the unreadable file is opened as nobody instead.
  chmod 711 "$T"
  out=$(setpriv --reuid=65534 --regid=65534 --clear-groups "$MOUNTWISE" check "$T/locked.json" "$DES" 2>&1)
  judge "unreadable device (check, as nobody)" "$?" "$out" "cannot open.*[Pp]ermission"
  chmod 700 "$T"
else
  echo "SKIP unreadable file: running as root without setpriv (util-linux), which reads everything"
  skips=$((skips + 1))
fi
printf '\xff\xfe{"format": 1}' >"$T/binary.json"
expect_bad "$T/binary.json" "$DES" "malformed JSON" "binary junk"
printf '%0.s[' $(seq 1 5000) >"$T/deep.json"
expect_bad "$T/deep.json" "$DES" "nesting deeper" "deep nesting"

expect_bad_import "$T/missing.stl" "cannot open" "missing mesh"
expect_bad_import "$T" "is a directory" "directory as mesh"
printf 'solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n' >"$T/open.stl"
expect_bad_import "$T/open.stl" "ends inside facet 0 \(begun on line 2\): truncated" "ASCII STL cut inside a facet"

# Boards that are generated: nesting far past the reader's depth cap, a file over its size cap,
# a missing file, a directory, binary junk.
printf '%0.s(' $(seq 1 100000) >"$T/deep.kicad_pcb"
expect_bad_board "$T/deep.kicad_pcb" "line 1, column 101: lists nested deeper than 100 levels" "deep nesting (board)"
head -c $((65 * 1024 * 1024)) /dev/zero | tr '\0' ' ' >"$T/huge.kicad_pcb"
expect_bad_board "$T/huge.kicad_pcb" "files over 64 MB are refused" "65 MB board"
rm -f "$T/huge.kicad_pcb"
expect_bad_board "$T/missing.kicad_pcb" "cannot open" "missing board"
expect_bad_board "$T" "is a directory" "directory as board"
printf '\x7fELF\x02\x01' >"$T/binary.kicad_pcb"
expect_bad_board "$T/binary.kicad_pcb" "line 1, column 1: expected '\(' to open the file's list, got byte 0x7f" "binary junk (board)"

echo "bad-input corpus: $pass passed, $fails failed, $skips skipped (commands: $cmds; $imports mesh cases through import; $boards boards through import-board)"
[ "$fails" = 0 ] || exit 1
[ "$skips" = 0 ] || exit 77 # ctest: skipped
