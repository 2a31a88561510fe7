"""TF: the cloud in every candidate's gripper frame, cropped and resampled for the network.

Two paths with identical output. The compiled one (``_kernels.crop_resample``) walks, per
candidate, the coarse buckets of points that can reach its crop box and transforms only
those. The numpy one (:func:`local_points` + :func:`resample`) transforms every point into
every frame with one matrix product per chunk of candidates and keeps the (candidate, point)
pairs inside the box — simple, exact, and ~10× slower; it serves pairs precomputed for the
filters (and is the kernel's test reference). Both see the points in the same (bucketed)
order, so their resamples agree point for point.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from multigrasp import _kernels as _k

# |x| < 0.09, |y| < 0.076, −0.085 < z < 0.155 (authors' code; docs/paper.md)
CROP_BOX = np.array([[-0.09, -0.076, -0.085], [0.09, 0.076, 0.155]])
DEFAULT_POINTS = 1024
_CHUNK_ELEMS = 1_500_000  # candidates × points per chunk: bounds the temporaries


@dataclass(frozen=True)
class LocalPoints:
    """(candidate, point) pairs with the point in that candidate's gripper frame, sorted by
    candidate. ``starts[i]:starts[i+1]`` are candidate i's pairs."""

    cand: np.ndarray  # M int64
    point: np.ndarray  # M int64
    xyz: np.ndarray  # M×3 float32
    starts: np.ndarray  # k+1 int64
    box: np.ndarray  # the 2×3 box (open) they were cut to

    def within(self, box: np.ndarray) -> LocalPoints:
        """The pairs strictly inside a smaller box."""
        box = np.asarray(box, dtype=np.float32)
        keep = np.ones(len(self.xyz), dtype=bool)
        for j in range(3):
            keep &= (self.xyz[:, j] > box[0, j]) & (self.xyz[:, j] < box[1, j])
        cand = self.cand[keep]
        k = len(self.starts) - 1
        starts = np.r_[0, np.cumsum(np.bincount(cand, minlength=k))]
        return LocalPoints(cand, self.point[keep], self.xyz[keep], starts, np.asarray(box, float))


