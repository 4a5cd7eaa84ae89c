"""nacre-bench's scene rounds (docs/lights.md, "nacre-bench") at a tiny size: one CSV row per scene and
one "forward:" row per light scene, the first scene's ratio to itself exactly 1, every other ratio and
time positive and finite, the tiled scene's lights per pixel between 1 and its light count, and the
stdout table naming the first scene as the one /first divides by. Python 3 standard library only.

    bench_scenes.py --bench nacre-bench --assets ASSETS_DIR --work DIR
"""

import argparse
import csv
import math
import shutil
import subprocess
import sys
from pathlib import Path

from shotlib import EXIT_NO_CONTEXT, TestSkipped, check, run_checks


def run(args):
    work = Path(args.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    table = work / "scenes.csv"
    scenes = [Path(args.assets) / "bench" / name for name in ("lights-1.gltf", "lights-64.gltf")]
    result = subprocess.run([args.bench, *map(str, scenes), "--no-knobs", "--size", "128x72", "--frames", "3",
                             "--csv", str(table)], capture_output=True, text=True, timeout=120)
    if result.returncode == EXIT_NO_CONTEXT:
        raise TestSkipped(f"no GL context: {result.stderr.strip()}")
    check(result.returncode == 0, f"exit {result.returncode}: {result.stderr}")
    check("first scene (lights-1.gltf)" in result.stdout, f"the table does not name its first scene:\n{result.stdout}")
    rows = {row["scene"]: row for row in csv.DictReader(table.open())}
    check(set(rows) == {"lights-1.gltf", "lights-64.gltf", "forward:lights-1.gltf", "forward:lights-64.gltf"},
          f"rows: {sorted(rows)}")
    check(float(rows["lights-1.gltf"]["ratio_to_first"]) == 1.0, "the first scene's ratio to itself is not 1")
    for name, row in rows.items():
        for column in ("frame_median", "frame_min", "frame_max", "floor_median", "nacre_floor_median", "ratio_to_first"):
            value = float(row[column])
            check(math.isfinite(value) and value > 0.0, f"{name}: {column} = {row[column]}")
        check(float(row["frame_min"]) <= float(row["frame_median"]) <= float(row["frame_max"]),
              f"{name}: min <= median <= max fails")
    tiled = rows["lights-64.gltf"]
    check(tiled["culling"] == "tiled", f"lights-64 culling: {tiled['culling']}")
    check(1.0 <= float(tiled["lights_per_pixel_mean"]) <= 64.0, f"lights-64 lights a pixel: {tiled['lights_per_pixel_mean']}")
    check(float(rows["lights-64.gltf"]["ratio_to_floor"]) > 0.0, "lights-64: no ratio to the floor")
    check(float(rows["lights-64.gltf"]["ratio_to_nacre_floor"]) > 0.0, "lights-64: no ratio to the nacre floor")
    print(f"PASS: {len(rows)} rows; lights-64 at {float(tiled['ratio_to_first']):.2f}x lights-1")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bench", required=True)
    parser.add_argument("--assets", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    return run_checks(run, args)


if __name__ == "__main__":
    sys.exit(main())
