#!/usr/bin/env bash
# Every C++ source of ours is formatted by .clang-format (docs/style.md). Exit 77 (ctest: skipped)
# when clang-format-14 is missing; setup.sh installs it, and CI fails on any skipped test.
set -u
cd "$(dirname "$0")/../.."
fmt=$(command -v clang-format-14 || command -v clang-format || true)
if [ -z "$fmt" ]; then
  echo "SKIP: clang-format-14 is not installed (apt-get install clang-format-14)"
  exit 77
fi
files=$(git ls-files 'core/*.cpp' 'core/*.h' 'app/*.cpp' 'app/*.h' 'ui/*.cpp' 'ui/*.h' 'render/*.cpp' 'render/*.h' \
  'tests/*.cpp' 'tests/*.h' 'bench/*.cpp' 'bench/*.h' 2>/dev/null)
[ -n "$files" ] || files=$(find core app ui render tests bench -name '*.cpp' -o -name '*.h')
bad=0
for f in $files; do
  [ -f "$f" ] || continue
  if ! "$fmt" --dry-run --Werror "$f" >/dev/null 2>&1; then
    echo "not formatted: $f (run: $fmt -i $f)"
    bad=$((bad + 1))
  fi
done
n=$(echo "$files" | wc -w)
echo "$n files checked, $bad not formatted"
[ "$bad" = 0 ]
