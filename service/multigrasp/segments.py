"""Object-aware candidates: reject a (candidate, type) whose closing volume holds two objects.

Why: the paper's multi-object grasps (two pile objects picked, or one pushed into the hand
by a finger) come from candidates whose fingers close around more than one object; its
suggested fix is "an off-the-shelf … segmentation … and an additional filtering step in
GEN". Here the table-free cloud the filters see is split into objects by Euclidean
clustering — DBSCAN, on scipy's KD-tree and connected components — and a (candidate, type) pair
is rejected when the volume that type's fingers sweep while closing
(``GripperSpec.swept_boxes``, the points-between-fingers filter's volume, counted by
:func:`multigrasp.filters.points_between_fingers` once per segment) holds points of more
than one segment. DBSCAN's noise points (label −1) belong to no segment and never count.

Parameters, and why:

* ``eps`` 1 cm — the neighbourhood radius: about 3× the service's 3 mm voxel, so a surface
  stays connected where a camera sees it obliquely (spacing 2–3× the voxel) and across
  small holes; objects closer than 1 cm to each other become one segment (the filter then
  does nothing for them: DBSCAN cannot split touching objects). At most 3 cm (``MAX_EPS``):
  every pair of points within eps is held at once, so memory and time grow as eps² × points.
* ``min_points`` 10 — points within ``eps`` for a core point: a surface patch of 1 cm radius
  at 3 mm spacing holds ≈ 30, so real surfaces are cores even at their edges, while a few
  stray points (flying pixels at depth edges) are noise rather than an extra "object".

The labels are open3d's ``PointCloud.cluster_dbscan``, point for point (tests/core/test_segments.py
compares them with open3d, a dev dependency): a point is a core point when at least
``min_points`` points, itself included, lie within ``eps``; clusters are the connected groups
of core points, numbered in the order of their first core point; a non-core point next to a
core point joins the lowest-numbered such cluster, any other point is noise (−1). Why not
open3d itself: it is a wheel of hundreds of megabytes that the serving install (and so the
container image) does not carry, while scipy is already there; both do the same
fixed-radius neighbour search in C.

Deterministic: DBSCAN defined this way has no randomness and no dependence on search order,
and the point order is the assembled cloud's, itself a function of the request; the same
request gives the same labels.

Off by default: it is on by default only once it measures better in the clearing benchmark,
and it has not (the ``5type+segments`` system of ``bench/results/clear_table.json``; the
figures are in ``docs/decisions.md``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from multigrasp.errors import InputError
from multigrasp.filters import gripper_region, points_between_fingers
from multigrasp.gen import Candidates
from multigrasp.gripper import GripperSpec

DEFAULT_EPS = 0.01  # m
DEFAULT_MIN_POINTS = 10
MAX_EPS = 0.03  # every pair within eps is held: memory grows as eps² × points; 3 cm is 10 voxels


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
    """(N int) segment label of every point, −1 for DBSCAN's noise (open3d's labels)."""
    opts = (options or SegmentOptions()).validated()
    points = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 3)
    n = len(points)
    labels = np.full(n, -1, np.int64)
    if n == 0:
        return labels
    pairs = cKDTree(points).query_pairs(float(opts.eps), output_type="ndarray").astype(np.int64)
    core = np.bincount(pairs.ravel(), minlength=n) + 1 >= int(opts.min_points)  # +1: the point itself
    if not core.any():
        return labels
    both = core[pairs[:, 0]] & core[pairs[:, 1]]
    links = pairs[both]
    graph = coo_matrix((np.ones(len(links), np.int8), (links[:, 0], links[:, 1])), shape=(n, n))
    _, component = connected_components(graph, directed=False)
    cores = np.flatnonzero(core)  # ascending: a component's first entry is its first core point
    found, first = np.unique(component[cores], return_index=True)
    number = np.empty(component.max() + 1, np.int64)
    number[found[np.argsort(first)]] = np.arange(len(found))
    labels[cores] = number[component[cores]]
    # border points: the lowest-numbered cluster among their core neighbours
    edge = pairs[~both & (core[pairs[:, 0]] | core[pairs[:, 1]])]
    inner = np.where(core[edge[:, 0]], edge[:, 0], edge[:, 1])
    outer = np.where(core[edge[:, 0]], edge[:, 1], edge[:, 0])
    border = np.full(n, np.iinfo(np.int64).max)
    np.minimum.at(border, outer, labels[inner])
    joined = border < np.iinfo(np.int64).max
    labels[joined] = border[joined]
    return labels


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
    "multi_object",
    "segment",
    "segments_held",
]
