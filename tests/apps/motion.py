"""Motion in nacre-shot (docs/motion.md): an analytic skin and an analytic morph checked through the
position AOV at --time against the shapes computed here, the skin with 4 and with 8 influences, a
skinned scene 10^6 m from the origin rendering as it does at the origin, --time-range sequences
(one context, frames equal to single --time shots), --json's motion section, and the command lines
nacre-shot refuses."""

import base64
import json
import math
import struct
import sys

from shotlib import EXIT_BAD_INPUT, TestFailure, check, main, write_json

SIZE = 64
# The strip: x from 0 to 2 in steps of 0.25, y from 0 to STRIP_HEIGHT, z = 0, facing +Z. The vertices
# with x <= 1 follow joint 0 (at the origin), the others joint 1 (at x = 1), which turns about -Y by
# BEND_DEGREES over one second (LINEAR: half of it at t = 0.5), lifting the strip's far half toward
# the camera: there z = (x - 1) tan(angle).
STRIP_COLUMNS = 9
STRIP_HEIGHT = 0.5
BEND_DEGREES = 60.0
# The orthographic camera looks down -Z from z = 5 over the strip's middle.
CAMERA = {"type": "orthographic", "orthographic": {"xmag": 1.25, "ymag": 1.25, "znear": 0.1, "zfar": 20}}
CAMERA_AT = (1.0, 0.25, 5.0)


class Buffer:
    def __init__(self):
        self.data = b""
        self.views = []
        self.accessors = []

    def add(self, values, fmt, component_type, count, kind, minmax=None):
        offset = len(self.data)
        raw = b"".join(struct.pack("<" + fmt, *v) if isinstance(v, tuple) else struct.pack("<" + fmt, v)
                       for v in values)
        self.data += raw + b"\0" * (-len(raw) % 4)
        self.views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(raw)})
        accessor = {"bufferView": len(self.views) - 1, "componentType": component_type, "count": count, "type": kind}
        if minmax:
            accessor["min"], accessor["max"] = minmax
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def floats(self, vectors, kind):
        n = {"SCALAR": 1, "VEC3": 3, "VEC4": 4, "MAT4": 16}[kind]
        minmax = None
        if kind == "VEC3":
            minmax = ([min(v[i] for v in vectors) for i in range(3)], [max(v[i] for v in vectors) for i in range(3)])
        if kind == "SCALAR":
            minmax = ([min(vectors)], [max(vectors)])
        return self.add(vectors, "f" if n == 1 else f"{n}f", 5126, len(vectors), kind, minmax)

    def document(self, document):
        document["buffers"] = [{"byteLength": len(self.data),
                                "uri": "data:application/octet-stream;base64," + base64.b64encode(self.data).decode()}]
        document["bufferViews"] = self.views
        document["accessors"] = self.accessors
        return document


def strip_vertices():
    positions, joints = [], []
    for row in (0.0, STRIP_HEIGHT):
        for column in range(STRIP_COLUMNS):
            x = 2.0 * column / (STRIP_COLUMNS - 1)
            positions.append((x, row, 0.0))
            joints.append(0 if x <= 1.0 else 1)
    indices = []
    for c in range(STRIP_COLUMNS - 1):
        a, b, d, e = c, c + 1, STRIP_COLUMNS + c, STRIP_COLUMNS + c + 1
        indices += [a, b, e, a, e, d]
    return positions, joints, indices


def bend_quaternion(degrees):
    # About -Y: +X turns toward +Z.
    half = math.radians(degrees) / 2
    return (0.0, -math.sin(half), 0.0, math.cos(half))


