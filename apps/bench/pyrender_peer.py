"""Nacre's deferred and forward frames beside pyrender's, in one run on one machine (docs/performance.md).

    pyrender_peer.py --shot build/bin/nacre-shot [--scene DamagedHelmet.glb] [--rounds 5] [--frames 10]
                     [--size 1280x720] [--work DIR] [--csv FILE] [--platforms osmesa,egl]
                     [--baseline-shot OTHER/nacre-shot] [--write-scene FILE.glb]

The scene is DamagedHelmet with nacre-bench's three lights (a sun of 2 lux, a warm and a cool point
light of 4 cd) and one fixed perspective camera: the script writes them into a copy of the .glb
(KHR_lights_punctual, a camera node) for nacre-shot, and builds the same camera and lights in pyrender.
Rounds are interleaved: each renders pyrender through OSMesa and EGL, then nacre-shot deferred and
forward, each `--frames` frames after a warm-up; every ratio is taken within a round and the medians
over the rounds printed. pyrender's time is its render() without the read-back (its renderer's draw and
a glFinish, as nacre-shot times its frame); the full render(), with the color and depth read back, is
printed beside it.

pyrender is a benchmark-only peer, not a dependency of Nacre: scripts/bench-pyrender.sh installs it
(pyrender 0.1.45, with PyOpenGL 3.1.7 for its OSMesa platform) into a virtual environment. Run outside
one, or where pyrender cannot make a context, the script says so and exits 0 with no comparison.
"""
import argparse
import json
import os
import statistics
import struct
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SIZE = (1280, 720)
CAMERA_Z = 3.0           # the camera looks down -Z at the helmet from (0, 0, 3)
CAMERA_YFOV = 0.8        # radians
CAMERA_ZNEAR = 0.05
SUN_LUX = 2.0            # nacre-bench's addHelmetLights: a sun pointing down -Z...
POINT_CANDELA = 4.0      # ...and two point lights
POINTS = (((1.5, 1.0, 2.0), (1.0, 0.8, 0.6)), ((-1.5, 0.5, 2.0), (0.6, 0.8, 1.0)))
GLB_MAGIC, JSON_CHUNK = 0x46546C67, 0x4E4F534A


def write_lit_copy(source: Path, target: Path, size):
    """source's GLB with the camera and the three lights added as nodes of its default scene."""
    data = source.read_bytes()
    magic, _, _ = struct.unpack_from("<III", data, 0)
    if magic != GLB_MAGIC:
        raise SystemExit(f"{source}: not a binary glTF")
    json_length, chunk_type = struct.unpack_from("<II", data, 12)
    if chunk_type != JSON_CHUNK:
        raise SystemExit(f"{source}: the first chunk is not JSON")
    gltf = json.loads(data[20:20 + json_length])
    rest = data[20 + json_length:]
    gltf.setdefault("extensionsUsed", []).append("KHR_lights_punctual")
    lights = [{"type": "directional", "intensity": SUN_LUX}]
    lights += [{"type": "point", "intensity": POINT_CANDELA, "color": list(color)} for _, color in POINTS]
    gltf.setdefault("extensions", {})["KHR_lights_punctual"] = {"lights": lights}
    gltf.setdefault("cameras", []).insert(0, {"type": "perspective", "perspective": {
        "yfov": CAMERA_YFOV, "znear": CAMERA_ZNEAR, "aspectRatio": size[0] / size[1]}})
    for camera_node in (n for n in gltf.get("nodes", []) if "camera" in n):
        camera_node["camera"] += 1
    nodes = gltf.setdefault("nodes", [])
    first = len(nodes)
    nodes.append({"camera": 0, "translation": [0.0, 0.0, CAMERA_Z]})
    nodes.append({"extensions": {"KHR_lights_punctual": {"light": 0}}})
    for i, (at, _) in enumerate(POINTS):
        nodes.append({"translation": list(at), "extensions": {"KHR_lights_punctual": {"light": i + 1}}})
    scene = gltf["scenes"][gltf.get("scene", 0)]
    scene["nodes"] = list(range(first, len(nodes))) + scene.get("nodes", [])
    text = json.dumps(gltf).encode()
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), JSON_CHUNK) + text + rest
    target.write_bytes(struct.pack("<III", GLB_MAGIC, 2, 12 + len(body)) + body)


