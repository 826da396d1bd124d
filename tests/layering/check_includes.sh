#!/usr/bin/env bash
# The include rules of docs/architecture.md, checked on every C/C++ file of ours:
#   1. ImGui, GLFW and GL headers (and render/'s GL-side headers) only in ui/view/ and render/
#      (not render/math/, which the UI logic links without GL);
#   2. the UI logic (ui/state, ui/jobs, ui/scene) never includes ui/view/;
#   3. core/ includes nothing from ui/, render/ or app/;
#   4. CGAL only in the adapter: core/export/cgal_booleans.cpp and core/export/cgal_decomposition.cpp.
# Prints every offending line and fails if there is one.
set -u
cd "$(dirname "$0")/../.."
files=$(find app core ui render tests bench tools -type f \( -name '*.cpp' -o -name '*.h' -o -name '*.hpp' -o -name '*.cc' \) | sort)
bad=0
report() { # rule, file, matching lines
  while IFS= read -r line; do
    [ -n "$line" ] || continue
    echo "$2:$line  ($1)"
    bad=$((bad + 1))
  done <<<"$3"
}
gl_headers='^\s*#\s*include\s*[<"](imgui[a-z_]*\.h|GLFW/|GL/|glad/|epoxy/|render/(gl|mesh|shader_program|framebuffer|line_batch|grid|backdrop|mesh_renderer|png_writer)\.h)'
for f in $files; do
  case "$f" in
  ui/view/* | render/math/*) ;;
  render/*) continue ;;
  esac
  case "$f" in
  ui/view/* | tests/render/*) ;; # render's own tests may include what they test
  *) report "GL/GLFW/ImGui outside ui/view and render" "$f" "$(grep -nE "$gl_headers" "$f")" ;;
  esac
  case "$f" in
  ui/state/* | ui/jobs/* | ui/scene/*)
    report "the UI logic includes the view" "$f" "$(grep -nE '^\s*#\s*include\s*"ui/view/' "$f")" ;;
  core/*)
    report "core/ includes ui, render or app" "$f" "$(grep -nE '^\s*#\s*include\s*"(ui|render|app)/' "$f")" ;;
  esac
  case "$f" in
  core/export/cgal_booleans.cpp | core/export/cgal_decomposition.cpp) ;;
  *) report "CGAL outside the adapter (core/export/cgal_booleans.cpp, cgal_decomposition.cpp)" "$f" "$(grep -nE '^\s*#\s*include\s*[<"]CGAL/' "$f")" ;;
  esac
done
n=$(echo "$files" | wc -w)
echo "$n files checked, $bad include(s) against the layering rules"
[ "$bad" = 0 ]
