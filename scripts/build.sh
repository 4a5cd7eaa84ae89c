#!/usr/bin/env bash
# Configures and builds Nacre (Release with debug info, Ninja) into BUILD_DIR (default: build).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -G Ninja -DNACRE_WERROR=ON ${NACRE_CMAKE_ARGS:-}
cmake --build "$build" --parallel "$(nproc)"
