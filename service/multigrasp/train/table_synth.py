"""The support plane's points for training crops, made from the plane and the sample's cameras.

Why synthesize them: a model whose config has ``table_in_crop`` sees, at serving time, the
scene's points plus the table's inliers (``SceneCloud.table_points``: every valid pixel within
the table threshold of the plane, voxelised like the scene). The shards store the object's
points only (the known plane was cut before they were written), and storing each sample's
table inliers would make them many times larger. Everything that decides what the service's table
points are is known for a simulator sample, though: the plane (z = 0, or the shard's
``support_plane``), the two camera poses and intrinsics and the sensor's depth noise (the
shard's meta), and what hides the plane from a camera — the object, whose observed points the
shard holds. So each camera's pixels are cast onto the plane, the depth noise the simulator
adds is added along each ray, the pixels whose ray meets the object first are dropped, the
views are merged and voxelised with the service's own voxel filter
(:func:`multigrasp.cloud.voxel_downsample`): the same density, the same two voxel layers that
depth noise spreads a plane over, the same holes where the object shadows the plane.

What hides a pixel: the object's points, splatted into a per-camera depth buffer as discs of
about one voxel (the cloud is voxelised, so neighbouring points are a voxel apart), are nearer
along its ray than the plane; and any plane point whose vertical column holds the object (its
footprint: its points projected onto the plane): the shards lack the object's lowest points
(those within the table threshold were cut with the table), so the depth buffer alone would
leave a strip of plane visible under an object's near edges. Both the silhouette in the depth
buffer and the footprint are morphologically closed (gaps up to :data:`CLOSE_VOXELS` filled,
the outline kept): datagen subsamples a large object's cloud to ``max_points``, which leaves
holes wider than a voxel that the plane would otherwise show through.

Only the plane within reach of a candidate's crop box is made (the rest is never cropped), and
every random draw comes from the caller's seed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import binary_closing, binary_dilation, maximum_filter, minimum_filter

from ..cloud import TABLE_THRESHOLD_M, voxel_downsample
from ..encode import CROP_BOX
from ..shards import SUPPORT_PLANE

VERSION = 2  # bump when the synthesized points change: training caches table-in-crop crops under it
DEFAULT_VOXEL_M = 0.003  # the service's and the simulator's voxel size
# the farthest a point of a candidate's crop box lies from its candidate point
CROP_REACH_M = float(np.linalg.norm(np.abs(CROP_BOX).max(axis=0)))
SPLAT_VOXELS = 0.75  # radius of an object point's disc in the depth buffer, in voxels
# gaps in the object's points up to this wide (voxels) are closed, in the depth buffer and in the
# footprint: a cloud subsampled to datagen's max_points has holes wider than a voxel
CLOSE_VOXELS = 3.0
DEPTH_TOLERANCE_M = 0.002  # an object point nearer than the plane by less than this hides nothing


@dataclass(frozen=True)
class DepthCamera:
    """A pinhole depth camera as the simulator renders it (``multigrasp.sim.camera``: square
    pixels from the vertical field of view, principal point at the image centre, OpenCV optical
    frame) and its sensor noise: each pixel reads the depth of a neighbour up to 2 px away
    (σ ``lateral_px``), plus axial noise σ(z) = ``axial_base`` + ``axial_quad``·(z − 0.4 m)²,
    and ``dropout`` of the pixels return nothing. Defaults are the simulator's; :meth:`from_meta` reads what a shard recorded."""

    width: int = 640
    height: int = 480
    fov_y_deg: float = 45.0
    near: float = 0.05
    far: float = 3.0
    axial_base: float = 0.0012
    axial_quad: float = 0.0019
    lateral_px: float = 0.8
    dropout: float = 0.02

    @property
    def focal(self) -> float:
        return self.height / 2 / np.tan(np.deg2rad(self.fov_y_deg) / 2)

    @classmethod
    def from_meta(cls, meta: dict) -> DepthCamera:
        """The camera a shard's samples were rendered with (``meta["label"]``), defaults where
        it recorded none."""
        label = meta.get("label", {}) if isinstance(meta, dict) else {}
        intr, noise = label.get("intrinsics", {}), label.get("noise", {})
        base = cls()
        return cls(
            width=int(intr.get("width", base.width)),
            height=int(intr.get("height", base.height)),
            fov_y_deg=float(intr.get("fov_y_deg", base.fov_y_deg)),
            near=float(intr.get("near", base.near)),
            far=float(intr.get("far", base.far)),
            axial_base=float(noise.get("axial_base", base.axial_base)),
            axial_quad=float(noise.get("axial_quad", base.axial_quad)),
            lateral_px=float(noise.get("lateral_px", base.lateral_px)),
            dropout=float(noise.get("dropout", base.dropout)),
        )


