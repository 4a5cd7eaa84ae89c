"""The arrays are nacre-shot's files of the same view, exactly: color is the PNG, radiance the EXR,
depth, instance, material and the other AOVs the --aov EXRs; with their shapes, types and the
background conventions (depth +inf, ids -1)."""

import subprocess

import numpy as np
import pytest

from conftest import DEFAULT_SCENE, HEIGHT, SPHERE_SCENE, WIDTH
from shotfiles import read_exr, read_png

SIZE = f"{WIDTH}x{HEIGHT}"


def run_shot(shot, *arguments):
    # One sample a pixel, the module's default (nacre-shot anti-aliases PNG and radiance with 8), unless
    # the test asks for samples.
    samples = [] if "--samples" in arguments else ["--samples", "1"]
    result = subprocess.run([shot, *map(str, arguments), *samples], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return result


def test_shapes_and_types(renderer, default_scene):
    out = renderer.render(default_scene, outputs=["color", "radiance", "depth", "instance", "material", "normal",
                                                  "roughness"])
    assert out["color"].shape == (HEIGHT, WIDTH, 4) and out["color"].dtype == np.uint8
    assert out["radiance"].shape == (HEIGHT, WIDTH, 4) and out["radiance"].dtype == np.float32
    assert out["depth"].shape == (HEIGHT, WIDTH) and out["depth"].dtype == np.float32
    assert out["instance"].shape == (HEIGHT, WIDTH) and out["instance"].dtype == np.int32
    assert out["material"].dtype == np.int32
    assert out["normal"].shape == (HEIGHT, WIDTH, 3)
    assert out["roughness"].shape == (HEIGHT, WIDTH)
    # The arrays own their memory (no copy was made from the engine's buffer into another array).
    assert out["color"].flags["C_CONTIGUOUS"] and out["color"].base is not None


@pytest.mark.parametrize("camera", [None, 0])
def test_color_is_the_png(renderer, default_scene, shot, tmp_path, camera):
    arguments = [] if camera is None else ["--camera", camera]
    run_shot(shot, DEFAULT_SCENE, "-o", tmp_path / "shot.png", "--size", SIZE, *arguments)
    out = renderer.render(default_scene, camera=camera, outputs=["color"])
    np.testing.assert_array_equal(out["color"], read_png(tmp_path / "shot.png"))


def test_radiance_is_the_exr(renderer, default_scene, shot, tmp_path):
    run_shot(shot, DEFAULT_SCENE, "-o", tmp_path / "shot.exr", "--size", SIZE)
    out = renderer.render(default_scene, outputs=["radiance", "color"])  # one frame keeping its radiance
    np.testing.assert_array_equal(out["radiance"], read_exr(tmp_path / "shot.exr"))


@pytest.mark.parametrize("name,aov", [("depth", "depth"), ("instance", "node"), ("material", "material"),
                                      ("normal", "normal"), ("albedo", "albedo"), ("roughness", "roughness")])
def test_aovs_are_the_aov_exrs(renderer, default_scene, shot, tmp_path, name, aov):
    run_shot(shot, DEFAULT_SCENE, "-o", tmp_path / "aov.exr", "--size", SIZE, "--aov", aov)
    exr = read_exr(tmp_path / "aov.exr")
    # Kept after a display frame, and from an AOV frame of their own: the same values.
    for outputs in (["color", name], [name]):
        array = renderer.render(default_scene, outputs=outputs)[name]
        covered = exr[..., 3] > 0
        if name == "depth":
            np.testing.assert_array_equal(array[covered], exr[..., 0][covered])
            assert np.all(np.isposinf(array[~covered]))
        elif array.ndim == 3:
            np.testing.assert_array_equal(array, exr[..., :3])
        else:
            np.testing.assert_array_equal(array, exr[..., 0].astype(array.dtype))


def test_every_output_name_renders(renderer, default_scene):
    out = renderer.render(default_scene, outputs=list(__import__("nacre").output_names()))
    assert set(out) == set(__import__("nacre").output_names())
    assert np.all(out["light-count"][out["instance"] >= 0] >= 1)


def test_specular_aa_is_nacre_shots(renderer, sphere_scene, shot, tmp_path):
    """specular_aa=True is --specular-aa on: the same widened roughness; off (the default) the material's."""
    run_shot(shot, SPHERE_SCENE, "-o", tmp_path / "on.exr", "--size", SIZE, "--aov", "roughness", "--specular-aa", "on")
    on = renderer.render(sphere_scene, outputs=["roughness"], specular_aa=True)["roughness"]
    off = renderer.render(sphere_scene, outputs=["roughness"])["roughness"]
    exr = read_exr(tmp_path / "on.exr")
    covered = exr[..., 3] > 0
    np.testing.assert_array_equal(on[covered], exr[..., 0][covered])
    assert (on[covered] >= off[covered]).all() and (on[covered] > off[covered]).any()


def test_samples_are_nacre_shots(renderer, default_scene, shot, tmp_path):
    """samples=8 is nacre-shot's default PNG and EXR (8 samples); the AOVs stay one frame at the pixel
    center; a count out of range is a ValueError."""
    run_shot(shot, DEFAULT_SCENE, "-o", tmp_path / "shot.png", "--size", SIZE, "--samples", 8)
    run_shot(shot, DEFAULT_SCENE, "-o", tmp_path / "shot.exr", "--size", SIZE, "--samples", 8)
    out = renderer.render(default_scene, outputs=["color", "radiance", "depth"], samples=8)
    np.testing.assert_array_equal(out["color"], read_png(tmp_path / "shot.png"))
    np.testing.assert_array_equal(out["radiance"], read_exr(tmp_path / "shot.exr"))
    one = renderer.render(default_scene, outputs=["color", "depth"])
    np.testing.assert_array_equal(out["depth"], one["depth"])
    assert (out["color"] != one["color"]).any()  # the edges are anti-aliased
    for bad in (0, 257):
        with pytest.raises(ValueError, match="samples"):
            renderer.render(default_scene, samples=bad)
