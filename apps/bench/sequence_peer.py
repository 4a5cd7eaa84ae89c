#!/usr/bin/env python3
"""A --time-range sequence against the same frames rendered by separate nacre-shot processes (issue 19's
target: a 240-frame sequence of Fox at 640x360 at least 5x faster than 240 processes).

    apps/bench/sequence_peer.py --shot build/bin/nacre-shot --scene FOX.gltf [--frames 240] [--fps 30]
                                [--size 640x360] [--rounds 2] [--work DIR]

Each round times one sequence process writing every frame, then the frames one process each (wall clock,
process start to exit, images written), alternating so that the machine's drift falls on both; it prints
each round's times and their ratio, and checks that a frame of the sequence equals the separate
process's image of the same time (the same pose, the same pixels)."""

import argparse
import filecmp
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def run(command):
    start = time.perf_counter()
    completed = subprocess.run([str(c) for c in command], capture_output=True, text=True)
    if completed.returncode != 0:
        sys.exit(f"sequence_peer: {' '.join(map(str, command))} failed:\n{completed.stderr}")
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shot", required=True)
    parser.add_argument("--scene", required=True)
    parser.add_argument("--frames", type=int, default=240)
    parser.add_argument("--fps", type=float, default=30.0)
    parser.add_argument("--size", default="640x360")
    parser.add_argument("--rounds", type=int, default=2)
    parser.add_argument("--work", type=Path)
    args = parser.parse_args()
    work = args.work or Path(tempfile.mkdtemp(prefix="nacre-sequence-"))
    work.mkdir(parents=True, exist_ok=True)
    end = (args.frames - 1) / args.fps
    ratios = []
    for round_index in range(args.rounds):
        sequence_dir, separate_dir = work / "sequence", work / "separate"
        for folder in (sequence_dir, separate_dir):
            shutil.rmtree(folder, ignore_errors=True)
            folder.mkdir()
        sequence = run([args.shot, args.scene, "-o", sequence_dir / "frame_####.png", "--size", args.size,
                        "--time-range", f"0:{end!r}", "--fps", repr(args.fps)])
        written = sorted(sequence_dir.glob("frame_*.png"))
        if len(written) != args.frames:
            sys.exit(f"sequence_peer: the sequence wrote {len(written)} frames, not {args.frames}")
        separate = 0.0
        for frame in range(args.frames):
            separate += run([args.shot, args.scene, "-o", separate_dir / f"frame_{frame:04d}.png", "--size",
                             args.size, "--time", repr(frame / args.fps)])
        for frame in (0, args.frames // 2, args.frames - 1):
            name = f"frame_{frame:04d}.png"
            if not filecmp.cmp(sequence_dir / name, separate_dir / name, shallow=False):
                sys.exit(f"sequence_peer: {name} of the sequence differs from the separate process's")
        ratios.append(separate / sequence)
        print(f"round {round_index + 1}: sequence {sequence:.2f} s ({sequence / args.frames * 1000:.1f} ms a frame), "
              f"{args.frames} processes {separate:.2f} s ({separate / args.frames * 1000:.1f} ms each): "
              f"{separate / sequence:.1f}x", flush=True)
    ratios.sort()
    print(f"processes / sequence over {args.rounds} rounds: median {ratios[len(ratios) // 2]:.1f}x "
          f"(min {ratios[0]:.1f}x, max {ratios[-1]:.1f}x); frames 0, {args.frames // 2} and {args.frames - 1} "
          "identical in both")


if __name__ == "__main__":
    main()
