"""Headless depth cameras: render, convert metric depth to world points, add sensor noise.

Why EGL: PyBullet's EGL plugin renders on the CPU here (Mesa llvmpipe) at ~50 ms per
640×480 frame versus ~200 ms for the TINY software renderer; when the plugin cannot load
(no libEGL) we fall back to TINY and say so once. Depth comes back as the OpenGL depth
buffer value d ∈ [0, 1]; metric z = f·n / (f − (f − n)·d).

Camera pose convention: camera→world 4×4 with the *OpenCV* optical frame (x right, y down,
z forward), so ``points_world = R @ [(u−cx)·z/fx, (v−cy)·z/fy, z] + t``.

Noise model (structured-light/ToF-like, as in Nguyen et al. 2012 for the Kinect): axial
σ(z) = 1.2 mm + 1.9 mm·(z − 0.4 m)², lateral σ ≈ 0.8 px, random dropout of 2 % of pixels,
and dropout at depth discontinuities (where the sensor sees mixed pixels).
"""

from __future__ import annotations

import pkgutil
import weakref
from dataclasses import dataclass

import numpy as np
import pybullet

from multigrasp.cloud import look_at

# BulletClient -> plugin id (-1: fell back to TINY). Keyed by the client object, not its integer
# id: PyBullet reuses ids after a disconnect, and a stale "already loaded" record made a new
# client render without the plugin (other clouds, found by the full test suite's order).
_EGL: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


@dataclass(frozen=True)
class Intrinsics:
    width: int = 640
    height: int = 480
    fov_y_deg: float = 45.0
    near: float = 0.05
    far: float = 3.0

    @property
    def fy(self) -> float:
        return self.height / 2 / np.tan(np.deg2rad(self.fov_y_deg) / 2)

    @property
    def fx(self) -> float:
        return self.fy  # square pixels

    @property
    def cx(self) -> float:
        return (self.width - 1) / 2

    @property
    def cy(self) -> float:
        return (self.height - 1) / 2


@dataclass(frozen=True)
class Noise:
    axial_base: float = 0.0012
    axial_quad: float = 0.0019
    lateral_px: float = 0.8
    dropout: float = 0.02
    edge_jump: float = 0.02  # depth jump (m) to a neighbour that marks a discontinuity
    edge_dropout: float = 0.5

    @classmethod
    def none(cls) -> Noise:
        return cls(0.0, 0.0, 0.0, 0.0, 1.0, 0.0)


def enable_egl(p) -> bool:
    """Load the EGL renderer plugin into client ``p`` once; False means TINY is used."""
    if p not in _EGL:
        plugin = -1
        try:
            loader = pkgutil.get_loader("eglRenderer")
            if loader is not None:
                plugin = p.loadPlugin(loader.get_filename(), "_eglRendererPlugin")
        except pybullet.error:  # no libEGL on this machine
            plugin = -1
        _EGL[p] = plugin
    return _EGL[p] >= 0


def forget_client(p) -> None:
    """Drop the plugin record of a client about to disconnect."""
    _EGL.pop(p, None)


def _gl_matrices(p, pose: np.ndarray, K: Intrinsics) -> tuple[list[float], list[float]]:
    # OpenGL looks along −z with y up; OpenCV's optical frame looks along +z with y down.
    eye = pose[:3, 3]
    view = p.computeViewMatrix(eye.tolist(), (eye + pose[:3, 2]).tolist(), (-pose[:3, 1]).tolist())
    proj = p.computeProjectionMatrixFOV(K.fov_y_deg, K.width / K.height, K.near, K.far)
    return view, proj


