"""The limits a file meets before it is allocated (scene::LoadLimits, docs/reliability.md): each
refused with exit 2, a message naming the limit and the option that raises it, and no output; the
same file renders with the limit raised; a PNG whose header claims 10^10 pixels is refused from its
header by the default limit; --json reports the estimated GPU memory and the peak resident memory."""

import base64
import json
import re
import struct
import sys
import zlib

from shotlib import EXIT_BAD_INPUT, check, main, quad_gltf, write_json


def png(width, height, claimed=None):
    """An RGBA PNG of width x height gray pixels; `claimed`: the size the header says instead."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    header_size = claimed or (width, height)
    rows = b"".join(b"\0" + b"\x80\x80\x80\xff" * width for _ in range(height))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", *header_size, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def textured(images):
    document, _ = quad_gltf()
    document["images"] = [{"uri": "data:image/png;base64," + base64.b64encode(data).decode()} for data in images]
    document["textures"] = [{"source": i} for i in range(len(images))]
    material = document["materials"][0]
    material["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
    if len(images) > 1:
        material["emissiveTexture"] = {"index": 1}
        material["emissiveFactor"] = [1, 1, 1]
    return document


def chain(depth):
    """The quad under `depth` nested nodes."""
    document, _ = quad_gltf()
    nodes = [{"mesh": 0}]
    for _ in range(depth - 1):
        nodes.insert(0, {"children": [1]})
        for n in nodes[1:]:
            if "children" in n:
                n["children"] = [c + 1 for c in n["children"]]
    camera = document["nodes"][1]
    document["nodes"] = nodes + [camera]
    document["scenes"][0]["nodes"] = [0, len(nodes)]
    return document


def refused_then_raised(env, document, name, option, refusing, raising, pattern):
    scene = write_json(env.work / f"{name}.gltf", document)
    output = env.work / "out.png"
    result = env.shot(scene, "-o", output, "--size", "16x16", option, str(refusing))
    check(result.returncode == EXIT_BAD_INPUT, f"{option} {refusing}: expected exit {EXIT_BAD_INPUT}" + result.describe())
    check(re.search(pattern, result.stderr), f"the message does not say /{pattern}/" + result.describe())
    check(option + " N raises it" in result.stderr, f"the message does not name {option}" + result.describe())
    check(str(scene) in result.stderr, "the message does not name the file" + result.describe())
    check(not output.exists(), "an image was written although the file was refused")
    env.shot_ok(scene, "-o", output, "--size", "16x16", option, str(raising))
    check(output.exists(), f"{option} {raising}: no image")


def image_pixels(env):
    refused_then_raised(env, textured([png(64, 64)]), "image", "--max-image-pixels", 4095, 4096,
                        r"the image's 64x64 pixels are over the limit of 4095 pixels a texture")


def total_image_pixels(env):
    refused_then_raised(env, textured([png(32, 32), png(32, 32)]), "images", "--max-total-image-pixels", 2047,
                        2048, r"the images so far hold 2048 pixels, over the limit of 2047 in all")


def buffer_bytes(env):
    document = quad_gltf()[0]
    length = document["buffers"][0]["byteLength"]
    refused_then_raised(env, document, "buffers", "--max-buffer-bytes", length - 1, length,
                        rf"the buffers declare {length} bytes, over the limit of {length - 1}")


def node_depth(env):
    refused_then_raised(env, chain(6), "chain", "--max-node-depth", 5, 6,
                        r"the node hierarchy is deeper than the limit of 5 levels")


def shared_morph_targets(targets):
    """The quad with `targets` morph targets all reading one accessor (its positions as displacements):
    each use is decoded, so the bytes grow with the targets, not with the file."""
    document, _ = quad_gltf()
    primitive = document["meshes"][0]["primitives"][0]
    primitive["targets"] = [{"POSITION": 0} for _ in range(targets)]
    document["meshes"][0]["weights"] = [0.0] * targets
    return document


def accessor_bytes(env):
    # The quad's reads: positions, normals, texcoords (4 x 12, 12, 8 bytes as floats) and 6 indices
    # (4 bytes each as uint32), then 12 targets of 4 x 12 bytes.
    decoded = 4 * 12 + 4 * 12 + 4 * 8 + 6 * 4 + 12 * 4 * 12
    refused_then_raised(env, shared_morph_targets(12), "morph", "--max-accessor-bytes", decoded - 1, decoded,
                        rf"the accessors would decode to more than {decoded - 1} bytes")


def shared_accessor_bomb(env):
    """2048 morph targets sharing one 65 536-vertex accessor, a 3 MB file that decodes to 1.6 GB: refused by
    the default limit before the allocations, in little memory."""
    import struct
    n = 256
    positions = b"".join(struct.pack("<3f", x / n, y / n, 0.0) for y in range(n) for x in range(n))
    document = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0},
                                    "targets": [{"POSITION": 0} for _ in range(2048)]}]}],
        "buffers": [{"byteLength": len(positions), "uri": "grid.bin"}],
        "bufferViews": [{"buffer": 0, "byteLength": len(positions)}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": n * n, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
    }
    (env.work / "grid.bin").write_bytes(positions)
    scene = write_json(env.work / "bomb.gltf", document)
    result = env.shot(scene, "-o", env.work / "out.png", "--size", "16x16")
    check(result.returncode == EXIT_BAD_INPUT, "expected exit 2" + result.describe())
    check("--max-accessor-bytes N raises it" in result.stderr, "no limit message" + result.describe())


def gpu_bytes(env):
    refused_then_raised(env, quad_gltf()[0], "quad", "--max-gpu-bytes", 100, 100000,
                        r"the scene would take about \d+ bytes of GPU memory, over the limit of 100")


def pixel_bomb(env):
    """A 1x1 image whose header claims 100000 x 100000: refused by the default limit from its header."""
    scene = write_json(env.work / "bomb.gltf", textured([png(1, 1, claimed=(100000, 100000))]))
    result = env.shot(scene, "-o", env.work / "out.png", "--size", "16x16", "--json")
    check(result.returncode == EXIT_BAD_INPUT, "expected exit 2" + result.describe())
    check("100000x100000 pixels are over the limit of 67108864" in result.stderr, "no limit message" + result.describe())


def report(env):
    scene = write_json(env.work / "image.gltf", textured([png(64, 64)]))
    result = env.shot_ok(scene, "-o", env.work / "out.png", "--size", "16x16", "--json")
    memory = json.loads(result.stdout)["memory_bytes"]
    # 64 x 64 RGBA with mipmaps, and the quad's 4 vertices and 6 indices.
    check(memory["estimated_gpu"] >= 64 * 64 * 4, f"estimated_gpu {memory['estimated_gpu']}")
    check(memory["peak_resident"] > 10 * 1024 * 1024, f"peak_resident {memory['peak_resident']} (a GL process is larger)")


CASES = {
    "image-pixels": image_pixels,
    "total-image-pixels": total_image_pixels,
    "buffer-bytes": buffer_bytes,
    "node-depth": node_depth,
    "gpu-bytes": gpu_bytes,
    "accessor-bytes": accessor_bytes,
    "shared-accessor-bomb": shared_accessor_bomb,
    "pixel-bomb": pixel_bomb,
    "report": report,
}

if __name__ == "__main__":
    sys.exit(main(CASES))
