"""Tests of nacre-view as a program, in scripted mode (--frames N --screenshot FILE [--script FILE]):
its screenshot equals nacre-shot's image of the same scene, camera, size and options; a scripted
orbit changes the image and R resets it; the G-buffer views show the channels; bad input exits 2.
CTest runs each case under `xvfb-run -a` (tests/view/CMakeLists.txt). Python 3 standard library only;
the shared helpers are tests/apps/shotlib.py."""

import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "apps"))
from shotlib import (EXIT_BAD_INPUT, EXIT_NO_CONTEXT, EXIT_OK, EXIT_SKIP, Env, TestFailure, TestSkipped,  # noqa: E402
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

    def view(self, *arguments, env=None, timeout=120):
        command = [self.view_path, *[str(a) for a in arguments]]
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
        self.shot_ok(scene, "-o", output, "--size", SIZE, *arguments)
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
    """nacre-shot's options mean the same in the viewer: exposure, tone mapping, framing camera."""
    check_matches_shot(env, env.asset(DEFAULT), "--exposure", "1.5", "--tonemap", "aces")
    # No glTF camera: both frame the scene the same way; a point light in front of the quad.
    document, _ = quad_gltf(camera=False, lights=[{"type": "point", "intensity": 0.6, "color": [1, 0.9, 0.8]}])
    check_matches_shot(env, write_json(env.work / "quad.gltf", document), "--tonemap", "none")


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


CASES = {name[len("case_"):].replace("_", "-"): f for name, f in globals().items() if name.startswith("case_")}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--view", required=True)
    parser.add_argument("--shot", required=True)
    parser.add_argument("--pixels", required=True)
    parser.add_argument("--source", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--skip", help="the reason this machine cannot run the case")
    parser.add_argument("case", choices=sorted(CASES))
    args = parser.parse_args()
    args.compare = None
    if args.skip:
        print(f"SKIPPED: {args.case}: {args.skip}")
        return EXIT_SKIP
    work = Path(args.work) / args.case
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    try:
        CASES[args.case](ViewEnv(args, work))
    except TestFailure as failure:
        print(f"FAIL: {args.case}: {failure}", file=sys.stderr)
        return 1
    except TestSkipped as reason:
        print(f"SKIPPED: {args.case}: {reason}")
        return EXIT_SKIP
    print(f"PASS: {args.case}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
