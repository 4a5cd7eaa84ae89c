#!/usr/bin/env python3
"""Writes shaders/include/srgb8_to_linear.inc: the 256 8-bit sRGB codes decoded to linear floats (the
exact IEC 61966-2-1 EOTF, evaluated in double, rounded to float), eight literals a line."""
import struct
from pathlib import Path

HEADER = """// The 256 8-bit sRGB codes decoded to linear: entry c is the exact IEC 61966-2-1 EOTF of c / 255
// (x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055)^2.4), evaluated in double and rounded to the
// nearest float. Included inside an array initializer by gbuffer_packing.glsl and by
// engine/shading/GBufferPacking.cpp (the same literals in both languages); GBufferPackingTest holds
// every entry to ColorSpace's srgbToLinearChannel. Regenerate with scripts/make-srgb8-table.py.
"""


def literal(code):
    s = code / 255.0
    value = s / 12.92 if s <= 0.04045 else ((s + 0.055) / 1.055) ** 2.4
    value = struct.unpack("f", struct.pack("f", value))[0]
    return ("%.9e" % value).replace("e-0", "e-").replace("e+00", "") + "f"


def main():
    values = [literal(c) for c in range(256)]
    rows = ["    " + ", ".join(values[i:i + 8]) + ("," if i + 8 < 256 else "") for i in range(0, 256, 8)]
    target = Path(__file__).resolve().parent.parent / "shaders" / "include" / "srgb8_to_linear.inc"
    target.write_text(HEADER + "\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
