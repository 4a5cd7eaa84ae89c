"""Tests of nacre-view as a program, in scripted mode (--frames N --screenshot FILE [--script FILE]):
its screenshot equals nacre-shot's image of the same scene, camera, size and options; a scripted
orbit changes the image and R resets it; the G-buffer views show the channels; an animated model at
a scripted time is nacre-shot's frame at that --time; bad input exits 2.
CTest runs each case under `xvfb-run -a` (tests/view/CMakeLists.txt). Python 3 standard library only;
the shared helpers are tests/apps/shotlib.py."""

import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "apps"))
from shotlib import (EXIT_BAD_INPUT, EXIT_NO_CONTEXT, EXIT_OK, EXIT_SKIP, Env, TestFailure, TestSkipped, run_case,  # noqa: E402
                     check, quad_gltf, write_json)

SIZE = "96x64"
DEFAULT = "default/default.gltf"  # a glTF perspective camera, spheres of every material, lights
# The viewer presents nacre-shot's 8-bit frame unchanged: the same pixels, to the last bit.
MATCH_TOLERANCE = 0.0
# The comparison must be able to fail: an exposure change of this size must exceed the tolerance on
# many pixels, or the images compared carry too little to tell pipelines apart.
SENSITIVITY_EV = 0.1


class ViewEnv(Env):
    def __init__(self, args, work):
        super().__init__(args, work)
        self.view_path = args.view
        self.shared = Path(args.shared) if args.shared else None

    def shared_asset(self, relative):
        """A Khronos sample model under NACRE_SHARED_ASSETS; the case is skipped when it is absent."""
        if self.shared is None:
            raise TestSkipped("no --shared folder given (NACRE_SHARED_ASSETS)")
        path = self.shared / relative
        if not path.exists():
            raise TestSkipped(f"{path} is absent (NACRE_SHARED_ASSETS, ../shared/assets)")
        return path

    def view(self, *arguments, env=None, timeout=120):
        # One sample, as nacre-shot --samples 1, unless a test asks: still frames otherwise accumulate
        # samples (case_still_accumulates).
        samples = [] if "--samples" in arguments else ["--samples", "1"]
        command = [self.view_path, *[str(a) for a in arguments], *samples]
        run_env = dict(os.environ)
        if env is not None:
            run_env = env
        completed = subprocess.run(command, capture_output=True, text=True, env=run_env, timeout=timeout)
        from shotlib import Result
        return Result(command, completed)

    def screenshot(self, name, scene, *arguments, frames=2, script=None):
        output = self.work / name
        extra = []
        if script is not None:
            script_file = self.work / (Path(name).stem + ".script")
            script_file.write_text(script)
            extra = ["--script", script_file]
        result = self.view(scene, "--size", SIZE, "--frames", frames, "--screenshot", output, "--hidden", *extra,
                           *arguments)
        check(result.returncode == EXIT_OK, "nacre-view failed" + result.describe())
        check(output.exists(), f"nacre-view exited 0 but wrote no {output}" + result.describe())
        check(output.with_suffix(".exr").exists(), f"nacre-view wrote no {output.with_suffix('.exr')}")
        return output

    def shot_image(self, name, scene, *arguments):
        output = self.work / name
        # One sample, as the viewer renders its frames (nacre-shot anti-aliases with 8 by default).
        self.shot_ok(scene, "-o", output, "--size", SIZE, "--samples", "1", *arguments)
        return output


def difference(env, a, b):
    """(max channel difference, fraction of pixels that differ at all) of two images of one size."""
    wa, ha, ca, ra = env.pixels(a)
    wb, hb, cb, rb = env.pixels(b)
    check((wa, ha, ca) == (wb, hb, cb), f"{a} is {wa}x{ha}x{ca}, {b} is {wb}x{hb}x{cb}")
    largest, differing = 0.0, 0
    for row_a, row_b in zip(ra, rb):
        for pa, pb in zip(row_a, row_b):
            d = max(abs(x - y) for x, y in zip(pa, pb))
            largest = max(largest, d)
            differing += d > 0
    return largest, differing / (wa * ha)


def relative_difference(env, a, b):
    """Largest |a - b| / max(|b|, 1e-3) over the channels of two float images."""
    _, _, _, ra = env.pixels(a)
    _, _, _, rb = env.pixels(b)
    return max(abs(x - y) / max(abs(y), 1e-3) for row_a, row_b in zip(ra, rb) for pa, pb in zip(row_a, row_b)
               for x, y in zip(pa, pb))


def check_matches_shot(env, scene, *arguments):
    viewed = env.screenshot("view.png", scene, *arguments)
    shot = env.shot_image("shot.png", scene, *arguments)
    largest, fraction = difference(env, viewed, shot)
    print(f"viewer vs nacre-shot {' '.join(str(a) for a in arguments) or '(defaults)'}: max {largest:.6f}, "
          f"{100 * fraction:.3f}% of pixels differ")
    check(largest <= MATCH_TOLERANCE, f"the viewer's screenshot differs from nacre-shot's image by {largest} "
          f"(tolerance {MATCH_TOLERANCE}) on {100 * fraction:.2f}% of the pixels")
    # The EXR beside the screenshot is the frame's radiance, as nacre-shot -o OUT.exr writes it.
    shot_exr = env.shot_image("shot.exr", scene, *arguments)
    relative = relative_difference(env, viewed.with_suffix(".exr"), shot_exr)
    print(f"viewer EXR vs nacre-shot EXR: max relative difference {relative:.3g}")
    check(relative <= 1e-6, f"the viewer's EXR differs from nacre-shot's by {relative} (relative)")
    return shot


def case_matches_shot(env):
    """Unmoved, the viewer shows nacre-shot's frame: the glTF camera, the lights, the display transform."""
    shot = check_matches_shot(env, env.asset(DEFAULT))
    # Sensitivity: a frame that differs a little (exposure +0.1 EV) must fail the comparison.
    brighter = env.shot_image("brighter.png", env.asset(DEFAULT), "--exposure", SENSITIVITY_EV)
    largest, fraction = difference(env, brighter, shot)
    check(largest > MATCH_TOLERANCE and fraction > 0.1,
          f"+{SENSITIVITY_EV} EV changed the image by only {largest} on {100 * fraction:.1f}% of the pixels: "
          "the comparison could not tell two pipelines apart")


def case_matches_shot_options(env):
    """nacre-shot's options mean the same in the viewer: exposure, tone mapping, the forward path,
    framing camera."""
    check_matches_shot(env, env.asset(DEFAULT), "--exposure", "1.5", "--tonemap", "aces")
    check_matches_shot(env, env.asset(DEFAULT), "--forward")
    # No glTF camera: both frame the scene the same way; a point light in front of the quad.
    document, _ = quad_gltf(camera=False, lights=[{"type": "point", "intensity": 0.6, "color": [1, 0.9, 0.8]}])
    check_matches_shot(env, write_json(env.work / "quad.gltf", document), "--tonemap", "none")
    # --aa fxaa: the viewer's frame filtered as nacre-shot's one-sample PNG is (PNG only: FXAA filters
    # the display image), and visibly not the unfiltered frame.
    viewed = env.screenshot("view-fxaa.png", env.asset(DEFAULT), "--aa", "fxaa")
    shot = env.shot_image("shot-fxaa.png", env.asset(DEFAULT), "--aa", "fxaa")
    largest, fraction = difference(env, viewed, shot)
    print(f"viewer vs nacre-shot --aa fxaa: max {largest:.6f}, {100 * fraction:.3f}% of pixels differ")
    check(largest <= MATCH_TOLERANCE, f"with --aa fxaa the viewer's screenshot differs from nacre-shot's by {largest}")
    unfiltered = env.shot_image("shot-no-aa.png", env.asset(DEFAULT))
    largest, fraction = difference(env, viewed, unfiltered)
    check(largest > MATCH_TOLERANCE and fraction > 0.001,
          f"--aa fxaa changed the viewer's frame by only {largest} on {100 * fraction:.2f}% of the pixels")