def skinned_strip(eight_influences=False, origin=(0.0, 0.0, 0.0)):
    """The strip, its two-joint skin, the bend animation, and the camera; everything under a root node
    at `origin`."""
    buffer = Buffer()
    positions, joints, indices = strip_vertices()
    normals = [(0.0, 0.0, 1.0)] * len(positions)
    attributes = {"POSITION": buffer.floats(positions, "VEC3"), "NORMAL": buffer.floats(normals, "VEC3")}
    if eight_influences:
        # Five distinct joints a vertex, a fifth of its weight each, over both sets: its own joint (0 or 1)
        # and the four joints that ride on it (skin joints 2-5 on the root, 6-9 on the tip, at the same
        # place). Left out, the second set's fifth would be missing: the strip would shrink.
        riders = lambda j: [2, 3, 4, 5] if j == 0 else [6, 7, 8, 9]
        attributes["JOINTS_0"] = buffer.add([(j, *riders(j)[:3]) for j in joints], "4B", 5121, len(joints), "VEC4")
        attributes["WEIGHTS_0"] = buffer.floats([(0.2, 0.2, 0.2, 0.2)] * len(joints), "VEC4")
        attributes["JOINTS_1"] = buffer.add([(riders(j)[3], 0, 0, 0) for j in joints], "4B", 5121, len(joints), "VEC4")
        attributes["WEIGHTS_1"] = buffer.floats([(0.2, 0.0, 0.0, 0.0)] * len(joints), "VEC4")
    else:
        attributes["JOINTS_0"] = buffer.add([(j, 0, 0, 0) for j in joints], "4B", 5121, len(joints), "VEC4")
        attributes["WEIGHTS_0"] = buffer.floats([(1.0, 0.0, 0.0, 0.0)] * len(joints), "VEC4")
    index_accessor = buffer.add(indices, "H", 5123, len(indices), "SCALAR")
    identity = (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)
    at_one = (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 1)
    inverse_bind = buffer.floats([identity, at_one] + ([identity] * 4 + [at_one] * 4 if eight_influences else []),
                                 "MAT4")
    times = buffer.floats([0.0, 1.0], "SCALAR")
    rotations = buffer.floats([bend_quaternion(0.0), bend_quaternion(BEND_DEGREES)], "VEC4")
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [4]}],
        "nodes": [
            {"name": "strip", "mesh": 0, "skin": 0},
            {"name": "root", "children": [2]},
            {"name": "tip", "translation": [1.0, 0.0, 0.0]},
            {"name": "camera", "camera": 0, "translation": list(CAMERA_AT)},
            {"name": "origin", "translation": list(origin), "children": [0, 1, 3]},
        ],
        "meshes": [{"primitives": [{"attributes": attributes, "indices": index_accessor, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1], "metallicFactor": 0},
                       "doubleSided": True}],
        "skins": [{"joints": [1, 2] + (list(range(5, 13)) if eight_influences else []),
                   "inverseBindMatrices": inverse_bind}],
        "animations": [{"name": "bend",
                        "samplers": [{"input": times, "output": rotations}],
                        "channels": [{"sampler": 0, "target": {"node": 2, "path": "rotation"}}]}],
        "cameras": [CAMERA],
    }
    if eight_influences:
        # Nodes 5-8 ride on the root (node 1), 9-12 on the tip (node 2), at their joint's place.
        document["nodes"] += [{"name": f"rider{i}"} for i in range(8)]
        document["nodes"][1]["children"] = [2, 5, 6, 7, 8]
        document["nodes"][2]["children"] = [9, 10, 11, 12]
    return buffer.document(document)


