"""nacre-bench --knobs-only (docs/quality-knobs.md) at a tiny size: every knob writes its CSV rows
("knob:<name>=<value>"), every error is finite and non-negative, the reference setting's error is 0,
the errors fall where they must (SH order, light cut-off, subdivision level), and the SVG has one
panel per knob. The knobs that need NACRE_SHARED_ASSETS must say on stderr that they were skipped when
it is absent (--shared-assets to a missing folder). Python 3 standard library only.

    bench_knobs.py --bench nacre-bench --shared SHARED_ASSETS --work DIR
"""

import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ElementTree
from pathlib import Path

from shotlib import EXIT_NO_CONTEXT, TestSkipped, check, run_checks

# Knobs on the project's own assets, and those on the shared ones (venice_sunset_1k, sample models).
OWN = ["light_cutoff", "subdivision", "aa_edges"]
SHARED = {"sh_order": "hdr/venice_sunset_1k.hdr", "sh_window": "hdr/venice_sunset_1k.hdr",
          "prefilter_samples": "gltf/MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf",
          "cube_size": "gltf/MetalRoughSpheresNoTextures/glTF/MetalRoughSpheresNoTextures.gltf",
          "anisotropy": "gltf/DamagedHelmet/glTF-Binary/DamagedHelmet.glb",
          "aa_cost": "gltf/DamagedHelmet/glTF-Binary/DamagedHelmet.glb"}
# Knobs whose reference is a brute-force integral or an exact value rather than one of their settings
# (aa_edges: each pixel's covered area): no reference row.
BRUTE_FORCE = {"sh_order", "sh_window", "aa_edges"}


def number(text):
    return float(text) if text != "" else None


