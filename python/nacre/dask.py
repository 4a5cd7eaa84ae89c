"""Batches of frames on a Dask cluster (Debian's python3-distributed): docs/python.md, "Batches".

A job is a dict:

    {"scene": "model.glb",            # the file (the workers must see it at this path)
     "width": 640, "height": 480,     # optional (default 640 x 480)
     "poses": [[...4x4...], ...],     # or "cv_poses" with "intrinsics", or "camera": 0, or none
     "outputs": ["color", "depth"],   # as Renderer.render
     "render": {"exposure": 1.0},     # optional: any other Renderer.render keyword
     "load": {"env": "studio.hdr"},   # optional: any Renderer.load keyword
     "output": "out/job-17.npz"}      # optional: the worker writes the arrays there and returns the path

Each worker process keeps one Renderer per image size and backend (one GL context, made on its first
job) and its most recently used scenes, so a worker loads a scene once for all the jobs that share
it. A job that fails (a bad file, a bad pose) returns {"ok": False, "error": "ValueError: ..."} and the
others go on.
"""

import collections
import os
import threading

import numpy as np

import nacre

# Per worker process: Renderers by (width, height, backend), scenes by (renderer, file, load options).
_lock = threading.Lock()
_renderers = {}
_scenes = collections.OrderedDict()
SCENES_KEPT = 8  # loaded scenes a worker keeps (least recently used dropped first)


def _renderer(width, height, backend):
    key = (width, height, backend)
    with _lock:
        if key not in _renderers:
            _renderers[key] = nacre.Renderer(width=width, height=height, backend=backend)
        return _renderers[key]


def _scene(renderer, path, load_options):
    key = (id(renderer), os.path.abspath(path), repr(sorted(load_options.items())))
    with _lock:
        if key in _scenes:
            _scenes.move_to_end(key)
            return _scenes[key]
    scene = renderer.load(path, **load_options)
    with _lock:
        _scenes[key] = scene
        while len(_scenes) > SCENES_KEPT:
            _scenes.popitem(last=False)
    return scene


def render_job(job):
    """Renders one job in this process (a Dask task, or a plain call). Never raises for a bad job."""
    try:
        renderer = _renderer(int(job.get("width", 640)), int(job.get("height", 480)), job.get("backend", "auto"))
        scene = _scene(renderer, job["scene"], dict(job.get("load", {})))
        options = dict(job.get("render", {}))
        for key in ("camera", "intrinsics", "time"):
            if key in job:
                options[key] = job[key]
        for key in ("pose", "poses", "cv_pose", "cv_poses"):
            if key in job:
                options[key] = np.asarray(job[key], dtype=np.float64)
        arrays = renderer.render(scene, outputs=list(job.get("outputs", ["color"])), **options)
        result = {"ok": True, "scene": job["scene"], "frame_ms": [f["frame_ms"] for f in renderer.last_frame_stats()]}
        if "output" in job:
            folder = os.path.dirname(job["output"])
            if folder:
                os.makedirs(folder, exist_ok=True)
            partial = job["output"] + ".partial.npz"  # never a half-written file under the real name
            np.savez(partial, **arrays)
            os.replace(partial, job["output"])
            result["output"] = job["output"]
        else:
            result["arrays"] = arrays
        return result
    except Exception as error:  # the job's failure is its result: the batch goes on
        return {"ok": False, "scene": job.get("scene"), "error": f"{type(error).__name__}: {error}"}


def submit_jobs(client, jobs, **submit_options):
    """Submits every job to the cluster of `client` (a distributed.Client); returns their futures.

    Jobs of one scene are submitted together so that the scheduler tends to keep them on one worker
    (each worker loads a scene once and keeps it)."""
    ordered = sorted(range(len(jobs)), key=lambda i: str(jobs[i].get("scene")))
    futures = [None] * len(jobs)
    for i in ordered:
        futures[i] = client.submit(render_job, jobs[i], pure=False, **submit_options)
    return futures


def run_jobs(client, jobs, **submit_options):
    """Renders the jobs on the cluster and returns their results, in the jobs' order."""
    return client.gather(submit_jobs(client, jobs, **submit_options))