def morphed_quad():
    """A unit quad at z = 0 whose one morph target lifts it by 1; its weight goes from 0 to 1 in a second."""
    buffer = Buffer()
    positions = [(0.5, 0.0, 0.0), (1.5, 0.0, 0.0), (1.5, 0.5, 0.0), (0.5, 0.5, 0.0)]
    attributes = {"POSITION": buffer.floats(positions, "VEC3"),
                  "NORMAL": buffer.floats([(0.0, 0.0, 1.0)] * 4, "VEC3")}
    target = {"POSITION": buffer.floats([(0.0, 0.0, 1.0)] * 4, "VEC3")}
    index_accessor = buffer.add([0, 1, 2, 0, 2, 3], "H", 5123, 6, "SCALAR")
    times = buffer.floats([0.0, 1.0], "SCALAR")
    weights = buffer.floats([0.0, 1.0], "SCALAR")
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"name": "quad", "mesh": 0}, {"camera": 0, "translation": list(CAMERA_AT)}],
        "meshes": [{"primitives": [{"attributes": attributes, "indices": index_accessor, "targets": [target]}],
                    "weights": [0.0]}],
        "animations": [{"name": "lift",
                        "samplers": [{"input": times, "output": weights}],
                        "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}]}],
        "cameras": [CAMERA],
    }
    return buffer.document(document)


def instanced_quads(offsets):
    """EXT_mesh_gpu_instancing: one unit quad (x, y in [-0.5, 0.5]) drawn at each of `offsets` (x), the
    second instance mirrored (scale -1 on x: its own draw, one winding a draw), seen by the
    orthographic camera at x = 0."""
    buffer = Buffer()
    positions = [(-0.5, -0.5, 0.0), (0.5, -0.5, 0.0), (0.5, 0.5, 0.0), (-0.5, 0.5, 0.0)]
    attributes = {"POSITION": buffer.floats(positions, "VEC3"),
                  "NORMAL": buffer.floats([(0.0, 0.0, 1.0)] * 4, "VEC3")}
    index_accessor = buffer.add([0, 1, 2, 0, 2, 3], "H", 5123, 6, "SCALAR")
    translations = buffer.floats([(x, 0.0, 0.0) for x in offsets], "VEC3")
    scales = buffer.floats([(-1.0 if i == 1 else 1.0, 1.0, 1.0) for i in range(len(offsets))], "VEC3")
    document = {
        "asset": {"version": "2.0"},
        "extensionsUsed": ["EXT_mesh_gpu_instancing"],
        "extensionsRequired": ["EXT_mesh_gpu_instancing"],
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0, "extensions": {"EXT_mesh_gpu_instancing": {
                      "attributes": {"TRANSLATION": translations, "SCALE": scales}}}},
                  {"camera": 0, "translation": [0.0, 0.0, 5.0]}],
        "meshes": [{"primitives": [{"attributes": attributes, "indices": index_accessor,
                                    "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"metallicFactor": 0}, "doubleSided": True}],
        "cameras": [{"type": "orthographic", "orthographic": {"xmag": 1.0, "ymag": 1.0, "znear": 0.1, "zfar": 20}}],
    }
    return buffer.document(document)


def instancing(env):
    """Each instance is culled as an object, the visible ones of a node drawn together: of instances at
    x = -10, 0 (mirrored), 0.75, 10 and 20, the camera (x in [-1, 1]) sees the two near the middle, drawn
    in two draws (the mirrored one apart) of one quad each; the image shows both."""
    scene = write_json(env.work / "instances.gltf", instanced_quads([-10.0, 0.0, 0.75, 10.0, 20.0]))
    result = env.shot_ok(scene, "-o", env.work / "out.exr", "--size", f"{SIZE}x{SIZE}", "--json")
    report = json.loads(result.stdout)
    check(report["triangles"] == 4, f"{report['triangles']} triangles drawn, expected 4 (2 visible instances)")
    # draw_calls counts the lighting pass's full-screen triangle too.
    check(report["draw_calls"] == 2 + 1, f"{report['draw_calls']} draw calls, expected 2 and the lighting pass's")
    pixels = covered(env, env.work / "out.exr")
    # Both quads: x in [-0.5, 1.25], cut at the image's right edge x = 1, and the middle half of its height.
    check(abs(len(pixels) / (SIZE * SIZE) - 1.5 / 2.0 * 0.5) < 0.02, f"{len(pixels)} pixels covered")
    # Without the mirrored one they are one run: one instanced draw of 3 quads when the camera is wide.
    wide = instanced_quads([0.0, 40.0, 0.75, 1.5])
    wide["cameras"][0]["orthographic"]["xmag"] = 4.0
    scene = write_json(env.work / "wide.gltf", wide)
    # One sample: the instance at 1.5 touches the frustum's right plane (x = 1: the square image keeps
    # ymag), which a jittered sample's frustum, a fraction of a pixel to the left, leaves outside.
    report = json.loads(env.shot_ok(scene, "-o", env.work / "wide.png", "--size", f"{SIZE}x{SIZE}", "--json",
                                    "--samples", "1").stdout)
    check(report["triangles"] == 6 and report["draw_calls"] == 1 + 1,
          f"{report['triangles']} triangles in {report['draw_calls']} draws, expected 6 in 1")


def covered(env, image):
    _, _, _, rows = env.pixels(image)
    return [(x, y, p) for y, row in enumerate(rows) for x, p in enumerate(row) if p[3] == 1.0]


def position_aov(env, scene, name, *arguments):
    output = env.work / name
    env.shot_ok(scene, "-o", output, "--size", f"{SIZE}x{SIZE}", "--aov", "position", *arguments)
    return covered(env, output)


def check_bent_strip(pixels, degrees, origin=(0.0, 0.0, 0.0), what="strip"):
    """Every covered pixel lies on the strip bent by `degrees`: z = 0 over its first half, z = (x - 1) tan
    over its second; the second half ends at x = 1 + cos(angle)."""
    check(len(pixels) > SIZE * SIZE // 20, f"{what}: only {len(pixels)} pixels covered")
    slope = math.tan(math.radians(degrees))
    far_end = 1.0 + math.cos(math.radians(degrees))
    reach = 0.0
    for x, y, p in pixels:
        px, py, pz = p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]
        expected = 0.0 if px <= 1.0 else (px - 1.0) * slope
        check(abs(pz - expected) < 2e-3,
              f"{what} at {degrees} degrees: pixel ({x},{y}) at {p[:3]} has z {pz:.5f}, the bent strip {expected:.5f}")
        check(-1e-3 <= py <= STRIP_HEIGHT + 1e-3, f"{what}: pixel ({x},{y}) at y = {py}, off the strip")
        check(px <= far_end + 1e-3, f"{what}: pixel ({x},{y}) at x = {px}, beyond the bent end {far_end:.4f}")
        reach = max(reach, px)
    # The image's pixels are 2.5 / 64 = 0.039 wide: the farthest covered one is within two of the end.
    check(reach > far_end - 0.08, f"{what}: the strip reaches x = {reach:.4f}, its bent end is at {far_end:.4f}")


def skin_bend(env):
    scene = write_json(env.work / "strip.gltf", skinned_strip())
    check_bent_strip(position_aov(env, scene, "rest.exr"), 0.0, what="rest pose")
    for time in (0.5, 1.0, 3.0):  # 3.0: after the last key, clamped to it
        degrees = BEND_DEGREES * min(time, 1.0)
        check_bent_strip(position_aov(env, scene, f"t{time}.exr", "--time", str(time)), degrees,
                         what=f"--time {time}")


def skin_eight_influences(env):
    """JOINTS_1 / WEIGHTS_1 carry half of each vertex's weight: left out, the strip would shrink."""
    scene = write_json(env.work / "strip8.gltf", skinned_strip(eight_influences=True))
    check_bent_strip(position_aov(env, scene, "t05.exr", "--time", "0.5"), BEND_DEGREES / 2, what="8 influences")


def morph_lift(env):
    scene = write_json(env.work / "quad.gltf", morphed_quad())
    for time, height in ((0.0, 0.0), (0.5, 0.5), (0.25, 0.25), (2.0, 1.0)):
        pixels = position_aov(env, scene, f"t{time}.exr", "--time", str(time))
        check(len(pixels) > SIZE * SIZE // 20, f"--time {time}: only {len(pixels)} pixels covered")
        for x, y, p in pixels:
            check(abs(p[2] - height) < 1e-5, f"--time {time}: pixel ({x},{y}) at height {p[2]}, expected {height}")


def far_from_origin(env):
    """The same animated skinned scene at the origin and 10^6 m away on every axis, at --time 0.5: the
    images agree within one 8-bit step (everything is camera-relative, composed in double)."""
    near = write_json(env.work / "near.gltf", skinned_strip())
    far = write_json(env.work / "far.gltf", skinned_strip(origin=(1e6, -1e6, 1e6)))
    images = []
    for scene, name in ((near, "near.png"), (far, "far.png")):
        env.shot_ok(scene, "-o", env.work / name, "--size", f"{SIZE}x{SIZE}", "--time", "0.5")
        images.append(env.pixels(env.work / name)[3])
    worst = max(abs(a - b) for row_a, row_b in zip(*images) for pa, pb in zip(row_a, row_b) for a, b in zip(pa, pb))
    check(worst <= 1.0 / 255.0 + 1e-9, f"far from the origin the image differs by {worst * 255:.1f}/255")
    check(sum(1 for row in images[0] for p in row if p[3] > 0) > SIZE * SIZE // 20, "the strip is not in view")


def sequence(env):
    """--time-range 0:1 --fps 4: five frames, 0 to 4, each equal to a --time shot of its time, and --json
    reports the sequence and the BVH refit of its poses."""
    scene = write_json(env.work / "strip.gltf", skinned_strip())
    result = env.shot_ok(scene, "-o", env.work / "frame_###.png", "--size", f"{SIZE}x{SIZE}", "--time-range", "0:1",
                         "--fps", "4", "--json")
    for frame in range(5):
        check((env.work / f"frame_{frame:03d}.png").exists(), f"no frame_{frame:03d}.png" + result.describe())
    check(not (env.work / "frame_005.png").exists(), "a sixth frame was written")
    report = json.loads(result.stdout)
    motion = report["motion"]
    check(motion["times"] == {"first": 0.0, "last": 1.0, "count": 5}, f"motion.times: {motion['times']}")
    check(isinstance(motion["refit_ms"], float) and motion["refit_ms"] >= 0.0, f"refit_ms: {motion['refit_ms']}")
    check(motion["skinned_drawables"] == 1, f"skinned_drawables: {motion['skinned_drawables']}")
    env.shot_ok(scene, "-o", env.work / "single.png", "--size", f"{SIZE}x{SIZE}", "--time", "0.5")
    same = env.pixels(env.work / "single.png")[3] == env.pixels(env.work / "frame_002.png")[3]
    check(same, "frame 2 of the sequence (t = 0.5) differs from a --time 0.5 shot")
    changed = env.pixels(env.work / "frame_000.png")[3] != env.pixels(env.work / "frame_004.png")[3]
    check(changed, "the first and last frames are the same: nothing moved")


def json_report(env):
    scene = write_json(env.work / "strip.gltf", skinned_strip())
    result = env.shot_ok(scene, "-o", env.work / "out.png", "--size", f"{SIZE}x{SIZE}", "--time", "0.5", "--json")
    motion = json.loads(result.stdout)["motion"]
    check(motion["animations"] == [{"name": "bend", "start": 0.0, "end": 1.0}], f"animations: {motion['animations']}")
    check(motion["times"] == [0.5] and motion["animation"] == "all", f"motion: {motion}")
    check(motion["skins"] == 1 and motion["morphed_drawables"] == 0, f"motion: {motion}")
    check(isinstance(motion["refit_ms"], float), f"refit_ms: {motion['refit_ms']}")
    still = env.shot_ok(env.work / "strip.gltf", "-o", env.work / "rest.png", "--size", "16x16", "--json")
    check(json.loads(still.stdout)["motion"]["refit_ms"] is None, "the rest pose measured a refit it did not do")


def refused(env, pattern, *arguments, scene=None, output="out.png"):
    import re
    scene = scene or write_json(env.work / "strip.gltf", skinned_strip())
    result = env.shot(scene, "-o", env.work / output, "--size", "16x16", *arguments)
    check(result.returncode == EXIT_BAD_INPUT, f"expected exit {EXIT_BAD_INPUT}" + result.describe())
    check(re.search(pattern, result.stderr), f"the message does not say /{pattern}/" + result.describe())
    check(not list(env.work.glob("*.png")), "an image was written although nacre-shot refused")


CASES = {
    "skin-bend": skin_bend,
    "skin-eight-influences": skin_eight_influences,
    "morph-lift": morph_lift,
    "far-from-origin": far_from_origin,
    "sequence": sequence,
    "json": json_report,
    "instancing": instancing,
    "unknown-animation": lambda env: refused(env, r'no animation "walk" in .*strip\.gltf: it has 0 "bend"',
                                             "--animation", "walk", "--time", "1"),
    "animation-without-time": lambda env: refused(env, r"--animation chooses what plays at --time", "--animation", "0"),
    "sequence-without-frame-number": lambda env: refused(env, r"-o must name them with a run of #",
                                                         "--time-range", "0:1"),
    "time-and-range": lambda env: refused(env, r"leave out one of them", "--time", "0", "--time-range", "0:1",
                                          output="f_#.png"),
}

if __name__ == "__main__":
    sys.exit(main(CASES))
