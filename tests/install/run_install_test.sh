#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then the installed program is tested there and again
# after the whole prefix was moved: it finds its assets relative to itself, not through a path
# compiled in. Needs MW_BINARY_DIR (the build tree); exit codes as check_installed.sh.
set -u
: "${MW_BINARY_DIR:?set MW_BINARY_DIR to the build tree}"
HERE="$(cd "$(dirname "$0")" && pwd)"
T=$(mktemp -d /tmp/mw_install.XXXXXX)
trap 'rm -rf "$T"' EXIT
cmake --install "$MW_BINARY_DIR" --prefix "$T/prefix" >"$T/install.log" 2>&1 ||
  { echo "FAIL cmake --install"; cat "$T/install.log"; exit 1; }
echo "cmake --install: $(grep -c 'Installing:' "$T/install.log") files"
mv "$T/prefix" "$T/moved"
bash "$HERE/check_installed.sh" "$T/moved"