def case_still_accumulates(env):
    """Still, the viewer adds one jittered sample a frame: after N frames its screenshot is nacre-shot's
    --samples N image, bit for bit, and its EXR nacre-shot's N-sample radiance; after fewer frames, an
    image of fewer samples."""
    scene = env.asset(DEFAULT)
    samples = 4
    viewed = env.screenshot("still.png", scene, "--samples", samples, frames=samples)
    shot = env.work / "shot-4.png"
    env.shot_ok(scene, "-o", shot, "--size", SIZE, "--samples", samples)
    largest, fraction = difference(env, viewed, shot)
    print(f"viewer after {samples} still frames vs nacre-shot --samples {samples}: max {largest}, {100 * fraction:.3f}%")
    check(largest == 0.0, f"after {samples} still frames the viewer's image differs from nacre-shot's by {largest}")
    shot_exr = env.work / "shot-4.exr"
    env.shot_ok(scene, "-o", shot_exr, "--size", SIZE, "--samples", samples)
    relative = relative_difference(env, viewed.with_suffix(".exr"), shot_exr)
    check(relative <= 1e-6, f"the accumulated image's EXR differs from nacre-shot's by {relative} (relative)")
    # A screenshot of the first sample (the default 8 to come): its EXR from the same offset, no GL error.
    env.screenshot("still-1.png", scene, "--samples", 8, frames=1)
    fewer = env.screenshot("still-2.png", scene, "--samples", samples, frames=2)
    largest_four, _ = difference(env, fewer, shot)
    largest_one, _ = difference(env, fewer, env.shot_image("shot-1.png", scene))
    check(largest_four > 0.0 and largest_one > 0.0,
          f"after 2 frames the image equals the {'4-sample' if largest_four == 0 else 'one-sample'} image")


def case_orbit_changes(env):
    """A scripted orbit moves the camera (the image changes); R returns it to nacre-shot's camera."""
    scene = env.asset(DEFAULT)
    shot = env.shot_image("shot.png", scene)
    orbited = env.screenshot("orbit.png", scene, script="orbit 40 -10\n")
    largest, fraction = difference(env, orbited, shot)
    check(fraction > 0.2, f"after 'orbit 40 -10' only {100 * fraction:.1f}% of the pixels changed")
    for name, script in (("pan.png", "pan 10 5\n"), ("zoom.png", "zoom 3\n"), ("frame.png", "key F\n")):
        moved = env.screenshot(name, scene, script=script)
        largest, fraction = difference(env, moved, shot)
        check(fraction > 0.05, f"after '{script.strip()}' only {100 * fraction:.1f}% of the pixels changed")
    reset = env.screenshot("reset.png", scene, script="orbit 40 -10\nzoom 2\npan 3 4\nkey R\n")
    largest, _ = difference(env, reset, shot)
    check(largest == 0.0, f"after R the image differs from nacre-shot's by {largest}")


