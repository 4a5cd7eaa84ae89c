"""`pip install --no-build-isolation .` from the repository root into a fresh virtual environment
(Debian's python3-venv, with the system's numpy), reusing this build's CMake folder (NACRE_BUILD_DIR:
setup.py then only brings nacre_python up to date): the installed package imports from elsewhere, with
no PYTHONPATH, carries its shaders, and renders what the build tree's module renders."""

import os
import subprocess
import sys

import numpy as np
import pytest

import nacre
from conftest import DEFAULT_SCENE, SOURCE

CHECK = """
import os, sys, numpy as np, nacre
assert nacre.__file__.startswith(sys.prefix), nacre.__file__
assert os.path.isdir(nacre._PACKAGED_SHADERS), nacre._PACKAGED_SHADERS
r = nacre.Renderer(48, 32)
np.save(sys.argv[2], r.render(r.load(sys.argv[1]), outputs=["color"])["color"])
"""


def test_pip_install_into_a_virtual_environment(tmp_path):
    build_dir = os.environ.get("NACRE_BUILD_DIR")
    if not build_dir:
        pytest.skip("NACRE_BUILD_DIR is not set (CTest sets it to the build folder)")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "NACRE_SHADER_DIR")}
    env["NACRE_BUILD_DIR"] = build_dir
    install = subprocess.run([str(venv / "bin" / "python"), "-m", "pip", "install", "--no-build-isolation",
                              "--no-deps", "--no-index", "-q", str(SOURCE)], env=env, capture_output=True, text=True)
    assert install.returncode == 0, install.stdout + install.stderr
    out = tmp_path / "color.npy"
    run = subprocess.run([str(venv / "bin" / "python"), "-c", CHECK, str(DEFAULT_SCENE), str(out)], env=env,
                         cwd=tmp_path, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    here = nacre.Renderer(48, 32)
    np.testing.assert_array_equal(np.load(out), here.render(here.load(DEFAULT_SCENE), outputs=["color"])["color"])
