"""The Python module's targets, measured in one run on one machine (docs/python.md, "Measured"):

  1. 200 poses of DamagedHelmet at 640x480, color and depth, in one process: nacre.Renderer beside
     pyrender's OffscreenRenderer (run by the benchmark-only virtual environment of
     scripts/bench-pyrender.sh), rounds interleaved, the ratio taken within each round;
  2. the binding's overhead: each call's Python wall time against the engine's own C++ time of the
     same call (Renderer.last_render_ms), one pose a call;
  3. a job list on a local Dask cluster: 2 worker processes with one rasterizer thread each
     (LP_NUM_THREADS=1) against one worker with two threads (LP_NUM_THREADS=2).

    python_peer.py --pyrender-python VENV/bin/python [--rounds 3] [--poses 200] [--size 640x480]
                   [--dask-frames 400] [--skip-dask] [--scene DamagedHelmet.glb]

Run by scripts/bench-python.sh. Without pyrender (no --pyrender-python, or it cannot make a context)
that comparison is skipped with a message.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import pyrender_peer  # noqa: E402  (the lit copy of the scene, pyrender's scene and lights)

import nacre  # noqa: E402


def orbit_poses(count, radius=pyrender_peer.CAMERA_Z):
    """Camera-to-world poses (OpenGL axes) on a circle about the helmet, looking at its center."""
    poses = []
    for i in range(count):
        angle = 2 * math.pi * i / count
        eye = np.array([radius * math.sin(angle), 0.3 * math.sin(3 * angle), radius * math.cos(angle)])
        back = eye / np.linalg.norm(eye)
        right = np.cross([0.0, 1.0, 0.0], back)
        right /= np.linalg.norm(right)
        pose = np.eye(4)
        pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = right, np.cross(back, right), back, eye
        poses.append(pose)
    return np.stack(poses)


PYRENDER_POSES = """
import json, sys, time
import numpy as np
sys.path.insert(0, sys.argv[1])
import pyrender_peer as p
from pathlib import Path
size = (int(sys.argv[3]), int(sys.argv[4]))
peer = p.PyrenderPeer(Path(sys.argv[2]), size, sys.argv[5])
poses = np.load(sys.argv[6])
camera = next(iter(peer.scene.camera_nodes))
start = time.perf_counter()
for pose in poses:
    peer.scene.set_pose(camera, pose)
    color, depth = peer.renderer.render(peer.scene)
