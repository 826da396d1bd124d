#!/usr/bin/env bash
# The KiCad import on Debian's kicad-demos boards (the Catch2 cases tagged [kicad-demos]).
# Skipped (exit 77) only when the package is not installed; setup.sh installs it, so CI runs it.
set -u
: "${MW_CORE_TESTS:?set MW_CORE_TESTS to the mw_core_tests binary}"
DEMOS=${MW_KICAD_DEMOS:-/usr/share/kicad/demos}
if [ ! -d "$DEMOS" ]; then
  echo "SKIP: $DEMOS not found (apt-get install kicad-demos)"
  exit 77
fi
exec "$MW_CORE_TESTS" "[kicad-demos]"
