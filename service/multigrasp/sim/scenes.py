"""The standard demo scene: two 640×480 depth cameras over a cluttered table.

``render_table_scene(seed)`` drops ~8 catalogue objects (test split, the objects no model is
trained on) in a 30 × 30 cm patch of a table, lets them settle, and renders two noisy depth
views from opposite sides, as the paper's real-robot set-up does (two fixed clouds). The
result is what a robot would send: each cloud in **its camera's frame** (OpenCV optical
axes) with the camera→world pose — the convention of ``multigrasp.cloud.assemble``, the
HTTP API and ``multigrasp.cloud_io.load_scene`` (keys ``points_0``, ``points_1``,
``camera_pose_0``, ``camera_pose_1``). The table stays in (the service removes it); far
table points are cropped and the clouds subsampled to keep the file small.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from multigrasp.sim import camera
from multigrasp.sim.objects import load_split, make_instance, spawn
from multigrasp.sim.world import SimParams, add_plane, connect, settle

EXAMPLE = Path(__file__).resolve().parent.parent / "examples" / "scene.npz"
SCENE_OBJECTS = ["cube", "sphere", "toy_cylinder", "toy_prism"]  # test-split named objects


def render_table_scene(
    seed: int = 0, n_objects: int = 8, max_points_per_view: int = 150_000, crop_radius: float = 0.45
) -> dict[str, np.ndarray]:
    """Clouds (camera frame, float32) and camera→world poses of a cluttered table scene."""
    rng = np.random.default_rng(seed)
    p = connect(SimParams(), render=True)
    try:
        add_plane(p)
        test = load_split()["test"]
        named = [o for o in SCENE_OBJECTS if o in test]
        blobs = [o for o in test if o.startswith("random_")]
        bodies = []
        for i in range(n_objects):
            oid = named[i] if i < len(named) and i % 2 == 0 else str(blobs[rng.integers(len(blobs))])
            size = rng.uniform(0.05, 0.11) if i % 4 else rng.uniform(0.12, 0.16)
            inst = make_instance(oid, size, mass=0.3)
            xy = rng.uniform(-0.15, 0.15, 2)
            z = 0.05 + 0.12 * i
            quat = Rotation.random(random_state=rng).as_quat()
            bodies.append(spawn(p, inst, (xy[0], xy[1], z), quat, color=list(rng.uniform(0.2, 0.9, 3)) + [1]))
            for _ in range(60):
                p.stepSimulation()
        for b in bodies:
            settle(p, b, max_s=2.0)
        out: dict[str, np.ndarray] = {}
        target = np.array([0.0, 0.0, 0.03])
        for j, eye in enumerate([(0.55, -0.45, 0.55), (-0.55, -0.40, 0.60)]):
            pose = camera.look_at(np.array(eye), target)
            depth, _ = camera.render_depth(p, pose)
            depth = camera.add_noise(depth, rng)
            cam_pts = camera.depth_to_points(depth, np.eye(4))
            world = cam_pts @ pose[:3, :3].T + pose[:3, 3]
            keep = np.flatnonzero(np.linalg.norm(world[:, :2], axis=1) < crop_radius)
            if len(keep) > max_points_per_view:
                keep = np.sort(rng.choice(keep, max_points_per_view, replace=False))
            out[f"points_{j}"] = cam_pts[keep].astype(np.float32)
            out[f"camera_pose_{j}"] = pose.astype(np.float64)
        return out
    finally:
        camera.forget_client(p)
        p.disconnect()


def write_example(path: Path = EXAMPLE, seed: int = 0) -> Path:
    """(Re)generate the bundled example scene file."""
    scene = render_table_scene(seed)
    path.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **scene)
    return path


__all__ = ["EXAMPLE", "render_table_scene", "write_example"]
