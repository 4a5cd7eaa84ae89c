#!/usr/bin/env bash
# The Python module's targets in one run (apps/bench/python_peer.py, docs/python.md): nacre.Renderer
# beside pyrender over 200 poses, the binding's overhead, and a job list on a local Dask cluster. The
# module is the build's (BUILD_DIR, default build); pyrender runs in scripts/bench-pyrender.sh's
# benchmark-only virtual environment, made here the first time (network access to PyPI).
#   scripts/bench-python.sh [python_peer.py options: --rounds N --poses N --size WxH --skip-dask]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
venv="$build/pyrender-venv"
if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import pyrender" 2>/dev/null; then
    /usr/bin/python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet pyrender==0.1.45
    "$venv/bin/pip" install --quiet PyOpenGL==3.1.7
fi
PYTHONPATH="$build/python" exec /usr/bin/python3 "$root/apps/bench/python_peer.py" \
    --pyrender-python "$venv/bin/python" "$@"
