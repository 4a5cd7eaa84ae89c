#!/usr/bin/env bash
# nacre-shot's DamagedHelmet frame beside pyrender's, in one run (apps/bench/pyrender_peer.py,
# docs/performance.md). pyrender is a benchmark-only peer: it is installed here, into a virtual
# environment under the build folder (BUILD_DIR, default build), never into the system; Nacre itself
# depends on Debian's packages only. Needs network access to PyPI the first time.
#   scripts/bench-pyrender.sh [pyrender_peer.py options: --rounds N --frames N --size WxH --csv FILE]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
venv="$build/pyrender-venv"
# pyrender 0.1.45 pins PyOpenGL 3.1.0, whose OSMesa module lacks OSMesaCreateContextAttribs, which
# pyrender's OSMesa platform calls: 3.1.7 has it (pip notes the pin it overrides).
if [ ! -x "$venv/bin/python" ] || ! "$venv/bin/python" -c "import pyrender" 2>/dev/null; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet pyrender==0.1.45
    "$venv/bin/pip" install --quiet PyOpenGL==3.1.7
fi
exec "$venv/bin/python" "$root/apps/bench/pyrender_peer.py" --shot "$build/bin/nacre-shot" "$@"
