"""nacre-shot --json (README "nacre-shot"): stdout holds exactly one JSON object with the frame's
timings and counts; with --repeat N every timing is {"median", "min", "max"}; messages stay on
stderr."""

import json
import sys

from shotlib import TestFailure, check, finite_positive, main, quad_gltf, write_json

TIMINGS = ("load_ms", "upload_ms")
# A PNG of more than one sample (8 by default) sums its jittered frames and resolves their mean: a
# deferred frame adds itself to the sum in its lighting pass, a forward frame by a pass of its own.
SAMPLE_PASSES = ["sample_resolve"]
FORWARD_SAMPLE_PASSES = ["sample_accumulate", "sample_resolve"]


def report(env, *arguments, scene=None):
    scene = scene or env.asset("default/default.gltf")
    output = env.work / "out.png"
    result = env.shot_ok(scene, "-o", output, "--size", "64x48", "--json", *arguments)
    check(output.exists(), f"nacre-shot --json wrote no {output}")
    try:
        data = json.loads(result.stdout)  # fails on anything but one JSON value
    except json.JSONDecodeError as error:
        raise TestFailure(f"stdout is not one JSON object: {error}" + result.describe())
    check(isinstance(data, dict), "the JSON is not an object" + result.describe())
    return data, result


def check_counts(data):
    """default.gltf: 15 spheres, the cube and the ground; a sun, a point and a spot light."""
    check(isinstance(data.get("draw_calls"), int) and data["draw_calls"] > 0, f"draw_calls: {data.get('draw_calls')}")
    check(isinstance(data.get("triangles"), int) and data["triangles"] > 0, f"triangles: {data.get('triangles')}")
    objects, lights = data.get("objects", {}), data.get("lights", {})
    check(objects.get("total") == 17 and 0 < objects.get("visible", 0) <= 17, f"objects: {objects}")
    check(lights.get("total") == 3 and lights.get("shaded") == 3, f"lights: {lights}")
    for key in TIMINGS:
        check(finite_positive(data.get(key)), f"{key} is not a positive finite number: {data.get(key)}")
    passes = data.get("passes")
    check(isinstance(passes, list) and passes, f"passes: {passes}")
    names = [p.get("name") for p in passes]
    check("gbuffer" in names and "lighting" in names, f"pass names: {names}")
    return passes


def single(env):
    data, _ = report(env)
    passes = check_counts(data)
    check(data.get("frames") == 1, f"frames: {data.get('frames')}, expected 1")
    for key in ("frame_ms", "cull_ms"):
        check(finite_positive(data.get(key)), f"{key}: {data.get(key)}")
    for p in passes:
        for key in ("gpu_ms", "cpu_ms"):
            check(finite_positive(p.get(key)), f"pass {p.get('name')}: {key} = {p.get(key)}")


def check_summary(where, value):
    check(isinstance(value, dict) and set(value) == {"median", "min", "max"},
          f"{where} is not {{median, min, max}}: {value}")
    check(all(finite_positive(value[k]) for k in value), f"{where} has a value not positive and finite: {value}")
    check(value["min"] <= value["median"] <= value["max"], f"{where}: not min <= median <= max: {value}")


def repeat(env):
    data, _ = report(env, "--repeat", "3")
    passes = check_counts(data)
    check(data.get("frames") == 3, f"frames: {data.get('frames')}, expected 3")
    check_summary("frame_ms", data.get("frame_ms"))
    check_summary("cull_ms", data.get("cull_ms"))
    for p in passes:
        for key in ("gpu_ms", "cpu_ms"):
            check_summary(f"pass {p.get('name')} {key}", p.get(key))


def messages_on_stderr(env):
    """A scene without lights: the default-light message goes to stderr, stdout stays pure JSON."""
    document, _ = quad_gltf()
    _, result = report(env, scene=write_json(env.work / "quad.gltf", document))
    check("added one directional light" in result.stderr, "the default-light message is missing" + result.describe())


def forward(env):
    """--forward: "path" says so, one "forward" pass draws (no G-buffer, no lighting pass)."""
    data, _ = report(env, "--forward")
    check(data.get("path") == "forward", f"path: {data.get('path')}, expected forward")
    names = [p.get("name") for p in data.get("passes", [])]
    check(names == ["forward", *FORWARD_SAMPLE_PASSES], f"pass names: {names}, expected forward and the samples' passes")
    check(data.get("lights", {}).get("per_pixel", {}).get("max") == 3, f"lights: {data.get('lights')}")
    deferred, _ = report(env)
    check(deferred.get("path") == "deferred", f"path without --forward: {deferred.get('path')}")


def light_volumes(env):
    """--light-culling volumes: a "light_volumes" pass and a "resolve" pass, culling "volumes", lights per
    pixel null (the stencil decides per pixel); tiled names "light_cull" and counts lights per pixel."""
    data, _ = report(env, "--light-culling", "volumes")
    lights = data.get("lights", {})
    check(lights.get("culling") == "volumes", f"lights: {lights}")
    check("per_pixel" in lights and lights["per_pixel"] is None, f"per_pixel: {lights.get('per_pixel')}")
    names = [p.get("name") for p in data.get("passes", [])]
    check(names[:4] == ["gbuffer", "lighting", "light_volumes", "resolve"], f"pass names: {names}")
    tiled, _ = report(env, "--light-culling", "tiled")
    check(tiled.get("lights", {}).get("culling") == "tiled", f"lights: {tiled.get('lights')}")
    check("light_cull" in [p.get("name") for p in tiled.get("passes", [])], f"passes: {tiled.get('passes')}")
    check(tiled["lights"]["per_pixel"]["mean"] > 0, f"per_pixel: {tiled['lights']['per_pixel']}")


def samples(env):
    """--samples: "samples" and the samples' passes and memory; the counts are one frame's (the sums of
    the times: tests/render/FrameStatsTest.cpp)."""
    one, _ = report(env, "--samples", "1")
    four, _ = report(env, "--samples", "4")
    default, _ = report(env)
    check(one.get("samples") == 1 and four.get("samples") == 4 and default.get("samples") == 8,
          f"samples: {one.get('samples')}, {four.get('samples')}, {default.get('samples')}; expected 1, 4, 8")
    one_names = [p["name"] for p in one["passes"]]
    four_names = [p["name"] for p in four["passes"]]
    check(not set(SAMPLE_PASSES) & set(one_names), f"one sample has sample passes: {one_names}")
    check(four_names == one_names + SAMPLE_PASSES, f"passes of 4 samples: {four_names}")
    check(one["memory_bytes"]["samples"] == 0, f"one sample allocated {one['memory_bytes']['samples']} bytes")
    # The RGBA32F sum and the 8-bit resolve target of 64x48 pixels.
    check(four["memory_bytes"]["samples"] == 64 * 48 * (16 + 4), f"samples memory: {four['memory_bytes']}")
    check(four["triangles"] == one["triangles"] and four["draw_calls"] == one["draw_calls"],
          f"counts: {four['triangles']}, {four['draw_calls']} against one sample's {one['triangles']}, "
          f"{one['draw_calls']}")

CASES = {"samples": samples, "single": single, "repeat": repeat, "messages-on-stderr": messages_on_stderr, "forward": forward,
         "light-volumes": light_volumes}

if __name__ == "__main__":
    sys.exit(main(CASES))
