"""Analytic depth cameras: ray-cast a table with boxes, cylinders and spheres.

Why: the benchmarks and the tests need realistic two-camera clouds (640×480, points on the
table and on objects, self-occlusion, the far sides unseen) without a renderer (no
simulator: numpy only). Each pixel's ray is intersected exactly with every primitive; the
nearest hit wins.

Camera convention (OpenCV): +z forward, +x right, +y down; poses are camera→world.
Clouds come back in the camera frame, as a depth camera would give them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from multigrasp.cloud import look_at


@dataclass(frozen=True)
class Box:
    center: tuple[float, float, float]
    half: tuple[float, float, float]
    yaw: float = 0.0


@dataclass(frozen=True)
class Cylinder:
    center_xy: tuple[float, float]
    radius: float
    height: float  # standing on the table z = 0


@dataclass(frozen=True)
class Sphere:
    center: tuple[float, float, float]
    radius: float


def _ray_dirs(width: int, height: int, fx: float) -> np.ndarray:
    u, v = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
    d = np.stack([(u - width / 2) / fx, (v - height / 2) / fx, np.ones_like(u)], axis=-1)
    return d.reshape(-1, 3)  # z = 1: t is the depth


def _hit_plane(o, d):
    t = np.full(len(d), np.inf)
    ok = d[:, 2] < -1e-12
    t[ok] = -o[2] / d[ok, 2]
    return t


def _hit_sphere(o, d, s: Sphere):
    oc = o - np.asarray(s.center)
    a = np.einsum("ij,ij->i", d, d)
    b = 2 * d @ oc
    c = oc @ oc - s.radius**2
    disc = b * b - 4 * a * c
    t = np.full(len(d), np.inf)
    ok = disc >= 0
    t0 = (-b[ok] - np.sqrt(disc[ok])) / (2 * a[ok])
    t[ok] = np.where(t0 > 0, t0, np.inf)
    return t


def _hit_cylinder(o, d, cyl: Cylinder):
    cx, cy = cyl.center_xy
    ox, oy = o[0] - cx, o[1] - cy
    a = d[:, 0] ** 2 + d[:, 1] ** 2
    b = 2 * (ox * d[:, 0] + oy * d[:, 1])
    c = ox * ox + oy * oy - cyl.radius**2
    disc = b * b - 4 * a * c
    t = np.full(len(d), np.inf)
    ok = (disc >= 0) & (a > 1e-12)
    ts = (-b[ok] - np.sqrt(disc[ok])) / (2 * a[ok])
    z = o[2] + ts * d[ok, 2]
    t[ok] = np.where((ts > 0) & (z >= 0) & (z <= cyl.height), ts, np.inf)
    # top cap
    cap = np.full(len(d), np.inf)
    down = d[:, 2] < -1e-12
    tc = (cyl.height - o[2]) / d[down, 2]
    px, py = ox + tc * d[down, 0], oy + tc * d[down, 1]
    cap[down] = np.where((tc > 0) & (px * px + py * py <= cyl.radius**2), tc, np.inf)
    return np.minimum(t, cap)


def _hit_box(o, d, box: Box):
    c, s = np.cos(box.yaw), np.sin(box.yaw)
    rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    lo_o = (o - np.asarray(box.center)) @ rot
    ld = d @ rot
    half = np.asarray(box.half)
    with np.errstate(divide="ignore", invalid="ignore"):
        t1 = (-half - lo_o) / ld
        t2 = (half - lo_o) / ld
    tmin = np.nanmax(np.minimum(t1, t2), axis=1)
    tmax = np.nanmin(np.maximum(t1, t2), axis=1)
    return np.where((tmax >= tmin) & (tmin > 0), tmin, np.inf)


def render(objects, pose: np.ndarray, width=640, height=480, fx=525.0, noise=0.0, seed=0, table=True):
    """One depth view: N×3 points in the camera frame (rays that hit nothing are dropped).
    ``noise``: σ of Gaussian depth noise in metres (seeded)."""
    dirs_cam = _ray_dirs(width, height, fx)
    d = dirs_cam @ pose[:3, :3].T
    o = pose[:3, 3]
    t = _hit_plane(o, d) if table else np.full(len(d), np.inf)
    for obj in objects:
        hit = {Box: _hit_box, Cylinder: _hit_cylinder, Sphere: _hit_sphere}[type(obj)]
        t = np.minimum(t, hit(o, d, obj))
    ok = np.isfinite(t) & (t < 5.0)
    depth = t[ok]
    if noise > 0:
        depth = depth + np.random.default_rng(seed).normal(0, noise, len(depth))
    return dirs_cam[ok] * depth[:, None]


DEFAULT_OBJECTS = (
    Box((0.00, 0.00, 0.04), (0.04, 0.03, 0.04), yaw=0.3),
    Box((-0.14, 0.10, 0.025), (0.06, 0.025, 0.025), yaw=-0.5),
    Cylinder((0.13, 0.05), 0.035, 0.14),
    Cylinder((0.10, -0.14), 0.025, 0.09),
    Sphere((-0.10, -0.10, 0.04), 0.04),
    Sphere((0.02, 0.16, 0.03), 0.03),
)


def two_camera_poses(distance=0.9, elevation_deg=50.0, separation_deg=54.0):
    """Two cameras ``separation_deg`` apart in azimuth (the paper's two views are 54° apart)."""
    poses = []
    for az in (-separation_deg / 2, separation_deg / 2):
        a, e = np.radians(az - 90), np.radians(elevation_deg)
        eye = distance * np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
        poses.append(look_at(eye))
    return poses


def two_camera_scene(objects=DEFAULT_OBJECTS, width=640, height=480, noise=0.001, seed=0):
    """(clouds in camera frames, camera poses) for a table with objects seen by two cameras."""
    poses = two_camera_poses()
    clouds = [render(objects, p, width, height, noise=noise, seed=seed + i) for i, p in enumerate(poses)]
    return clouds, poses


TABLE_PLANE = (0.0, 0.0, 1.0, 0.0)
WORKSPACE = ((-0.35, -0.35, -0.05), (0.35, 0.35, 0.5))


__all__ = [
    "DEFAULT_OBJECTS",
    "TABLE_PLANE",
    "WORKSPACE",
    "Box",
    "Cylinder",
    "Sphere",
    "render",
    "two_camera_poses",
    "two_camera_scene",
]
