"""The organised-input fast path: clouds whose pixel grid is known (depth images, organised clouds).

Why: a 1280×720 depth frame holds many times more points than a 3 mm voxel grid of the scene
keeps, and the unorganised path transforms, validates and buckets every one of them. On the pixel
grid the same result is cheaper: neighbouring pixels are neighbouring points, so a lattice of
every s-th pixel in both directions, with s chosen so the lattice stays finer than the voxel
size, keeps what the voxel grid would keep; the rest of the frame is read once, to count its
invalid pixels, and never copied.

A cloud carries its layout as a :class:`GridCloud`: an ordinary (H·W)×3 array (so every
consumer that only wants points keeps working) with ``grid = (H, W)``. An H×W×3 array passed to
:func:`multigrasp.cloud.assemble` is taken as organised too. Slices, copies and arithmetic on a
``GridCloud`` are plain arrays again: only the array made by :func:`as_grid` claims a layout.
"""

from __future__ import annotations

import numpy as np

from multigrasp import _kernels as _k

MAX_STRIDE = 8  # coarser than this and thin objects (a pen seen side-on) lose their pixels
SPACING_ROWS = 9  # rows sampled to measure the pixel spacing
SAME_SURFACE_M = 0.02  # neighbouring pixels farther apart than this straddle a depth edge


class GridCloud(np.ndarray):
    """An (H·W)×3 cloud in row-major pixel order, with its ``grid = (H, W)``."""

    grid: tuple[int, int] | None

    def __array_finalize__(self, obj) -> None:
        # views, slices and results of arithmetic are not organised: only as_grid says so
        self.grid = None


def as_grid(points: np.ndarray, grid: tuple[int, int]) -> GridCloud:
    """``points`` ((H·W)×3, row-major) marked as organised on ``grid`` (a view, no copy)."""
    h, w = int(grid[0]), int(grid[1])
    if points.ndim != 2 or points.shape != (h * w, 3):
        raise ValueError(f"{points.shape} points cannot lie on a {h}×{w} grid")
    out = np.ascontiguousarray(points).view(GridCloud)
    out.grid = (h, w)
    return out


def grid_of(cloud) -> tuple[int, int] | None:
    """The (H, W) layout of a cloud when it is known: a :class:`GridCloud`'s grid, or the first
    two axes of an H×W×3 array (H, W > 1); else None (an unorganised cloud)."""
    grid = getattr(cloud, "grid", None)
    if grid is not None:
        return grid
    shape = getattr(cloud, "shape", None)
    if shape is not None and len(shape) == 3 and shape[2] == 3 and shape[0] > 1 and shape[1] > 1:
        return int(shape[0]), int(shape[1])
    return None


def pixel_spacing(grid_points: np.ndarray) -> float:
    """Median sideways step (camera x) between horizontally neighbouring valid pixels on the
    same surface, over a few evenly spaced rows (metres; inf when none is measurable). Sideways
    only: depth noise would inflate a 3-D distance by its own size."""
    h = grid_points.shape[0]
    rows = grid_points[np.linspace(0, h - 1, min(SPACING_ROWS, h)).astype(np.int64)].astype(np.float64)
    with np.errstate(invalid="ignore"):
        step = np.abs(np.diff(rows[:, :, 0], axis=1))
        ok = np.isfinite(step) & (step > 0) & (np.abs(np.diff(rows[:, :, 2], axis=1)) < SAME_SURFACE_M)
    ok &= (rows[:, 1:, 2] != 0) & (rows[:, :-1, 2] != 0)
    return float(np.median(step[ok])) if ok.any() else float("inf")


def stride_for(grid_points: np.ndarray, voxel_size: float) -> int:
    """Every how many pixels to keep: the largest s whose lattice (s × the pixel spacing) is
    still no coarser than the voxel grid, so the voxels keep what they would keep of the whole
    frame. 1 (every pixel) without voxels or when the spacing cannot be measured."""
    if voxel_size <= 0:
        return 1
    spacing = pixel_spacing(grid_points)
    if not np.isfinite(spacing):
        return 1
    return int(np.clip(np.floor(voxel_size / spacing), 1, MAX_STRIDE))


@_k._njit()
def _lattice_pass(pts, stride, rot, trans):  # pragma: no cover - compiled
    """One read of an H×W×3 grid: the number of invalid pixels in the whole frame, and the
    valid pixels of the stride lattice transformed to the world (R p + t) with their flat pixel
    index and the camera-frame extent of those pixels (max over axes of max − min)."""
    h, w = pts.shape[0], pts.shape[1]
    invalid = 0
    for r in range(h):
        for c in range(w):
            a, b, z = pts[r, c, 0], pts[r, c, 1], pts[r, c, 2]
            if not (np.isfinite(a) and np.isfinite(b) and np.isfinite(z)) or (a == 0 and b == 0 and z == 0):
                invalid += 1
    hs, ws = (h + stride - 1) // stride, (w + stride - 1) // stride
    out = np.empty((hs * ws, 3), np.float64)
    index = np.empty(hs * ws, np.int64)
    mn = np.full(3, np.inf)
    mx = np.full(3, -np.inf)
    m = 0
    for r in range(0, h, stride):
        for c in range(0, w, stride):
            a, b, z = pts[r, c, 0], pts[r, c, 1], pts[r, c, 2]
            if not (np.isfinite(a) and np.isfinite(b) and np.isfinite(z)) or (a == 0 and b == 0 and z == 0):
                continue
            mn[0], mx[0] = min(mn[0], a), max(mx[0], a)
            mn[1], mx[1] = min(mn[1], b), max(mx[1], b)
            mn[2], mx[2] = min(mn[2], z), max(mx[2], z)
            out[m, 0] = rot[0, 0] * a + rot[0, 1] * b + rot[0, 2] * z + trans[0]
            out[m, 1] = rot[1, 0] * a + rot[1, 1] * b + rot[1, 2] * z + trans[1]
            out[m, 2] = rot[2, 0] * a + rot[2, 1] * b + rot[2, 2] * z + trans[2]
            index[m] = r * w + c
            m += 1
    extent = max(mx[0] - mn[0], max(mx[1] - mn[1], mx[2] - mn[2])) if m else 0.0
    return out[:m], index[:m], invalid, extent


def lattice(
    points: np.ndarray, grid: tuple[int, int], pose: np.ndarray, voxel_size: float
) -> tuple[np.ndarray, np.ndarray, int, float, int]:
    """(world points of the lattice's valid pixels, their flat pixel index, invalid pixels in
    the whole frame, the lattice's camera-frame extent, the stride) for one organised cloud
    (``points``: (H·W)×3 row-major, read in place)."""
    pts = np.asarray(points).reshape(grid[0], grid[1], 3)
    stride = stride_for(pts, voxel_size)
    world, index, invalid, extent = _lattice_pass(
        pts,
        stride,
        np.ascontiguousarray(pose[:3, :3], np.float64),
        np.ascontiguousarray(pose[:3, 3], np.float64),
    )
    return world, index, int(invalid), float(extent), stride


__all__ = ["GridCloud", "as_grid", "grid_of", "lattice", "pixel_spacing", "stride_for"]
