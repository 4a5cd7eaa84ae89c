#!/usr/bin/env python3
"""Markdown tables from nacre-bench's JSON (--benchmark_out=FILE --benchmark_out_format=json, run with
--benchmark_repetitions=N --benchmark_report_aggregates_only=true): median CPU times, BVH against brute
force, and the growth of each series (slope of log time over log n between successive sizes)."""
import json
import math
import sys


def main(path):
    runs = json.load(open(path))["benchmarks"]
    median = {}
    counters = {}
    for run in runs:
        if run.get("aggregate_name") != "median":
            continue
        name = run["run_name"]
        unit = {"ns": 1e-6, "us": 1e-3, "ms": 1.0}[run["time_unit"]]
        median[name] = run["cpu_time"] * unit  # milliseconds
        counters[name] = run
    sizes = sorted({int(n.split("/")[2]) for n in median})
    layouts = ["uniform", "clustered"]
    print("Build (median CPU ms; MiB: the tree with its copies of the boxes):\n")
    print("| layout | " + " | ".join("%d" % n for n in sizes) + " | growth (log-log slope, last decade) |")
    print("|---|" + "---|" * (len(sizes) + 1))
    for layout in layouts:
        times = [median["build/%s/%d" % (layout, n)] for n in sizes]
        mib = [counters["build/%s/%d" % (layout, n)]["MiB"] for n in sizes]
        cells = ["%.3g ms (%.3g MiB)" % (t, m) for t, m in zip(times, mib)]
        slope = math.log(times[-1] / times[-2]) / math.log(sizes[-1] / sizes[-2])
        print("| %s | %s | %.2f |" % (layout, " | ".join(cells), slope))
    print("\nCull (median CPU ms, brute force / BVH = speed-up):\n")
    percents = sorted({int(n.split("/")[3].rstrip("%")) for n in median if n.startswith("cull/")})
    print("| layout | n | " + " | ".join("%d%% visible" % p for p in percents) + " |")
    print("|---|---|" + "---|" * len(percents))
    for layout in layouts:
        for n in sizes:
            cells = []
            for p in percents:
                brute = median["cull/%s/%d/%d%%/brute" % (layout, n, p)]
                bvh = median["cull/%s/%d/%d%%/bvh" % (layout, n, p)]
                cells.append("%.3g / %.3g = **%.1f×**" % (brute, bvh, brute / bvh))
            print("| %s | %d | %s |" % (layout, n, " | ".join(cells)))
    print("\nCull growth (log-log slope of time over n, 10^5 -> 10^6):\n")
    print("| layout | method | " + " | ".join("%d%%" % p for p in percents) + " |")
    print("|---|---|" + "---|" * len(percents))
    for layout in layouts:
        for method in ("brute", "bvh"):
            slopes = []
            for p in percents:
                a = median["cull/%s/%d/%d%%/%s" % (layout, sizes[-2], p, method)]
                b = median["cull/%s/%d/%d%%/%s" % (layout, sizes[-1], p, method)]
                slopes.append("%.2f" % (math.log(b / a) / math.log(sizes[-1] / sizes[-2])))
            print("| %s | %s | %s |" % (layout, method, " | ".join(slopes)))


if __name__ == "__main__":
    main(sys.argv[1])