seconds = time.perf_counter() - start
peer.close()
print(json.dumps({"seconds": seconds}))
"""


def pyrender_fps(python, scene, size, poses_file, count, platform):
    result = subprocess.run([python, "-c", PYRENDER_POSES, str(HERE), str(scene), str(size[0]), str(size[1]),
                             platform, str(poses_file)], capture_output=True, text=True, timeout=1800)
    if result.returncode != 0:
        lines = [line for line in result.stderr.splitlines() if line.strip()]
        return None, lines[-1] if lines else f"exit {result.returncode}"
    return count / json.loads(result.stdout.strip().splitlines()[-1])["seconds"], None


def nacre_fps(renderer, scene, poses):
    start = time.perf_counter()
    out = renderer.render(scene, poses=poses, yfov=pyrender_peer.CAMERA_YFOV, znear=pyrender_peer.CAMERA_ZNEAR,
                          outputs=["color", "depth"])
    seconds = time.perf_counter() - start
    assert out["color"].shape[0] == len(poses)
    return len(poses) / seconds


def overhead(renderer, scene, poses):
    """Per call of one pose: (Python wall time - the engine's C++ time) / the engine's C++ time."""
    ratios = []
    for pose in poses:
        start = time.perf_counter()
        renderer.render(scene, pose=pose, yfov=pyrender_peer.CAMERA_YFOV, znear=pyrender_peer.CAMERA_ZNEAR,
                        outputs=["color", "depth"])
        wall_ms = (time.perf_counter() - start) * 1e3
        ratios.append((wall_ms - renderer.last_render_ms) / renderer.last_render_ms)
    return statistics.median(ratios), max(ratios)


def dask_seconds(scene, size, poses, workers, threads, rasterizer_threads, frames_per_job):
    import distributed
    import nacre.dask
    jobs = [{"scene": str(scene), "width": size[0], "height": size[1], "outputs": ["color", "depth"],
             "poses": poses[i:i + frames_per_job].tolist(),
             "render": {"yfov": pyrender_peer.CAMERA_YFOV, "znear": pyrender_peer.CAMERA_ZNEAR}}
            for i in range(0, len(poses), frames_per_job)]
    with distributed.LocalCluster(n_workers=workers, threads_per_worker=threads, processes=True,
                                  dashboard_address=None, env={"LP_NUM_THREADS": str(rasterizer_threads)}) as cluster, \
            distributed.Client(cluster) as client:
        # Warm-up: each worker makes its context and loads the scene once (not timed).
        client.run(lambda: nacre.dask.render_job({**jobs[0], "poses": jobs[0]["poses"][:1]}))
        start = time.perf_counter()
        results = nacre.dask.run_jobs(client, jobs)
        seconds = time.perf_counter() - start
    failed = [r["error"] for r in results if not r["ok"]]
    if failed:
        raise SystemExit(f"dask jobs failed: {failed[0]}")
    return seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scene", type=Path, default=Path(__file__).resolve().parents[2].parent / "shared" /
                        "assets" / "gltf" / "DamagedHelmet" / "glTF-Binary" / "DamagedHelmet.glb")
    parser.add_argument("--pyrender-python")
    parser.add_argument("--platform", default="osmesa", help="pyrender's platform (osmesa or egl)")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--poses", type=int, default=200)
    parser.add_argument("--size", default="640x480")
    parser.add_argument("--dask-frames", type=int, default=400)
    parser.add_argument("--dask-frames-per-job", type=int, default=20)
    parser.add_argument("--skip-dask", action="store_true")
    args = parser.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    if not args.scene.exists():
        raise SystemExit(f"{args.scene}: not found (--scene)")

    with tempfile.TemporaryDirectory() as work:
        work = Path(work)
        lit = work / "helmet-lit.glb"
        pyrender_peer.write_lit_copy(args.scene, lit, size)
        poses = orbit_poses(args.poses)
        poses_file = work / "poses.npy"
        np.save(poses_file, poses)

        renderer = nacre.Renderer(width=size[0], height=size[1])
        scene = renderer.load(lit)
        renderer.render(scene, poses=poses[:2], outputs=["color", "depth"])  # warm-up: programs, first use
        print(f"machine: {os.cpu_count()} CPUs; {renderer.backend}; {renderer.gl_renderer}")
        print(f"{args.poses} poses of {args.scene.name} at {size[0]}x{size[1]}, color and depth, one process")
        ratios = []
        for round_index in range(args.rounds):
            ours = nacre_fps(renderer, scene, poses)
            theirs, why = (pyrender_fps(args.pyrender_python, args.scene, size, poses_file, args.poses, args.platform)
                           if args.pyrender_python else (None, "no --pyrender-python"))
            line = f"  round {round_index + 1}: nacre {ours:.1f} frames/s"
            if theirs:
                ratios.append(ours / theirs)
                line += f", pyrender ({args.platform}) {theirs:.1f} frames/s, ratio {ours / theirs:.2f}"
            else:
                line += f"; pyrender skipped: {why}"
            print(line, flush=True)
        if ratios:
            print(f"  nacre / pyrender frames per second: median {statistics.median(ratios):.2f} "
                  f"(rounds {min(ratios):.2f}-{max(ratios):.2f}; target >= 2)")
        median, worst = overhead(renderer, scene, poses[:50])
        print(f"binding overhead per call (one pose, color and depth), 50 calls: median {100 * median:.2f} %, "
              f"max {100 * worst:.2f} % of the C++ call (target <= 5 %)")
        del scene, renderer

        if not args.skip_dask:
            dask_poses = orbit_poses(args.dask_frames)
            two = dask_seconds(lit, size, dask_poses, 2, 1, 1, args.dask_frames_per_job)
            one = dask_seconds(lit, size, dask_poses, 1, 2, 2, args.dask_frames_per_job)
            print(f"{args.dask_frames} frames in jobs of {args.dask_frames_per_job} on a local Dask cluster: "
                  f"2 workers x 1 thread (LP_NUM_THREADS=1) {two:.1f} s ({args.dask_frames / two:.1f} frames/s); "
                  f"1 worker x 2 threads (LP_NUM_THREADS=2) {one:.1f} s ({args.dask_frames / one:.1f} frames/s); "
                  f"ratio {one / two:.2f} (target >= 1)")


if __name__ == "__main__":
    main()
