"""nacre-shot's output files as numpy arrays, through nacre-pixels (tests/apps/PixelsMain.cpp: every
value as text, 9 significant digits, enough to round-trip a float; NACRE_PIXELS names it), as the
nacre-shot tests read them."""

import os
import subprocess

import numpy as np


def read_image(path):
    """RGBA float32, rows top to bottom; an 8-bit file's values are its codes / 255."""
    text = subprocess.run([os.environ["NACRE_PIXELS"], str(path)], capture_output=True, text=True, check=True).stdout
    header, _, body = text.partition("\n")
    width, height, channels = (int(v) for v in header.split())
    return np.array(body.split(), dtype=np.float64).astype(np.float32).reshape(height, width, channels)


def read_png(path):
    return np.rint(read_image(path).astype(np.float64) * 255).astype(np.uint8)


def read_exr(path):
    return read_image(path)
