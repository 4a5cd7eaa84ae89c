"""Shared by the tests of nacre-shot as a program (tests/apps/*.py): running it, tiny generated
glTF files, and pixel access through nacre-pixels. Python 3 standard library only."""

import base64
import json
import math
import os
import shutil
import struct
import subprocess
import sys
from pathlib import Path

# nacre-shot's exit statuses (apps/shot/main.cpp).
EXIT_OK, EXIT_INTERNAL, EXIT_BAD_INPUT, EXIT_NO_CONTEXT = 0, 1, 2, 3
# What CTest reports as skipped (SKIP_RETURN_CODE in tests/apps/CMakeLists.txt).
EXIT_SKIP = 77


class TestFailure(Exception):
    pass


class TestSkipped(Exception):
    """The machine cannot run the case (said why); CTest shows it as skipped, not passed."""


def check(condition, message):
    if not condition:
        raise TestFailure(message)


def main(cases, argv=None):
    """Runs one named case: `script.py --shot S --pixels P --source SRC --work DIR CASE`.
    `cases` maps a case name to a function taking the Env."""
    import argparse

    parser = argparse.ArgumentParser()
    parser.add_argument("--shot", required=True)
    parser.add_argument("--pixels")
    parser.add_argument("--compare")
    parser.add_argument("--source", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("case", choices=sorted(cases))
    args = parser.parse_args(argv)
    return run_case(cases, args, Env)


def run_case(cases, args, make_env):
    """Runs cases[args.case] with make_env(args, work) in a fresh work folder args.work/CASE; prints PASS,
    FAIL or SKIPPED and returns the exit status ctest reads (EXIT_SKIP: skipped)."""
    work = Path(args.work) / args.case
    # Every run starts from nothing: no file left by an earlier run can pass for this run's output.
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    try:
        cases[args.case](make_env(args, work))
    except TestFailure as failure:
        print(f"FAIL: {args.case}: {failure}", file=sys.stderr)
        return 1
    except TestSkipped as reason:
        print(f"SKIPPED: {args.case}: {reason}")
        return EXIT_SKIP
    print(f"PASS: {args.case}")
    return 0


def run_checks(run, args):
    """The exit status of a script that is one test rather than named cases: run(args) prints its own
    PASS line; a TestFailure prints FAIL, a TestSkipped SKIPPED (EXIT_SKIP), as run_case does."""
    try:
        run(args)
    except TestFailure as failure:
        print(f"FAIL: {failure}", file=sys.stderr)
        return 1
    except TestSkipped as reason:
        print(f"SKIPPED: {reason}")
        return EXIT_SKIP
    return 0


class Result:
    def __init__(self, command, completed):
        self.command = command
        self.returncode = completed.returncode
        self.stdout = completed.stdout
        self.stderr = completed.stderr

    def describe(self):
        return (f"\n  command: {' '.join(str(c) for c in self.command)}\n  exit: {self.returncode}"
                f"\n  stdout: {self.stdout.strip()[:2000]}\n  stderr: {self.stderr.strip()[:2000]}")


class Env:
    def __init__(self, args, work):
        self.shot_path = args.shot
        self.pixels_path = args.pixels
        self.compare_path = args.compare
        self.source = Path(args.source)
        self.work = work

    def asset(self, relative):
        return self.source / "assets" / relative

    def shot(self, *arguments, env=None, timeout=120):
        command = [self.shot_path, *[str(a) for a in arguments]]
        run_env = dict(os.environ)
        if env:
            run_env.update(env)
        completed = subprocess.run(command, capture_output=True, text=True, env=run_env, timeout=timeout)
        return Result(command, completed)

    def shot_ok(self, *arguments, **kwargs):
        result = self.shot(*arguments, **kwargs)
        check(result.returncode == EXIT_OK, "nacre-shot failed" + result.describe())
        return result

    def pixels(self, image):
        """The image as (width, height, channels, values): values[y][x] is a tuple of floats, 8-bit
        files read as value / 255."""
        completed = subprocess.run([self.pixels_path, str(image)], capture_output=True, text=True)
        check(completed.returncode == 0, f"nacre-pixels could not read {image}: {completed.stderr.strip()}")
        lines = completed.stdout.splitlines()
        width, height, channels = (int(v) for v in lines[0].split())
        rows = []
        for y in range(height):
            values = [float(v) for v in lines[1 + y].split()]
            rows.append([tuple(values[x * channels:(x + 1) * channels]) for x in range(width)])
        return width, height, channels, rows


# ---- tiny glTF files ----------------------------------------------------------------------------

def _pad4(data):
    return data + b"\0" * (-len(data) % 4)


def quad_gltf(uri=None, indices=(0, 1, 2, 0, 2, 3), material=None, camera=True, lights=None):
    """A 2x2 quad in the z = 0 plane facing +Z, seen by an orthographic camera at z = 5 (unless
    camera is False). Returns (document, buffer bytes); the buffer is a data URI unless `uri` names
    an external file, which the caller then writes."""
    positions = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    normals = [(0, 0, 1)] * 4
    texcoords = [(0, 1), (1, 1), (1, 0), (0, 0)]
    pos_bytes = b"".join(struct.pack("<3f", *p) for p in positions)
    nrm_bytes = b"".join(struct.pack("<3f", *n) for n in normals)
    uv_bytes = b"".join(struct.pack("<2f", *t) for t in texcoords)
    idx_bytes = _pad4(b"".join(struct.pack("<H", i) for i in indices))
    data = pos_bytes + nrm_bytes + uv_bytes + idx_bytes
    o_nrm, o_uv, o_idx = len(pos_bytes), len(pos_bytes) + len(nrm_bytes), len(pos_bytes) + len(nrm_bytes) + len(uv_bytes)
    if uri is None:
        uri = "data:application/octet-stream;base64," + base64.b64encode(data).decode()
    document = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0] + ([1] if camera else [])}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{
            "attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
            "indices": 3,
            "material": 0,
        }]}],
        "materials": [material if material is not None else
                      {"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.8, 1], "metallicFactor": 0,
                                                "roughnessFactor": 0.5}}],
        "buffers": [{"byteLength": len(data), "uri": uri}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(pos_bytes)},
            {"buffer": 0, "byteOffset": o_nrm, "byteLength": len(nrm_bytes)},
            {"buffer": 0, "byteOffset": o_uv, "byteLength": len(uv_bytes)},
            {"buffer": 0, "byteOffset": o_idx, "byteLength": len(indices) * 2},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": [-1, -1, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
            {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 3, "componentType": 5123, "count": len(indices), "type": "SCALAR"},
        ],
    }
    if camera:
        document["nodes"].append({"camera": 0, "translation": [0, 0, 5]})
        document["cameras"] = [{"type": "orthographic",
                                "orthographic": {"xmag": 1.5, "ymag": 1.5, "znear": 0.1, "zfar": 10}}]
    if lights:
        document.setdefault("extensionsUsed", []).append("KHR_lights_punctual")
        document["extensions"] = {"KHR_lights_punctual": {"lights": lights}}
        document["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": 0}}, "translation": [0, 0, 3]})
        document["scenes"][0]["nodes"].append(len(document["nodes"]) - 1)
    return document, data


def write_json(path, document):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(document, indent=1))
    return path


def glb_bytes(document, binary=b""):
    json_chunk = json.dumps(document).encode()
    json_chunk += b" " * (-len(json_chunk) % 4)
    chunks = struct.pack("<I4s", len(json_chunk), b"JSON") + json_chunk
    if binary:
        binary = _pad4(binary)
        chunks += struct.pack("<I4s", len(binary), b"BIN\0") + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks


def finite_positive(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value) and value > 0