def render_depth(p, pose: np.ndarray, K: Intrinsics = Intrinsics()) -> tuple[np.ndarray, np.ndarray]:
    """Metric depth (H×W, metres along the optical axis, 0 = no return) and the
    segmentation mask (body id per pixel, −1 background) from camera ``pose``."""
    egl = enable_egl(p)
    view, proj = _gl_matrices(p, pose, K)
    renderer = p.ER_BULLET_HARDWARE_OPENGL if egl else p.ER_TINY_RENDERER
    _, _, _, depth_buf, seg = p.getCameraImage(K.width, K.height, view, proj, renderer=renderer)
    d = np.asarray(depth_buf, dtype=np.float64).reshape(K.height, K.width)
    z = K.far * K.near / (K.far - (K.far - K.near) * d)
    z[d >= 1.0 - 1e-7] = 0.0
    seg = np.asarray(seg).reshape(K.height, K.width)
    return z, seg


def add_noise(depth: np.ndarray, rng: np.random.Generator, noise: Noise = Noise()) -> np.ndarray:
    """Depth with axial/lateral noise, random and edge dropout (0 = dropped)."""
    z = depth.copy()
    valid = z > 0
    if noise.lateral_px > 0:
        # lateral noise: read each pixel's depth from a jittered neighbour
        h, w = z.shape
        dv = np.clip(np.rint(rng.normal(0, noise.lateral_px, z.shape)).astype(int), -2, 2)
        du = np.clip(np.rint(rng.normal(0, noise.lateral_px, z.shape)).astype(int), -2, 2)
        vv = np.clip(np.arange(h)[:, None] + dv, 0, h - 1)
        uu = np.clip(np.arange(w)[None, :] + du, 0, w - 1)
        z = z[vv, uu]
        valid = z > 0
    sigma = noise.axial_base + noise.axial_quad * (z - 0.4) ** 2
    z = np.where(valid, z + rng.normal(0, 1, z.shape) * sigma, 0.0)
    drop = rng.random(z.shape) < noise.dropout
    if noise.edge_dropout > 0:
        jump = np.zeros(z.shape, bool)
        dz_v = np.abs(np.diff(depth, axis=0)) > noise.edge_jump
        dz_u = np.abs(np.diff(depth, axis=1)) > noise.edge_jump
        jump[1:] |= dz_v
        jump[:-1] |= dz_v
        jump[:, 1:] |= dz_u
        jump[:, :-1] |= dz_u
        drop |= jump & (rng.random(z.shape) < noise.edge_dropout)
    z[drop] = 0.0
    return z


def depth_to_points(
    depth: np.ndarray, pose: np.ndarray, K: Intrinsics = Intrinsics(), mask=None
) -> np.ndarray:
    """World points (M×3) of the valid pixels (optionally only where ``mask``)."""
    valid = depth > 0
    if mask is not None:
        valid &= mask
    v, u = np.nonzero(valid)
    z = depth[v, u]
    cam = np.stack([(u - K.cx) * z / K.fx, (v - K.cy) * z / K.fy, z], axis=1)
    return cam @ pose[:3, :3].T + pose[:3, 3]


def view_pair(
    target: np.ndarray,
    rng: np.random.Generator,
    distance=(0.45, 0.75),
    elevation_deg=(30.0, 65.0),
    separation_deg: float = 54.0,
) -> list[np.ndarray]:
    """Two camera poses looking at ``target`` from the same elevation and distance, their
    azimuths ``separation_deg`` apart — the paper's (BigBIRD turntable) 54° view pair."""
    dist = rng.uniform(*distance)
    elev = np.deg2rad(rng.uniform(*elevation_deg))
    az0 = rng.uniform(0, 2 * np.pi)
    poses = []
    for az in (az0, az0 + np.deg2rad(separation_deg)):
        eye = target + dist * np.array([np.cos(elev) * np.cos(az), np.cos(elev) * np.sin(az), np.sin(elev)])
        poses.append(look_at(eye, target))
    return poses


__all__ = [
    "Intrinsics",
    "Noise",
    "add_noise",
    "depth_to_points",
    "enable_egl",
    "forget_client",
    "look_at",
    "render_depth",
    "view_pair",
]
