#!/usr/bin/env bash
# Configures and builds Nacre (Release with debug info, Ninja) into BUILD_DIR (default: build).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
# The test scripts run with Debian's own Python (cmake/NacrePython.cmake), even in a build folder
# configured before with another; NACRE_CMAKE_ARGS=-DPython3_EXECUTABLE=... chooses one on purpose.
python=()
if [ -x /usr/bin/python3 ]; then python=(-DPython3_EXECUTABLE=/usr/bin/python3); fi
cmake -S "$root" -B "$build" -G Ninja -DNACRE_WERROR=ON "${python[@]}" ${NACRE_CMAKE_ARGS:-}
cmake --build "$build" --parallel "$(nproc)"