def _plane_basis(normal: np.ndarray) -> np.ndarray:
    """2×3: two unit vectors spanning the plane (rows), so plane points have 2-D coordinates."""
    helper = np.array([1.0, 0.0, 0.0]) if abs(normal[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    a = np.cross(normal, helper)
    a /= np.linalg.norm(a)
    return np.stack([a, np.cross(normal, a)])


def _roi(cam: DepthCamera, pose: np.ndarray, corners: np.ndarray) -> tuple[int, int, int, int]:
    """(u0, u1, v0, v1): the pixel box that can see the plane region with these world corners;
    the whole image when a corner lies behind the camera."""
    local = (corners - pose[:3, 3]) @ pose[:3, :3]
    if np.any(local[:, 2] <= cam.near):
        return 0, cam.width, 0, cam.height
    f, cx, cy = cam.focal, (cam.width - 1) / 2, (cam.height - 1) / 2
    u = f * local[:, 0] / local[:, 2] + cx
    v = f * local[:, 1] / local[:, 2] + cy
    clip = lambda x, n: int(np.clip(x, 0, n))
    return (
        clip(np.floor(u.min()), cam.width),
        clip(np.ceil(u.max()) + 1, cam.width),
        clip(np.floor(v.min()), cam.height),
        clip(np.ceil(v.max()) + 1, cam.height),
    )


def _depth_buffer(cam: DepthCamera, pose: np.ndarray, points: np.ndarray, voxel: float) -> np.ndarray:
    """H×W: the nearest object depth per pixel (inf where none), each point a square splat of
    about :data:`SPLAT_VOXELS` voxels' radius at its depth."""
    buf = np.full((cam.height, cam.width), np.inf)
    local = (points - pose[:3, 3]) @ pose[:3, :3]
    local = local[local[:, 2] > cam.near]
    if not len(local):
        return buf
    f, cx, cy = cam.focal, (cam.width - 1) / 2, (cam.height - 1) / 2
    z = local[:, 2]
    u = np.rint(f * local[:, 0] / z + cx).astype(np.int64)
    v = np.rint(f * local[:, 1] / z + cy).astype(np.int64)
    radius = np.maximum(0, np.rint(SPLAT_VOXELS * voxel * f / z)).astype(np.int64)
    r_max = int(radius.max())
    for du in range(-r_max, r_max + 1):
        for dv in range(-r_max, r_max + 1):
            sel = (abs(du) <= radius) & (abs(dv) <= radius)
            uu, vv = u[sel] + du, v[sel] + dv
            inside = (uu >= 0) & (uu < cam.width) & (vv >= 0) & (vv < cam.height)
            np.minimum.at(buf, (vv[inside], uu[inside]), z[sel][inside])
    # a closing of the object's silhouette (a minimum, then a maximum filter: inf is "empty"):
    # holes narrower than the window fill with nearby depths, the outline stays where it is
    size = 2 * int(np.ceil(CLOSE_VOXELS * voxel * f / z.min() / 2)) + 1
    rows, cols = np.nonzero(np.isfinite(buf))
    if len(rows):
        r0, r1 = max(rows.min() - size, 0), min(rows.max() + size + 1, cam.height)
        c0, c1 = max(cols.min() - size, 0), min(cols.max() + size + 1, cam.width)
        window = buf[r0:r1, c0:c1]
        buf[r0:r1, c0:c1] = maximum_filter(
            minimum_filter(window, size, mode="nearest"), size, mode="constant", cval=np.inf
        )
    return buf


def _plane_image(cam: DepthCamera, pose: np.ndarray, plane: np.ndarray, box: tuple[int, int, int, int]):
    """Over the pixel box ``box`` (u0, u1, v0, v1): (x, y: the pixels' normalised image
    coordinates, 1×w and h×1; depth h×w along the optical axis where each pixel's ray meets the
    plane, NaN where it does not in front of the camera within its range)."""
    u0, u1, v0, v1 = box
    f, cx, cy = cam.focal, (cam.width - 1) / 2, (cam.height - 1) / 2
    x = ((np.arange(u0, u1) - cx) / f)[None, :]
    y = ((np.arange(v0, v1) - cy) / f)[:, None]
    m = pose[:3, :3].T @ plane[:3]  # the plane's normal in the camera frame
    with np.errstate(divide="ignore", invalid="ignore"):
        depth = -(pose[:3, 3] @ plane[:3] + plane[3]) / (x * m[0] + y * m[1] + m[2])
    depth[~((depth > cam.near) & (depth < cam.far))] = np.nan
    return x, y, depth


def _within_reach(x, y, depth, pose, basis, centres_uv, heights) -> np.ndarray:
    """h×w bool: the pixel's plane point lies within :data:`CROP_REACH_M` of a candidate point
    (in the plane's coordinates: within √(reach² − height²) of the candidate's foot)."""
    a = basis @ pose[:3, :3]
    e = basis @ pose[:3, 3]
    pu = e[0] + depth * (x * a[0, 0] + y * a[0, 1] + a[0, 2])
    pv = e[1] + depth * (x * a[1, 0] + y * a[1, 1] + a[1, 2])
    out = np.zeros(depth.shape, bool)
    for (cu, cv), h in zip(centres_uv, heights, strict=True):
        if abs(h) < CROP_REACH_M:
            out |= (pu - cu) ** 2 + (pv - cv) ** 2 < CROP_REACH_M**2 - h**2
    return out


def _camera_plane_points(
    cam: DepthCamera,
    pose: np.ndarray,
    plane: np.ndarray,
    basis: np.ndarray,
    centres: np.ndarray,
    points: np.ndarray,
    voxel: float,
    rng: np.random.Generator,
) -> np.ndarray:
    """One camera's noisy view of the plane near the candidates (M×3 world), the pixels whose
    ray meets the object first left out. The noise is the simulator's (``sim.camera.add_noise``)
    on a plane: a pixel reads its jittered neighbour's depth, then axial noise, then dropout."""
    heights = centres @ plane[:3] + plane[3]
    centres_uv = (centres - heights[:, None] * plane[:3]) @ basis.T
    lo, hi = centres_uv.min(axis=0) - CROP_REACH_M, centres_uv.max(axis=0) + CROP_REACH_M
    origin = -plane[3] * plane[:3]
    corners = np.array([origin + basis.T @ np.array([a, b]) for a in (lo[0], hi[0]) for b in (lo[1], hi[1])])
    box = _roi(cam, pose, corners)
    u0, u1, v0, v1 = box
    if u1 <= u0 or v1 <= v0:
        return np.zeros((0, 3))
    x, y, depth = _plane_image(cam, pose, plane, box)
    with np.errstate(invalid="ignore"):
        keep = _within_reach(x, y, depth, pose, basis, centres_uv, heights)
        if len(points):
            keep &= ~(_depth_buffer(cam, pose, points, voxel)[v0:v1, u0:u1] < depth - DEPTH_TOLERANCE_M)
    vi, ui = np.nonzero(keep & ~np.isnan(depth))
    normal = lambda: rng.standard_normal(len(ui), dtype=np.float32)
    if cam.lateral_px > 0:
        step = lambda: np.clip(np.rint(normal() * cam.lateral_px), -2, 2).astype(np.int64)
        z = depth[np.clip(vi + step(), 0, v1 - v0 - 1), np.clip(ui + step(), 0, u1 - u0 - 1)]
    else:
        z = depth[vi, ui]
    z = z + normal() * (cam.axial_base + cam.axial_quad * (z - 0.4) ** 2)
    ok = ~np.isnan(z) & (rng.random(len(z), dtype=np.float32) >= cam.dropout)
    z, xs, ys = z[ok], x[0, ui[ok]], y[vi[ok], 0]
    r, eye = pose[:3, :3], pose[:3, 3]
    # eye + z·R·(x, y, 1), column by column (a k×3 @ 3×3 product is numpy's slow case)
    return np.column_stack([eye[j] + z * (r[j, 0] * xs + r[j, 1] * ys + r[j, 2]) for j in range(3)])


def _under_object(table: np.ndarray, points: np.ndarray, basis: np.ndarray, voxel: float) -> np.ndarray:
    """(M,) bool: table points whose vertical column holds the object — its points' projection
    onto the plane on a half-voxel grid, closed (gaps up to :data:`CLOSE_VOXELS` filled) and
    grown by one cell."""
    cell = voxel / 2
    k = 2 * int(np.ceil(CLOSE_VOXELS * voxel / cell / 2)) + 1
    flat, table_uv = points @ basis.T, table @ basis.T
    lo = flat.min(axis=0) - (k + 1) * cell  # room for the closing: no border effects
    q = np.floor((flat - lo) / cell).astype(np.int64)
    grid = np.zeros(tuple(q.max(axis=0) + k + 2), bool)
    grid[q[:, 0], q[:, 1]] = True
    grid = binary_dilation(binary_closing(grid, np.ones((k, k), bool)), np.ones((3, 3), bool))
    t = np.floor((table_uv - lo) / cell).astype(np.int64)
    inside = np.all((t >= 0) & (t < grid.shape), axis=1)
    out = np.zeros(len(table), bool)
    out[inside] = grid[t[inside, 0], t[inside, 1]]
    return out


def synthesize_table(
    points: np.ndarray,
    camera_poses: np.ndarray,
    centres: np.ndarray,
    camera: DepthCamera | None = None,
    plane=SUPPORT_PLANE,
    voxel_size: float = DEFAULT_VOXEL_M,
    seed: int | np.random.SeedSequence = 0,
) -> np.ndarray:
    """M×3 world: the support plane's points as the service would keep them aside
    (``SceneCloud.table_points``) for a simulator sample — the object's observed ``points``
    (world), seen by cameras at ``camera_poses`` (C×4×4 camera→world, OpenCV optical frame) —
    near the candidate points ``centres`` (K×3: only the plane a crop box around one of them
    can reach). See the module docstring for how; seeded by ``seed``."""
    plane = np.asarray(plane, np.float64)
    centres = np.asarray(centres, np.float64).reshape(-1, 3)
    if not len(centres):
        return np.zeros((0, 3))
    cam = camera or DepthCamera()
    points = np.asarray(points, np.float64).reshape(-1, 3)
    n = plane[:3] / np.linalg.norm(plane[:3])
    plane = np.r_[n, plane[3] / np.linalg.norm(plane[:3])]
    basis = _plane_basis(n)
    rng = np.random.default_rng(seed)
    views = [
        _camera_plane_points(
            cam, np.asarray(pose, np.float64), plane, basis, centres, points, voxel_size, rng
        )
        for pose in camera_poses
    ]
    table = np.concatenate(views) if views else np.zeros((0, 3))
    table = table[np.abs(table @ plane[:3] + plane[3]) <= TABLE_THRESHOLD_M]  # what assembly calls the table
    if not len(table):
        return np.zeros((0, 3))
    table = voxel_downsample(table, voxel_size, np.zeros(len(table), np.int64))[0]
    if len(points):
        table = table[~_under_object(table, points, basis, voxel_size)]
    return table


__all__ = ["CROP_REACH_M", "DepthCamera", "synthesize_table"]
