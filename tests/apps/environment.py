"""nacre-shot --env (docs/environment.md): an unreadable map is bad input (exit 2, no image); NaN, Inf
and negative texels are sanitized and counted on stderr; the preprocessing is cached by content (a
second run says the cache served it); a scene without an environment has no environment in --json
and no environment program variant; SH orders and windows reach the report."""

import json
import re

from shotlib import EXIT_BAD_INPUT, TestSkipped, check, main


def write_hdr(path, width, height, texel):
    """A Radiance .hdr (uncompressed RGBE scanlines) whose texel(x, y) gives (r, g, b) floats."""
    import math

    def rgbe(r, g, b):
        v = max(r, g, b)
        if not (v > 1e-32) or math.isnan(v):
            return bytes((0, 0, 0, 0))
        m, e = math.frexp(v)
        scale = m * 256.0 / v
        return bytes((int(r * scale), int(g * scale), int(b * scale), e + 128))

    with open(path, "wb") as out:
        out.write(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n")
        out.write(f"-Y {height} +X {width}\n".encode())
        for y in range(height):
            out.write(b"".join(rgbe(*texel(x, y)) for x in range(width)))


def shot_json(env, *arguments, cache=None):
    output = env.work / "out.png"
    variables = {"NACRE_CACHE_DIR": str(cache or env.work / "cache")}
    result = env.shot_ok(env.asset("analytic/dielectric-r07-point.gltf"), "-o", output, "--size", "48x48", "--json",
                         *arguments, env=variables)
    return json.loads(result.stdout), result


def unreadable(env):
    bad = env.work / "broken.hdr"
    bad.write_bytes(b"#?RADIANCE\nnot really\n")
    output = env.work / "out.png"
    result = env.shot(env.asset("default/default.gltf"), "-o", output, "--env", bad)
    check(result.returncode == EXIT_BAD_INPUT, "an unreadable map must exit 2" + result.describe())
    check(str(bad) in result.stderr, "the message must name the map" + result.describe())
    check(not output.exists(), "no image may be written on bad input")
    missing = env.shot(env.asset("default/default.gltf"), "-o", output, "--env", env.work / "nothere.hdr")
    check(missing.returncode == EXIT_BAD_INPUT and "nothere.hdr" in missing.stderr, missing.describe())


def oiiotool(*arguments):
    """OpenImageIO's command-line tool (openimageio-tools, installed by scripts/install-deps.sh)."""
    import shutil
    import subprocess

    tool = shutil.which("oiiotool")
    if not tool:
        raise TestSkipped("oiiotool not found")
    subprocess.run([tool, *[str(a) for a in arguments]], check=True, capture_output=True)


def sanitized(env):
    # A 32x16 float map of 0.5 with, in its first row: 2 texels of +Inf (6 channels, from 1e30 x 1e30),
    # and in its second row 2 texels of NaN (Inf x 0) and one of (-0.5, 0.5, 0.5).
    w = env.work
    oiiotool("--pattern", "constant:color=0.5,0.5,0.5", "32x16", "3", "-d", "float", "-o", w / "base.exr")
    oiiotool("--pattern", "constant:color=1e30,1e30,1e30", "2x1", "3", "-d", "float", "--mulc", "1e30", "-o", w / "inf.exr")
    oiiotool(w / "inf.exr", "--mulc", "0", "-d", "float", "-o", w / "nan.exr")
    oiiotool("--pattern", "constant:color=-0.5,0.5,0.5", "1x1", "3", "-d", "float", "-o", w / "negative.exr")
    oiiotool(w / "inf.exr", w / "base.exr", "--paste", "+0+0", "-d", "float", "-o", w / "a.exr")
    oiiotool(w / "nan.exr", w / "a.exr", "--paste", "+0+1", "-d", "float", "-o", w / "b.exr")
    oiiotool(w / "negative.exr", w / "b.exr", "--paste", "+5+1", "-d", "float", "-o", w / "sky.exr")
    output = w / "out.exr"
    result = env.shot_ok(env.asset("analytic/dielectric-r07-point.gltf"), "-o", output, "--size", "48x48",
                         "--env", w / "sky.exr", "--env-background", "sharp", env={"NACRE_CACHE_DIR": str(w / "cache")})
    check("13 texel channel(s)" in result.stderr and "6 NaN, 6 +Inf, 0 -Inf, 1 negative" in result.stderr,
          "the sanitized texels must be counted on stderr" + result.describe())
    width, height, channels, rows = env.pixels(output)
    for row in rows:
        for pixel in row:
            check(all(v == v and abs(v) != float("inf") and v >= 0.0 for v in pixel), f"a pixel is not finite: {pixel}")


def cache(env):
    sky = env.work / "sky.hdr"
    write_hdr(sky, 64, 32, lambda x, y: (0.2 + x / 64.0, 0.3, 1.0 - y / 32.0))
    store = env.work / "cache"
    # A sharp background needs the prefiltered cube, so both results are cached.
    first, _ = shot_json(env, "--env", sky, "--env-background", "sharp", cache=store)
    second, _ = shot_json(env, "--env", sky, "--env-background", "sharp", cache=store)
    check(first["environment"]["cache"] == {"sh": False, "prefiltered": False}, f"first run: {first['environment']}")
    check(second["environment"]["cache"] == {"sh": True, "prefiltered": True}, f"second run: {second['environment']}")
    check(any(store.iterdir()), "the cache folder holds nothing")
    # A different map (one texel changed) is not served from the cache.
    write_hdr(sky, 64, 32, lambda x, y: (5.0, 0.3, 1.0) if (x, y) == (3, 3) else (0.2 + x / 64.0, 0.3, 1.0 - y / 32.0))
    third, _ = shot_json(env, "--env", sky, "--env-background", "sharp", cache=store)
    check(third["environment"]["cache"]["sh"] is False, f"a changed map must not hit the cache: {third['environment']}")


def cache_not_writable(env):
    # A cache folder that cannot be made (its parent is a file), as on a machine whose HOME is read-only:
    # the frame still renders, preprocessing the map itself, and stderr says the cache was not written.
    sky = env.work / "sky.hdr"
    write_hdr(sky, 64, 32, lambda x, y: (0.2 + x / 64.0, 0.3, 1.0 - y / 32.0))
    blocker = env.work / "not-a-folder"
    blocker.write_text("")
    for run in ("first", "second"):
        data, result = shot_json(env, "--env", sky, "--env-background", "sharp", cache=blocker / "cache")
        check(data["environment"]["cache"] == {"sh": False, "prefiltered": False}, f"{run} run: {data['environment']}")
        check(re.search(r"nacre-shot: warning: cannot write the environment cache in \S*not-a-folder", result.stderr),
              f"{run} run: no warning about the cache" + result.describe())


def specular_from_sh(env):
    # A smooth sky and a rough scene (roughness 0.7): SH carries the specular term and no cube exists;
    # a sharp background brings the cube back.
    sky = env.work / "sky.hdr"
    write_hdr(sky, 64, 32, lambda x, y: (0.5 + x / 128.0, 0.6, 1.0 - y / 64.0))
    data, _ = shot_json(env, "--env", sky, "--sh-order", "8")
    e = data["environment"]
    check(e["specular"]["source"] == "sh" and e["prefiltered_cube"]["levels"] == 0, f"environment: {e}")
    check(any("ENV_SPECULAR_SH" in v for v in data["variants"]), f"variants: {data['variants']}")
    sharp, _ = shot_json(env, "--env", sky, "--sh-order", "8", "--env-background", "sharp")
    check(sharp["environment"]["specular"]["source"] == "prefiltered", f"environment: {sharp['environment']}")
    check(sharp["environment"]["prefiltered_cube"]["levels"] > 0 and sharp["environment"]["gpu_bytes"] > e["gpu_bytes"],
          f"the cube costs memory: {sharp['environment']}")


def left_out(env):
    data, _ = shot_json(env)
    check(data["environment"] is None, f"no --env: environment must be null, got {data['environment']}")
    check(not any("ENVIRONMENT" in v for v in data["variants"]), f"variants: {data['variants']}")
    sky = env.work / "sky.hdr"
    write_hdr(sky, 32, 16, lambda x, y: (1.0, 1.0, 1.0))
    with_env, _ = shot_json(env, "--env", sky, "--sh-order", "5", "--sh-window", "lanczos")
    e = with_env["environment"]
    check(e["sh_order"] == 5 and e["sh_window"] == "lanczos", f"environment: {e}")
    check(any("HAS_ENVIRONMENT" in v for v in with_env["variants"]), f"variants: {with_env['variants']}")
    check(e["gpu_bytes"] > 0 and e["preprocess_ms"] > 0, f"environment: {e}")


if __name__ == "__main__":
    raise SystemExit(main({"unreadable": unreadable, "sanitized": sanitized, "cache": cache,
                           "cache-not-writable": cache_not_writable,
                           "specular-from-sh": specular_from_sh, "left-out": left_out}))
