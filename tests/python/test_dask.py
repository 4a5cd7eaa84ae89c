"""Batches on a local Dask cluster of 2 worker processes (one thread each): every job's arrays equal a
local render of the same job, and a job on a bad file fails alone, with nacre-shot's message."""

import numpy as np
import pytest

from conftest import DEFAULT_SCENE, SPHERE_SCENE
from test_cameras import look_at

distributed = pytest.importorskip("distributed")
import nacre.dask  # noqa: E402


def jobs(tmp_path):
    listing = []
    for i, angle in enumerate(np.linspace(0, 2 * np.pi, 6, endpoint=False)):
        pose = look_at(np.array([3 * np.sin(angle), 0.4, 3 * np.cos(angle)]), np.zeros(3))
        listing.append({"scene": str(SPHERE_SCENE), "width": 64, "height": 48, "poses": [pose.tolist()],
                        "outputs": ["color", "depth"], "output": str(tmp_path / f"job-{i}.npz")})
    listing.append({"scene": str(DEFAULT_SCENE), "width": 64, "height": 48, "camera": 0, "outputs": ["instance"]})
    bad = tmp_path / "bad.gltf"
    bad.write_text('{"asset": {"version": "1.0"}}')
    listing.append({"scene": str(bad), "width": 64, "height": 48, "outputs": ["color"]})
    return listing


def test_local_cluster_renders_a_job_list(tmp_path):
    listing = jobs(tmp_path)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  env={"LP_NUM_THREADS": "1"}) as cluster, distributed.Client(cluster) as client:
        results = nacre.dask.run_jobs(client, listing)
    assert [r["ok"] for r in results] == [True] * 7 + [False]
    assert "ValueError" in results[-1]["error"] and "bad.gltf" in results[-1]["error"]
    # Each job equals the same job rendered here.
    for job, result in zip(listing[:-1], results[:-1]):
        local = nacre.dask.render_job({k: v for k, v in job.items() if k != "output"})
        assert local["ok"], local
        arrays = np.load(result["output"]) if "output" in result else result["arrays"]
        for name in job["outputs"]:
            np.testing.assert_array_equal(arrays[name], local["arrays"][name])
