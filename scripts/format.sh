#!/usr/bin/env bash
# Formats the C/C++ sources with clang-format (style: .clang-format at the root, common/ and
# target/ have their own column limit). Generated files are left alone: the exported blobs in
# models/, tests/hil/fixture_blob.c and examples/firmware-c/imucal_example_blob.{c,h} (their
# freshness tests compare them byte for byte).
# Usage: scripts/format.sh          format in place
#        scripts/format.sh --check  change nothing; list the files that differ, exit 1 if any
set -euo pipefail
cd "$(dirname "$0")/.."
clang_format=${CLANG_FORMAT:-clang-format}
mapfile -t files < <(git -c safe.directory="$PWD" ls-files '*.cpp' '*.hpp' '*.h' '*.c' | grep -v -e '^models/' -e '^tests/hil/fixture_blob\.c$' -e '^examples/firmware-c/imucal_example_blob\.[ch]$')
if [[ ${1:-} == --check ]]; then
  bad=()
  for f in "${files[@]}"; do
    "$clang_format" --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
  done
  if ((${#bad[@]})); then
    printf 'format: not formatted (run scripts/format.sh): %s\n' "${bad[@]}" >&2
    exit 1
  fi
  echo "format: ${#files[@]} files formatted"
else
  "$clang_format" -i "${files[@]}"
fi
