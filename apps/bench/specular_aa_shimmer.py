#!/usr/bin/env python3
"""Specular anti-aliasing measured (docs/antialiasing.md): the shimmer of a moving camera and the error
against the supersampled image, with and without nacre-shot --specular-aa.

    apps/bench/specular_aa_shimmer.py --shot build/bin/nacre-shot --pixels build/bin/nacre-pixels
        [--scene SCENE.gltf] [--size 480x270] [--frames 9] [--orbit DEGREES] [--reference-samples 64]

The default camera turns by --orbit degrees over the sequence (nacre-shot --time-range 0:1 --orbit).
Each setting renders the sequence; its **change** is the mean absolute difference of consecutive
frames, its **error** the mean absolute difference of each frame from the same frame supersampled
(--reference-samples, specular AA off: each pixel's true average), both in display-linear values (the
PNG decoded from sRGB) over every channel of every pixel. A frame that shimmers changes more from frame
to frame than the reference does: its own change beside the reference's is the shimmer. Python 3
standard library only; the images are read through nacre-pixels."""

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

DEFAULT_SCENE = Path(__file__).resolve().parents[2] / "assets" / "antialiasing" / "bumpy-metal-plane.gltf"


def srgb_decode(v):
    return v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4


def load(pixels, image):
    lines = subprocess.run([pixels, str(image)], capture_output=True, text=True, check=True).stdout.splitlines()
    width, height, channels = (int(v) for v in lines[0].split())
    values = []
    for row in lines[1:1 + height]:
        numbers = [float(v) for v in row.split()]
        values.extend(srgb_decode(numbers[i]) for i in range(len(numbers)) if i % channels != 3)
    return values


def mean_difference(a, b):
    return sum(abs(x - y) for x, y in zip(a, b)) / len(a)


def sequence(args, work, name, *options):
    pattern = work / f"{name}-####.png"
    command = [args.shot, args.scene, "-o", pattern, "--size", args.size, "--time-range", "0:1",
               "--fps", str(args.frames - 1), "--orbit", str(args.orbit), *options]
    completed = subprocess.run([str(c) for c in command], capture_output=True, text=True)
    if completed.returncode != 0:
        sys.exit(f"specular_aa_shimmer: {' '.join(map(str, command))} failed:\n{completed.stderr}")
    return [load(args.pixels, image) for image in sorted(work.glob(f"{name}-*.png"))]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shot", required=True)
    parser.add_argument("--pixels", required=True)
    parser.add_argument("--scene", default=str(DEFAULT_SCENE))
    parser.add_argument("--size", default="480x270")
    parser.add_argument("--frames", type=int, default=9)
    parser.add_argument("--orbit", type=float, default=4.0)
    parser.add_argument("--reference-samples", type=int, default=64)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        work = Path(folder)
        reference = sequence(args, work, "reference", "--samples", str(args.reference_samples),
                             "--specular-aa", "off")
        own = sum(mean_difference(a, b) for a, b in zip(reference, reference[1:])) / (len(reference) - 1)
        print(f"{Path(args.scene).name}, {args.size}, {len(reference)} frames over {args.orbit} degrees; "
              f"display-linear mean absolute differences")
        print(f"reference ({args.reference_samples} samples, specular AA off): change {own:.5f}")
        print(f"{'setting':<26}{'change':>10}{'error':>10}")
        for samples in (1, 8):
            for state in ("off", "on"):
                frames = sequence(args, work, f"s{samples}-{state}", "--samples", str(samples), "--specular-aa", state)
                change = sum(mean_difference(a, b) for a, b in zip(frames, frames[1:])) / (len(frames) - 1)
                error = sum(mean_difference(f, r) for f, r in zip(frames, reference)) / len(frames)
                print(f"{f'{samples} sample(s), specular AA {state}':<26}{change:>10.5f}{error:>10.5f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
