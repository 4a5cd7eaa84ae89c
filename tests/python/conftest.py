"""pytest fixtures of the Python module's tests (CTest runs them: tests/python/CMakeLists.txt).

PYTHONPATH points at build/python; NACRE_SHOT at the nacre-shot the same build made, whose files the
arrays are held to; NACRE_SOURCE_DIR at the source tree (its assets)."""

import os
import pathlib

import pytest

import nacre

SOURCE = pathlib.Path(os.environ.get("NACRE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DEFAULT_SCENE = SOURCE / "assets" / "default" / "default.gltf"
SPHERE_SCENE = SOURCE / "assets" / "analytic" / "dielectric-r07-point.gltf"
WIDTH, HEIGHT = 160, 120


@pytest.fixture(scope="session")
def renderer():
    return nacre.Renderer(width=WIDTH, height=HEIGHT)


@pytest.fixture(scope="session")
def default_scene(renderer):
    return renderer.load(DEFAULT_SCENE)


@pytest.fixture(scope="session")
def sphere_scene(renderer):
    return renderer.load(SPHERE_SCENE)


@pytest.fixture(scope="session")
def shot():
    path = os.environ.get("NACRE_SHOT")
    if not path or not os.path.exists(path):
        pytest.skip("NACRE_SHOT is not set to a nacre-shot binary")
    return path
