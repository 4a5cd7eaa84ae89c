"""Lights given from Python, batches of poses, calls from several threads, animation times, and the
errors: bad input raises ValueError with nacre-shot's message, no GL context RuntimeError."""

import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import nacre
from conftest import DEFAULT_SCENE, SOURCE, SPHERE_SCENE
from test_cameras import look_at


def test_python_light_equals_the_files_light(renderer, sphere_scene):
    # dielectric-r07-point.gltf: one point light of 30 cd at (1.5, 2, 2.4494897).
    light = {"type": "point", "color": [1, 1, 1], "intensity": 30.0, "position": [1.5, 2.0, 2.4494897]}
    from_file = renderer.render(sphere_scene, camera=0, outputs=["radiance"])["radiance"]
    from_python = renderer.render(sphere_scene, camera=0, outputs=["radiance"], lights=[light],
                                  scene_lights=False)["radiance"]
    np.testing.assert_array_equal(from_python, from_file)
    both = renderer.render(sphere_scene, camera=0, outputs=["radiance"], lights=[light])["radiance"]
    np.testing.assert_allclose(both[..., :3], 2 * from_file[..., :3], rtol=1e-6, atol=1e-7)


def test_light_errors(renderer, sphere_scene):
    for light, message in [({"type": "area"}, "not point, spot or directional"),
                           ({"intensity": -1}, "intensity: must be >= 0"),
                           ({"type": "spot", "inner_cone_angle": 1.0, "outer_cone_angle": 0.5}, "cone angles"),
                           ({"colour": [1, 1, 1]}, "unknown key")]:
        with pytest.raises(ValueError, match=message):
            renderer.render(sphere_scene, lights=[light])


def test_batch_equals_single_views(renderer, sphere_scene):
    poses = np.stack([look_at(np.array([3 * np.sin(a), 0.5, 3 * np.cos(a)]), np.zeros(3)) for a in (0.0, 0.7, 2.1)])
    batch = renderer.render(sphere_scene, poses=poses, outputs=["color", "depth", "instance"])
    assert batch["color"].shape == (3, renderer.height, renderer.width, 4)
    for i, pose in enumerate(poses):
        single = renderer.render(sphere_scene, pose=pose, outputs=["color", "depth", "instance"])
        for name in single:
            np.testing.assert_array_equal(batch[name][i], single[name])


def test_threads_share_one_renderer(renderer, default_scene):
    expected = renderer.render(default_scene, outputs=["color", "depth"])
    results, errors = [], []

    def work():
        try:
            for _ in range(3):
                results.append(renderer.render(default_scene, outputs=["color", "depth"]))
        except Exception as error:  # collected, asserted below
            errors.append(error)

    threads = [threading.Thread(target=work) for _ in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    assert len(results) == 9
    for result in results:
        np.testing.assert_array_equal(result["color"], expected["color"])
        np.testing.assert_array_equal(result["depth"], expected["depth"])


def shot_message(shot, path):
    result = subprocess.run([shot, str(path), "-o", os.devnull + ".png"], capture_output=True, text=True)
    assert result.returncode == 2, result.stderr
    return result.stderr.strip().splitlines()[0].removeprefix("nacre-shot: ")


def test_bad_file_is_a_value_error_with_nacre_shots_message(renderer, shot, tmp_path):
    bad = tmp_path / "bad.gltf"
    bad.write_text('{"asset": {"version": "2.0"}, "nodes": [{"mesh": 3}]}')
    with pytest.raises(ValueError) as raised:
        renderer.load(bad)
    assert str(raised.value) == shot_message(shot, bad)
    missing = tmp_path / "missing.gltf"
    with pytest.raises(ValueError) as raised:
        renderer.load(missing)
    assert str(raised.value) == shot_message(shot, missing)


def test_bad_arguments(renderer, default_scene):
    with pytest.raises(ValueError, match='unknown output "colour"'):
        renderer.render(default_scene, outputs=["colour"])
    with pytest.raises(ValueError, match="4x4"):
        renderer.render(default_scene, pose=np.eye(3))
    with pytest.raises(ValueError, match="not finite"):
        renderer.render(default_scene, pose=np.full((4, 4), np.nan))
    with pytest.raises(ValueError, match="tonemap"):
        renderer.render(default_scene, tonemap="filmic")
    with pytest.raises(ValueError, match="one of"):
        renderer.render(default_scene, camera=0, pose=np.eye(4))


def test_animation_time(renderer):
    box = SOURCE.parent / "shared" / "assets" / "gltf" / "BoxAnimated" / "glTF" / "BoxAnimated.gltf"
    if not box.exists():
        pytest.skip(f"{box} not found")
    scene = renderer.load(box)
    rest = renderer.render(scene, outputs=["color"])["color"]
    moved = renderer.render(scene, outputs=["color"], time=0.5)["color"]  # the box turned
    assert np.any(rest != moved)
    np.testing.assert_array_equal(renderer.render(scene, outputs=["color"])["color"], rest)  # back at rest
    with pytest.raises(ValueError, match="animation"):
        renderer.render(scene, time=1.0, animation="no such animation")


def test_no_context_is_a_runtime_error():
    # As tests/apps/context.py: no EGL vendor, and Mesa offering 3.3 only, so OSMesa cannot give 4.5.
    env = dict(os.environ, __EGL_VENDOR_LIBRARY_FILENAMES="/nonexistent.json", MESA_GL_VERSION_OVERRIDE="3.3")
    code = "import nacre\ntry:\n    nacre.Renderer(8, 8)\nexcept RuntimeError as e:\n    print('RuntimeError', e)\n"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("RuntimeError") and "no OpenGL 4.5 core context could be made" in result.stdout


def test_load_options_are_nacre_shots(renderer, shot, tmp_path):
    hdr = SOURCE.parent / "shared" / "assets" / "hdr" / "studio_small_03_1k.hdr"
    if not hdr.exists():
        pytest.skip(f"{hdr} not found")
    options = ["--env", hdr, "--env-background", "sharp", "--sh-order", "3", "--sh-window", "hann",
               "--env-intensity", "0.5", "--env-rotation", "30"]
    size = f"{renderer.width}x{renderer.height}"
    result = subprocess.run([shot, str(DEFAULT_SCENE), "-o", str(tmp_path / "env.png"), "--size", size,
                             "--samples", "1", *map(str, options)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    from shotfiles import read_png
    scene = renderer.load(DEFAULT_SCENE, env=hdr, env_background="sharp", sh_order=3, sh_window="hann",
                          env_intensity=0.5, env_rotation=30.0)
    np.testing.assert_array_equal(renderer.render(scene, outputs=["color"])["color"], read_png(tmp_path / "env.png"))
    for options, message in [({"env_background": "x"}, "env_background"), ({"sh_order": 9}, "sh_order"),
                             ({"sh_window": "box"}, "sh_window"), ({"max_node_depth": 0}, "max_node_depth")]:
        with pytest.raises(ValueError, match=message):
            renderer.load(DEFAULT_SCENE, **options)
    with pytest.raises(ValueError, match="max-image-pixels|image"):
        renderer.load(SOURCE / "assets" / "displacement" / "perlin-terrain.gltf", max_image_pixels=16)
