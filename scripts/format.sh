#!/usr/bin/env bash
# The tree's C++ layout (.clang-format, clang-format 14 as Debian 12 ships it).
#   bash scripts/format.sh           rewrite every tracked C++ file that does not follow it
#   bash scripts/format.sh --check   list those files and exit 1 if there is one (.ci/run)
set -euo pipefail
cd "$(dirname "$0")/.."
tool=${CLANG_FORMAT:-clang-format}
if ! command -v "$tool" > /dev/null; then
  echo "format: $tool not found (bash scripts/install-deps.sh installs clang-format)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if [[ "${1:-}" == "--check" ]]; then
  bad=()
  for f in "${files[@]}"; do
    if ! "$tool" --dry-run --Werror "$f" > /dev/null 2>&1; then bad+=("$f"); fi
  done
  if [[ ${#bad[@]} -gt 0 ]]; then
    echo "format: ${#bad[@]} of ${#files[@]} files do not follow .clang-format ($("$tool" --version)); run bash scripts/format.sh:" >&2
    printf '  %s\n' "${bad[@]}" >&2
    exit 1
  fi
  echo "format: all ${#files[@]} C++ files follow .clang-format"
else
  "$tool" -i "${files[@]}"
  echo "format: ${#files[@]} files formatted"
fi
