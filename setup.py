"""pip's entry to the CMake build: `pip install --no-build-isolation .` (docs/python.md).

The extension is built by CMake (the target nacre_python, with the engine's libraries, in
build/pip unless NACRE_BUILD_DIR names an already configured build folder), then copied with the
package's Python files and the shaders into the wheel. Debian's packages provide everything the build
needs (scripts/install-deps.sh); --no-build-isolation keeps pip from fetching setuptools again."""

import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, extension):
        build_dir = pathlib.Path(os.environ.get("NACRE_BUILD_DIR", ROOT / "build" / "pip")).resolve()
        if not (build_dir / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir), "-G", "Ninja",
                            "-DCMAKE_BUILD_TYPE=Release", f"-DPython3_EXECUTABLE={sys.executable}",
                            "-DNACRE_BUILD_TESTS=OFF", "-DNACRE_BUILD_BENCH=OFF"], check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "nacre_python"], check=True)
        built = build_dir / "python" / "nacre"
        target = pathlib.Path(self.get_ext_fullpath(extension.name)).parent
        target.mkdir(parents=True, exist_ok=True)
        for module in built.glob("_nacre*.so"):
            shutil.copy2(module, target / module.name)
        # The shaders the installed module reads (nacre/__init__.py passes them to the renderer).
        shutil.copytree(ROOT / "shaders", target / "shaders", dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns("CMakeLists.txt", "*.cmake"))


# setuptools' own files under build/, beside the CMake build, not in the source tree.
setuptools_dir = ROOT / "build" / "setuptools"
setuptools_dir.mkdir(parents=True, exist_ok=True)
setup(
    packages=["nacre"],
    package_dir={"nacre": "python/nacre"},
    ext_modules=[CMakeExtension("nacre._nacre")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(setuptools_dir)}, "egg_info": {"egg_base": str(setuptools_dir)}},
    zip_safe=False,
)