def case_gbuffer_views(env):
    """The G-buffer views: the quad facing +Z shows normal (0, 0, 1) as (0.5, 0.5, 1), its albedo
    0.8 sRGB-encoded, roughness 0.5 as grey; the background is dark grey (32/255)."""
    document, _ = quad_gltf()
    scene = write_json(env.work / "quad.gltf", document)
    expected = {"normal": (128 / 255, 128 / 255, 1.0), "albedo": (231 / 255,) * 3, "roughness": (128 / 255,) * 3}
    for view, color in expected.items():
        image = env.screenshot(f"{view}.png", scene, script=f"view {view}\n")
        width, height, _, rows = env.pixels(image)
        center = rows[height // 2][width // 2]
        check(all(abs(c - e) <= 1.5 / 255 for c, e in zip(center, color)),
              f"view {view}: center pixel {center[:3]}, expected {color}")
        corner = rows[0][0]
        check(all(abs(c - 32 / 255) <= 0.5 / 255 for c in corner[:3]), f"view {view}: background {corner[:3]}")


def case_broken_scene(env):
    """A scene that fails to load: exit 2, the message names the file, no screenshot."""
    broken = env.work / "broken.gltf"
    broken.write_text("{ not json")
    output = env.work / "never.png"
    result = env.view(broken, "--frames", 1, "--screenshot", output, "--hidden")
    check(result.returncode == EXIT_BAD_INPUT, "expected exit 2" + result.describe())
    check("broken.gltf" in result.stderr, "the message does not name the file" + result.describe())
    check(not output.exists(), f"{output} was written for a scene that failed to load")


def case_bad_script(env):
    """An unknown script event: exit 2 naming the file and line, before any window opens."""
    script = env.work / "bad.script"
    script.write_text("orbit 1 2\nspin 3\n")
    result = env.view(env.asset(DEFAULT), "--frames", 1, "--script", script)
    check(result.returncode == EXIT_BAD_INPUT, "expected exit 2" + result.describe())
    check("bad.script:2" in result.stderr and "spin" in result.stderr, "no file:line in the message" + result.describe())


def case_no_display(env):
    """No display to open a window on: exit 3 with GLFW's reason."""
    run_env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    result = env.view(env.asset(DEFAULT), "--frames", 1, env=run_env)
    check(result.returncode == EXIT_NO_CONTEXT, "expected exit 3" + result.describe())
    check("GLFW" in result.stderr, "the message does not give GLFW's reason" + result.describe())


def read_gltf(path):
    import json
    return json.loads(Path(path).read_text())


def case_pick_material(env):
    """'cursor X Y' and --print-pick: the node, mesh and material under the cursor are those nacre-shot
    --pick X,Y finds (the same ray query, apps/common/ScenePick), with the glTF's material values; the
    background shows nothing."""
    import json
    scene = env.asset(DEFAULT)
    document = read_gltf(scene)
    hits = 0
    for x, y in ((48, 32), (20, 40), (70, 20), (0, 0)):
        result = env.view(scene, "--size", SIZE, "--frames", 1, "--hidden", "--print-pick", "--script",
                          write_script(env, f"pick-{x}-{y}", f"cursor {x} {y}\n"))
        check(result.returncode == EXIT_OK, "nacre-view failed" + result.describe())
        lines = result.stdout.splitlines()
        shot = json.loads(env.shot_ok(scene, "--size", SIZE, "--pick", f"{x},{y}").stdout)
        print(f"{x},{y}: viewer {lines[:4]}; nacre-shot hit {shot['hit']}")
        check(lines and lines[0] == f"pick {x} {y}: " + ("hit" if shot["hit"] else "nothing"),
              f"pick {x},{y}: first line {lines[:1]}, nacre-shot hit {shot['hit']}" + result.describe())
        if not shot["hit"]:
            continue
        hits += 1
        fields = {line.split(" ", 1)[0]: line for line in lines[1:]}
        material = shot["material"]
        check(fields.get("node") == f"node {shot['node']['index']} {shot['node']['name']}", f"node: {lines}")
        check(fields.get("material") == f"material {material['index']} {material['name']}", f"material: {lines}")
        pbr = document["materials"][material["index"]].get("pbrMetallicRoughness", {})
        color = " ".join(f"{c:.4g}" for c in pbr.get("baseColorFactor", [1, 1, 1, 1]))
        check(f"base color {color}" in lines, f"no 'base color {color}' in {lines}")
        check(f"metallic {pbr.get('metallicFactor', 1):.4g}" in lines, f"metallic: {lines}")
        check(f"roughness {pbr.get('roughnessFactor', 1):.4g}" in lines, f"roughness: {lines}")
        check(any(line.startswith("textures ") for line in lines), f"no textures line: {lines}")
    check(hits >= 2, f"only {hits} of the picked pixels hit something: the test picks too little")


def write_script(env, name, text):
    script = env.work / (name + ".script")
    script.write_text(text)
    return script


def quad_with_light(env):
    document, _ = quad_gltf(camera=False, lights=[{"type": "point", "intensity": 0.6, "color": [1, 0.9, 0.8]}])
    return write_json(env.work / "quad.gltf", document)


def case_light_edit(env):
    """'light I intensity V' (the panel's light list) changes the LightSet of the next frame: the glTF's
    own values give nacre-shot's image exactly, doubled intensity a brighter one, intensity 0 black."""
    scene = quad_with_light(env)
    shot = env.shot_image("shot.png", scene, "--tonemap", "none")
    same = env.screenshot("same.png", scene, "--tonemap", "none", script="light 0 intensity 0.6\nlight 0 color 1 0.9 0.8\n")
    largest, _ = difference(env, same, shot)
    check(largest == 0.0, f"the glTF's own intensity and color differ from nacre-shot's image by {largest}")
    brighter = env.screenshot("brighter.png", scene, "--tonemap", "none", script="light 0 intensity 1.2\n")
    largest, fraction = difference(env, brighter, shot)
    check(fraction > 0.2, f"doubling the intensity changed only {100 * fraction:.1f}% of the pixels")
    _, _, _, rows_b = env.pixels(brighter)
    _, _, _, rows_s = env.pixels(shot)
    center_b, center_s = rows_b[32][48], rows_s[32][48]
    check(center_b[0] > center_s[0], f"doubled intensity: center {center_b[:3]} not brighter than {center_s[:3]}")
    dark = env.screenshot("dark.png", scene, "--tonemap", "none", script="light 0 intensity 0\n")
    _, _, _, rows = env.pixels(dark)
    check(max(rows[32][48][:3]) == 0.0, f"intensity 0: center {rows[32][48][:3]}, expected black")
    result = env.view(scene, "--frames", 1, "--hidden", "--script", write_script(env, "bad-light", "light 3 intensity 1\n"))
    check(result.returncode == EXIT_BAD_INPUT and "no light 3" in result.stderr, "light 3 of 1: expected exit 2" + result.describe())


def case_fly_moves(env):
    """Fly mode: G toggles it, W moves the camera forward (the image changes); without G, W does nothing."""
    scene = env.asset(DEFAULT)
    shot = env.shot_image("shot.png", scene)
    still = env.screenshot("still.png", scene, script="key W\nkey A\n")
    largest, _ = difference(env, still, shot)
    check(largest == 0.0, f"W and A outside fly mode changed the image by {largest}")
    for name, script in (("forward.png", "key G\nkey W\nkey W\n"), ("side.png", "key G\nkey D\nkey D\n"),
                         ("look.png", "key G\norbit 20 0\n"), ("move.png", "fly 0.3 0 0\n")):
        moved = env.screenshot(name, scene, script=script)
        largest, fraction = difference(env, moved, shot)
        print(f"{script.strip()!r}: {100 * fraction:.1f}% of the pixels changed")
        check(fraction > 0.05, f"after {script.strip()!r} only {100 * fraction:.1f}% of the pixels changed")
    orbit = env.screenshot("orbit.png", scene, script="orbit 20 0\n")
    look = env.work / "look.png"
    largest, _ = difference(env, orbit, look)
    check(largest > 0.0, "a drag in fly mode (look about the eye) gave the same image as an orbit")


def break_then_fix_shader(env, scene, shader, run_env, *options):
    """Runs the viewer on `scene` in scripted mode waiting for shader changes ('wait-shaders'), breaks
    `shader` while it waits, then fixes it. Returns the screenshot, the 'shader reload failed' line and
    the whole stderr, after checking the viewer exited 0."""
    original = shader.read_text()
    output = env.work / "view.png"
    script = write_script(env, "reload", "wait-shaders 60\nwait-shaders 60\n")
    command = [env.view_path, str(scene), "--size", SIZE, "--frames", "2", "--screenshot", str(output), "--hidden",
               "--script", str(script), "--samples", "1", *options]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=run_env)
    said = []

    def wait_for(text):
        while True:
            line = process.stderr.readline()
            if not line:
                process.kill()
                raise TestFailure(f"nacre-view ended before saying {text!r}; stderr: {''.join(said)}")
            said.append(line)
            if text in line:
                return line

    def replace(text):
        temporary = shader.with_suffix(".tmp")
        temporary.write_text(text)
        os.replace(temporary, shader)

    try:
        wait_for("waiting for a change")
        replace(original + "\nthis is not GLSL;\n")
        failed = wait_for("shader reload failed")
        wait_for("waiting for a change")
        replace(original + "\n// an edit that compiles\n")
        wait_for("shaders reloaded")
        _, rest = process.communicate(timeout=120)
        said.append(rest)
    finally:
        if process.poll() is None:
            process.kill()
    stderr = "".join(said)
    print(stderr)
    check(process.returncode == EXIT_OK, f"nacre-view exited {process.returncode}: {stderr}")
    return output, failed, stderr


def case_shader_reload(env):
    """A shader file that changes makes a new Renderer: a broken one keeps the previous shaders (the
    viewer keeps rendering, nacre-shot's image) and says the compiler's message; fixed, it reloads."""
    shaders = env.work / "shaders"
    shutil.copytree(env.source / "shaders", shaders)
    lighting = shaders / "lighting.frag"
    scene = env.asset(DEFAULT)
    shot = env.shot_image("shot.png", scene)
    run_env = dict(os.environ, NACRE_SHADER_DIR=str(shaders))
    output, failed, stderr = break_then_fix_shader(env, scene, lighting, run_env)
    check("lighting.frag" in failed and "compile failed" in failed, f"the message names no file: {failed}")
    check("error" in stderr.split("shader reload failed", 1)[1].split("waiting for a change", 1)[0].lower(),
          f"no compiler message in stderr: {stderr}")
    largest, _ = difference(env, output, shot)
    check(largest == 0.0, f"after the reloads the image differs from nacre-shot's by {largest}")


def case_no_scene(env):
    """No SCENE: an empty window (dark grey) with the hint to drop a glTF; exit 0."""
    output = env.work / "empty.png"
    result = env.view("--size", SIZE, "--frames", 2, "--screenshot", output, "--hidden")
    check(result.returncode == EXIT_OK, "nacre-view without a scene failed" + result.describe())
    check("drop a glTF" in result.stderr, "no hint to drop a glTF" + result.describe())
    _, _, _, rows = env.pixels(output)
    values = {tuple(p[:3]) for row in rows for p in row}
    check(all(abs(c - 32 / 255) <= 0.5 / 255 for value in values for c in value), f"the empty window is not uniformly dark grey: {sorted(values)[:4]}")


def luminance(rgb):
    return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]


