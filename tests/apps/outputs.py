"""What nacre-shot writes: EXR radiance (32-bit float RGBA, linear, alpha = coverage), the seven
AOVs on the analytic unit sphere (README "nacre-shot", assets/README.md "analytic/"), and the PNG
display options (--exposure, --tonemap, --size)."""

import math
import struct
import sys

from shotlib import TestFailure, check, main, quad_gltf, write_json

# assets/analytic: a unit sphere at the origin seen by an orthographic camera at (0, 0, 5) looking
# down -Z with xmag = ymag = 1.05; at a square size it covers pi/4 / 1.05^2 = 71% of the image.
SPHERE = "analytic/metal-r03-directional.gltf"
SPHERE_BASE_COLOR = (0.95, 0.64, 0.54)
SPHERE_ROUGHNESS, SPHERE_METALLIC = 0.3, 1.0
CAMERA_Z = 5.0
SIZE = 64


def exr_channels(path):
    """The channel list of an OpenEXR file: {name: pixel type} (0 uint, 1 half, 2 float)."""
    data = path.read_bytes()
    check(data[:4] == b"\x76\x2f\x31\x01", f"{path} is not an OpenEXR file")
    position = 8
    while data[position] != 0:
        name_end = data.index(b"\0", position)
        type_end = data.index(b"\0", name_end + 1)
        name, kind = data[position:name_end], data[name_end + 1:type_end]
        (size,) = struct.unpack_from("<i", data, type_end + 1)
        value = data[type_end + 5:type_end + 5 + size]
        position = type_end + 5 + size
        if name == b"channels" and kind == b"chlist":
            channels, at = {}, 0
            while value[at] != 0:
                end = value.index(b"\0", at)
                (pixel_type,) = struct.unpack_from("<i", value, end + 1)
                channels[value[at:end].decode()] = pixel_type
                at = end + 1 + 16  # pixel type, pLinear + reserved, xSampling, ySampling
            return channels
    raise TestFailure(f"{path} has no channel list")


def render(env, name, *arguments, scene=None, size=f"{SIZE}x{SIZE}"):
    output = env.work / name
    output.unlink(missing_ok=True)  # a case may render twice to the same name
    env.shot_ok(scene or env.asset(SPHERE), "-o", output, "--size", size, *arguments)
    check(output.exists(), f"nacre-shot exited 0 but wrote no {output}")
    return output


def covered_pixels(rows):
    """(x, y, pixel) where alpha (coverage) is 1; checks the sphere covers about 71% of the image."""
    covered = [(x, y, p) for y, row in enumerate(rows) for x, p in enumerate(row) if p[3] == 1.0]
    fraction = len(covered) / (len(rows) * len(rows[0]))
    check(0.65 < fraction < 0.77, f"coverage {fraction:.3f}, expected about 0.71 (the unit sphere)")
    return covered


def check_background(rows, what):
    for x, y in ((0, 0), (len(rows[0]) - 1, 0), (0, len(rows) - 1), (len(rows[0]) - 1, len(rows) - 1)):
        check(rows[y][x] == (0.0, 0.0, 0.0, 0.0), f"{what}: background pixel ({x},{y}) is {rows[y][x]}, not 0")


def aov(env, name, scene=None):
    output = render(env, f"{name}.exr", "--aov", name, scene=scene)
    channels = exr_channels(output)
    check(channels == {c: 2 for c in "RGBA"}, f"{name} AOV channels: {channels}, expected float RGBA")
    width, height, count, rows = env.pixels(output)
    check((width, height, count) == (SIZE, SIZE, 4), f"{name} AOV is {width}x{height}x{count}")
    check_background(rows, f"{name} AOV")
    return rows


def close(a, b, tolerance):
    return all(abs(x - y) <= tolerance for x, y in zip(a, b))


def quad_scene(env, **material):
    """The quad of shotlib.quad_gltf moved to (0.25, 0.25, -1): it spans x and y in [-0.75, 1.25] at
    z = -1, facing +Z, in the orthographic view of [-1.5, 1.5]^2 from z = 5."""
    document, _ = quad_gltf()
    document["nodes"][0]["translation"] = list(QUAD_OFFSET)
    document["materials"][0].update(material)
    return write_json(env.work / "quad.gltf", document)


QUAD_OFFSET = (0.25, 0.25, -1.0)
QUAD_YMAG = 1.5


