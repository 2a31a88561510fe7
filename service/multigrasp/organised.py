"""The organised-input fast path: clouds whose pixel grid is known (depth images, organised clouds).

Why: a 1280×720 depth frame holds many times more points than a 3 mm voxel grid of the scene
keeps, most of them the table, and the unorganised path transforms, validates, splits and copies
every one of them. On the pixel grid it is cheaper:

1. :func:`lattice` — one read of the frame counts its invalid pixels and transforms only a
   lattice of every s-th pixel in both directions (s: the lattice stays finer than the voxel
   size). The table is found, cut and kept aside on the lattice.
2. :func:`survivors` — one more read keeps every pixel above the table and inside the workspace,
   transformed as the unorganised path transforms it, so both paths give the filters the same
   scene. Not the lattice's: a lattice samples surfaces by their image footprint, and surfaces
   seen at a grazing angle (an object's sides, from above) then keep fewer voxels than the whole
   frame gives them, so GEN draws another mix of sides and tops. Dropping table pixels by a
   camera-frame plane test before transforming them makes the read cheap.
3. :func:`grid_normals` — the normals at GEN's points, from the pixels around each point's
   own (the radius normals' 1 cm ball, found on the grid instead of a cell grid of the cloud).

No full-frame copy is made: the caller's array is read in place, and the scene keeps a
reference to it (:class:`PixelFrame`) for the normals.

A cloud carries its layout as a :class:`GridCloud`: an ordinary (H·W)×3 array (so every
consumer that only wants points keeps working) with ``grid = (H, W)``. An H×W×3 array passed to
:func:`multigrasp.cloud.assemble` is taken as organised too. Slices, copies and arithmetic on a
``GridCloud`` are plain arrays again: only the array made by :func:`as_grid` claims a layout.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from multigrasp import _kernels as _k

MAX_STRIDE = 8  # coarser than this and thin objects (a pen seen side-on) lose their pixels
SPACING_ROWS = 9  # rows sampled to measure the pixel spacing
SAME_SURFACE_M = 0.02  # neighbouring pixels farther apart than this straddle a depth edge
CUT_SLACK_M = 1e-6  # far beyond rounding: the camera-frame plane test never drops a pixel the world one keeps
WINDOW_SAMPLES = 8  # a normal's pixel window is read at most this many samples each side of its centre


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
    """Every how many pixels the lattice keeps: the largest s whose lattice (s × the pixel
    spacing) is still no coarser than the voxel grid: dense enough for what the lattice serves
    (the table's fit, its inliers kept aside, its extent on 1 cm cells). 1 (every pixel) without
    voxels or when the spacing cannot be measured."""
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


@_k._njit()
def _survivors_pass(
    pts, stride, rot, trans, plane, cam_plane, threshold, use_plane, lo, hi, use_box
):  # pragma: no cover - compiled
    """One read of an H×W×3 grid after the table is found: every valid pixel transformed to the
    world (R p + t, the unorganised path's arithmetic), kept when inside the box and more than
    ``threshold`` above the plane (the unorganised path's split); returns (kept world points in
    pixel order, their flat pixel index, valid pixels inside the box off the lattice — 0 without
    a box). Without a box that count is not needed, so a pixel clearly on or below the table
    by the plane in the camera frame (``cam_plane``, ``CUT_SLACK_M`` inside the threshold) is
    dropped before its transform: most of a frame is table."""
    h, w = pts.shape[0], pts.shape[1]
    out = np.empty((h * w, 3), np.float64)  # pages untouched past the last survivor stay unmapped
    index = np.empty(h * w, np.int64)
    off_lattice = 0
    m = 0
    quick = use_plane and not use_box
    below = threshold - CUT_SLACK_M
    for r in range(h):
        for c in range(w):
            a, b, z = pts[r, c, 0], pts[r, c, 1], pts[r, c, 2]
            if quick and cam_plane[0] * a + cam_plane[1] * b + cam_plane[2] * z + cam_plane[3] <= below:
                continue  # false for NaN: an invalid pixel goes on to the validity test
            if not (np.isfinite(a) and np.isfinite(b) and np.isfinite(z)) or (a == 0 and b == 0 and z == 0):
                continue
            x = rot[0, 0] * a + rot[0, 1] * b + rot[0, 2] * z + trans[0]
            y = rot[1, 0] * a + rot[1, 1] * b + rot[1, 2] * z + trans[1]
            zw = rot[2, 0] * a + rot[2, 1] * b + rot[2, 2] * z + trans[2]
            if use_box and (x < lo[0] or x > hi[0] or y < lo[1] or y > hi[1] or zw < lo[2] or zw > hi[2]):
                continue
            if use_box and (r % stride != 0 or c % stride != 0):
                off_lattice += 1
            if use_plane and plane[0] * x + plane[1] * y + plane[2] * zw + plane[3] <= threshold:
                continue
            out[m, 0], out[m, 1], out[m, 2] = x, y, zw
            index[m] = r * w + c
            m += 1
    return out[:m].copy(), index[:m].copy(), off_lattice


def survivors(
    points: np.ndarray,
    grid: tuple[int, int],
    pose: np.ndarray,
    plane: np.ndarray | None,
    threshold: float,
    box: np.ndarray | None,
    stride: int,
) -> tuple[np.ndarray, np.ndarray, int]:
    """(world points, flat pixel index) of every valid pixel that survives the table cut and
    the workspace, and how many valid pixels off the lattice (``stride``) lie inside the
    workspace (0 without one: then every valid pixel does).

    Why every pixel and not the lattice's: a lattice samples a surface by its image footprint,
    so surfaces seen at a grazing angle (an object's sides, from above) leave gaps between its
    pixels wider than a voxel, and the voxel grid keeps fewer of their voxels than it keeps of
    the whole frame — GEN, sampling voxels, then draws another mix of sides and tops than on
    the same frame sent unorganised. What survives the table is a small share of the frame, so
    reading all of it here gives the filters the unorganised path's scene at little cost; the
    lattice still serves the table (RANSAC, its inliers, its extent)."""
    pts = np.asarray(points).reshape(grid[0], grid[1], 3)
    lo, hi = box if box is not None else np.zeros((2, 3))
    rot = np.ascontiguousarray(pose[:3, :3], np.float64)
    trans = np.ascontiguousarray(pose[:3, 3], np.float64)
    plane_w = np.zeros(4) if plane is None else np.asarray(plane, np.float64)
    world, index, off_lattice = _survivors_pass(
        pts,
        int(stride),
        rot,
        trans,
        plane_w,
        np.r_[plane_w[:3] @ rot, plane_w[:3] @ trans + plane_w[3]],  # n·(R p + t) + d = (Rᵀn)·p + (n·t + d)
        float(threshold),
        plane is not None,
        np.asarray(lo, np.float64),
        np.asarray(hi, np.float64),
        box is not None,
    )
    return world, index, int(off_lattice)


def focal_length(grid_points: np.ndarray) -> float:
    """The camera's focal length in pixels as the grid itself shows it: the median of depth over
    the sideways step between horizontally neighbouring valid pixels on the same surface (an
    organised cloud carries no intrinsics). 0 when nothing is measurable."""
    h = grid_points.shape[0]
    rows = grid_points[np.linspace(0, h - 1, min(SPACING_ROWS, h)).astype(np.int64)].astype(np.float64)
    with np.errstate(invalid="ignore", divide="ignore"):
        step = np.abs(np.diff(rows[:, :, 0], axis=1))
        ok = np.isfinite(step) & (step > 0) & (np.abs(np.diff(rows[:, :, 2], axis=1)) < SAME_SURFACE_M)
        ok &= (rows[:, 1:, 2] > 0) & (rows[:, :-1, 2] > 0)
        ratio = rows[:, 1:, 2] / step
    return float(np.median(ratio[ok])) if ok.any() else 0.0


@_k._njit()
def _window_normals(pts, rows, cols, centres, focal, radius, samples):  # pragma: no cover - compiled
    """PCA normals (camera frame, toward the camera) at ``centres`` (m×3, camera frame) from the
    valid pixels of an H×W×3 grid in a window around pixel (``rows``, ``cols``) that lie within
    ``radius`` of the centre. The window's half-width is the radius in pixels at the centre's
    depth (radius · focal / z; its distance from the origin where z ≤ 0, a cloud not in its
    camera's frame); it is read every ``step`` pixels, at most ``samples`` a side of the centre,
    so a point costs at most (2 · samples + 1)² reads whatever the window. Zero where undefined:
    fewer than 3 pixels, or all on a line (the radius normals' rule)."""
    h, w = pts.shape[0], pts.shape[1]
    m = rows.shape[0]
    out = np.zeros((m, 3))
    r2 = radius * radius
    for i in range(m):
        qx, qy, qz = centres[i, 0], centres[i, 1], centres[i, 2]
        depth = qz if qz > 0 else np.sqrt(qx * qx + qy * qy + qz * qz)
        half = int(min(np.ceil(radius * focal / max(depth, 1e-6)), h + w))
        step = max(1, (half + samples - 1) // samples)
        half = (half // step) * step
        n = 0.0
        sx = sy = sz = 0.0
        sxx = sxy = sxz = syy = syz = szz = 0.0
        for r in range(max(rows[i] - half, rows[i] % step), min(rows[i] + half + 1, h), step):
            for c in range(max(cols[i] - half, cols[i] % step), min(cols[i] + half + 1, w), step):
                dx, dy, dz = pts[r, c, 0] - qx, pts[r, c, 1] - qy, pts[r, c, 2] - qz
                if not dx * dx + dy * dy + dz * dz <= r2:  # also drops NaN (no return)
                    continue
                n += 1.0
                sx += dx
                sy += dy
                sz += dz
                sxx += dx * dx
                sxy += dx * dy
                sxz += dx * dz
                syy += dy * dy
                syz += dy * dz
                szz += dz * dz
        x, y, z = _k._normal_from_sums(n, sx, sy, sz, sxx, sxy, sxz, syy, syz, szz)
        if x == 0.0 and y == 0.0 and z == 0.0:  # undefined: the output row stays as it was
            continue
        if x * qx + y * qy + z * qz > 0:  # toward the camera, at the origin of its frame
            x, y, z = -x, -y, -z
        out[i, 0], out[i, 1], out[i, 2] = x, y, z
    return out


@dataclass(frozen=True)
class PixelFrame:
    """One organised camera's frame as the scene keeps it for the normals: its H×W×3
    camera-frame ``points`` (the caller's array, not a copy), camera→world ``pose`` and
    ``focal`` length in pixels (:func:`focal_length`)."""

    points: np.ndarray
    pose: np.ndarray
    focal: float

    @classmethod
    def of(cls, points: np.ndarray, grid: tuple[int, int], pose: np.ndarray) -> PixelFrame:
        pts = np.asarray(points).reshape(grid[0], grid[1], 3)
        return cls(pts, np.asarray(pose, np.float64), focal_length(pts))


def grid_normals(
    frame: PixelFrame, world: np.ndarray, pixels: np.ndarray, radius: float, samples: int = WINDOW_SAMPLES
) -> np.ndarray:
    """Unit normals (world, toward the camera; zero where undefined) at ``world`` points (m×3)
    seen at flat ``pixels`` of ``frame``: PCA of the frame's pixels around each within
    ``radius`` — the radius normals' ball, found on the pixel grid instead of a cell grid of
    the whole cloud, on the raw pixels rather than voxel centroids."""
    rot, trans = frame.pose[:3, :3], frame.pose[:3, 3]
    centres = (np.asarray(world, np.float64) - trans) @ rot  # world → camera: Rᵀ (p − t)
    rows, cols = np.divmod(np.asarray(pixels, np.int64), frame.points.shape[1])
    if frame.focal <= 0:
        return np.zeros((len(centres), 3))
    order = np.argsort(pixels, kind="stable")  # in pixel order, neighbouring windows share cache lines
    normals = np.empty((len(centres), 3))
    normals[order] = _window_normals(
        frame.points,
        rows[order],
        cols[order],
        np.ascontiguousarray(centres[order]),
        float(frame.focal),
        float(radius),
        int(samples),
    )
    return normals @ rot.T


__all__ = [
    "GridCloud",
    "PixelFrame",
    "as_grid",
    "focal_length",
    "grid_normals",
    "grid_of",
    "lattice",
    "pixel_spacing",
    "stride_for",
    "survivors",
]
