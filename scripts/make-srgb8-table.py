#!/usr/bin/env python3
"""Writes the two tables of the G-buffer's sRGB codes (shaders/include/gbuffer_packing.glsl), eight float
literals a line, each evaluated in double and rounded to float:
  srgb8_to_linear.inc   the 256 codes decoded (the exact IEC 61966-2-1 EOTF of c / 255);
  srgb8_thresholds.inc  the decision thresholds of the encode: entry c is the linear value whose sRGB
                        encoding is (c + 0.5) / 255, above which a value rounds to code c + 1 (entry
                        255: 2, above every clamped input)."""
import struct
from pathlib import Path

HEADER = """// The 256 8-bit sRGB codes decoded to linear: entry c is the exact IEC 61966-2-1 EOTF of c / 255
// (x <= 0.04045 ? x / 12.92 : ((x + 0.055) / 1.055)^2.4), evaluated in double and rounded to the
// nearest float. Included inside an array initializer by gbuffer_packing.glsl and by
// engine/shading/GBufferPacking.cpp (the same literals in both languages); GBufferPackingTest holds
// every entry to ColorSpace's srgbToLinearChannel. Regenerate with scripts/make-srgb8-table.py.
"""


THRESHOLDS_HEADER = """// The sRGB encode's decision thresholds: entry c is the exact IEC 61966-2-1 EOTF of (c + 0.5) / 255,
// evaluated in double and rounded to the nearest float; a linear value at or above it rounds to code
// c + 1 (entry 255 is 2, above every clamped input). Included inside an array initializer by
// gbuffer_packing.glsl and engine/shading/GBufferPacking.cpp; GBufferPackingTest holds the encode to
// the exactly rounded curve. Regenerate with scripts/make-srgb8-table.py.
"""


def eotf(s):
    return s / 12.92 if s <= 0.04045 else ((s + 0.055) / 1.055) ** 2.4


def literal(value):
    value = struct.unpack("f", struct.pack("f", value))[0]
    return ("%.9e" % value).replace("e-0", "e-").replace("e+00", "") + "f"


def write(name, header, values):
    rows = ["    " + ", ".join(values[i:i + 8]) + ("," if i + 8 < 256 else "") for i in range(0, 256, 8)]
    target = Path(__file__).resolve().parent.parent / "shaders" / "include" / name
    target.write_text(header + "\n".join(rows) + "\n")


def main():
    write("srgb8_to_linear.inc", HEADER, [literal(eotf(c / 255.0)) for c in range(256)])
    write("srgb8_thresholds.inc", THRESHOLDS_HEADER,
          [literal(eotf((c + 0.5) / 255.0)) for c in range(255)] + [literal(2.0)])


if __name__ == "__main__":
    main()