def run(args):
    work = Path(args.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    table, plot = work / "knobs.csv", work / "knobs.svg"
    # The knobs bypass the preprocessing cache; NACRE_CACHE_DIR keeps anything else out of the home folder.
    environment = dict(os.environ, NACRE_CACHE_DIR=str(work / "cache"))
    result = subprocess.run([args.bench, "--knobs-only", "--size", "160x90", "--frames", "1", "--csv", str(table),
                             "--plot", str(plot)], capture_output=True, text=True, timeout=300, env=environment)
    if result.returncode == EXIT_NO_CONTEXT:
        raise TestSkipped(f"no GL context: {result.stderr.strip()}")
    check(result.returncode == 0, f"exit {result.returncode}: {result.stderr}")
    check("knob:" in result.stdout, "no knob table on stdout")

    rows = list(csv.DictReader(table.open()))
    knobs = {}
    for row in rows:
        name, _, value = row["scene"].partition("=")
        check(name.startswith("knob:"), f"--knobs-only wrote a scene row: {row['scene']}")
        check(None not in row and all(v is not None for v in row.values()),
              f"{row['scene']}: not as many fields as the header")
        knobs.setdefault(name[len("knob:"):], []).append((value, row))

    shared = Path(args.shared)
    expected = list(OWN)
    for knob, asset in SHARED.items():
        if (shared / asset).exists():
            expected.append(knob)
        else:
            check(knob in result.stderr and "skipped" in result.stderr,
                  f"{knob}: {shared / asset} is absent but stderr does not say the knob was skipped")
    for knob in expected:
        check(knob in knobs, f"no rows for knob {knob} (have {sorted(knobs)})")

    errors = {}
    for knob, entries in knobs.items():
        check(len(entries) >= 3, f"{knob}: only {len(entries)} settings")
        series = []
        for value, row in entries:
            frame, time = number(row["frame_median"]), number(row["time_ms"])
            check(frame is not None and math.isfinite(frame) and frame > 0.0, f"{knob}={value}: frame time {frame}")
            check(time is not None and time >= frame, f"{knob}={value}: time {time} below the frame's {frame}")
            triple = [number(row[c]) for c in ("max_error", "mean_error", "relative_mean_error")]
            check(all(e is not None and math.isfinite(e) and e >= 0.0 for e in triple),
                  f"{knob}={value}: errors {triple} not finite and non-negative")
            check(triple[1] <= triple[0] * (1 + 1e-9), f"{knob}={value}: mean error above the max {triple}")
            if row["reference"] == "1":
                check(triple == [0.0, 0.0, 0.0], f"{knob}={value}: the reference setting has error {triple}")
            series.append((value, triple))
        references = [value for value, row in entries if row["reference"] == "1"]
        if knob in BRUTE_FORCE:
            check(not references, f"{knob}: a reference row {references} although the reference is brute force")
        else:
            check(references == [entries[-1][0]], f"{knob}: reference rows {references}, not the last setting")
            # (Not anisotropy: a driver without anisotropic filtering renders every setting the same.)
            check(knob == "anisotropy" or series[0][1][1] > 0.0,
                  f"{knob}: the lowest setting matches the reference exactly")
        errors[knob] = series

    if "sh_order" in errors:
        orders = errors["sh_order"]
        check([v for v, _ in orders] == [str(n) for n in range(9)], f"sh_order settings {[v for v, _ in orders]}")
        mean = [e[1] for _, e in orders]
        for low, high in zip(range(8), range(1, 9)):
            # Odd orders above 1 add nothing to irradiance (A_l = 0), so equal is allowed; a rise is not.
            check(mean[high] <= mean[low] * 1.01 + 1e-7,
                  f"SH mean radiance error rises from order {low} to {high}: {mean[low]:.4g} -> {mean[high]:.4g}")
        check(mean[8] < 0.1 * mean[0], f"SH order 8 is not 10x better than order 0: {mean[0]:.4g}, {mean[8]:.4g}")
        check(orders[8][1][2] < 0.01, f"SH order 8 is {100 * orders[8][1][2]:.2f} % off the brute-force reference")
    cutoff = errors["light_cutoff"]  # settings from the largest cut-off to 0
    for (a, ea), (b, eb) in zip(cutoff, cutoff[1:]):
        check(eb[1] <= ea[1] * 1.01 + 1e-7, f"cut-off {a} -> {b}: mean error rises {ea[1]:.4g} -> {eb[1]:.4g}")
    levels = knobs["subdivision"]
    triangles = [number(row["triangles"]) for _, row in levels]
    check(all(b > 3.5 * a for a, b in zip(triangles, triangles[1:])),
          f"subdivision triangles do not grow about 4x per level: {triangles}")
    check(errors["subdivision"][-2][1][1] < errors["subdivision"][0][1][1],
          "subdivision: the level below the reference is no closer to it than level 0")
    edges = [e[1] for _, e in errors["aa_edges"]]  # samples 1, 2, 4, 8, 16, then fxaa (one sample, filtered)
    check([v for v, _ in errors["aa_edges"]] == ["1", "2", "4", "8", "16", "fxaa"],
          f"aa_edges settings {errors['aa_edges']}")
    edges, fxaa = edges[:5], edges[5]
    check(all(b < a for a, b in zip(edges, edges[1:])), f"aa_edges: the edge error does not fall with samples: {edges}")
    check(edges[0] > 0.1 and edges[3] < 0.07, f"aa_edges: mean edge errors {edges} (one sample about 0.17)")
    check(fxaa < 0.8 * edges[0], f"aa_edges: fxaa's mean edge error {fxaa} is not below one sample's {edges[0]}")
    if "cube_size" in knobs:
        cube_bytes = [number(row["bytes"]) for _, row in knobs["cube_size"]]
        check(all(b > a for a, b in zip(cube_bytes, cube_bytes[1:])), f"cube bytes do not grow: {cube_bytes}")

    svg = ElementTree.parse(plot).getroot()
    titles = [t.text or "" for t in svg.iter("{http://www.w3.org/2000/svg}text") if t.get("font-weight") == "bold"]
    check(len(titles) == len(knobs), f"{len(titles)} SVG panels for {len(knobs)} knobs")
    check(all(any(t.startswith(k + ":") for t in titles) for k in knobs), f"SVG panels {titles}")
    # Without the shared assets, their knobs are skipped with a message, and the run still succeeds.
    absent = work / "no-shared-assets"
    lone = work / "lone.csv"
    result = subprocess.run([args.bench, "--knobs-only", "--knobs", "sh,prefilter,anisotropy,antialiasing", "--shared-assets",
                             str(absent), "--csv", str(lone)], capture_output=True, text=True, timeout=120,
                            env=environment)
    check(result.returncode == 0, f"without shared assets: exit {result.returncode}: {result.stderr}")
    for knob in SHARED:
        check(f"{knob}" in result.stderr, f"without shared assets, stderr does not name {knob}: {result.stderr}")
    check(result.stderr.count("skipped") == 4 and str(absent) in result.stderr,
          f"without shared assets, not four skip messages naming the folder: {result.stderr}")
    # Only aa_edges, on the project's own square, has rows.
    lone_rows = [line.partition(",")[0].partition("=")[0] for line in lone.read_text().splitlines()[1:]]
    check(set(lone_rows) == {"knob:aa_edges"}, f"without shared assets, rows of {sorted(set(lone_rows))}")
    print(f"PASS: {len(rows)} rows, knobs {', '.join(sorted(knobs))}; shared-asset knobs skipped without them")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bench", required=True)
    parser.add_argument("--shared", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    return run_checks(run, args)


if __name__ == "__main__":
    sys.exit(main())
