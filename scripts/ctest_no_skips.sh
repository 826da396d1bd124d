#!/usr/bin/env bash
# ctest, then a failure if any test was skipped (ctest's SKIP_RETURN_CODE, a missing prerequisite)
# or not run: CI has every prerequisite (setup.sh, ../shared), so a skip there is a fault.
#   scripts/ctest_no_skips.sh BUILD_DIR [more ctest arguments]
# Two tests at a time (MW_CTEST_JOBS, default 2: CI's two cores; most tests use one): the window
# tests hold RESOURCE_LOCK xvfb (tests/ui/CMakeLists.txt), so they run one after another in one slot
# while the other slot runs the headless tests. Serial: MW_CTEST_JOBS=1.
set -uo pipefail
build=$1
shift
junit="$(cd "$build" && pwd)/ctest-junit-$$.xml"
ctest --test-dir "$build" --output-on-failure --output-junit "$junit" -j "${MW_CTEST_JOBS:-2}" "$@"
rc=$?
python3 - "$junit" <<'PY' || rc=1
import sys, xml.etree.ElementTree as ET
cases = ET.parse(sys.argv[1]).getroot().iter("testcase")
bad = [(c.get("name"), c.get("status")) for c in cases
       if c.get("status") not in ("run", "fail") or c.find("skipped") is not None]
for name, status in bad:
    print(f"SKIPPED in CI: {name} ({status}); every test must run here, see its output above")
sys.exit(1 if bad else 0)
PY
rm -f "$junit"
exit $rc
