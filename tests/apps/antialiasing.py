"""nacre-shot's anti-aliasing (docs/antialiasing.md) against exact coverage: the white emissive
square of assets/antialiasing/rotated-square.gltf on black, its area in each pixel computed here
independently of the engine (the square's corners from the file and its orthographic camera,
clipped against each pixel in Python), against the PNG nacre-shot writes by default, with one
sample, and with --aa fxaa. Python 3 standard library only."""

import base64
import json
import math
import struct
import sys

from shotlib import check, main

WIDTH, HEIGHT = 640, 360
# The bound for the default PNG's mean edge error (one sample a pixel: about 0.17).
DEFAULT_MEAN_EDGE_ERROR = 0.06


def square_in_pixels(env):
    """The square's corners in image coordinates (x right, y down): orthographic camera at the
    origin's +Z looking down -Z, ymag kept and xmag = ymag * aspect (nacre-shot never distorts)."""
    document = json.loads(env.asset("antialiasing/rotated-square.gltf").read_text())
    ymag = document["cameras"][0]["orthographic"]["ymag"]
    xmag = ymag * WIDTH / HEIGHT
    accessor = document["meshes"][0]["primitives"][0]["attributes"]["POSITION"]
    count = document["accessors"][accessor]["count"]
    view = document["bufferViews"][document["accessors"][accessor]["bufferView"]]
    uri = document["buffers"][0]["uri"]
    data = base64.b64decode(uri.split(",", 1)[1])[view.get("byteOffset", 0):]
    corners = [struct.unpack_from("<3f", data, 12 * i) for i in range(count)]
    return [((x / xmag * 0.5 + 0.5) * WIDTH, (0.5 - y / ymag * 0.5) * HEIGHT) for x, y, _ in corners]


def clip(polygon, axis, bound, keep_above):
    out = []
    for i, a in enumerate(polygon):
        b = polygon[(i + 1) % len(polygon)]
        a_in = a[axis] >= bound if keep_above else a[axis] <= bound
        b_in = b[axis] >= bound if keep_above else b[axis] <= bound
        if a_in:
            out.append(a)
        if a_in != b_in:
            t = (bound - a[axis]) / (b[axis] - a[axis])
            out.append((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    return out


def area_in_pixel(polygon, x, y):
    for axis, low in ((0, x), (1, y)):
        polygon = clip(polygon, axis, low, True)
        polygon = clip(polygon, axis, low + 1, False) if polygon else polygon
        if len(polygon) < 3:
            return 0.0
    return abs(sum(p[0] * q[1] - q[0] * p[1] for p, q in zip(polygon, polygon[1:] + polygon[:1]))) / 2


def srgb_decode(v):
    return v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4


def edge_error(env, name, *arguments):
    output = env.work / name
    env.shot_ok(env.asset("antialiasing/rotated-square.gltf"), "-o", output, "--size", f"{WIDTH}x{HEIGHT}",
                "--no-default-light", "--tonemap", "none", *arguments)
    _, _, _, rows = env.pixels(output)
    square = square_in_pixels(env)
    xs, ys = [p[0] for p in square], [p[1] for p in square]
    errors = []
    for y in range(max(0, math.floor(min(ys))), min(HEIGHT, math.floor(max(ys)) + 1)):
        for x in range(max(0, math.floor(min(xs))), min(WIDTH, math.floor(max(xs)) + 1)):
            coverage = area_in_pixel(square, x, y)
            if 0.0 < coverage < 1.0:
                errors.append(abs(srgb_decode(rows[y][x][0]) - coverage))
    check(len(errors) > 500, f"{name}: only {len(errors)} edge pixels")
    check(all(p[3] == 1.0 for row in rows for p in row), f"{name}: a PNG pixel is not opaque")
    return sum(errors) / len(errors), max(errors)


def default_png(env):
    mean, worst = edge_error(env, "default.png")
    one_mean, _ = edge_error(env, "one.png", "--samples", "1")
    print(f"mean edge error: default {mean:.4f} (max {worst:.4f}), one sample {one_mean:.4f}")
    check(mean <= DEFAULT_MEAN_EDGE_ERROR, f"the default PNG's mean edge error {mean:.4f} is over "
          f"{DEFAULT_MEAN_EDGE_ERROR}")
    check(one_mean > 0.12, f"one sample's mean edge error {one_mean:.4f}: the reference cannot tell aliasing")


def fxaa_png(env):
    """--aa fxaa: one sample, filtered; closer to the exact coverage than one sample, further than 8."""
    mean, worst = edge_error(env, "fxaa.png", "--aa", "fxaa")
    one_mean, _ = edge_error(env, "one.png", "--samples", "1")
    default_mean, _ = edge_error(env, "default.png")
    print(f"mean edge error: fxaa {mean:.4f} (max {worst:.4f}), one sample {one_mean:.4f}, "
          f"default {default_mean:.4f}")
    check(mean < 0.8 * one_mean, f"fxaa's mean edge error {mean:.4f} is not below one sample's {one_mean:.4f}")
    check(mean > default_mean, f"fxaa's mean edge error {mean:.4f} below 8 samples' {default_mean:.4f}")
    result = env.shot_ok(env.asset("antialiasing/rotated-square.gltf"), "-o", env.work / "fxaa-json.png",
                         "--aa", "fxaa", "--json")
    report = json.loads(result.stdout)
    check(report["samples"] == 1, f"--aa fxaa rendered {report['samples']} samples, not one")
    check([p["name"] for p in report["passes"]][-1] == "fxaa", f"passes {report['passes']}: fxaa not last")


CASES = {"default-png": default_png, "fxaa-png": fxaa_png}

if __name__ == "__main__":
    sys.exit(main(CASES))
