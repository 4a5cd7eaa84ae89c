"""glTF's points and lines (docs/motion.md, "Primitive modes"): drawn, not skipped; without normals
unlit, their base color exactly in the radiance EXR, through the deferred path, the forward path and
light volumes; LINE_STRIP and LINE_LOOP as their segments; with normals lit like triangles."""

import base64
import json
import struct
import sys

from shotlib import check, main, write_json

SIZE = 32
COLOR = (0.2, 0.4, 0.6)


def lines_scene(mode, normals=False):
    """Four vertices on the image's middle row and middle column (x, y in [-0.75, 0.75]); `mode` 1 LINES
    (two segments: the row and the column), 2 LINE_LOOP, 3 LINE_STRIP or 0 POINTS, seen by an
    orthographic camera with xmag = ymag = 1 (one pixel is 2 / 32 wide)."""
    positions = [(-0.75, 0.0, 0.0), (0.75, 0.0, 0.0), (0.0, -0.75, 0.0), (0.0, 0.75, 0.0)]
    data = b"".join(struct.pack("<3f", *p) for p in positions)
    attributes = {"POSITION": 0}
    accessors = [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                  "min": [-0.75, -0.75, 0], "max": [0.75, 0.75, 0]}]
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": len(data)}]
    if normals:
        normal_bytes = struct.pack("<3f", 0.0, 0.0, 1.0) * 4
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(normal_bytes)})
        accessors.append({"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"})
        attributes["NORMAL"] = 1
        data += normal_bytes
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0.0, 0.0, 5.0]}],
        "meshes": [{"primitives": [{"attributes": attributes, "mode": mode, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [*COLOR, 1.0], "metallicFactor": 0}}],
        "cameras": [{"type": "orthographic", "orthographic": {"xmag": 1.0, "ymag": 1.0, "znear": 0.1, "zfar": 20}}],
        "buffers": [{"byteLength": len(data), "uri": "data:application/octet-stream;base64," +
                     base64.b64encode(data).decode()}],
        "bufferViews": views,
        "accessors": accessors,
    }


def covered(env, scene, name, *arguments):
    output = env.work / name
    # One sample: a one-pixel point covers one pixel (jittered samples would spread it over four).
    env.shot_ok(scene, "-o", output, "--size", f"{SIZE}x{SIZE}", "--no-default-light", "--samples", "1",
                *arguments)
    _, _, _, rows = env.pixels(output)
    return {(x, y): p for y, row in enumerate(rows) for x, p in enumerate(row) if p[3] > 0.0}


def unlit_lines(env):
    scene = write_json(env.work / "lines.gltf", lines_scene(1))
    for path in ((), ("--forward",), ("--light-culling", "volumes")):
        pixels = covered(env, scene, "lines.exr", *path)
        # One pixel wide: a row and a column of about 24 pixels each (1.5 / (2 / 32)), crossing.
        check(40 <= len(pixels) <= 52, f"{' '.join(path) or 'deferred'}: {len(pixels)} pixels covered, expected "
                                       "a row and a column of about 24")
        rows = {y for (x, y) in pixels}
        columns = {x for (x, y) in pixels}
        check(min(len(rows), len(columns)) >= 20, f"the lines cover rows {sorted(rows)} and columns {sorted(columns)}")
        for (x, y), p in pixels.items():
            check(all(abs(a - b) < 1e-6 for a, b in zip(p[:3], COLOR)),
                  f"{' '.join(path) or 'deferred'}: pixel ({x},{y}) = {p[:3]}, unlit lines give {COLOR} (no light at all)")


def strips_and_loops(env):
    """LINE_STRIP draws 3 segments (row, then to the column's bottom, then the column); LINE_LOOP adds the
    fourth, from the column's top back to the row's left end: more pixels than the strip."""
    counts = {}
    for mode, name in ((1, "lines"), (3, "strip"), (2, "loop")):
        counts[name] = len(covered(env, write_json(env.work / f"{name}.gltf", lines_scene(mode)), f"{name}.exr"))
    check(counts["lines"] < counts["strip"] < counts["loop"], f"pixels covered: {counts}")


def points(env):
    pixels = covered(env, write_json(env.work / "points.gltf", lines_scene(0)), "points.exr")
    check(len(pixels) == 4, f"{len(pixels)} pixels covered by 4 one-pixel points")


def lit_lines(env):
    """With NORMAL the lines are lit: with no light and no environment they are black, not their color."""
    pixels = covered(env, write_json(env.work / "lit.gltf", lines_scene(1, normals=True)), "lit.exr")
    check(len(pixels) >= 40, f"{len(pixels)} pixels covered")
    check(all(max(p[:3]) == 0.0 for p in pixels.values()), "lit lines without any light are not black")


CASES = {"unlit-lines": unlit_lines, "strips-and-loops": strips_and_loops, "points": points, "lit-lines": lit_lines}

if __name__ == "__main__":
    sys.exit(main(CASES))