def pixel_centre(x, y):
    """World x, y of the centre of pixel (x, y) in the quad scene's orthographic view at SIZE."""
    step = 2 * QUAD_YMAG / SIZE
    return -QUAD_YMAG + (x + 0.5) * step, QUAD_YMAG - (y + 0.5) * step


def quad_covered(rows):
    covered = [(x, y, p) for y, row in enumerate(rows) for x, p in enumerate(row) if p[3] == 1.0]
    # The quad is 2 x 2 of the 3 x 3 view: 44% of the pixels.
    fraction = len(covered) / (SIZE * SIZE)
    check(0.40 < fraction < 0.48, f"the quad covers {fraction:.3f} of the image, expected 0.44")
    return covered


def aov_position(env):
    for x, y, p in covered_pixels(aov(env, "position")):
        check(abs(math.hypot(*p[:3]) - 1) <= 1e-3, f"position ({x},{y}) = {p[:3]} is not on the unit sphere")
    # World positions, not camera-relative ones, and at the pixel they belong to.
    for x, y, p in quad_covered(aov(env, "position", scene=quad_scene(env))):
        expected = (*pixel_centre(x, y), QUAD_OFFSET[2])
        check(close(p[:3], expected, 1e-3), f"quad position ({x},{y}) = {p[:3]}, expected {expected}")


def aov_normal(env):
    positions = aov(env, "position")
    for x, y, n in covered_pixels(aov(env, "normal")):
        check(abs(math.hypot(*n[:3]) - 1) <= 1e-3, f"normal ({x},{y}) = {n[:3]} is not of unit length")
        # On a unit sphere at the origin the normal is the position (mesh normals: within 1e-2).
        check(close(n, positions[y][x], 1e-2), f"normal ({x},{y}) = {n[:3]}, position {positions[y][x][:3]}")
    # Where normal and position differ: the quad faces +Z everywhere.
    for x, y, n in quad_covered(aov(env, "normal", scene=quad_scene(env))):
        check(close(n[:3], (0.0, 0.0, 1.0), 1e-3), f"quad normal ({x},{y}) = {n[:3]}, expected (0, 0, 1)")


def aov_depth(env):
    positions = aov(env, "position")
    for x, y, d in covered_pixels(aov(env, "depth")):
        check(d[0] > 0 and d[0] == d[1] == d[2], f"depth ({x},{y}) = {d[:3]}")
        # View-space depth: the distance along -Z from the camera plane at z = 5.
        expected = CAMERA_Z - positions[y][x][2]
        check(abs(d[0] - expected) <= 1e-3, f"depth ({x},{y}) = {d[0]}, expected {expected}")


def aov_constant(name, expected, tolerance, encode=lambda v: v):
    """Every covered pixel of the sphere's `name` AOV is `expected`, compared after `encode`."""
    def case(env):
        for x, y, p in covered_pixels(aov(env, name)):
            check(close([encode(v) for v in p[:3]], [encode(v) for v in expected], tolerance),
                  f"{name} ({x},{y}) = {p[:3]}, expected {expected}")
    return case


def aov_emissive(env):
    # The sphere emits nothing: the quad does.
    emission = (1.0, 0.5, 0.25)
    for x, y, p in quad_covered(aov(env, "emissive", scene=quad_scene(env, emissiveFactor=list(emission)))):
        check(close(p[:3], emission, 1e-3), f"emissive ({x},{y}) = {p[:3]}, expected {emission}")


def emissive_strength(env):
    """KHR_materials_emissive_strength (issue 20 asks that its support be checked complete): a black,
    unlit quad emitting emissiveFactor x emissiveStrength is exactly that radiance in the EXR, through
    the deferred and the forward path, and in the emissive AOV (half floats: 2^-11 relative)."""
    factor, strength = (0.1, 0.5, 0.9), 16.0
    expected = tuple(c * strength for c in factor)
    document, _ = quad_gltf(material={
        "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0, "roughnessFactor": 1},
        "emissiveFactor": list(factor),
        "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": strength}}})
    document["nodes"][0]["translation"] = list(QUAD_OFFSET)
    document["extensionsUsed"] = ["KHR_materials_emissive_strength"]
    scene = write_json(env.work / "emissive-strength.gltf", document)
    for path in ([], ["--forward"]):
        _, _, _, rows = env.pixels(render(env, "emissive-strength.exr", "--no-default-light", *path, scene=scene))
        for x, y, p in quad_covered(rows):
            check(all(abs(a - b) <= 2 ** -11 * b for a, b in zip(p[:3], expected)),
                  f"{' '.join(path) or 'deferred'}: radiance ({x},{y}) = {p[:3]}, expected {expected}")
    for x, y, p in quad_covered(aov(env, "emissive", scene=scene)):
        check(all(abs(a - b) <= 2 ** -11 * b for a, b in zip(p[:3], expected)),
              f"emissive AOV ({x},{y}) = {p[:3]}, expected {expected}")


