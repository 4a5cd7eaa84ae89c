#!/usr/bin/env python3
"""nacre-shot --pick against the frame's own G-buffer.

    pick_test.py SHOT IMGSTATS SCENE WxH OUTPUT_DIR X,Y=NODE ...

For each X,Y=NODE: the picked node must be NODE ("-": nothing under the pixel, "*": any node), and a
hit's world position and normal must be the position and normal AOVs at that pixel (position within
1 mm: the AOV is float32, camera-relative; normal within 2e-3: the AOV's normal is octahedral 2 x 16 bits).
"""
import json
import re
import subprocess
import sys
from pathlib import Path


def main(argv):
    shot, imgstats, scene, size, output_dir = argv[1:6]
    cases = argv[6:]
    out = Path(output_dir)
    out.mkdir(parents=True, exist_ok=True)
    for aov in ("position", "normal"):
        subprocess.run([shot, scene, "-o", str(out / (aov + ".exr")), "--size", size, "--aov", aov],
                       check=True, stderr=subprocess.DEVNULL)
    failures = []
    for case in cases:
        pixel, expected = case.split("=", 1)
        x, y = pixel.split(",")
        run = subprocess.run([shot, scene, "--size", size, "--pick", pixel], capture_output=True, text=True)
        if run.returncode != 0:
            failures.append("%s: nacre-shot exit %d: %s" % (pixel, run.returncode, run.stderr))
            continue
        report = json.loads(run.stdout)
        if expected == "-":
            if report["hit"]:
                failures.append("%s: expected nothing, picked %s" % (pixel, report["node"]["name"]))
            else:
                print("%s: %s" % (pixel, report["message"]))
            continue
        if not report["hit"]:
            failures.append("%s: expected %s, picked nothing" % (pixel, expected))
            continue
        node = report["node"]["name"]
        if expected != "*" and node != expected:
            failures.append("%s: picked %s, expected %s" % (pixel, node, expected))
        for field, tolerance in (("position", 1e-3), ("normal", 2e-3)):
            stats = subprocess.run([imgstats, str(out / (field + ".exr")), "--pixel", x, y],
                                   capture_output=True, text=True, check=True).stdout
            match = re.search(r"pixel \(%s,%s\): (\S+) (\S+) (\S+)" % (x, y), stats)
            reference = [float(v) for v in match.groups()]
            picked = report[field]
            error = max(abs(a - b) for a, b in zip(picked, reference))
            print("%s: %s %s picked %s, G-buffer %s (max difference %.2g)" % (pixel, node, field,
                  ["%.6g" % v for v in picked], ["%.6g" % v for v in reference], error))
            if error > tolerance:
                failures.append("%s: %s differs from the %s AOV by %.3g" % (pixel, field, field, error))
    for failure in failures:
        print("FAIL " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