# The heat ramp's ends (apps/view/ChannelView.cpp, matplotlib's inferno): no light, the frame's most.
HEAT_ZERO = (0 / 255, 0 / 255, 4 / 255)
HEAT_MAX = (252 / 255, 255 / 255, 164 / 255)
BACKGROUND = (32 / 255,) * 3


def near(a, b, tolerance=0.5 / 255):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b))


def quad_with_lights(env, name, lights):
    """The quad of quad_gltf under point lights at the given (x, y, z, range), one node each."""
    document, _ = quad_gltf(lights=[{"type": "point", "intensity": 0.05, "range": r} for (_, _, _, r) in lights])
    document["nodes"] = document["nodes"][:2]  # the quad and its camera; quad_gltf's light node goes
    document["scenes"][0]["nodes"] = [0, 1]
    for index, (x, y, z, _) in enumerate(lights):
        document["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": index}}, "translation": [x, y, z]})
        document["scenes"][0]["nodes"].append(len(document["nodes"]) - 1)
    return write_json(env.work / name, document)


def case_light_count(env):
    """'view light-count': the lights evaluated per pixel (the EXR beside the screenshot is the AOV's
    floats) through the heat ramp, scaled to the frame's most. On assets/default every covered pixel
    evaluates its 3 lights (no tiled culling under 8 lights): the ramp's top, not the background; a
    quad under 13 ranged point lights (tiled culling) counts more somewhere, and the colours grow
    brighter with the count, one colour per count, 0 lights the ramp's dark end."""
    png = env.screenshot("default.png", env.asset(DEFAULT), script="view light-count\n")
    _, _, _, rows = env.pixels(png)
    _, _, _, counts = env.pixels(png.with_suffix(".exr"))
    covered = [(x, y) for y, row in enumerate(counts) for x, p in enumerate(row) if p[3] > 0]
    check(len(covered) > 100, f"only {len(covered)} covered pixels")
    default_most = max(counts[y][x][0] for x, y in covered)
    check(default_most == 3, f"assets/default: at most {default_most} lights a pixel, expected its 3")
    for x, y in covered:
        check(near(rows[y][x][:3], HEAT_MAX), f"default: pixel {x},{y} is {rows[y][x][:3]}, not the ramp's top")
        check(not near(rows[y][x][:3], BACKGROUND, 4 / 255), f"default: covered pixel {x},{y} looks like background")
    for y, row in enumerate(counts):
        for x, p in enumerate(row):
            if p[3] == 0:
                check(near(rows[y][x][:3], BACKGROUND), f"default: background pixel {x},{y} is {rows[y][x][:3]}")

    grid = [(-0.6 + 0.6 * i, -0.6 + 0.6 * j, 0.2, 0.7) for i in range(3) for j in range(3)]
    grid += [(0.1, 0.1, 0.2, 0.9), (-0.1, 0.1, 0.2, 0.9), (0.0, -0.1, 0.2, 0.9), (0.05, 0.0, 0.2, 0.9)]
    scene = quad_with_lights(env, "lights.gltf", grid)
    png = env.screenshot("lights.png", scene, script="view light-count\n")
    _, _, _, rows = env.pixels(png)
    _, _, _, counts = env.pixels(png.with_suffix(".exr"))
    colors = {}
    for y, row in enumerate(counts):
        for x, p in enumerate(row):
            if p[3] == 0:
                check(near(rows[y][x][:3], BACKGROUND), f"lights: background pixel {x},{y} is {rows[y][x][:3]}")
                continue
            colors.setdefault(p[0], set()).add(tuple(round(c * 255) for c in rows[y][x][:3]))
    most = max(colors)
    print(f"light counts on the quad: {sorted(colors)} (assets/default: {default_most})")
    check(most > default_most, f"13 lights: at most {most} a pixel, no more than assets/default's {default_most}")
    check(len(colors) >= 3, f"only the counts {sorted(colors)}: tiled culling should make them vary")
    check(colors[most] == {(252, 255, 164)}, f"the largest count shows {colors[most]}, not the ramp's top")
    if 0.0 in colors:
        check(colors[0.0] == {(0, 0, 4)}, f"0 lights shows {colors[0.0]}, not the ramp's dark end")
    previous = -1.0
    for count in sorted(colors):
        check(len(colors[count]) == 1, f"count {count} shows several colours: {colors[count]}")
        shown = luminance(next(iter(colors[count])))
        check(shown > previous, f"count {count}: luminance {shown:.1f} not above the lower count's {previous:.1f}")
        previous = shown


def two_quads(env):
    """The quad at the origin (seen by the glTF camera) and a second instance at (4, 4, 0) (outside it)."""
    document, _ = quad_gltf()
    document["nodes"].append({"mesh": 0, "translation": [4, 4, 0]})
    document["scenes"][0]["nodes"].append(len(document["nodes"]) - 1)
    return write_json(env.work / "two.gltf", document)


# render::CullingOverlay's line colours (engine/render/CullingOverlay.h).
OVERLAY_VISIBLE = (64 / 255, 255 / 255, 96 / 255)
OVERLAY_CULLED = (255 / 255, 40 / 255, 40 / 255)
OVERLAY_FRUSTUM = (1.0, 1.0, 1.0)


