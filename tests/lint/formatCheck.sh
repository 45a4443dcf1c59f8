#!/usr/bin/env bash
# Fails, naming the files, when a C++ file of lib/, applications/ or tests/ does not follow
# .clang-format. Mend with: clang-format -i <file>
set -uo pipefail
top=${1:-$(dirname "$0")/../..}
cd "$top" || exit 2
command -v clang-format >/dev/null || { echo "clang-format is not installed: run etc/install-dependencies"; exit 1; }
off=$(find lib applications tests -name '*.[ch]pp' -print0 | xargs -0 -n 20 -P 2 sh -c '
    for f; do clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || echo "$f"; done' sh | sort)
if [ -n "$off" ]; then
    echo "these files do not follow .clang-format (clang-format -i <file> mends them):"
    echo "$off"
    exit 1
fi
echo "every C++ file follows .clang-format"
