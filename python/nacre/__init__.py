"""Nacre: glTF 2.0 scenes rendered headless, physically based, into numpy arrays.

    import nacre
    r = nacre.Renderer(width=640, height=480)        # backend="auto" (EGL, then OSMesa), "egl", "osmesa"
    s = r.load("model.gltf")                         # ValueError on bad input, with nacre-shot's message
    out = r.render(s, camera=0, outputs=["color", "depth", "instance"])
    out = r.render(s, pose=camera_to_world, yfov=0.8, outputs=["color", "depth"])
    out["color"]                                     # H x W x 4 uint8, the pixels nacre-shot writes

One Renderer owns one GL context for its lifetime (on a thread of its own, so it may be called from
any Python thread; the GIL is released while it renders). Scenes load once and stay on the GPU until
the Scene object is freed. docs/python.md has every argument, the outputs and their conventions.
"""

import os as _os

from . import _nacre
from ._nacre import Scene, output_names

__all__ = ["Renderer", "Scene", "output_names"]

# An installed package carries the shaders beside this file (setup.py); from a build tree the module
# reads the source tree's (or $NACRE_SHADER_DIR).
_PACKAGED_SHADERS = _os.path.join(_os.path.dirname(__file__), "shaders")


class Renderer(_nacre.Renderer):
    """One headless GL context and the frames rendered with it.

    Renderer(width=640, height=480, backend="auto")
      load(path, scene=None, variant="", env="", env_intensity=1.0, env_rotation=0.0, env_background="blur",
           sh_order=2, sh_window=None, max_*=..., anisotropy=1.0) -> Scene
      render(scene, *, camera=None, pose=None, poses=None, yfov=0.8, intrinsics=None, cv_pose=None,
             cv_poses=None, znear=None, zfar=None, outputs=["color"], lights=None, scene_lights=True,
             default_light=True, exposure=0.0, tonemap="neutral", light_culling="auto",
             forward=False, time=None, animation="all") -> dict of numpy arrays
    """

    def __init__(self, width=640, height=480, backend="auto"):
        shaders = _PACKAGED_SHADERS if _os.path.isdir(_PACKAGED_SHADERS) else ""
        super().__init__(width, height, backend, shaders)

    def load(self, path, *args, **kwargs):
        if "env" in kwargs and kwargs["env"] is not None:
            kwargs["env"] = _os.fspath(kwargs["env"])
        elif "env" in kwargs:
            kwargs["env"] = ""
        return super().load(_os.fspath(path), *args, **kwargs)