def local_points(points: np.ndarray, positions: np.ndarray, rotations: np.ndarray, box) -> LocalPoints:
    """All (candidate, point) pairs whose point lies strictly inside ``box`` (2×3, gripper
    frame): local = Rᵀ (p − c), for every candidate at once, in chunks."""
    box = np.asarray(box, dtype=np.float64)
    k, n = len(positions), len(points)
    if k == 0 or n == 0:
        empty = np.zeros(0, dtype=np.int64)
        return LocalPoints(empty, empty, np.zeros((0, 3), np.float32), np.zeros(k + 1, np.int64), box)
    # float64 so this reference path and the compiled one agree to rounding
    origin = positions.mean(axis=0)
    pts_t = np.ascontiguousarray((points - origin).T)  # 3×N
    rel = positions - origin
    rot = rotations.astype(np.float64)
    lo, hi = box
    chunk = max(1, _CHUNK_ELEMS // max(n, 1))
    cands, pts, xyzs = [], [], []
    for s in range(0, k, chunk):
        r = rot[s : s + chunk]  # ch×3×3, columns = axes
        m = len(r)
        rt = r.transpose(0, 2, 1).reshape(3 * m, 3)  # rows = axes
        local = (rt @ pts_t).reshape(m, 3, n)
        local -= np.einsum("mji,mj->mi", r, rel[s : s + m])[:, :, None]
        keep = (local[:, 0] > lo[0]) & (local[:, 0] < hi[0])
        for j in (1, 2):
            keep &= local[:, j] > lo[j]
            keep &= local[:, j] < hi[j]
        ci, pi = np.nonzero(keep)
        cands.append(ci + s)
        pts.append(pi)
        xyzs.append(
            np.stack([local[ci, 0, pi], local[ci, 1, pi], local[ci, 2, pi]], axis=1).astype(np.float32)
        )
    cand = np.concatenate(cands).astype(np.int64)
    starts = np.r_[0, np.cumsum(np.bincount(cand, minlength=k))].astype(np.int64)
    return LocalPoints(cand, np.concatenate(pts).astype(np.int64), np.concatenate(xyzs), starts, box)


def column_min(a: np.ndarray) -> np.ndarray:
    """Per-column minimum of an N×3 array: ~15× faster than ``a.min(axis=0)``, whose
    reduction over a 3-wide inner axis is numpy's slow case."""
    return np.array([a[:, j].min() for j in range(a.shape[1])])


def column_max(a: np.ndarray) -> np.ndarray:
    return np.array([a[:, j].max() for j in range(a.shape[1])])


@dataclass(frozen=True)
class Buckets:
    """Points sorted into coarse cubic buckets, so a compiled loop can skip every bucket
    that cannot reach a candidate's box (most of the scene, for most candidates)."""

    points: np.ndarray  # N×3 float64, bucket order
    order: np.ndarray  # N: index into the original points
    centers: np.ndarray  # B×3, occupied buckets only
    starts: np.ndarray  # B+1
    radius: float  # circumscribed radius of a bucket
    half: float = 0.0  # half the bucket's edge
    origin: np.ndarray | None = None  # (3,) subtracted from ``local32``
    local32: tuple | None = None  # (x, y, z) float32 columns of points − origin: SIMD-friendly


def buckets(points: np.ndarray, size: float = 0.03) -> Buckets:
    points = np.ascontiguousarray(points, dtype=np.float64)
    if len(points) == 0:
        empty = np.zeros(0, np.float32)
        return Buckets(
            points,
            np.zeros(0, np.int64),
            np.zeros((0, 3)),
            np.zeros(1, np.int64),
            size,
            size / 2,
            np.zeros(3),
            (empty, empty, empty),
        )
    lo = column_min(points)
    q = np.floor((points - lo) / size).astype(np.int64)
    dims = np.floor((column_max(points) - lo) / size).astype(np.int64) + 1
    key = (q[:, 0] * dims[1] + q[:, 1]) * dims[2] + q[:, 2]
    order = np.argsort(key, kind="stable")
    sk = key[order]
    first = np.flatnonzero(np.r_[True, sk[1:] != sk[:-1]])
    starts = np.r_[first, len(sk)].astype(np.int64)
    centers = lo + (q[order[first]] + 0.5) * size
    sorted_pts = np.ascontiguousarray(points[order])
    cols = tuple(np.ascontiguousarray(sorted_pts[:, j] - lo[j], dtype=np.float32) for j in range(3))
    return Buckets(sorted_pts, order, centers, starts, size * np.sqrt(3) / 2, size / 2, lo, cols)


def _phases(k: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).random(k)


def resample(
    local: LocalPoints, n_points: int = DEFAULT_POINTS, seed: int = 0
) -> tuple[np.ndarray, np.ndarray]:
    """Per candidate, ``n_points`` of its m points: stratified without replacement when
    m ≥ N (every (m/N)-th point with a seeded random phase, so the sample covers the crop
    evenly), all m points repeated cyclically when fewer. Returns (crops k×N×3 float32,
    valid k bool); a candidate with no points is invalid and its crop is zeros.

    Why not a shuffle: a random permutation of ~10⁶ pairs costs a sort (≈ 300 ms here);
    this is O(k·N)."""
    k = len(local.starts) - 1
    counts = np.diff(local.starts)
    valid = counts > 0
    out = np.zeros((k, n_points, 3), dtype=np.float32)
    if not valid.any():
        return out, valid
    phase = _phases(k, seed)[valid][:, None]
    m = counts[valid][:, None]
    j = np.arange(n_points)[None]
    strided = np.floor((j + phase) * (m / n_points)).astype(np.int64)
    offset = np.where(m >= n_points, strided, j % m)
    out[valid] = local.xyz[local.starts[:-1][valid][:, None] + offset]
    return out, valid


def crop_points(scene, table_in_crop: bool) -> np.ndarray:
    """The points TF crops from an assembled scene: its points, plus the support plane's
    inliers (``scene.table_points``) for a model trained with the table in its crops (its
    config's ``table_in_crop``), so the network can see where a close would meet the table.
    Training crops the same points: a shard's stored table points, else ones synthesized from
    the plane and the sample's cameras (``train.table_synth``)."""
    if not table_in_crop:  # before reading table_points: they are voxelised on first use
        return scene.points
    table = getattr(scene, "table_points", None)
    if table is None or not len(table):
        return scene.points
    return np.concatenate([scene.points, table])


def crop(points: np.ndarray, candidates, n_points: int = DEFAULT_POINTS, seed: int = 0, local=None):
    """(crops k×N×3 float32, valid k bool): the cloud in each candidate's gripper frame,
    cropped to :data:`CROP_BOX` (strict inequalities), resampled to N. ``local``: pairs
    already computed over a box containing the crop box (shared with the filters)."""
    if local is None:
        # both paths see the points in bucket order, so their resamples are identical
        b = buckets(points)
        if len(b.points) and len(candidates):
            crops, counts = _k.crop_resample(
                b.points,
                b.centers,
                b.starts,
                b.radius,
                np.ascontiguousarray(candidates.positions, np.float64),
                np.ascontiguousarray(candidates.rotations, np.float64),
                CROP_BOX[0],
                CROP_BOX[1],
                _phases(len(candidates), seed),
                n_points,
            )
            return crops, counts > 0
        # not a twin: no points or no candidates, local_points' empty answer
        local = local_points(b.points, candidates.positions, candidates.rotations, CROP_BOX)
    elif not np.allclose(local.box, CROP_BOX):
        if np.any(local.box[0] > CROP_BOX[0]) or np.any(local.box[1] < CROP_BOX[1]):
            raise ValueError("local points were cut to a box that does not contain CROP_BOX")
        local = local.within(CROP_BOX)
    return resample(local, n_points, seed)


__all__ = ["CROP_BOX", "LocalPoints", "crop", "crop_points", "local_points", "resample"]
