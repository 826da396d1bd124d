#!/usr/bin/env bash
# The independent checker (../shared/tools/verify_design.py) on the project the part editor's
# end-to-end test saved (a part made in the editor, placed by Automatic). Exit 77 (skipped)
# without ../shared or without a Python that has numpy.
set -euo pipefail
OUT="${MW_GUI_OUT:?}/part-editor-e2e"
VERIFY="${MW_SHARED_DIR:-}/tools/verify_design.py"
if [ -z "${MW_PYTHON:-}" ] || [ ! -f "$VERIFY" ]; then
  echo "SKIP: ../shared/tools/verify_design.py or a Python with numpy is missing"; exit 77
fi
for f in project.device.json project.design.json; do
  [ -s "$OUT/$f" ] || { echo "FAIL: $OUT/$f is missing (did ui_part_editor_end_to_end pass?)"; exit 1; }
done
"$MW_PYTHON" "$VERIFY" "$OUT/project.device.json" "$OUT/project.design.json"
echo "ok   verify_design.py accepts the part editor's design"
