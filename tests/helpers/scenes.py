"""Small scenes for the tests.

* :func:`tabletop_scene` — two sampled views of a box and a cylinder on a table, small enough
  for a request that stays fast (the ``scene`` fixture);
* :func:`view` / :func:`views` — exact ray-cast depth views of planes, boxes, cylinders and
  spheres (:mod:`multigrasp.testing.scenes`, shared with the benchmarks) at 5/16 of a
  640×480 camera, small enough to keep each core test fast;
* :func:`plane_patch` / :func:`box_points` — points on a plane square and on a box's faces;
* :func:`sim_box` — a static box in a simulator world (``multigrasp.sim.world.connect``).
"""

from __future__ import annotations

import numpy as np
from multigrasp.cloud import look_at
from multigrasp.testing.scenes import render

TABLETOP_TARGET = (0.0, 0.0, 0.05)  # where the tabletop scene's cameras look: 5 cm above the table

SMALL = {"width": 200, "height": 150, "fx": 164.0}  # a 640×480 / 525 px camera at 5/16 size


def view(objects, eye, target=(0.0, 0.0, 0.0), table=True, noise=0.0, seed=0, size=SMALL):
    """(cloud in the camera frame, camera→world pose) of one ray-cast depth view."""
    pose = look_at(eye, target)
    return render(
        objects, pose, size["width"], size["height"], size["fx"], noise=noise, seed=seed, table=table
    ), pose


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


def tabletop_scene(seed: int = 0, spacing: float = 0.004) -> dict[str, list[np.ndarray]]:
    """Two views, 54° apart as in the paper, of a box and a cylinder on a table: surface
    samples whose outward normal faces the camera, in each camera's frame (float32)."""
    rng = np.random.default_rng(seed)
    g = np.arange(-0.25, 0.25, spacing)
    xx, yy = np.meshgrid(g, g)
    surf = [np.c_[xx.ravel(), yy.ravel(), np.zeros(xx.size)]]
    normals = [np.tile([0.0, 0.0, 1.0], (xx.size, 1))]
    # box 6 × 8 × 10 cm centred at (−0.05, 0.04)
    half, centre = np.array([0.03, 0.04, 0.05]), np.array([-0.05, 0.04, 0.05])
    for axis in range(3):
        for sign in (-1, 1):
            if axis == 2 and sign == -1:
                continue
            u = rng.uniform(-1, 1, (1500, 3)) * half
            u[:, axis] = sign * half[axis]
            n = np.zeros((1500, 3))
            n[:, axis] = sign
            surf.append(u + centre)
            normals.append(n)
    # cylinder r = 3 cm, h = 12 cm at (0.08, −0.06)
    th, h = rng.uniform(0, 2 * np.pi, 5000), rng.uniform(0, 0.12, 5000)
    n = np.c_[np.cos(th), np.sin(th), np.zeros_like(th)]
    surf.append(np.c_[0.08 + 0.03 * n[:, 0], -0.06 + 0.03 * n[:, 1], h])
    normals.append(n)
    pts, nrm = np.concatenate(surf), np.concatenate(normals)
    inside_box = np.all(np.abs(pts - centre) < half - 1e-6, axis=1)
    on_table_under = (pts[:, 2] == 0) & (
        np.all(np.abs(pts[:, :2] - centre[:2]) < half[:2], axis=1)
        | (np.hypot(pts[:, 0] - 0.08, pts[:, 1] + 0.06) < 0.03)
    )
    pts, nrm = pts[~inside_box & ~on_table_under], nrm[~inside_box & ~on_table_under]
    clouds, poses = [], []
    for azimuth in (-27.0, 27.0):
        a = np.radians(azimuth)
        eye = np.array([-0.55 * np.cos(a), 0.55 * np.sin(a), 0.55])
        pose = look_at(eye, TABLETOP_TARGET)
        seen = np.einsum("ij,ij->i", nrm, eye - pts) > 0
        p = pts[seen] + rng.normal(0, 0.0005, (int(seen.sum()), 3))
        clouds.append(((p - pose[:3, 3]) @ pose[:3, :3]).astype(np.float32))
        poses.append(pose)
    return {"clouds": clouds, "poses": poses}


__all__ = ["SMALL", "TABLETOP_TARGET", "box_points", "plane_patch", "tabletop_scene", "view", "views"]


def sim_box(p, half, position) -> int:
    """A static box (collision and visual shape, half extents ``half``) centred at ``position``
    in the simulator world ``p``; its body id."""
    half, position = [float(v) for v in half], [float(v) for v in position]
    return p.createMultiBody(
        0,
        p.createCollisionShape(p.GEOM_BOX, halfExtents=half),
        p.createVisualShape(p.GEOM_BOX, halfExtents=half),
        basePosition=position,
    )