def exr_radiance(env):
    # One sample: the display transform of a mean is not the mean of the display transforms.
    exr = render(env, "radiance.exr", "--samples", "1")
    channels = exr_channels(exr)
    check(channels == {c: 2 for c in "RGBA"}, f"EXR channels: {channels}, expected 32-bit float R, G, B, A")
    _, _, _, radiance = env.pixels(exr)
    covered = covered_pixels(radiance)
    check(radiance[0][0] == (0.0, 0.0, 0.0, 0.0), f"background {radiance[0][0]}, expected 0 (alpha = coverage)")
    # Linear and scene-referred: highlights above 1 survive, and the same frame displayed with no
    # tone mapping is the sRGB encoding of the radiance clamped to [0, 1].
    check(max(p[0] for _, _, p in covered) > 1, "no radiance above 1: the EXR looks display-referred")
    _, _, _, display = env.pixels(render(env, "display.png", "--tonemap", "none", "--samples", "1"))
    for x, y, p in covered:
        expected = tuple(srgb_encode(min(max(v, 0.0), 1.0)) for v in p[:3])
        check(close(display[y][x][:3], expected, 1.5 / 255),
              f"pixel ({x},{y}): PNG {display[y][x][:3]} is not sRGB(radiance {p[:3]}) = {expected}")


def srgb_encode(v):
    return 12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055


def png_pixels(env, name, *arguments):
    return [p for row in env.pixels(render(env, name, *arguments, scene=env.asset("analytic/dielectric-r07-directional.gltf")))[3]
            for p in row]


def exposure(env):
    dark, bright = png_pixels(env, "ev0.png", "--exposure", "0"), png_pixels(env, "ev1.png", "--exposure", "1")
    check(all(b[c] >= d[c] for d, b in zip(dark, bright) for c in range(3)), "a pixel is darker at --exposure 1")
    mean_dark = sum(sum(p[:3]) for p in dark) / len(dark)
    mean_bright = sum(sum(p[:3]) for p in bright) / len(bright)
    check(mean_bright > 1.15 * mean_dark, f"mean {mean_bright:.4f} at --exposure 1, {mean_dark:.4f} at 0")


def tonemap(env):
    images = {name: png_pixels(env, f"{name}.png", "--tonemap", name) for name in ("none", "aces", "neutral")}
    names = sorted(images)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            largest = max(abs(p[c] - q[c]) for p, q in zip(images[a], images[b]) for c in range(3))
            check(largest > 4 / 255, f"--tonemap {a} and {b} differ by at most {largest * 255:.1f}/255")


def size(env):
    width, height, channels, _ = env.pixels(render(env, "size.png", size="64x32"))
    check((width, height) == (64, 32), f"--size 64x32 wrote {width}x{height}")
    check(channels == 4, f"the PNG has {channels} channels, expected RGBA")


CASES = {
    "exr-radiance": exr_radiance,
    "aov-position": aov_position,
    "aov-normal": aov_normal,
    # Stored as 8-bit sRGB (SRGB8_ALPHA8): within 0.6 of an 8-bit step, in sRGB.
    "aov-albedo": aov_constant("albedo", SPHERE_BASE_COLOR, 0.6 / 255, encode=lambda v: srgb_encode(v)),
    "aov-roughness": aov_constant("roughness", (SPHERE_ROUGHNESS,) * 3, 1e-4),  # 16-bit unorm
    "aov-metallic": aov_constant("metallic", (SPHERE_METALLIC,) * 3, 1e-3),
    "aov-depth": aov_depth,
    "aov-emissive": aov_emissive,
    "emissive-strength": emissive_strength,
    # The sphere has no light: the default directional one, evaluated at every covered pixel.
    "aov-light-count": aov_constant("light-count", (1.0, 1.0, 1.0), 0.0),
    "exposure": exposure,
    "tonemap": tonemap,
    "size": size,
}

if __name__ == "__main__":
    sys.exit(main(CASES))
