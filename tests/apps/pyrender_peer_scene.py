"""apps/bench/pyrender_peer.py, the benchmark-only pyrender comparison (docs/performance.md), without
pyrender: its lit copy of DamagedHelmet is the scene both renderers draw, so nacre-shot must read the
camera and the three lights the script adds (no default light added, three lights shaded, a lit helmet
in the middle of the image); and where pyrender is absent the script says so and exits 0, with no
comparison. Python 3 standard library only.

    pyrender_peer_scene.py --peer pyrender_peer.py --shot nacre-shot --shared SHARED_ASSETS --work DIR
"""

import argparse
import importlib.util
import json
import shutil
import subprocess
import sys
import zlib
from pathlib import Path

from shotlib import EXIT_NO_CONTEXT, TestSkipped, check, run_checks


def png_rows(path: Path):
    """The 8-bit RGBA rows of a PNG nacre-shot wrote (filter types 0-4, one IDAT stream)."""
    data = path.read_bytes()
    pos, chunks = 8, {}
    width = height = 0
    idat = b""
    while pos < len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height = int.from_bytes(body[0:4], "big"), int.from_bytes(body[4:8], "big")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride, rows, previous = width * 4, [], bytearray(width * 4)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - 4] if i >= 4 else 0
            up = previous[i]
            corner = previous[i - 4] if i >= 4 else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        rows.append(line)
        previous = line
    return width, height, rows


def run(args):
    work = Path(args.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    helmet = Path(args.shared) / "gltf/DamagedHelmet/glTF-Binary/DamagedHelmet.glb"
    if not helmet.exists():
        raise TestSkipped(f"{helmet} is absent")

    lit = work / "helmet-3-lights.glb"
    result = subprocess.run([sys.executable, args.peer, "--shot", args.shot, "--scene", str(helmet),
                             "--size", "160x90", "--write-scene", str(lit)], capture_output=True, text=True)
    check(result.returncode == 0 and lit.exists(), f"--write-scene failed: {result.stderr}")
    image = work / "helmet.png"
    result = subprocess.run([args.shot, str(lit), "-o", str(image), "--size", "160x90", "--json"],
                            capture_output=True, text=True, timeout=120)
    if result.returncode == EXIT_NO_CONTEXT:
        raise TestSkipped(f"no GL context: {result.stderr.strip()}")
    check(result.returncode == 0, f"nacre-shot exit {result.returncode}: {result.stderr}")
    check("added one directional light" not in result.stderr, "nacre-shot did not find the script's lights")
    report = json.loads(result.stdout)
    check(report["lights"]["total"] == 3, f"lights: {report['lights']}")
    width, height, rows = png_rows(image)
    center = rows[height // 2][(width // 2) * 4:(width // 2) * 4 + 3]
    corner = rows[0][0:3]
    check(max(center) > 0 and max(corner) == 0, f"the helmet is not lit in the middle on black: center "
          f"{list(center)}, corner {list(corner)}")

    if importlib.util.find_spec("pyrender") is None:
        result = subprocess.run([sys.executable, args.peer, "--shot", args.shot, "--scene", str(helmet),
                                 "--rounds", "1", "--frames", "1"], capture_output=True, text=True, timeout=120)
        check(result.returncode == 0, f"without pyrender: exit {result.returncode}: {result.stderr}")
        check("pyrender is not installed" in result.stdout and "round 0" not in result.stdout,
              f"without pyrender the script should say so and compare nothing:\n{result.stdout}")
    print(f"PASS: the lit copy renders with its 3 lights (center {list(center)})")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--peer", required=True)
    parser.add_argument("--shot", required=True)
    parser.add_argument("--shared", required=True)
    parser.add_argument("--work", required=True)
    return run_checks(run, parser.parse_args())


if __name__ == "__main__":
    sys.exit(main())
