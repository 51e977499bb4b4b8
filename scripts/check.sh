#!/usr/bin/env bash
# Style and lint of what changed (not part of the tests):
#
#   scripts/check.sh [BASE]        # default BASE: main (or HEAD~1 on main itself)
#
# 1. clang-format (.clang-format) on the changed lines of every changed C++ file: prints the
#    reformatting it wants and fails when there is any (`git clang-format` semantics, so old
#    code around a change is left alone).
# 2. clang-tidy (.clang-tidy: bugprone-*, performance-*) on every changed .cpp, with the build's
#    compile_commands.json (build/ by default, HOMESIGHT_BUILD_DIR to choose another).
# Exit 0 clean, 1 findings, 2 a tool is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
base=${1:-main}
if [ "$(git rev-parse HEAD)" = "$(git rev-parse "$base" 2>/dev/null || true)" ]; then base=HEAD~1; fi
build_dir=${HOMESIGHT_BUILD_DIR:-build}
for tool in clang-format clang-tidy git-clang-format; do
  command -v "$tool" > /dev/null || { echo "check.sh: $tool is missing (Debian: clang-format, clang-tidy)" >&2; exit 2; }
done
mapfile -t files < <(git diff --name-only --diff-filter=ACMR "$base" -- '*.cpp' '*.h')
if [ ${#files[@]} -eq 0 ]; then echo "check.sh: no C++ file changed against $base"; exit 0; fi
status=0

echo "== clang-format: ${#files[@]} file(s) changed against $base"
if ! diff=$(git clang-format --diff --extensions cpp,h "$base" -- "${files[@]}" 2>&1); then status=1; fi
case "$diff" in
  ""|"no modified files to format"|"clang-format did not modify any files") ;;
  *) echo "$diff"; status=1 ;;
esac

sources=()
for f in "${files[@]}"; do [[ "$f" == *.cpp ]] && sources+=("$f"); done
if [ ${#sources[@]} -gt 0 ]; then
  if [ ! -f "$build_dir/compile_commands.json" ]; then
    echo "check.sh: no $build_dir/compile_commands.json (build first: scripts/setup.sh)" >&2
    exit 2
  fi
  echo "== clang-tidy: ${#sources[@]} source file(s)"
  log=$(mktemp)
  if ! nice clang-tidy -p "$build_dir" --quiet "${sources[@]}" > "$log" 2>/dev/null; then status=1; fi
  if grep -q "warning:\|error:" "$log"; then
    grep -A3 "warning:\|error:" "$log"
    status=1
  fi
  rm -f "$log"
fi
[ $status -eq 0 ] && echo "check.sh: clean" || echo "check.sh: findings above" >&2
exit $status
