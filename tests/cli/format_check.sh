#!/usr/bin/env bash
# Every C++ source follows the committed .clang-format.
set -euo pipefail
command -v clang-format >/dev/null || { echo "SKIP: clang-format not installed"; exit 77; }
cd "$SRC"
files=$(git ls-files '*.cpp' '*.h' 2>/dev/null || find engine game tools tests -name '*.cpp' -o -name '*.h')
clang-format --dry-run --Werror $files
echo "$(wc -w <<<"$files") files formatted"
