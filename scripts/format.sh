#!/usr/bin/env bash
# Applies .clang-format to every C++ file of the project (the vendored glad loader excepted), or, with
# --check, lists the files it would change and exits 1 if there is any (the repo.format test).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
formatter="${CLANG_FORMAT:-clang-format}"
if ! command -v "$formatter" >/dev/null 2>&1; then
    echo "format: $formatter not found (Debian package clang-format; scripts/install-deps.sh installs it)" >&2
    exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h' | grep -v '^engine/gl/glad/')
if [ "${1:-}" = "--check" ]; then
    unformatted=()
    for file in "${files[@]}"; do
        if ! "$formatter" --dry-run -Werror "$file" >/dev/null 2>&1; then unformatted+=("$file"); fi
    done
    if [ ${#unformatted[@]} -gt 0 ]; then
        printf 'format: not as .clang-format says (run scripts/format.sh): %s\n' "${unformatted[@]}"
        exit 1
    fi
    echo "format: all ${#files[@]} files as .clang-format says"
    exit 0
fi
"$formatter" -i "${files[@]}"
echo "format: applied .clang-format to ${#files[@]} files"
