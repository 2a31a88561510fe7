"""Analytic clouds for the core's tests: exact ray-cast depth views of planes, boxes,
cylinders and spheres (``bench/_scenes.py``), small enough to keep each test fast."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT / "bench") not in sys.path:
    sys.path.insert(0, str(ROOT / "bench"))

from _scenes import (
    DEFAULT_OBJECTS,
    TABLE_PLANE,
    WORKSPACE,
    Box,
    Cylinder,
    Sphere,
    look_at,
    render,
    two_camera_poses,
    two_camera_scene,
)

SMALL = {"width": 200, "height": 150, "fx": 164.0}  # a 640×480 / 525 px camera at 5/16 size


def view(objects, eye, target=(0.0, 0.0, 0.0), table=True, noise=0.0, seed=0, size=SMALL):
    """(cloud in the camera frame, camera→world pose) of one ray-cast depth view."""
    pose = look_at(eye, target)
    return render(objects, pose, size["width"], size["height"], size["fx"], noise=noise, seed=seed, table=table), pose


def views(objects, eyes, target=(0.0, 0.0, 0.0), table=True, noise=0.0, size=SMALL):
    out = [view(objects, e, target, table, noise, i, size) for i, e in enumerate(eyes)]
    return [c for c, _ in out], [p for _, p in out]


def plane_patch(half=0.1, spacing=0.003, z=0.0) -> np.ndarray:
    """A square of points on the plane z = const (world)."""
    g = np.arange(-half, half + 1e-9, spacing)
    x, y = np.meshgrid(g, g)
    return np.stack([x.ravel(), y.ravel(), np.full(x.size, z)], axis=1)


def box_points(center, half, spacing=0.003) -> np.ndarray:
    """Points on the six faces of an axis-aligned box (world)."""
    center, half = np.asarray(center, float), np.asarray(half, float)
    out = []
    for ax in range(3):
        others = [a for a in range(3) if a != ax]
        u = np.arange(-half[others[0]], half[others[0]] + 1e-9, spacing)
        v = np.arange(-half[others[1]], half[others[1]] + 1e-9, spacing)
        uu, vv = np.meshgrid(u, v)
        for sign in (-1, 1):
            p = np.zeros((uu.size, 3))
            p[:, others[0]], p[:, others[1]] = uu.ravel(), vv.ravel()
            p[:, ax] = sign * half[ax]
            out.append(p)
    return np.unique(np.round(np.concatenate(out) + center, 9), axis=0)


__all__ = [
    "DEFAULT_OBJECTS",
    "SMALL",
    "TABLE_PLANE",
    "WORKSPACE",
    "Box",
    "Cylinder",
    "Sphere",
    "box_points",
    "look_at",
    "plane_patch",
    "render",
    "two_camera_poses",
    "two_camera_scene",
    "view",
    "views",
]