def count_color(rows, color):
    """(pixels of `color`, how many of them in the upper-right quadrant)."""
    height, width = len(rows), len(rows[0])
    hits = [(x, y) for y, row in enumerate(rows) for x, p in enumerate(row) if near(p[:3], color)]
    return len(hits), sum(1 for x, y in hits if x >= width // 2 and y < height // 2)


def case_culling_overlay(env):
    """B draws the culling overlay (render::CullingOverlay): from the glTF camera, the quad's box in the
    visible colour and nothing culled in view; L freezes the culling camera, F then frames both quads:
    the second quad is not drawn (the frozen frustum culls it, in the PNG and the EXR), its box shows in
    the culled colour where it would be (up and to the right), and the frozen frustum in white. Without
    B the image is nacre-shot's."""
    scene = two_quads(env)
    shot = env.shot_image("shot.png", scene)
    plain = env.screenshot("plain.png", scene, script="key B\nkey B\n")
    largest, _ = difference(env, plain, shot)
    check(largest == 0.0, f"B twice (overlay off again) differs from nacre-shot's image by {largest}")

    boxes = env.screenshot("boxes.png", scene, script="key B\n")
    _, _, _, rows = env.pixels(boxes)
    visible, _ = count_color(rows, OVERLAY_VISIBLE)
    culled, _ = count_color(rows, OVERLAY_CULLED)
    print(f"overlay from the glTF camera: {visible} visible-colour pixels, {culled} culled")
    check(visible > 50, f"only {visible} pixels of the visible colour: no box around the quad")
    check(culled == 0, f"{culled} pixels of the culled colour, but the culled quad is out of view")

    framed = env.screenshot("framed.png", scene, script="key F\n")
    frozen = env.screenshot("frozen.png", scene, script="key B\nkey L\nkey F\n")
    _, _, _, framed_rows = env.pixels(framed)
    _, _, _, rows = env.pixels(frozen)
    _, _, _, frozen_exr = env.pixels(frozen.with_suffix(".exr"))
    height, width = len(rows), len(rows[0])
    # The second quad's center in the framed view: the brightest covered region up and to the right.
    quad_pixels = [(x, y) for y in range(height // 2) for x in range(width // 2, width)
                   if max(framed_rows[y][x][:3]) > 0.1]
    check(len(quad_pixels) > 20, f"after F the second quad covers only {len(quad_pixels)} pixels")
    cx = sum(x for x, _ in quad_pixels) // len(quad_pixels)
    cy = sum(y for _, y in quad_pixels) // len(quad_pixels)
    check(max(rows[cy][cx][:3]) < 0.05, f"frozen: the culled quad is still drawn at {cx},{cy}: {rows[cy][cx][:3]}")
    check(frozen_exr[cy][cx][3] == 0.0, f"frozen: the EXR covers the culled quad at {cx},{cy}")
    culled, culled_upper_right = count_color(rows, OVERLAY_CULLED)
    visible, _ = count_color(rows, OVERLAY_VISIBLE)
    frustum, _ = count_color(rows, OVERLAY_FRUSTUM)
    print(f"frozen and framed: culled {culled} ({culled_upper_right} upper right), visible {visible}, "
          f"frustum {frustum} pixels; the culled quad's center {cx},{cy}")
    check(culled > 30, f"only {culled} pixels of the culled colour")
    check(culled_upper_right >= 0.9 * culled, f"the culled box is not up and to the right ({culled_upper_right} of {culled})")
    check(visible > 30, f"only {visible} pixels of the visible colour")
    check(frustum > 20, f"only {frustum} pixels of the frozen frustum's white")


def spot_quad(env):
    document, _ = quad_gltf(lights=[{"type": "spot", "intensity": 3.0, "spot": {"innerConeAngle": 0.3,
                                                                                "outerConeAngle": 0.5}}])
    return write_json(env.work / "spot.gltf", document)


def case_light_placement(env):
    """'light I position|direction|cone': a spot 3 m above the quad, pointing down. Its own position,
    direction and cones give nacre-shot's image exactly; a narrower cone darkens the quad's corner and
    not its center; moved to +x it lights the right side more than the left; pointed up it leaves the
    quad black; a direction of length 0 is bad input (exit 2)."""
    scene = spot_quad(env)
    shot = env.shot_image("shot.png", scene, "--tonemap", "none")
    same = env.screenshot("same.png", scene, "--tonemap", "none",
                          script="light 0 position 0 0 3\nlight 0 direction 0 0 -1\n")
    largest, _ = difference(env, same, shot)
    check(largest == 0.0, f"the light's own position and direction differ from nacre-shot's image by {largest}")
    _, _, _, base = env.pixels(shot)
    # Pixel centers on the quad (21.3 px a unit, the view 4.5 x 3 units): a corner 1.19 from the
    # center (21.6 degrees off the axis at 3 m), the center, and two points 0.82 left and right of it.
    corner, center = (30, 14), (48, 32)

    def at(rows, xy):
        return luminance(rows[xy[1]][xy[0]][:3])

    narrow = env.screenshot("narrow.png", scene, "--tonemap", "none", script="light 0 cone 5 10\n")
    _, _, _, rows = env.pixels(narrow)
    print(f"cone 5/10 deg: corner {at(rows, corner):.4f} (was {at(base, corner):.4f}), center {at(rows, center):.4f} "
          f"(was {at(base, center):.4f})")
    check(at(base, corner) > 0.02 and at(rows, corner) == 0.0, "a 10 degree cone should leave the corner dark")
    check(abs(at(rows, center) - at(base, center)) <= 1 / 255, "a narrower cone changed the center (inside both)")

    moved = env.screenshot("moved.png", scene, "--tonemap", "none", script="light 0 position 0.6 0 3\n")
    _, _, _, rows = env.pixels(moved)
    left, right = at(rows, (30, 32)), at(rows, (65, 32))
    check(abs(at(base, (30, 32)) - at(base, (65, 32))) <= 1 / 255, "the unmoved spot is not symmetric")
    check(right > left + 0.01, f"moved to +x: right {right:.4f} not brighter than left {left:.4f}")

    up = env.screenshot("up.png", scene, "--tonemap", "none", script="light 0 direction 0 0 1\n")
    _, _, _, rows = env.pixels(up)
    check(max(max(p[:3]) for row in rows for p in row) == 0.0, "the spot pointing away still lights the quad")

    result = env.view(scene, "--frames", 1, "--hidden", "--script",
                      write_script(env, "bad-direction", "light 0 direction 0 0 0\n"))
    check(result.returncode == EXIT_BAD_INPUT and "length 0" in result.stderr,
          "a direction of length 0: expected exit 2" + result.describe())


def case_shader_reload_env(env):
    """With an environment, a changed env_*.comp rebuilds the GpuEnvironment from the new file: broken,
    the viewer says so naming the file and keeps rendering; fixed, it reloads, and the image is
    nacre-shot's with the same map exactly."""
    from environment import write_hdr
    shaders = env.work / "shaders"
    shutil.copytree(env.source / "shaders", shaders)
    to_cube = shaders / "env_to_cube.comp"
    sky = env.work / "sky.hdr"
    write_hdr(sky, 32, 16, lambda x, y: (0.2 + x / 32.0, 0.4, 1.0 - y / 16.0))
    scene = env.asset(DEFAULT)
    run_env = dict(os.environ, NACRE_SHADER_DIR=str(shaders), NACRE_CACHE_DIR=str(env.work / "cache"))
    options = ["--env", str(sky), "--env-background", "sharp"]
    shot = env.work / "shot.png"
    result = env.shot(scene, "-o", shot, "--size", SIZE, "--samples", "1", *options, env=run_env)
    check(result.returncode == EXIT_OK, "nacre-shot failed" + result.describe())
    output, failed, _ = break_then_fix_shader(env, scene, to_cube, run_env, *options)
    check("env_to_cube.comp" in failed, f"the message names no environment shader: {failed}")
    largest, fraction = difference(env, output, shot)
    print(f"after the environment's reload vs nacre-shot: max {largest}, {100 * fraction:.2f}% of pixels")
    check(largest == 0.0, f"after the reloads the image differs from nacre-shot's by {largest}")


def case_drop(env):
    """Files dropped on the window (script 'drop', the handler GLFW's drop callback feeds): a broken one
    leaves the scene as it was and names itself on stderr, exit 0; a good one replaces the scene, shown as
    nacre-shot shows that file."""
    scene = env.asset(DEFAULT)
    shot = env.shot_image("shot.png", scene)
    broken = env.work / "broken.gltf"
    broken.write_text("{ not json")
    quad = quad_with_light(env)
    quad_shot = env.shot_image("quad-shot.png", quad)

    def dropping(name, text):
        output = env.work / name
        script = write_script(env, Path(name).stem, text)
        result = env.view(scene, "--size", SIZE, "--frames", 2, "--screenshot", output, "--hidden", "--script", script)
        check(result.returncode == EXIT_OK, f"{text.strip()}: nacre-view failed" + result.describe())
        return output, result

    kept, result = dropping("kept.png", f"drop {broken}\n")
    check("broken.gltf" in result.stderr and "dropped" in result.stderr,
          "the failed drop is not reported on stderr" + result.describe())
    largest, _ = difference(env, kept, shot)
    check(largest == 0.0, f"after a failed drop the image differs from the scene's by {largest}")
    replaced, _ = dropping("replaced.png", f"drop {quad}\n")
    largest, _ = difference(env, replaced, quad_shot)
    check(largest == 0.0, f"after dropping quad.gltf the image differs from nacre-shot's of it by {largest}")
    largest, fraction = difference(env, replaced, shot)
    check(fraction > 0.2, f"dropping another scene changed only {100 * fraction:.1f}% of the pixels")
    # Several files: each is loaded in turn, the last good one stays.
    last, _ = dropping("last.png", f"drop {quad} {broken}\n")
    largest, _ = difference(env, last, quad_shot)
    check(largest == 0.0, f"drop quad then broken: the image differs from quad's by {largest}")


def case_hidpi(env):
    """A HiDPI screen (Xft.dpi 192, which GLFW reads as content scale 2 on X11; the X server runs with
    -noreset so the property outlives xprop): the window is scaled to the monitor, so its framebuffer is
    twice --size; the viewer scales its panel by 2 and renders at the framebuffer's size, and its frame is
    nacre-shot's at that size, exactly."""
    xprop = shutil.which("xprop")
    if xprop is None:
        raise TestSkipped("xprop not found (Debian package x11-utils)")
    subprocess.run([xprop, "-root", "-f", "RESOURCE_MANAGER", "8s", "-set", "RESOURCE_MANAGER", "Xft.dpi:\t192\n"],
                   check=True, timeout=30)
    try:
        scene = env.asset(DEFAULT)
        output = env.work / "hidpi.png"
        result = env.view(scene, "--size", SIZE, "--frames", 2, "--screenshot", output, "--hidden")
        check(result.returncode == EXIT_OK, "nacre-view failed" + result.describe())
        check("content scale 2 x 2" in result.stderr, "the viewer did not see content scale 2" + result.describe())
        width, height = (int(v) for v in SIZE.split("x"))
        doubled = f"{2 * width}x{2 * height}"
        image_width, image_height, _, _ = env.pixels(output)
        check(f"{image_width}x{image_height}" == doubled, f"screenshot {image_width}x{image_height}, expected {doubled}")
        shot = env.work / "shot.png"
        env.shot_ok(scene, "-o", shot, "--size", doubled, "--samples", "1")
        largest, _ = difference(env, output, shot)
        check(largest == 0.0, f"at content scale 2 the frame differs from nacre-shot's at {doubled} by {largest}")
    finally:
        subprocess.run([xprop, "-root", "-remove", "RESOURCE_MANAGER"], timeout=30)


def case_idle(env):
    """Interactive mode with nothing changing draws no frames (no busy loop): in 3 s the viewer draws the
    first frames only (measured 3: the first and the window's expose events) and uses well under a
    second of CPU time after its start-up, where a loop drawing without waiting would draw hundreds at
    this size."""
    import re
    import resource
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    result = env.view(env.asset(DEFAULT), "--size", SIZE, "--hidden", "--quit-after", "3")
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    check(result.returncode == EXIT_OK, "nacre-view failed" + result.describe())
    match = re.search(r"(\d+) frame\(s\) drawn", result.stderr)
    check(match is not None, "no frame count on stderr" + result.describe())
    frames = int(match.group(1))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    print(f"idle for 3 s: {frames} frame(s) drawn, {cpu:.2f} s of CPU time")
    check(1 <= frames <= 5, f"{frames} frames drawn in 3 s with nothing changing")
    check(cpu < 2.0, f"{cpu:.2f} s of CPU time in 3 s of idling")


# ---- animation (the panel's Animation section, script events animation/time/play/pause/speed/weight) ----
CESIUM_MAN = "gltf/CesiumMan/glTF/CesiumMan.gltf"  # skinned, one animation from 1/24 s to 2 s
MORPH_CUBE = "gltf/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf"  # two morph targets, one weights animation


def check_same(env, viewed, expected, what):
    """The viewer's PNG equals `expected` exactly, and its EXR the EXR beside `expected` when there is one."""
    largest, fraction = difference(env, viewed, expected)
    print(f"{what}: max {largest:.6f}, {100 * fraction:.3f}% of pixels differ")
    check(largest <= MATCH_TOLERANCE, f"{what}: the viewer's screenshot differs from {expected.name} by {largest} "
          f"(tolerance {MATCH_TOLERANCE}) on {100 * fraction:.2f}% of the pixels")
    if expected.with_suffix(".exr").exists():
        relative = relative_difference(env, viewed.with_suffix(".exr"), expected.with_suffix(".exr"))
        check(relative <= 1e-6, f"{what}: the viewer's EXR differs from {expected.with_suffix('.exr').name} by "
              f"{relative} (relative)")


def animation_report(result):
    """(selection, time or None for the rest pose, playing) from the viewer's last stderr line about it."""
    import re
    match = re.search(r"nacre-view: animation (\S+) at (?:([-0-9.e+]+) s|the rest pose), (playing|paused)",
                      result.stderr)
    check(match is not None, "no 'animation ... at' line on stderr" + result.describe())
    return match.group(1), None if match.group(2) is None else float(match.group(2)), match.group(3) == "playing"


def scripted(env, name, scene, script, frames=2, *arguments):
    """A scripted run that must succeed: (screenshot, result)."""
    output = env.work / name
    result = env.view(scene, "--size", SIZE, "--frames", frames, "--screenshot", output, "--hidden", "--script",
                      write_script(env, Path(name).stem, script), *arguments)
    check(result.returncode == EXIT_OK, f"{script!r}: nacre-view failed" + result.describe())
    return output, result


def case_animation_matches_shot(env):
    """CesiumMan (skinned): `time 1` gives nacre-shot --time 1's frame exactly (PNG, EXR within 1e-6), and
    so do `animation 0` + `time 1`, the viewer's own --time 1, and 30 scripted frames played from
    `time 0.5` (1/60 s a frame: 1 s exactly, not the wall clock); unscripted, the viewer shows the rest
    pose, nacre-shot's frame without --time. The rest pose differs from time 1 (the comparison can fail).
    An animation the file lacks is bad input, on the command line and in a script."""
    scene = env.shared_asset(CESIUM_MAN)
    shot = env.shot_image("shot-t1.png", scene, "--time", "1")
    env.shot_image("shot-t1.exr", scene, "--time", "1")
    for name, script, frames, expected in (("script-t1.png", "time 1\n", 2, ("all", 1.0, False)),
                                           ("animation0-t1.png", "animation 0\ntime 1\n", 2, ("0", 1.0, False)),
                                           ("played.png", "time 0.5\nplay\n", 30, ("all", 1.0, True))):
        viewed, result = scripted(env, name, scene, script, frames)
        check(animation_report(result) == expected,
              f"{script!r}: stderr says {animation_report(result)}, expected {expected}" + result.describe())
        check_same(env, viewed, shot, f"{script.strip()!r}, {frames} frames vs nacre-shot --time 1")
    check_matches_shot(env, scene, "--time", "1")
    rest = check_matches_shot(env, scene)  # no script, no --time: the rest pose in both
    largest, fraction = difference(env, rest, shot)
    print(f"rest pose vs time 1: max {largest:.3f}, {100 * fraction:.1f}% of pixels differ")
    check(largest > 0.1 and fraction > 0.01, f"the rest pose and time 1 differ by only {largest} on "
          f"{100 * fraction:.2f}% of the pixels: the comparison could not tell poses apart")

    result = env.view(scene, "--frames", 1, "--hidden", "--animation", "walk")
    check(result.returncode == EXIT_BAD_INPUT and "walk" in result.stderr,
          "--animation walk on a file without it: expected exit 2 naming it" + result.describe())
    result = env.view(scene, "--frames", 1, "--hidden", "--script", write_script(env, "walk", "animation walk\n"))
    check(result.returncode == EXIT_BAD_INPUT and "line 1" in result.stderr and "walk" in result.stderr,
          "script 'animation walk': expected exit 2 naming the line" + result.describe())


def case_animation_time(env):
    """The clock: `time 0` and `time 1` give different frames; `pause` stops the scripted clock (30 frames
    after play + pause still show time 0.5); `speed 2` plays 15 frames from 0.5 s to 1 s exactly (nacre-shot
    --time 1's frame); playing past the end wraps to the start (1.5 s + 60 frames of 1/60 s over CesiumMan's
    [1/24, 2] is 2.5 - (2 - 1/24) s); a time past the end is not wrapped: `time 5` is the last key's pose,
    as nacre-shot --time 5."""
    scene = env.shared_asset(CESIUM_MAN)
    t0, _ = scripted(env, "t0.png", scene, "time 0\n")
    t1, _ = scripted(env, "t1.png", scene, "time 1\n")
    largest, fraction = difference(env, t0, t1)
    print(f"time 0 vs time 1: max {largest:.3f}, {100 * fraction:.1f}% of pixels differ")
    check(largest > 0.1 and fraction > 0.01, f"time 0 and time 1 differ by only {largest} on "
          f"{100 * fraction:.2f}% of the pixels")

    paused, result = scripted(env, "paused.png", scene, "time 0.5\nplay\npause\n", 30)
    check(animation_report(result) == ("all", 0.5, False), f"after pause: {animation_report(result)}")
    check_same(env, paused, env.shot_image("shot-t0.5.png", scene, "--time", "0.5"), "play, pause, 30 frames")

    fast, result = scripted(env, "fast.png", scene, "time 0.5\nspeed 2\nplay\n", 15)
    check(animation_report(result) == ("all", 1.0, True), f"speed 2, 15 frames from 0.5 s: {animation_report(result)}")
    check_same(env, fast, env.shot_image("shot-t1.png", scene, "--time", "1"), "speed 2, 15 frames from 0.5 s")

    _, result = scripted(env, "wrapped.png", scene, "time 1.5\nplay\n", 60)
    document = read_gltf(scene)  # the span: the samplers' first and last keys, as the accessors bound them
    inputs = [document["accessors"][s["input"]] for a in document["animations"] for s in a["samplers"]]
    start, end = min(a["min"][0] for a in inputs), max(a["max"][0] for a in inputs)
    check(abs(start - 1 / 24) < 1e-6 and end == 2.0, f"CesiumMan's span is [{start}, {end}], not [1/24, 2]")
    _, time, playing = animation_report(result)
    expected = 2.5 - (end - start)
    print(f"1.5 s + 60 frames: {time} s (expected {expected})")
    check(playing and time is not None and abs(time - expected) < 1e-9,
          f"playing past the end: {time} s, expected {expected} (wrapped to the start)")

    late, _ = scripted(env, "t5.png", scene, "time 5\n")
    check_same(env, late, env.shot_image("shot-t5.png", scene, "--time", "5"), "time 5 vs nacre-shot --time 5")


def morph_cube_copies(env):
    """AnimatedMorphCube in the work folder, seen by a glTF camera from above and to the side (a framing
    camera would follow the morphed bounds of the rest pose): `cube.gltf` as the file has it, and
    `weights.gltf`, without its animation, node 0's weights set to (1, 0.25)."""
    import json
    import math
    source = env.shared_asset(MORPH_CUBE)
    shutil.copy(source.with_suffix(".bin"), env.work / source.with_suffix(".bin").name)
    document = json.loads(source.read_text())
    yaw, pitch, distance = math.radians(35), math.radians(-25), 5.0
    qy = (0.0, math.sin(yaw / 2), 0.0, math.cos(yaw / 2))
    qx = (math.sin(pitch / 2), 0.0, 0.0, math.cos(pitch / 2))
    rotation = (qy[3] * qx[0], qy[1] * qx[3], -qy[1] * qx[0], qy[3] * qx[3])  # qy * qx, (x, y, z, w)
    eye = (distance * math.cos(pitch) * math.sin(yaw), -distance * math.sin(pitch),
           distance * math.cos(pitch) * math.cos(yaw))
    document["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}}]
    document["nodes"].append({"camera": 0, "translation": list(eye), "rotation": list(rotation)})
    document["scenes"][0]["nodes"].append(len(document["nodes"]) - 1)
    cube = write_json(env.work / "cube.gltf", document)
    del document["animations"]
    document["nodes"][0]["weights"] = [1.0, 0.25]
    return cube, write_json(env.work / "weights.gltf", document)


def case_morph_weight(env):
    """`weight NODE K W` (the panel's morph weight sliders) on AnimatedMorphCube: weights (1, 0.25) set on
    the rest pose give nacre-shot's frame of the file with those node weights and no animation, exactly,
    and set at time 1 (paused) too; a `time` after them poses the animation again, which writes the
    weights back (nacre-shot --time 1's frame); the edited frame differs from the unedited one; a target
    or a node without morph targets is bad input."""
    cube, weighted = morph_cube_copies(env)
    expected = env.shot_image("shot-weights.png", weighted)
    env.shot_image("shot-weights.exr", weighted)
    edit = "weight 0 0 1\nweight 0 1 0.25\n"
    edited, _ = scripted(env, "edited.png", cube, edit)
    check_same(env, edited, expected, "weights (1, 0.25) on the rest pose")
    at_time, _ = scripted(env, "edited-t1.png", cube, "time 1\n" + edit)
    check_same(env, at_time, expected, "weights (1, 0.25) at time 1, paused")
    rest = env.shot_image("shot-rest.png", cube)
    largest, fraction = difference(env, edited, rest)
    print(f"edited vs unedited: max {largest:.3f}, {100 * fraction:.1f}% of pixels differ")
    check(largest > 0.1 and fraction > 0.01, f"weights (1, 0.25) changed only {100 * fraction:.2f}% of the pixels")
    again, _ = scripted(env, "again.png", cube, edit + "time 1\n")
    check_same(env, again, env.shot_image("shot-t1.png", cube, "--time", "1"), "weights, then time 1")
    for script, says in (("weight 0 2 1\n", "no target 2"), ("weight 1 0 1\n", "no morph targets")):
        result = env.view(cube, "--frames", 1, "--hidden", "--script", write_script(env, "bad-weight", script))
        check(result.returncode == EXIT_BAD_INPUT and "line 1" in result.stderr and says in result.stderr,
              f"{script.strip()!r}: expected exit 2 saying {says!r}" + result.describe())


def animated_light_and_camera(env):
    """quad_gltf's quad, its orthographic camera and a point light, both nodes animated over [0, 1] s (LINEAR
    translations): the light from (-0.8, 0, 1) to (0.8, 0, 1), the camera from (0, 0, 5) to (0.5, 0.3, 5).
    Returns (the file, its document, the light node's index)."""
    import base64
    import struct
    document, _ = quad_gltf(lights=[{"type": "point", "intensity": 0.6, "color": [1, 0.9, 0.8]}])
    light_node, camera_node = 2, 1
    times = struct.pack("<2f", 0.0, 1.0)
    light = struct.pack("<6f", -0.8, 0.0, 1.0, 0.8, 0.0, 1.0)
    camera = struct.pack("<6f", 0.0, 0.0, 5.0, 0.5, 0.3, 5.0)
    data = times + light + camera
    document["buffers"].append({"byteLength": len(data),
                                "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()})
    first_view, first_accessor = len(document["bufferViews"]), len(document["accessors"])
    for offset, length in ((0, len(times)), (len(times), len(light)), (len(times) + len(light), len(camera))):
        document["bufferViews"].append({"buffer": 1, "byteOffset": offset, "byteLength": length})
    document["accessors"] += [
        {"bufferView": first_view, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
        {"bufferView": first_view + 1, "componentType": 5126, "count": 2, "type": "VEC3"},
        {"bufferView": first_view + 2, "componentType": 5126, "count": 2, "type": "VEC3"}]
    document["animations"] = [{"name": "move", "samplers": [
        {"input": first_accessor, "output": first_accessor + 1, "interpolation": "LINEAR"},
        {"input": first_accessor, "output": first_accessor + 2, "interpolation": "LINEAR"}], "channels": [
        {"sampler": 0, "target": {"node": light_node, "path": "translation"}},
        {"sampler": 1, "target": {"node": camera_node, "path": "translation"}}]}]
    document["nodes"][light_node]["translation"] = [-0.8, 0.0, 1.0]
    return write_json(env.work / "moving.gltf", document), document, light_node


def case_animation_lights_camera(env):
    """A light and a glTF camera moved by an animation (a generated quad scene, no shared assets): `time 1`
    gives nacre-shot --time 1's frame exactly, so the lights and the camera come from the posed scene
    (the light edits follow their node; the camera follows while unmoved), and it differs from `time 0`;
    an intensity edit still applies (brighter than nacre-shot's) and keeps the light on its node; a
    light placed by hand (`light 0 position`) stays there at time 1: nacre-shot's frame of the file
    whose light node is not animated and stands there."""
    import copy
    scene, document, light_node = animated_light_and_camera(env)
    shot = env.shot_image("shot-t1.png", scene, "--tonemap", "none", "--time", "1")
    env.shot_image("shot-t1.exr", scene, "--tonemap", "none", "--time", "1")
    posed, _ = scripted(env, "t1.png", scene, "time 1\n", 2, "--tonemap", "none")
    check_same(env, posed, shot, "time 1 vs nacre-shot --time 1")
    start, _ = scripted(env, "t0.png", scene, "time 0\n", 2, "--tonemap", "none")
    check_same(env, start, env.shot_image("shot-t0.png", scene, "--tonemap", "none", "--time", "0"), "time 0")
    largest, fraction = difference(env, start, posed)
    print(f"time 0 vs time 1: max {largest:.3f}, {100 * fraction:.1f}% of pixels differ")
    check(largest > 0.1 and fraction > 0.2, f"the moving light and camera changed only {100 * fraction:.2f}% "
          "of the pixels")

    brighter, _ = scripted(env, "brighter.png", scene, "light 0 intensity 1.2\ntime 1\n", 2, "--tonemap", "none")
    _, _, _, rows_b = env.pixels(brighter)
    _, _, _, rows_s = env.pixels(shot)
    width, height = len(rows_s[0]), len(rows_s)
    # Under the light at time 1 (x 0.8 on the quad, seen from the camera moved by 0.5): brighter.
    x, y = int(width / 2 + (0.8 - 0.5) * height / 3), int(height / 2 + 0.3 * height / 3)
    check(luminance(rows_b[y][x][:3]) > luminance(rows_s[y][x][:3]) + 0.02,
          f"intensity 1.2 at time 1: pixel {x},{y} is {rows_b[y][x][:3]}, nacre-shot's 0.6 {rows_s[y][x][:3]}")

    placed = copy.deepcopy(document)
    placed["animations"][0]["channels"] = [c for c in placed["animations"][0]["channels"]
                                           if c["target"]["node"] != light_node]
    placed["nodes"][light_node]["translation"] = [0.0, 0.5, 1.0]
    placed_file = write_json(env.work / "placed.gltf", placed)
    expected = env.shot_image("shot-placed.png", placed_file, "--tonemap", "none", "--time", "1")
    kept, _ = scripted(env, "placed.png", scene, "light 0 position 0 0.5 1\ntime 1\n", 2, "--tonemap", "none")
    check_same(env, kept, expected, "a light placed by hand, at time 1")


def case_animation_bad_script(env):
    """Animation events with a bad argument, and the nacre-shot options the viewer does not take: exit 2
    naming the file and line (or the option), before any window opens (no X server needed)."""
    for number, (script, says) in enumerate((("time x\n", "time: expected a number, got 'x'"),
                                             ("play\nspeed 0\n", "speed: must be > 0"),
                                             ("pause now\n", "pause takes 0 argument(s)"),
                                             ("weight 0 first 1\n", "weight: expected a number, got 'first'"))):
        file = write_script(env, f"bad-{number}", script)
        line = script.count("\n")
        result = env.view(env.asset(DEFAULT), "--frames", 1, "--script", file)
        check(result.returncode == EXIT_BAD_INPUT, f"{script!r}: expected exit 2" + result.describe())
        check(f"bad-{number}.script:{line}: {says}" in result.stderr,
              f"{script!r}: no 'bad-{number}.script:{line}: {says}' in the message" + result.describe())
    for option in (("--time-range", "0:1"), ("--fps", "24"), ("--orbit", "90")):
        result = env.view(env.asset(DEFAULT), "--frames", 1, *option)
        check(result.returncode == EXIT_BAD_INPUT and option[0] in result.stderr and "viewer" in result.stderr,
              f"{' '.join(option)}: expected exit 2, not for the viewer" + result.describe())


SHOE = "gltf/MaterialsVariantsShoe/glTF/MaterialsVariantsShoe.gltf"  # KHR_materials_variants: 3 variants


def case_material_variant(env):
    """KHR_materials_variants: `variant beach` gives nacre-shot --variant beach's frame exactly, as does the
    viewer's own --variant beach; `variant default` goes back to the file's materials (nacre-shot without
    --variant); beach differs from the default (the comparison can fail); a variant the file lacks is bad
    input, naming the line."""
    scene = env.shared_asset(SHOE)
    beach = env.shot_image("shot-beach.png", scene, "--variant", "beach")
    plain = env.shot_image("shot-default.png", scene)
    viewed, result = scripted(env, "variant-beach.png", scene, "variant beach\n")
    check("material variant beach" in result.stderr, "no 'material variant beach' on stderr" + result.describe())
    check_same(env, viewed, beach, "script 'variant beach' vs nacre-shot --variant beach")
    viewed, _ = scripted(env, "variant-default.png", scene, "variant 1\nvariant default\n")
    check_same(env, viewed, plain, "'variant 1' then 'variant default' vs nacre-shot")
    check_matches_shot(env, scene, "--variant", "beach")
    largest, fraction = difference(env, beach, plain)
    check(largest > 0.1 and fraction > 0.01, f"beach and the default differ by only {largest} on "
          f"{100 * fraction:.2f}% of the pixels: the comparison could not tell variants apart")
    result = env.view(scene, "--frames", 1, "--hidden", "--script", write_script(env, "sapphire", "variant sapphire\n"))
    check(result.returncode == EXIT_BAD_INPUT and "line 1" in result.stderr and "sapphire" in result.stderr,
          "script 'variant sapphire': expected exit 2 naming the line" + result.describe())


CASES = {name[len("case_"):].replace("_", "-"): f for name, f in globals().items() if name.startswith("case_")}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--view", required=True)
    parser.add_argument("--shot", required=True)
    parser.add_argument("--pixels", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--shared", help="NACRE_SHARED_ASSETS: the Khronos sample models")
    parser.add_argument("--skip", help="the reason this machine cannot run the case")
    parser.add_argument("case", choices=sorted(CASES))
    args = parser.parse_args()
    args.compare = None
    if args.skip:
        print(f"SKIPPED: {args.case}: {args.skip}")
        return EXIT_SKIP
    return run_case(CASES, args, ViewEnv)


if __name__ == "__main__":
    sys.exit(main())
