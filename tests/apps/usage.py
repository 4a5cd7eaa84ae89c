"""nacre-shot on command lines it cannot understand: exit 2, a message naming the option and why,
the usage text, and no output file. `control` is the same command line with nothing wrong."""

import re
import sys

from shotlib import EXIT_BAD_INPUT, check, main, quad_gltf, write_json


def scene(env):
    document, _ = quad_gltf()
    return write_json(env.work / "quad.gltf", document)


def expect_usage(env, output_name, pattern, *arguments):
    output = env.work / output_name
    result = env.shot(scene(env), "-o", output, "--size", "32x32", *arguments)
    check(result.returncode == EXIT_BAD_INPUT, f"expected exit {EXIT_BAD_INPUT}" + result.describe())
    check(re.search(pattern, result.stderr), f"the message does not say /{pattern}/" + result.describe())
    check("usage: nacre-shot" in result.stderr, "no usage text on stderr" + result.describe())
    check(result.stdout == "", "stdout is not empty" + result.describe())
    check(not output.exists(), f"{output} was written although the command line was rejected")


def control(env):
    output = env.work / "out.png"
    env.shot_ok(scene(env), "-o", output, "--size", "32x32")
    check(output.exists(), f"nacre-shot exited 0 but wrote no {output}")


CASES = {
    "control": control,
    "unknown-option": lambda env: expect_usage(env, "out.png", r"unknown option '--frobnicate'", "--frobnicate"),
    "size-zero": lambda env: expect_usage(env, "out.png", r"--size: .*got '0'", "--size", "0x10"),
    "size-missing-value": lambda env: expect_usage(env, "out.png", r"--size: missing value", "--size"),
    "output-jpg": lambda env: expect_usage(env, "out.jpg", r"-o: the output must end in \.png or \.exr"),
    "aov-unknown": lambda env: expect_usage(env, "out.exr", r"--aov: expected position.*got 'foo'", "--aov", "foo"),
    "aov-png": lambda env: expect_usage(env, "out.png", r"--aov .*must be \.exr", "--aov", "normal"),
    "forward-aov": lambda env: expect_usage(env, "out.exr", r"--aov reads the G-buffer", "--forward", "--aov", "normal"),
    "light-culling-unknown": lambda env: expect_usage(env, "out.png", r"--light-culling: expected auto, tiled, none or volumes, got 'stencil'",
                                                      "--light-culling", "stencil"),
}

if __name__ == "__main__":
    sys.exit(main(CASES))
