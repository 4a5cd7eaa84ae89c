#!/usr/bin/env bash
# One command, on a fresh Debian 12 machine: install what Nacre needs, build it, and render the
# default scene (assets/default/default.gltf) to a PNG.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
BUILD_DIR="$build" "$root/scripts/build.sh"
out="${1:-$root/out/default.png}"
mkdir -p "$(dirname "$out")"
"$build/bin/nacre-shot" "$root/assets/default/default.gltf" -o "$out"
echo "Rendered the default scene to $out"
