#!/usr/bin/env bash
# Regenerates golden images after an intended rendering change.
#
#   scripts/update-goldens.sh [BUILD_DIR] [TEST_REGEX]
#
# BUILD_DIR defaults to ./build. TEST_REGEX (a ctest regular expression matched against the name after
# "golden.", e.g. 'Duck$' or 'analytic-') limits which goldens are rewritten; default: all of them.
# It runs the golden tests themselves with NACRE_UPDATE_GOLDENS=1, so the render commands are exactly
# the tests' (tests/golden/CMakeLists.txt): each renders and copies its output over
# tests/golden/images/<name>.png instead of comparing. Tests whose sample model is missing are skipped
# and their goldens left alone. Look at every changed image (git status / git diff) before committing.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
filter=${2:-}
jobs=${JOBS:-2}

if [[ ! -f "$build/CTestTestfile.cmake" ]]; then
    echo "update-goldens: $build is not a configured build folder (cmake -S $root -B $build)" >&2
    exit 2
fi

cmake --build "$build" --target nacre-shot nacre-imgcompare nacre-imgcrop

if [[ -n "$filter" ]]; then
    regex="^golden\\..*(${filter})"
else
    regex="^golden\\."
fi
NACRE_UPDATE_GOLDENS=1 ctest --test-dir "$build" -L image -R "$regex" -j "$jobs" --output-on-failure

echo
echo "Goldens changed (review each image before committing):"
git -C "$root" status --short -- tests/golden/images
