#!/usr/bin/env bash
# One command, on a fresh Debian 12 machine: install what Nacre needs, build it, and run every test
# with ctest. Tests that need the Khronos sample models (NACRE_SHARED_ASSETS, default ../shared/assets)
# are reported as skipped, with the reason, when that folder is absent.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
BUILD_DIR="$build" "$root/scripts/build.sh"
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" "$@"
