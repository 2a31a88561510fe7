"""The two fixed depth cameras of the clearing cell, and what the robot side does with them.

Why these poses: the paper's real robot captures two clouds from fixed locations; the
networks were trained on view pairs 54° apart (``multigrasp.sim.camera.view_pair``), so the
cell's cameras are 54° apart too, at 55° elevation, far enough back (0.85 m) that the whole
workspace is in view. Rendering and the sensor noise model are ``multigrasp.sim.camera``'s.

Robot-side preprocessing (:func:`robot_side`): as in the paper, points within a threshold of
the *known* table plane are removed before the clouds are sent, and points outside the
workspace are dropped. The plane is still sent with the request, so the service's collision
check knows where the table is.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from multigrasp.sim import camera

TARGET = np.array([0.0, 0.0, 0.05])
DISTANCE = 0.85
ELEVATION_DEG = 55.0
SEPARATION_DEG = 54.0
AZIMUTH_DEG = 180.0  # the cameras look from −x, as a robot facing the table from its base
TABLE_PLANE = (0.0, 0.0, 1.0, 0.0)
TABLE_THRESHOLD = 0.005  # the paper: "remove all points within a threshold of the known table plane"


def camera_poses() -> list[np.ndarray]:
    """camera→world poses (OpenCV optical frame) of the two fixed cameras."""
    out = []
    elev = np.deg2rad(ELEVATION_DEG)
    for az in (AZIMUTH_DEG - SEPARATION_DEG / 2, AZIMUTH_DEG + SEPARATION_DEG / 2):
        a = np.deg2rad(az)
        eye = TARGET + DISTANCE * np.array([np.cos(elev) * np.cos(a), np.cos(elev) * np.sin(a), np.sin(elev)])
        out.append(camera.look_at(eye, TARGET))
    return out


def overview_pose() -> np.ndarray:
    """A camera above the table for the report's pictures (not used for detection)."""
    return camera.look_at(np.array([-0.3, 0.0, 0.88]), np.array([0.02, 0.0, 0.0]))


@dataclass
class Capture:
    """Clouds as a robot sends them (camera frame) plus what only the simulator knows:
    the body each point came from (for bookkeeping, never sent)."""

    clouds: list[np.ndarray]  # camera frame, float32
    poses: list[np.ndarray]
    bodies: list[np.ndarray]  # body id per point
    world_points: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    world_bodies: np.ndarray = field(default_factory=lambda: np.zeros(0, int))

    @property
    def n_points(self) -> int:
        return int(sum(len(c) for c in self.clouds))


def robot_side(points_cam: np.ndarray, pose: np.ndarray, workspace: np.ndarray) -> np.ndarray:
    """Mask of points to send: inside the workspace and above the known table plane."""
    w = points_cam @ pose[:3, :3].T + pose[:3, 3]
    a, b, c, d = TABLE_PLANE
    above = w @ np.array([a, b, c]) + d > TABLE_THRESHOLD
    inside = np.all((w >= workspace[0]) & (w <= workspace[1]), axis=1)
    return above & inside


def capture(
    p,
    rng: np.random.Generator,
    workspace: np.ndarray,
    intrinsics: camera.Intrinsics | None = None,
    noise: camera.Noise | None = None,
) -> Capture:
    """Render both cameras with noise and apply :func:`robot_side`."""
    K = intrinsics or camera.Intrinsics()
    noise = noise or camera.Noise()
    clouds, poses, bodies, wp, wb = [], [], [], [], []
    for pose in camera_poses():
        depth, seg = camera.render_depth(p, pose, K)
        depth = camera.add_noise(depth, rng, noise)
        valid = depth > 0
        pts = camera.depth_to_points(depth, np.eye(4), K)
        ids = (seg[valid] & ((1 << 24) - 1)) if seg.dtype.kind in "iu" else seg[valid]
        keep = robot_side(pts, pose, workspace)
        pts, ids = pts[keep].astype(np.float32), np.asarray(ids)[keep]
        clouds.append(pts)
        poses.append(pose)
        bodies.append(ids)
        wp.append(pts.astype(np.float64) @ pose[:3, :3].T + pose[:3, 3])
        wb.append(ids)
    return Capture(clouds, poses, bodies, np.concatenate(wp), np.concatenate(wb))


def render_rgb(p, pose: np.ndarray, K: camera.Intrinsics | None = None) -> np.ndarray:
    """An RGB picture (H×W×3 uint8) from ``pose`` (camera→world, OpenCV frame)."""
    K = K or camera.Intrinsics()
    egl = camera.enable_egl(p)
    view, proj = camera._gl_matrices(p, pose, K)
    renderer = p.ER_BULLET_HARDWARE_OPENGL if egl else p.ER_TINY_RENDERER
    _, _, rgba, _, _ = p.getCameraImage(K.width, K.height, view, proj, renderer=renderer)
    return np.asarray(rgba, dtype=np.uint8).reshape(K.height, K.width, 4)[..., :3].copy()


def project(points: np.ndarray, pose: np.ndarray, K: camera.Intrinsics | None = None) -> np.ndarray:
    """Pixel coordinates (m×2, u right, v down) of world points seen from ``pose``."""
    K = K or camera.Intrinsics()
    cam = (np.atleast_2d(points) - pose[:3, 3]) @ pose[:3, :3]
    z = np.maximum(cam[:, 2], 1e-6)
    return np.stack([K.fx * cam[:, 0] / z + K.cx, K.fy * cam[:, 1] / z + K.cy], axis=1)


__all__ = [
    "TABLE_PLANE",
    "Capture",
    "camera_poses",
    "capture",
    "overview_pose",
    "project",
    "render_rgb",
    "robot_side",
]
