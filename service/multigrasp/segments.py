"""Object-aware candidates: reject a (candidate, type) whose closing volume holds two objects.

Why: the paper's multi-object grasps (two pile objects picked, or one pushed into the hand
by a finger) come from candidates whose fingers close around more than one object; its
suggested fix is "an off-the-shelf … segmentation … and an additional filtering step in
GEN". Here the table-free cloud the filters see is split into objects by Euclidean
clustering — open3d's DBSCAN (``PointCloud.cluster_dbscan``) — and a (candidate, type) pair
is rejected when the volume that type's fingers sweep while closing
(``GripperSpec.swept_boxes``, the points-between-fingers filter's volume, counted by
:func:`multigrasp.filters.points_between_fingers` once per segment) holds points of more
than one segment. DBSCAN's noise points (label −1) belong to no segment and never count.

Parameters, and why:

* ``eps`` 1 cm — the neighbourhood radius: about 3× the service's 3 mm voxel, so a surface
  stays connected where a camera sees it obliquely (spacing 2–3× the voxel) and across
  small holes; objects closer than 1 cm to each other become one segment (the filter then
  does nothing for them: DBSCAN cannot split touching objects). At most 3 cm (``MAX_EPS``):
  open3d keeps every point's neighbour list, so memory and time grow as eps² × points.
* ``min_points`` 10 — points within ``eps`` for a core point: a surface patch of 1 cm radius
  at 3 mm spacing holds ≈ 30, so real surfaces are cores even at their edges, while a few
  stray points (flying pixels at depth edges) are noise rather than an extra "object".

Deterministic: DBSCAN has no randomness (KD-tree neighbours, clusters grown in point order),
and the point order is the assembled cloud's, itself a function of the request; the same
request gives the same labels (tests/core/test_segments.py runs it repeatedly).

Off by default: the issue makes it "on by default only if it measures better", and it did
not: in the clearing table's ``5type+segments`` system (20 trials, the retrained hand-v2
models, 2026-12-21) removal was 0.581 against 0.592 for plain 5type, inside each other's 95 %
intervals, though multi-object picks fell from 3 to 0 (``bench/results/clear_table.json``).
open3d is imported only when the option is used, so serving without it stays as light.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from multigrasp.errors import InputError
from multigrasp.filters import gripper_region, points_between_fingers
from multigrasp.gen import Candidates
from multigrasp.gripper import GripperSpec

DEFAULT_EPS = 0.01  # m
DEFAULT_MIN_POINTS = 10
MAX_EPS = 0.03  # DBSCAN keeps every point's neighbour list: memory grows as eps² × points; 3 cm is 10 voxels


class SegmentsUnavailable(InputError):
    """The option needs open3d, which this install lacks: the server's limitation, not the caller's (501)."""

    status = 501


@dataclass(frozen=True)
class SegmentOptions:
    """DBSCAN's neighbourhood radius ``eps`` (m) and core-point count ``min_points``."""

    eps: float = DEFAULT_EPS
    min_points: int = DEFAULT_MIN_POINTS

    def validated(self) -> SegmentOptions:
        if not (isinstance(self.eps, (int, float)) and math.isfinite(self.eps) and 0 < self.eps <= MAX_EPS):
            raise InputError(f"must be a distance in (0, {MAX_EPS}] metres", "segments.eps")
        if not isinstance(self.min_points, (int, np.integer)) or not 1 <= self.min_points <= 1000:
            raise InputError("must be an integer between 1 and 1000", "segments.min_points")
        return self


def segment(points: np.ndarray, options: SegmentOptions | None = None) -> np.ndarray:
    """(N int) segment label of every point, −1 for DBSCAN's noise."""
    opts = (options or SegmentOptions()).validated()
    points = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 3)
    if len(points) == 0:
        return np.zeros(0, np.int64)
    try:
        import open3d as o3d
    except ImportError as exc:
        raise SegmentsUnavailable(
            "object-aware candidates need open3d, which this server lacks: install open3d-cpu==0.20.0 (the [dev] "
            "extra) where the service runs, or send the request without `segments`",
            "segments",
            code="not_installed",
        ) from exc
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
    labels = cloud.cluster_dbscan(eps=float(opts.eps), min_points=int(opts.min_points), print_progress=False)
    return np.asarray(labels, dtype=np.int64)


def segments_held(
    points: np.ndarray,
    labels: np.ndarray,
    candidates: Candidates,
    spec: GripperSpec,
    rows: np.ndarray | None = None,
) -> np.ndarray:
    """(k×n int) how many segments have at least one point in each (candidate, type)'s
    closing volume; only candidates ``rows`` are examined (others stay 0). Segments out of
    the gripper's reach of a candidate are skipped before the point test."""
    k, n = len(candidates), spec.n_types
    held = np.zeros((k, n), np.int64)
    rows = np.arange(k) if rows is None else np.asarray(rows, np.int64)
    if len(rows) == 0 or len(points) == 0:
        return held
    region = gripper_region(spec)
    reach = float(np.linalg.norm(np.maximum(np.abs(region[0]), np.abs(region[1]))))  # any gripper-frame point
    pos = candidates.positions[rows]
    for s in np.unique(labels[labels >= 0]):
        pts = points[labels == s]
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        gap = np.linalg.norm(np.maximum(np.maximum(lo - pos, pos - hi), 0.0), axis=1)
        near = rows[gap <= reach]
        if len(near) == 0:
            continue
        count = points_between_fingers(pts, candidates.subset(near), spec)
        held[near] += count > 0  # −1 (every type collides with this segment alone): infeasible anyway
    return held


def multi_object(
    points: np.ndarray,
    labels: np.ndarray,
    candidates: Candidates,
    spec: GripperSpec,
    rows: np.ndarray | None = None,
) -> np.ndarray:
    """(k×n bool) the pairs whose closing volume holds points of more than one segment."""
    return segments_held(points, labels, candidates, spec, rows) > 1


__all__ = [
    "DEFAULT_EPS",
    "DEFAULT_MIN_POINTS",
    "MAX_EPS",
    "SegmentOptions",
    "SegmentsUnavailable",
    "multi_object",
    "segment",
    "segments_held",
]
