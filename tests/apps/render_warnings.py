"""What nacre-shot renders anyway, and says on stderr: an optional extension it does not support,
a BLEND material (drawn opaque), a scene without lights (a default light is added unless
--no-default-light, which leaves an unlit, non-emissive scene black)."""

import re
import sys

from shotlib import check, main, quad_gltf, write_json


def render(env, document, *arguments, output_name="out.png"):
    scene = write_json(env.work / "scene.gltf", document)
    output = env.work / output_name
    result = env.shot_ok(scene, "-o", output, "--size", "32x32", *arguments)
    check(output.exists(), f"nacre-shot exited 0 but wrote no {output}" + result.describe())
    return result, output


def optional_extension(env):
    document, _ = quad_gltf()
    document["extensionsUsed"] = ["EXT_nacre_unheard_of"]
    result, _ = render(env, document)
    check(re.search(r"warning: .*EXT_nacre_unheard_of.*not supported", result.stderr),
          "no warning naming the unsupported optional extension" + result.describe())


def blend(env):
    document, _ = quad_gltf()
    document["materials"][0]["alphaMode"] = "BLEND"
    result, _ = render(env, document)
    check(re.search(r"warning: BLEND .*drawn opaque \(materials\[0\]\)", result.stderr),
          "no warning that BLEND is drawn opaque" + result.describe())


def clean(env):
    """The file the other cases start from warns about nothing, so their warnings are theirs."""
    document, _ = quad_gltf(lights=[{"type": "directional", "intensity": 3}])
    result, _ = render(env, document)
    said = [line for line in result.stderr.splitlines() if not line.startswith("nacre-shot: wrote ")]
    check(not said, "stderr says more than that the file was written" + result.describe())


def radiance_stats(env, image):
    _, _, _, rows = env.pixels(image)
    pixels = [p for row in rows for p in row]
    covered = sum(1 for p in pixels if p[3] > 0)
    largest = max(max(p[:3]) for p in pixels)
    return covered, largest


def default_light(env):
    document, _ = quad_gltf()
    result, output = render(env, document, output_name="lit.exr")
    check(re.search(r"no lights: added one directional light", result.stderr),
          "stderr does not say that a default light was added" + result.describe())
    covered, largest = radiance_stats(env, output)
    check(covered > 0, "the quad covers no pixel")
    check(largest > 0, "the default light lights nothing: the radiance is 0 everywhere")


def no_default_light(env):
    document, _ = quad_gltf()
    result, output = render(env, document, "--no-default-light", output_name="unlit.exr")
    check("added one directional light" not in result.stderr,
          "stderr says a default light was added despite --no-default-light" + result.describe())
    covered, largest = radiance_stats(env, output)
    check(covered > 0, "the quad covers no pixel (alpha = coverage is 0 everywhere)")
    check(largest == 0, f"an unlit scene without emission has radiance up to {largest}, not 0")


CASES = {
    "clean": clean,
    "optional-extension": optional_extension,
    "blend": blend,
    "default-light": default_light,
    "no-default-light": no_default_light,
}

if __name__ == "__main__":
    sys.exit(main(CASES))
