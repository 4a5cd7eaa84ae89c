#!/usr/bin/env bash
# Installs every Debian 12 package Nacre needs to build, run and test. Idempotent: packages
# already present are left as they are, and apt is only asked when something is missing.
set -euo pipefail

packages=(
    build-essential cmake ninja-build pkg-config python3
    libglm-dev                               # math
    libegl-dev libegl1-mesa-dev libgl-dev    # EGL (Mesa surfaceless, EGL device platform)
    libosmesa6-dev                           # OSMesa fallback
    libgl1-mesa-dri                          # llvmpipe
    libglfw3-dev libimgui-dev                # windowed viewer (nacre-view)
    libtinygltf-dev nlohmann-json3-dev libstb-dev   # glTF
    libdraco-dev                             # KHR_draco_mesh_compression
    libmeshoptimizer-dev                     # EXT_meshopt_compression
    libopenimageio-dev openimageio-tools     # images (PNG, JPEG, EXR, HDR); idiff for inspection
    glslang-tools                            # shader validation at build time
    libgtest-dev libgmock-dev                # unit tests
    libbenchmark-dev                         # nacre-bench
    xvfb xauth                               # window tests under xvfb-run
    x11-utils                                # xprop: the HiDPI window test sets Xft.dpi
    python3-imath                            # only so that Imath's CMake package finds the library it names (else every configure warns)
    git clang-format                         # repo.format: the tree formatted as .clang-format says
    pybind11-dev python3-dev python3-numpy   # the Python module (import nacre, docs/python.md)
    python3-pytest                           # its tests
    python3-distributed                      # its batches on a Dask cluster (nacre.dask) and their test
    python3-setuptools python3-pip python3-venv   # pip install . (setup.py drives the CMake build)
)

# --fuzz: also clang-14 and its runtimes (libFuzzer, ASan, UBSan), for scripts/fuzz.sh only: the
# normal build, the tests and CI never need them.
if [ "${1:-}" = "--fuzz" ]; then
    packages+=(clang-14 libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    echo "install-deps: all ${#packages[@]} packages already installed"
    exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
