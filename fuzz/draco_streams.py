#!/usr/bin/env python3
"""Writes the Draco streams of a GLB (its KHR_draco_mesh_compression buffer views) as fuzz-draco seeds.

    python3 fuzz/draco_streams.py MODEL.glb CORPUS_DIR

Each seed is one byte (0: the attribute id fuzz-draco tries besides 0..7) followed by the stream.
Standard library only.
"""

import hashlib
import json
import struct
import sys
from pathlib import Path


def main():
    glb = Path(sys.argv[1]).read_bytes()
    corpus = Path(sys.argv[2])
    magic, _, _ = struct.unpack_from("<4sII", glb, 0)
    if magic != b"glTF":
        sys.exit(f"{sys.argv[1]}: not a GLB")
    offset, chunks = 12, {}
    while offset + 8 <= len(glb):
        length, kind = struct.unpack_from("<I4s", glb, offset)
        chunks[kind] = glb[offset + 8 : offset + 8 + length]
        offset += 8 + length
    document = json.loads(chunks[b"JSON"])
    binary = chunks.get(b"BIN\x00", b"")
    for mesh in document.get("meshes", []):
        for primitive in mesh.get("primitives", []):
            draco = primitive.get("extensions", {}).get("KHR_draco_mesh_compression")
            if not draco:
                continue
            view = document["bufferViews"][draco["bufferView"]]
            start = view.get("byteOffset", 0)
            stream = b"\x00" + binary[start : start + view["byteLength"]]
            name = "seed-draco-" + hashlib.sha1(stream).hexdigest()[:16]
            (corpus / name).write_bytes(stream)


if __name__ == "__main__":
    main()
