"""nacre-shot on bad input (README "Exit status"): exit 2, a message naming the file and what is
wrong, and no output file. Each case writes its own tiny file; `control` renders the unbroken file
every case starts from, so a case fails because of what it breaks and nothing else."""

import copy
import re
import sys

from shotlib import EXIT_BAD_INPUT, check, glb_bytes, main, quad_gltf, write_json


def expect_bad_input(env, scene, pattern, *extra, variables=None):
    """Runs nacre-shot SCENE -o OUT.png; requires exit 2, stderr naming SCENE and matching pattern,
    and no OUT.png."""
    output = env.work / "out.png"
    check(not output.exists(), f"{output} exists before the run")
    result = env.shot(scene, "-o", output, "--size", "32x32", *extra, env=variables)
    check(result.returncode == EXIT_BAD_INPUT, f"expected exit {EXIT_BAD_INPUT} (bad input)" + result.describe())
    check(str(scene) in result.stderr, f"the message does not name the file {scene}" + result.describe())
    check(re.search(pattern, result.stderr), f"the message does not say /{pattern}/" + result.describe())
    check(not output.exists(), f"{output} was written although the input was rejected" + result.describe())


def base():
    document, _ = quad_gltf()
    return document


def control(env):
    scene = write_json(env.work / "quad.gltf", base())
    output = env.work / "out.png"
    result = env.shot_ok(scene, "-o", output, "--size", "32x32")
    check(output.exists(), f"nacre-shot exited 0 but wrote no {output}" + result.describe())


def missing_file(env):
    expect_bad_input(env, env.work / "no-such-scene.gltf", r"file not found")


def malformed_json(env):
    scene = env.work / "malformed.gltf"
    scene.write_text('{"asset": {"version": "2.0"}, "meshes": [')
    expect_bad_input(env, scene, r"malformed JSON")


def glb_bad_magic(env):
    scene = env.work / "bad-magic.glb"
    scene.write_bytes(b"glTX" + glb_bytes(base())[4:])
    expect_bad_input(env, scene, r"bad magic")


def glb_truncated(env):
    scene = env.work / "truncated.glb"
    whole = glb_bytes(base())
    scene.write_bytes(whole[:len(whole) // 2])
    expect_bad_input(env, scene, r"GLB truncated")


def accessor_outside_view(env):
    document = base()
    document["accessors"][0]["count"] = 100  # 1200 bytes of positions in a 48-byte view
    expect_bad_input(env, write_json(env.work / "accessor.gltf", document),
                     r"buffer view has 48.*accessors\[0\]")


def index_out_of_range(env):
    document, _ = quad_gltf(indices=(0, 1, 2, 0, 2, 7))  # 4 vertices
    expect_bad_input(env, write_json(env.work / "index.gltf", document),
                     r"index value 7 .*>= the vertex count 4")


def texture_out_of_range(env):
    document = base()
    document["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 3}
    expect_bad_input(env, write_json(env.work / "texture.gltf", document),
                     r"texture index 3 out of range.*baseColorTexture")


def required_extension(env):
    document = base()
    document["extensionsUsed"] = document["extensionsRequired"] = ["EXT_nacre_unknown"]
    expect_bad_input(env, write_json(env.work / "required.gltf", document),
                     r"required extension EXT_nacre_unknown is not supported")


def image_decode(env):
    document = base()
    document["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    document["textures"] = [{"source": 0}]
    document["images"] = [{"uri": "garbage.png"}]
    # A PNG signature followed by garbage: the decoder gets past the magic and then fails.
    (env.work / "garbage.png").write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(range(256)) * 4)
    expect_bad_input(env, write_json(env.work / "image.gltf", document),
                     r'cannot decode image "garbage.png".*images\[0\]')


def uri_escape(env):
    document, data = quad_gltf(uri="../quad.bin")
    # The escaping file exists and is valid: only the confinement can reject it.
    (env.work / "quad.bin").write_bytes(data)
    expect_bad_input(env, write_json(env.work / "model" / "escape.gltf", document),
                     r"'\.\./quad\.bin' is refused: path escapes the model's folder")


def scene_index(env):
    expect_bad_input(env, write_json(env.work / "quad.gltf", base()), r"scene index 5 out of range", "--scene", "5")


def camera_index(env):
    expect_bad_input(env, write_json(env.work / "quad.gltf", base()), r"camera 7 does not exist", "--camera", "7")


def camera_index_without_context(env):
    """The camera is checked before a GL context is made: bad input (2), not no context (3)."""
    no_gl = {"__EGL_VENDOR_LIBRARY_FILENAMES": "/nonexistent.json", "MESA_GL_VERSION_OVERRIDE": "3.3"}
    expect_bad_input(env, write_json(env.work / "quad.gltf", base()), r"camera 7 does not exist", "--camera", "7",
                     variables=no_gl)


CASES = {
    "control": control,
    "missing-file": missing_file,
    "malformed-json": malformed_json,
    "glb-bad-magic": glb_bad_magic,
    "glb-truncated": glb_truncated,
    "accessor-outside-view": accessor_outside_view,
    "index-out-of-range": index_out_of_range,
    "texture-out-of-range": texture_out_of_range,
    "required-extension": required_extension,
    "image-decode": image_decode,
    "uri-escape": uri_escape,
    "scene-index": scene_index,
    "camera-index": camera_index,
    "camera-index-without-context": camera_index_without_context,
}

if __name__ == "__main__":
    sys.exit(main(CASES))