class PyrenderPeer:
    """pyrender's scene and renderer on one platform (its OSMesa or EGL context)."""

    def __init__(self, scene_file: Path, size, platform: str):
        os.environ["PYOPENGL_PLATFORM"] = platform
        import numpy as np
        import pyrender
        import trimesh
        from OpenGL import GL
        self.gl = GL
        self.scene = pyrender.Scene.from_trimesh_scene(trimesh.load(str(scene_file)), bg_color=[0, 0, 0, 1],
                                                       ambient_light=[0, 0, 0])
        pose = np.eye(4)
        pose[2, 3] = CAMERA_Z
        self.scene.add(pyrender.PerspectiveCamera(yfov=CAMERA_YFOV, znear=CAMERA_ZNEAR,
                                                  aspectRatio=size[0] / size[1]), pose=pose)
        self.scene.add(pyrender.DirectionalLight(intensity=SUN_LUX), pose=np.eye(4))  # points down -Z
        for at, color in POINTS:
            light_pose = np.eye(4)
            light_pose[:3, 3] = at
            self.scene.add(pyrender.PointLight(color=color, intensity=POINT_CANDELA), pose=light_pose)
        self.renderer = pyrender.OffscreenRenderer(*size)
        self.flags = pyrender.RenderFlags.NONE
        self.renderer.render(self.scene)  # warm-up: shaders, texture uploads

    def frame_ms(self):
        """The draw alone (no read-back), glFinish'd."""
        start = time.perf_counter()
        self.renderer._renderer.render(self.scene, self.flags)
        self.gl.glFinish()
        return (time.perf_counter() - start) * 1e3

    def full_frame_ms(self):
        """render() as a user calls it: the draw and the color and depth read back into numpy arrays."""
        start = time.perf_counter()
        self.renderer.render(self.scene)
        return (time.perf_counter() - start) * 1e3

    def close(self):
        self.renderer.delete()


def pyrender_round(platform, scene_file, size, frames):
    """One round of one platform in a child process (a process holds one PyOpenGL platform)."""
    code = ("import sys, json; sys.path.insert(0, %r); import pyrender_peer as p; from pathlib import Path;"
            "peer = p.PyrenderPeer(Path(%r), (%d, %d), %r);"
            "draw = [peer.frame_ms() for _ in range(%d)]; full = [peer.full_frame_ms() for _ in range(%d)];"
            "peer.close(); print(json.dumps({'draw': draw, 'full': full}))"
            % (str(Path(__file__).parent), str(scene_file), size[0], size[1], platform, frames, frames))
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=900)
    if result.returncode != 0:
        lines = [line.strip() for line in result.stderr.splitlines() if line.strip()]
        reason = next((line for line in reversed(lines) if "Error" in line or "error" in line), None)
        return None, reason or (lines[-1] if lines else f"exit {result.returncode}")
    times = json.loads(result.stdout.strip().splitlines()[-1])
    return {k: statistics.median(v) for k, v in times.items()}, None


