"""Cameras from a pose (glTF/OpenGL axes) and from OpenCV intrinsics and extrinsics, held to the
analytic unit sphere: the depth of each pixel is the distance along the view axis to where the
pixel's ray meets the sphere, computed here in double. The mesh is a UV sphere of 96 x 48 (its faces
lie inside the ideal sphere by at most 1 - cos(pi / 48) = 2.1e-3 along the normal), so the depth is
never nearer than the ideal one and farther by at most that sag over the cosine at the hit."""

import math

import numpy as np
import pytest

from conftest import HEIGHT, WIDTH

SAG = 1.0 - math.cos(math.pi / 48)
EYE = np.array([0.3, -0.2, 3.0])
YFOV = 0.9


def look_at(eye, target, up=(0.0, 1.0, 0.0)):
    """Camera-to-world in OpenGL axes: +X right, +Y up, looking down -Z."""
    back = eye - target
    back /= np.linalg.norm(back)
    right = np.cross(up, back)
    right /= np.linalg.norm(right)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = right, np.cross(back, right), back, eye
    return pose


def analytic_depth(pose, rays_camera):
    """Per ray (camera space, OpenGL axes), the view-axis depth of the unit sphere's first hit, or inf."""
    rotation, eye = pose[:3, :3], pose[:3, 3]
    d = rays_camera @ rotation.T  # world directions
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    b = d @ eye
    c = eye @ eye - 1.0
    disc = b * b - c
    t = -b - np.sqrt(np.maximum(disc, 0.0))
    forward = -rotation[:, 2]
    depth = np.where(disc > 0, t * (d @ forward), np.inf)
    hit = eye + t[..., None] * d
    cosine = np.abs(np.sum(hit * d, axis=-1))  # |n . d| at the hit (n = hit on the unit sphere)
    return depth, cosine


def pixel_rays_gl(yfov):
    """Rays through pixel centers (rows top to bottom), camera space, symmetric perspective."""
    t = math.tan(yfov / 2)
    x = ((np.arange(WIDTH) + 0.5) / WIDTH * 2 - 1) * t * WIDTH / HEIGHT
    y = (1 - (np.arange(HEIGHT) + 0.5) / HEIGHT * 2) * t
    xx, yy = np.meshgrid(x, y)
    return np.stack([xx, yy, -np.ones_like(xx)], axis=-1)


def check_depth(depth, pose, rays):
    expected, cosine = analytic_depth(pose, rays)
    inner = np.isfinite(expected) & (cosine > 0.45)  # away from the silhouette
    assert inner.sum() > 1000
    error = depth[inner] - expected[inner]
    assert error.min() > -1e-4, "nearer than the ideal sphere"
    assert np.all(error <= SAG / cosine[inner] + 1e-4), f"farther than the tessellation allows: {error.max()}"
    # Far from the sphere (the ray misses it by a margin): the background.
    outside = ~np.isfinite(expected)
    margin = np.ones_like(outside)
    for dy in (-2, -1, 0, 1, 2):
        for dx in (-2, -1, 0, 1, 2):
            margin &= np.roll(np.roll(outside, dy, 0), dx, 1)
    assert np.all(np.isposinf(depth[margin]))


def test_depth_from_a_pose_is_the_analytic_sphere(renderer, sphere_scene):
    pose = look_at(EYE, np.zeros(3))
    depth = renderer.render(sphere_scene, pose=pose, yfov=YFOV, outputs=["depth"])["depth"]
    check_depth(depth, pose, pixel_rays_gl(YFOV))


def test_opencv_camera_is_the_same_camera(renderer, sphere_scene):
    pose = look_at(EYE, np.zeros(3))
    f = 0.5 * HEIGHT / math.tan(YFOV / 2)
    cv_pose = np.linalg.inv(pose @ np.diag([1.0, -1.0, -1.0, 1.0]))  # world-to-camera, OpenCV axes
    gl = renderer.render(sphere_scene, pose=pose, yfov=YFOV, outputs=["depth", "color"])
    cv = renderer.render(sphere_scene, intrinsics=(f, f, (WIDTH - 1) / 2, (HEIGHT - 1) / 2), cv_pose=cv_pose,
                         outputs=["depth", "color"])
    finite = np.isfinite(gl["depth"])
    np.testing.assert_array_equal(finite, np.isfinite(cv["depth"]))
    np.testing.assert_allclose(cv["depth"][finite], gl["depth"][finite], rtol=1e-5)
    assert np.abs(cv["color"].astype(int) - gl["color"].astype(int)).max() <= 1


def test_opencv_principal_point_and_focal_lengths(renderer, sphere_scene):
    """An off-center principal point and unequal focal lengths, against OpenCV's pinhole projection."""
    pose = look_at(EYE, np.zeros(3))
    fx, fy, cx, cy = 150.0, 170.0, WIDTH / 2 + 13.0, HEIGHT / 2 - 7.0
    k = np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1]])
    cv_pose = np.linalg.inv(pose @ np.diag([1.0, -1.0, -1.0, 1.0]))
    depth = renderer.render(sphere_scene, intrinsics=k, cv_pose=cv_pose, outputs=["depth"])["depth"]
    u, v = np.meshgrid(np.arange(WIDTH, dtype=float), np.arange(HEIGHT, dtype=float))
    rays_cv = np.stack([(u - cx) / fx, (v - cy) / fy, np.ones_like(u)], axis=-1)
    rays_gl = rays_cv * np.array([1.0, -1.0, -1.0])
    check_depth(depth, pose, rays_gl)


def test_intrinsics_dict_checks_the_image_size(renderer, sphere_scene):
    cv_pose = np.linalg.inv(look_at(EYE, np.zeros(3)) @ np.diag([1.0, -1.0, -1.0, 1.0]))
    with pytest.raises(ValueError, match="image size"):
        renderer.render(sphere_scene, intrinsics={"fx": 100, "fy": 100, "cx": 10, "cy": 10, "width": 64,
                                                  "height": 64}, cv_pose=cv_pose)
    with pytest.raises(ValueError, match="fx and fy must be positive"):
        renderer.render(sphere_scene, intrinsics=(0, 100, 10, 10), cv_pose=cv_pose)


def test_scene_camera_by_index(renderer, sphere_scene):
    # The file's orthographic camera at z = 5: the depth of the sphere's front is 4 at its center.
    depth = renderer.render(sphere_scene, camera=0, outputs=["depth"])["depth"]
    assert abs(depth[HEIGHT // 2, WIDTH // 2] - 4.0) < 5e-3
    with pytest.raises(ValueError, match="camera 1 does not exist"):
        renderer.render(sphere_scene, camera=1)