def nacre_round(shot, scene_file, size, frames, work, forward):
    command = [shot, str(scene_file), "-o", str(work / "nacre.png"), "--size", f"{size[0]}x{size[1]}",
               "--repeat", str(frames), "--json"] + (["--forward"] if forward else [])
    result = subprocess.run(command, capture_output=True, text=True, timeout=900)
    if result.returncode != 0:
        raise SystemExit(f"nacre-shot failed ({result.returncode}): {result.stderr}")
    return json.loads(result.stdout)["frame_ms"]["median"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--shot", required=True, help="nacre-shot")
    default_scene = Path(__file__).resolve().parents[2] / "../shared/assets/gltf/DamagedHelmet/glTF-Binary/DamagedHelmet.glb"
    parser.add_argument("--scene", default=str(default_scene.resolve()))
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--frames", type=int, default=10)
    parser.add_argument("--size", default=f"{SIZE[0]}x{SIZE[1]}")
    parser.add_argument("--work", default=None)
    parser.add_argument("--csv", default=None)
    parser.add_argument("--platforms", default="osmesa,egl")
    parser.add_argument("--baseline-shot", default=None,
                        help="another nacre-shot (an earlier build) timed in the same rounds, deferred and forward")
    parser.add_argument("--write-scene", default=None, metavar="FILE.glb",
                        help="only write the lit copy of --scene (camera and lights added) and exit")
    args = parser.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    if args.write_scene:
        write_lit_copy(Path(args.scene), Path(args.write_scene), size)
        return 0
    try:
        import pyrender  # noqa: F401  (only to say early that it is absent)
    except ImportError as e:
        print(f"pyrender_peer: pyrender is not installed ({e}); scripts/bench-pyrender.sh installs it in a "
              "virtual environment. No comparison.")
        return 0
    work = Path(args.work or tempfile.mkdtemp(prefix="nacre-pyrender-"))
    work.mkdir(parents=True, exist_ok=True)
    scene_file = work / "helmet-3-lights.glb"
    write_lit_copy(Path(args.scene), scene_file, size)
    platforms = args.platforms.split(",")
    rows = []
    for round_index in range(args.rounds):
        row = {"round": round_index}
        for platform in platforms:
            times, error = pyrender_round(platform, scene_file, size, args.frames)
            if times is None:
                print(f"pyrender_peer: pyrender through {platform}: no frame ({error})")
                continue
            row[f"pyrender_{platform}_ms"] = times["draw"]
            row[f"pyrender_{platform}_full_ms"] = times["full"]
        row["deferred_ms"] = nacre_round(args.shot, scene_file, size, args.frames, work, False)
        row["forward_ms"] = nacre_round(args.shot, scene_file, size, args.frames, work, True)
        if args.baseline_shot:
            row["baseline_deferred_ms"] = nacre_round(args.baseline_shot, scene_file, size, args.frames, work, False)
            row["baseline_forward_ms"] = nacre_round(args.baseline_shot, scene_file, size, args.frames, work, True)
        peers = [row[f"pyrender_{p}_ms"] for p in platforms if f"pyrender_{p}_ms" in row]
        if peers:
            row["pyrender_ms"] = min(peers)  # the faster platform of the round
            row["deferred_over_pyrender"] = row["deferred_ms"] / row["pyrender_ms"]
            row["forward_over_pyrender"] = row["forward_ms"] / row["pyrender_ms"]
            row["pyrender_full_ms"] = min(row[f"pyrender_{p}_full_ms"] for p in platforms
                                          if f"pyrender_{p}_full_ms" in row)
            if args.baseline_shot:
                row["baseline_deferred_over_pyrender"] = row["baseline_deferred_ms"] / row["pyrender_ms"]
        row["deferred_over_forward"] = row["deferred_ms"] / row["forward_ms"]
        if args.baseline_shot:
            row["baseline_deferred_over_forward"] = row["baseline_deferred_ms"] / row["baseline_forward_ms"]
        rows.append(row)
        print("round %d: " % round_index + ", ".join(f"{k} {v:.2f}" for k, v in row.items() if k != "round"),
              flush=True)
    if not any("pyrender_ms" in r for r in rows):
        print("pyrender_peer: pyrender made no frame on any platform: no comparison")
        return 0
    print(f"\n{Path(args.scene).name}, {size[0]}x{size[1]}, {args.rounds} rounds of {args.frames} frames; "
          "medians over the rounds (ms; ratios taken within each round):")
    for key in sorted({k for r in rows for k in r if k != "round"}):
        values = [r[key] for r in rows if key in r]
        print(f"  {key:32s} {statistics.median(values):8.3f}  ({min(values):.3f}-{max(values):.3f})")
    if args.csv:
        keys = sorted({k for r in rows for k in r})
        with open(args.csv, "w") as out:
            out.write(",".join(keys) + "\n")
            for r in rows:
                out.write(",".join(str(r.get(k, "")) for k in keys) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
